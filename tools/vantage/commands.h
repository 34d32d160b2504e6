// The `vantage` subcommands. Each returns a process exit code (cli::kExit*).
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "cli.h"
#include "output_name.h"

namespace vantage::cli {

int runRender(int argc, char** argv);
int runValidate(int argc, char** argv);
int runView(int argc, char** argv);
int runDevices(int argc, char** argv);
int runPose(int argc, char** argv);
int runStadium(int argc, char** argv);
int runBench(int argc, char** argv, std::chrono::steady_clock::time_point processStart);

// `render SCENE.json` once its flags are judged: the scene loaded, its frames rendered to `out`.
struct SceneFlags {
  std::optional<std::uint32_t> frames;
  std::optional<Size> size;
  std::optional<float> time;  // the first frame's time on the camera path
};
int renderScene(const Args& args, const std::string& input, const OutputName& out, const SceneFlags& flags);

// `vantage COMMAND --help`: that command's help on stdout; false for an unknown command.
bool printCommandHelp(const std::string& command);

}  // namespace vantage::cli
