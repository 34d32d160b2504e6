// vantage: the command-line front end of the engine.
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>

#include "cli.h"
#include "commands.h"

namespace {

const char kUsage[] =
    "usage: vantage <command> [options]\n"
    "\n"
    "commands:\n"
    "  render INPUT --out OUT.png [--clip NAME|INDEX] [--time T] [--size WxH]\n"
    "         render a glTF character posed at a clip time to a PNG (headless); INPUT may be a\n"
    "         view space (--camera X,Y,Z [--look-at X,Y,Z]: the pose that camera gets)\n"
    "  render SCENE.json --out wave.mp4|frame_%04d.png|DIR|one.png [--frames N] [--size WxH]\n"
    "         render a crowd scene along its camera path (MP4 through ffmpeg), stats JSON beside\n"
    "  validate FILE        check a glTF file; prints a summary, exit 1 on errors\n"
    "  view INPUT|VIEWSPACE.json|SCENE.json [--clip NAME|INDEX] [--size WxH]\n"
    "       [--frames N [--screenshot F.png]]\n"
    "         open a window: play a character's clip; orbit a view space (drag: the pose and\n"
    "         stencil follow); or a crowd scene with controls (play, scrub, fly, r, weighting,\n"
    "         LOD colours, shadows; click a character to see its view space)\n"
    "  pose VIEWSPACE.json --camera X,Y,Z [--look-at X,Y,Z] [--time T]\n"
    "       [--weights continuous|barycentric|inverse-distance] [-r N] [--json] [--asset-root DIR]\n"
    "         evaluate a view space for one camera: print the stencil and the blended pose\n"
    "  bench SCENE.json|VIEWSPACE.json[,...] [--characters 1000,10000] [--frames N] [--size WxH]\n"
    "       [--json FILE] [--csv FILE] [--png FILE] [--no-naive] [--no-shadows] [--layers]\n"
    "       [-b] [-bw S] [-br S] [-bf FILE] [-bt]\n"
    "         the GPU crowd pipeline (a scene, or a synthetic stadium of those archetypes): frame\n"
    "         times (the --frames spread over one loop of a scene's camera path), GPU pass times,\n"
    "         and naive / raster / bandwidth ratios measured in the same run; --layers: what the\n"
    "         sky, scenery, meshes, impostors and shadow casters each cost\n"
    "  stadium --out FILE.glb [--rows N] [--inner-radius X,Z] [--row-depth M] [--row-rise M]\n"
    "         write the procedural stands as glTF (for a scene's stadium.file)\n"
    "  devices              list Vulkan devices\n"
    "  --version            print the version\n"
    "\n"
    "GPU options (render, view): --device INDEX|NAME (or VANTAGE_DEVICE), --validation\n"
    "exit codes: 0 success, 1 bad input, 2 usage error\n";

}  // namespace

int main(int argc, char** argv) {
  const auto processStart = std::chrono::steady_clock::now();
  using namespace vantage::cli;
  if (argc < 2) {
    std::fputs(kUsage, stderr);
    return kExitUsage;
  }
  const std::string command = argv[1];
  if (command == "--version" || command == "version") {
    std::printf("vantage %s\n", VANTAGE_VERSION);
    return kExitOk;
  }
  if (command == "--help" || command == "-h" || command == "help") {
    std::fputs(kUsage, stdout);
    return kExitOk;
  }
  if (command == "render") return runRender(argc, argv);
  if (command == "validate") return runValidate(argc, argv);
  if (command == "view") return runView(argc, argv);
  if (command == "devices") return runDevices(argc, argv);
  if (command == "pose") return runPose(argc, argv);
  if (command == "stadium") return runStadium(argc, argv);
  if (command == "bench") return runBench(argc, argv, processStart);
  std::fprintf(stderr, "vantage: unknown command '%s'\n\n%s", command.c_str(), kUsage);
  return kExitUsage;
}
