// vantage: the command-line front end of the engine.
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <string>

#include "app.h"
#include "cli.h"
#include "commands.h"
#include "core/text.h"

namespace {

// Each command's help: its synopsis lines, then what it does. `vantage --help` lists them all;
// `vantage COMMAND --help` prints one.
struct CommandHelp {
  const char* name;
  const char* text;
};
const CommandHelp kCommands[] = {
    {"render",
     "  render INPUT --out OUT.png [--clip NAME|INDEX] [--time T] [--size WxH]\n"
     "         render a glTF character posed at a clip time to a PNG (headless); INPUT may be a\n"
     "         view space (--camera X,Y,Z [--look-at X,Y,Z] [--asset-root DIR]: the pose that\n"
     "         camera gets)\n"
     "  render SCENE.json --out wave.mp4|frame_%04d.png|DIR/|one.png [--frames N] [--time T]\n"
     "         [--size WxH] [--asset-root DIR]\n"
     "         render a crowd scene along its camera path from --time (MP4 through ffmpeg), stats\n"
     "         JSON beside; Ctrl-C stops it with the frames so far written; --out takes one %d or\n"
     "         %0Nd (%% is a literal %)\n"},
    {"validate", "  validate FILE        check a glTF file; prints a summary, exit 1 on errors\n"},
    {"view",
     "  view INPUT|VIEWSPACE.json|SCENE.json [--clip NAME|INDEX] [--size WxH]\n"
     "       [--frames N [--screenshot F.png]] [--asset-root DIR] [--global-path]\n"
     "         open a window: play a character's clip; orbit a view space (drag: the pose and\n"
     "         stencil follow); or a crowd scene with controls (play, scrub, fly, r, weighting,\n"
     "         LOD colours, shadows, the global camera's path and look-at: --global-path shows\n"
     "         them from the start; click a character to see its view space)\n"},
    {"pose",
     "  pose VIEWSPACE.json --camera X,Y,Z [--look-at X,Y,Z] [--time T]\n"
     "       [--weights continuous|barycentric|inverse-distance] [-r N] [--json] [--asset-root DIR]\n"
     "         evaluate a view space for one camera: print the stencil and the blended pose\n"},
    {"bench",
     "  bench SCENE.json|VIEWSPACE.json[,...] [--characters 1000,10000] [--frames N] [--size WxH]\n"
     "       [--json FILE] [--csv FILE] [--png FILE] [--no-naive] [--no-shadows] [--layers]\n"
     "       [--far wave-poses|key-pose] [-b] [-bw S] [-br S] [-bf FILE] [-bt]\n"
     "         the GPU crowd pipeline (a scene, or a synthetic stadium of those archetypes): frame\n"
     "         times (the --frames spread over one loop of a scene's camera path), GPU pass times,\n"
     "         and naive / raster / bandwidth ratios measured in the same run; --layers: what the\n"
     "         sky, scenery, meshes, impostors and shadow casters each cost; --far: the pose far\n"
     "         characters show (default: the scene's render.farPose)\n"},
    {"stadium",
     "  stadium --out FILE.glb [--rows N] [--inner-radius X,Z] [--row-depth M] [--row-rise M]\n"
     "         write the procedural stands as glTF (for a scene's stadium.file)\n"},
    {"devices", "  devices              list Vulkan devices\n"},
};
const char kFooter[] =
    "\n"
    "GPU options (render, view, bench): --device INDEX|NAME (or VANTAGE_DEVICE), --validation\n"
    "exit codes: 0 success, 1 bad input, 2 usage error, 130/143 interrupted (SIGINT/SIGTERM)\n";

void printUsage(FILE* to) {
  std::fputs("usage: vantage <command> [options]\n\ncommands:\n", to);
  for (const CommandHelp& c : kCommands) std::fputs(c.text, to);
  std::fputs("  --version            print the version\n", to);
  std::fputs(kFooter, to);
}

const CommandHelp* findCommand(const std::string& name) {
  for (const CommandHelp& c : kCommands)
    if (name == c.name) return &c;
  return nullptr;
}

}  // namespace

int main(int argc, char** argv) {
  const auto processStart = std::chrono::steady_clock::now();
  using namespace vantage::cli;
  // A file-size limit (ulimit -f) makes a write fail with EFBIG, reported like a full disk,
  // instead of killing the process mid-file.
  std::signal(SIGXFSZ, SIG_IGN);
  installVulkanFailureHandler();
  if (argc < 2) {
    printUsage(stderr);
    return kExitUsage;
  }
  const std::string command = argv[1];
  if (command == "--version" || command == "version") {
    std::printf("vantage %s\n", VANTAGE_VERSION);
    return kExitOk;
  }
  if (command == "--help" || command == "-h" || command == "help") {
    printUsage(stdout);
    return kExitOk;
  }
  const CommandHelp* help = findCommand(command);
  if (!help) {
    std::fprintf(stderr, "vantage: unknown command '%s'\n\n", vantage::printable(command, 80).c_str());
    printUsage(stderr);
    return kExitUsage;
  }
  for (int i = 2; i < argc; ++i)
    if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h")) {
      std::printf("usage: vantage %s [options]\n\n%s%s", help->name, help->text, kFooter);
      return kExitOk;
    }
  if (command == "render") return runRender(argc, argv);
  if (command == "validate") return runValidate(argc, argv);
  if (command == "view") return runView(argc, argv);
  if (command == "devices") return runDevices(argc, argv);
  if (command == "pose") return runPose(argc, argv);
  if (command == "stadium") return runStadium(argc, argv);
  if (command == "bench") return runBench(argc, argv, processStart);
  printUsage(stderr);  // a command with help but no handler: a bug, reported as a usage error
  return kExitUsage;
}
