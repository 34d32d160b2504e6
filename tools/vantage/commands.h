// The `vantage` subcommands. Each returns a process exit code (cli::kExit*).
#pragma once

#include <chrono>

namespace vantage::cli {

int runRender(int argc, char** argv);
int runValidate(int argc, char** argv);
int runView(int argc, char** argv);
int runDevices(int argc, char** argv);
int runPose(int argc, char** argv);
int runStadium(int argc, char** argv);
int runBench(int argc, char** argv, std::chrono::steady_clock::time_point processStart);

}  // namespace vantage::cli
