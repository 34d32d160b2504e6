// vantage-humanoid: writes the procedural humanoid as .glb or .gltf.
// Exit codes: 0 written, 1 bad input (a value out of range, the file cannot be written),
// 2 usage (unknown flag, missing value, text that is not a number).
#include <cstdio>
#include <cstdlib>
#include <map>
#include <optional>
#include <string>

#include "humanoid.h"

namespace {

constexpr int kExitOk = 0, kExitBadInput = 1, kExitUsage = 2;

constexpr const char* kUsage =
    "usage: vantage-humanoid --out FILE.glb|FILE.gltf [options]\n"
    "  --height M            floor to top of head in metres (default 1.75, [0.5, 3])\n"
    "  --head-size F         proportion factors of the default figure (default 1, [0.5, 2]):\n"
    "  --shoulder-width F      the vertical ones (legs, torso, head) change the shape; the\n"
    "  --hip-width F           figure is rescaled so that its height stays --height\n"
    "  --arm-length F\n"
    "  --leg-length F\n"
    "  --torso-length F\n"
    "  --limb-thickness F\n"
    "  --skin R,G,B          material colours, linear RGB in [0, 1]\n"
    "  --shirt R,G,B\n"
    "  --trousers R,G,B\n"
    "  --shoes R,G,B\n"
    "  --no-clips            omit the \"idle\" and \"flex\" animations\n";

int usage(const std::string& message) {
  std::fprintf(stderr, "vantage-humanoid: %s (see vantage-humanoid --help)\n", message.c_str());
  return kExitUsage;
}

std::optional<float> parseFloat(const std::string& text) {
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  const float v = std::strtof(text.c_str(), &end);
  if (end != text.c_str() + text.size()) return std::nullopt;
  return v;
}

std::optional<glm::vec3> parseRgb(const std::string& text) {
  glm::vec3 c;
  std::size_t start = 0;
  for (int i = 0; i < 3; ++i) {
    const std::size_t comma = text.find(',', start);
    if ((i < 2) != (comma != std::string::npos)) return std::nullopt;
    auto v = parseFloat(text.substr(start, i < 2 ? comma - start : std::string::npos));
    if (!v) return std::nullopt;
    c[i] = *v;
    start = comma + 1;
  }
  return c;
}

struct Cli {
  std::string out;
  vantage::humanoid::HumanoidParams params;
};

// Fills `cli` from argv; returns an exit code on a usage error, or nothing.
std::optional<int> parseArgs(int argc, char** argv, Cli& cli) {
  auto& p = cli.params;
  const std::map<std::string, float*> scalars = {{"--height", &p.height},
                                                 {"--head-size", &p.headSize},
                                                 {"--shoulder-width", &p.shoulderWidth},
                                                 {"--hip-width", &p.hipWidth},
                                                 {"--arm-length", &p.armLength},
                                                 {"--leg-length", &p.legLength},
                                                 {"--torso-length", &p.torsoLength},
                                                 {"--limb-thickness", &p.limbThickness}};
  const std::map<std::string, glm::vec3*> colours = {{"--skin", &p.skin},
                                                     {"--shirt", &p.shirt},
                                                     {"--trousers", &p.trousers},
                                                     {"--shoes", &p.shoes}};
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "--help" || flag == "-h") {
      std::fputs(kUsage, stdout);
      return kExitOk;
    }
    if (flag == "--no-clips") {
      p.clips = false;
      continue;
    }
    const bool known = flag == "--out" || scalars.count(flag) || colours.count(flag);
    if (!known) return usage("unknown option '" + flag + "'");
    if (i + 1 >= argc) return usage(flag + " needs a value");
    const std::string value = argv[++i];
    if (flag == "--out") {
      cli.out = value;
    } else if (auto s = scalars.find(flag); s != scalars.end()) {
      auto v = parseFloat(value);
      if (!v) return usage(flag + ": '" + value + "' is not a number");
      *s->second = *v;
    } else {
      auto c = parseRgb(value);
      if (!c) return usage(flag + ": '" + value + "' is not R,G,B");
      *colours.at(flag) = *c;
    }
  }
  if (cli.out.empty()) return usage("--out FILE.glb|FILE.gltf is required");
  return std::nullopt;
}

}  // namespace

int main(int argc, char** argv) {
  Cli cli;
  if (auto code = parseArgs(argc, argv, cli)) return *code;
  vantage::humanoid::HumanoidStats stats;
  auto model = vantage::humanoid::build(cli.params, &stats);
  if (!model) {
    std::fprintf(stderr, "error: %s\n", model.error().message.c_str());
    return kExitBadInput;
  }
  if (auto st = vantage::humanoid::write(*model, cli.out); !st) {
    std::fprintf(stderr, "error: %s\n", st.error().message.c_str());
    return kExitBadInput;
  }
  std::printf("wrote %s: %d joints, triangles per LOD %u / %u / %u, %zu clips\n", cli.out.c_str(),
              int(vantage::humanoid::kJointCount), stats.triangles[0], stats.triangles[1],
              stats.triangles[2], model->animations.size());
  return kExitOk;
}
