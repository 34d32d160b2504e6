// `vantage pose`: evaluates a view space for one camera and prints the stencil and the pose.
#include <cstdio>

#include <nlohmann/json.hpp>

#include "app.h"
#include "cli.h"
#include "commands.h"
#include "io/viewspace_json.h"
#include "viewspace/evaluator.h"

namespace vantage::cli {
namespace {

int fail(const std::string& message, int exitCode) {
  return exitCode == kExitUsage ? usageError("pose", message) : inputError(Error{message});
}

nlohmann::json toJson(const LoadedViewSpace& loaded, const ViewCamera& camera,
                      const StencilOptions& options, const Evaluation& eval) {
  const ViewSpace& vs = loaded.viewSpace;
  const Character& c = *loaded.character;
  nlohmann::json out;
  out["camera"] = {{"position", {camera.position().x, camera.position().y, camera.position().z}},
                   {"lookAt", {camera.lookAt.x, camera.lookAt.y, camera.lookAt.z}},
                   {"direction", {camera.direction.x, camera.direction.y, camera.direction.z}},
                   {"distance", camera.distance},
                   {"time", camera.time}};
  out["weights"] = weightingModeName(options.mode);
  out["r"] = options.r;
  nlohmann::json stencil = nlohmann::json::array();
  for (std::uint32_t i = 0; i < eval.stencil.count; ++i) {
    const StencilEntry& e = eval.stencil.entries[i];
    const KeyView& k = vs.keyViews()[e.view];
    const Station& st = vs.stations()[k.firstStation + e.station];
    stencil.push_back({{"view", k.id},
                       {"viewIndex", e.view},
                       {"station", e.station},
                       {"weight", e.weight},
                       {"beta", e.beta},
                       {"delta", e.delta},
                       {"pose", vs.poseNames()[st.pose]}});
  }
  out["stencil"] = stencil;
  nlohmann::json joints = nlohmann::json::array();
  for (std::size_t j = 0; j < c.nodes.size(); ++j) {
    const Transform& t = eval.pose.locals[j];
    joints.push_back({{"name", c.nodes[j].name},
                      {"rotation", {t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w}},
                      {"translation", {t.translation.x, t.translation.y, t.translation.z}},
                      {"scale", {t.scale.x, t.scale.y, t.scale.z}}});
  }
  out["joints"] = joints;
  out["morphWeights"] = eval.pose.morphWeights;
  return out;
}

void printText(const LoadedViewSpace& loaded, const ViewCamera& camera, const Evaluation& eval) {
  const ViewSpace& vs = loaded.viewSpace;
  const glm::vec3 p = camera.position();
  std::printf("camera (%.4g, %.4g, %.4g) looking at (%.4g, %.4g, %.4g), distance %.4g, time %.4g\n",
              p.x, p.y, p.z, camera.lookAt.x, camera.lookAt.y, camera.lookAt.z, camera.distance,
              camera.time);
  std::printf("stencil:\n  %-16s %8s %10s %8s %10s  pose\n", "view", "station", "weight", "beta",
              "delta");
  for (std::uint32_t i = 0; i < eval.stencil.count; ++i) {
    const StencilEntry& e = eval.stencil.entries[i];
    const KeyView& k = vs.keyViews()[e.view];
    const Station& st = vs.stations()[k.firstStation + e.station];
    std::printf("  %-16s %8u %10.6f %8.4f %10.6f  %s\n", k.id.c_str(), e.station, e.weight, e.beta,
                e.delta, vs.poseNames()[st.pose].c_str());
  }
  std::printf("joints:\n");
  for (std::size_t j = 0; j < loaded.character->nodes.size(); ++j) {
    const Transform& t = eval.pose.locals[j];
    std::printf("  %-20s rot (%.5f, %.5f, %.5f, %.5f) pos (%.4g, %.4g, %.4g) scale (%.4g, %.4g, %.4g)\n",
                loaded.character->nodes[j].name.c_str(), t.rotation.x, t.rotation.y, t.rotation.z,
                t.rotation.w, t.translation.x, t.translation.y, t.translation.z, t.scale.x,
                t.scale.y, t.scale.z);
  }
}

}  // namespace

int runPose(int argc, char** argv) {
  auto args = parse(argc, argv, 2, {"--camera", "--look-at", "--time", "--weights", "-r", "--asset-root"},
                    {"--json"});
  if (!args) return fail(args.error().message, kExitUsage);
  if (args->positional.size() != 1) return fail("expected one VIEWSPACE.json", kExitUsage);
  auto cameraFlag = args->get("--camera");
  if (!cameraFlag) return fail("--camera X,Y,Z is required", kExitUsage);
  auto position = parseVec3("--camera", *cameraFlag);
  if (!position) return fail(position.error().message, kExitUsage);
  float time = 0.0f;
  if (auto t = args->get("--time")) {
    auto v = parseFloat("--time", *t);
    if (!v) return fail(v.error().message, kExitUsage);
    time = *v;
  }

  ViewSpaceLoadOptions loadOptions;
  loadOptions.assetRoot = args->get("--asset-root").value_or("");
  auto loaded = loadViewSpace(args->positional[0], loadOptions);
  if (!loaded) return fail(loaded.error().message, kExitBadInput);
  const ViewSpace& vs = loaded->viewSpace;

  StencilOptions options = loaded->stencil;
  if (auto w = args->get("--weights")) {
    auto mode = parseWeightingMode(*w);
    if (!mode) return fail("--weights " + mode.error().message, kExitUsage);
    options.mode = *mode;
  }
  if (auto r = args->get("-r")) {
    auto v = parseUint("-r", *r, 1, kMaxStencilKeys);
    if (!v) return fail(v.error().message, kExitUsage);
    options.r = *v;
  }
  if (auto st = checkStencilOptions(vs, options); !st)
    return fail(args->positional[0] + ": " + st.error().message, kExitBadInput);

  glm::vec3 lookAt = vs.defaultLookAt();
  if (auto l = args->get("--look-at")) {
    auto v = parseVec3("--look-at", *l);
    if (!v) return fail(v.error().message, kExitUsage);
    lookAt = *v;
  }
  auto camera = cameraLookingAt(*position, lookAt, time);
  if (!camera) return fail(args->positional[0] + ": " + camera.error().message, kExitBadInput);

  Evaluation eval;
  prepareEvaluation(*loaded->character, eval);
  evaluate(*loaded->character, vs, *camera, options, eval);
  if (args->has("--json"))
    std::printf("%s\n", toJson(*loaded, *camera, options, eval).dump(2).c_str());
  else
    printText(*loaded, *camera, eval);
  return kExitOk;
}

}  // namespace vantage::cli
