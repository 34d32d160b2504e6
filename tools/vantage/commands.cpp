#include "commands.h"

#include "app.h"
#include "viewer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <initializer_list>
#include <memory>
#include <optional>

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include "anim/pose.h"
#include "asset/gltf_import.h"
#include "cli.h"
#include "core/file.h"
#include "core/log.h"
#include "gpu/commands.h"
#include "gpu/context.h"
#include "gpu/image_io.h"
#include "gpu/swapchain.h"
#include "io/scene_json.h"
#include "io/viewspace_json.h"
#include "render/character_renderer.h"
#include "render/scene_renderer.h"
#include "render/target.h"
#include "viewspace/evaluator.h"

namespace vantage::cli {
namespace {

// Which clip --clip names: an index or a name; no flag means clip 0 (if any).
Result<std::uint32_t> chooseClip(const Character& c, const Args& args) {
  auto flag = args.get("--clip");
  if (!flag) return c.clips.empty() ? kNoIndex : 0u;
  if (c.clips.empty()) return Error{c.sourcePath + ": --clip " + *flag + ": file has no clips"};
  const std::uint32_t byName = c.findClip(*flag);
  if (byName != kNoIndex) return byName;
  auto index = parseUint("--clip", *flag, 0, static_cast<std::uint32_t>(c.clips.size() - 1));
  if (!index)
    return Error{c.sourcePath + ": --clip " + *flag + ": no clip with that name or index (" +
                 std::to_string(c.clips.size()) + " clips)"};
  return *index;
}

// The character posed at a clip time: what the GPU needs (palette, morph weights) plus the
// CPU-skinned bounds for framing.
struct PosedCharacter {
  Pose pose;
  std::vector<glm::mat4> model, palette;
  glm::vec3 boundsMin{0.0f}, boundsMax{0.0f};
};

void poseAt(const Character& c, std::uint32_t clip, float time, PosedCharacter& out,
            bool computeBounds) {
  out.pose = restPose(c);
  if (clip != kNoIndex) sampleClip(c, c.clips[clip], time, out.pose);
  out.model.resize(c.nodes.size());
  out.palette.resize(c.palette.size());
  computeModelMatrices(c, out.pose, out.model);
  computeSkinPalette(c, out.model, out.palette);
  if (!computeBounds) return;
  std::vector<SkinnedVertex> skinned(c.vertices.size());
  skinVertices(c, out.pose, out.palette, skinned);
  out.boundsMin = glm::vec3(INFINITY);
  out.boundsMax = glm::vec3(-INFINITY);
  for (const SkinnedVertex& v : skinned) {
    out.boundsMin = glm::min(out.boundsMin, v.position);
    out.boundsMax = glm::max(out.boundsMax, v.position);
  }
  if (skinned.empty()) out.boundsMin = out.boundsMax = glm::vec3(0.0f);
}

Result<Character> loadCharacter(const std::string& path) {
  Stopwatch sw;
  auto c = importGltf(path);
  if (c)
    VANTAGE_INFO("loaded %s: %zu nodes, %zu palette entries, %zu vertices, %zu triangles, "
                 "%zu clips (%.1f ms)",
                 path.c_str(), c->nodes.size(), c->palette.size(), c->vertices.size(),
                 c->indices.size() / 3, c->clips.size(), sw.elapsedMs());
  return c;
}

}  // namespace

namespace {

// What one headless render draws: a posed character seen by a camera.
struct Shot {
  const Character* character = nullptr;
  std::vector<glm::mat4> palette;
  std::vector<float> morphWeights;
  Camera camera;
  std::string description;  // for the timing line
};

// A glTF character posed by --clip/--time, framed automatically.
Result<Shot> clipShot(const Character& c, const Args& args, float aspect, PosedCharacter& posed) {
  float time = 0.0f;
  if (auto t = args.get("--time")) {
    VANTAGE_TRY(v, parseFloat("--time", *t));
    time = *v;
  }
  VANTAGE_TRY(clip, chooseClip(c, args));
  poseAt(c, *clip, time, posed, true);
  Shot shot;
  shot.character = &c;
  shot.palette = posed.palette;
  shot.morphWeights = posed.pose.morphWeights;
  shot.camera = render::frameBox(posed.boundsMin, posed.boundsMax, aspect);
  char timeText[32];
  std::snprintf(timeText, sizeof timeText, "%.3f", time);
  shot.description = "clip " + (*clip == kNoIndex ? std::string("none") : c.clips[*clip].name) +
                     ", t = " + timeText + " s";
  return shot;
}

// A view space seen by --camera (default: its first key view at its first station): the pose is
// the one the view space gives that very camera.
Result<Shot> viewSpaceShot(const LoadedViewSpace& loaded, const Args& args) {
  const ViewSpace& vs = loaded.viewSpace;
  const KeyView& first = vs.keyViews()[0];
  glm::vec3 lookAt = args.get("--camera") ? vs.defaultLookAt() : first.lookAt;
  if (auto l = args.get("--look-at")) {
    VANTAGE_TRY(v, parseVec3("--look-at", *l));
    lookAt = *v;
  }
  glm::vec3 position = first.lookAt - vs.stations()[first.firstStation].distance * first.direction;
  if (auto c = args.get("--camera")) {
    VANTAGE_TRY(v, parseVec3("--camera", *c));
    position = *v;
  }
  float time = first.time;
  if (auto t = args.get("--time")) {
    VANTAGE_TRY(v, parseFloat("--time", *t));
    time = *v;
  }
  VANTAGE_TRY(camera, cameraLookingAt(position, lookAt, time));
  Evaluation eval;
  prepareEvaluation(*loaded.character, eval);
  evaluate(*loaded.character, vs, *camera, loaded.stencil, eval);
  Shot shot;
  shot.character = loaded.character.get();
  shot.palette = eval.palette;
  shot.morphWeights = eval.pose.morphWeights;
  shot.camera.position = position;
  shot.camera.lookAt = lookAt;
  shot.camera.fovYDegrees = 35.0f;
  shot.camera.nearPlane = std::max(0.01f, 0.02f * camera->distance);
  shot.camera.farPlane = 100.0f * std::max(1.0f, camera->distance);
  char distanceText[32];
  std::snprintf(distanceText, sizeof distanceText, "%.3f", camera->distance);
  shot.description = std::string("view-space camera at distance ") + distanceText;
  return shot;
}

const char* kindName(DocumentKind kind) {
  switch (kind) {
    case DocumentKind::kCharacter: return "a glTF character";
    case DocumentKind::kViewSpace: return "a view space";
    case DocumentKind::kScene: return "a scene";
  }
  return "?";
}

// Flags that only some inputs take: any other input given one is a usage error (a flag that
// silently does nothing misleads).
struct FlagScope {
  const char* flag;
  std::initializer_list<DocumentKind> kinds;
};
Status checkFlagsApply(const Args& args, DocumentKind kind, std::initializer_list<FlagScope> scopes) {
  for (const FlagScope& s : scopes)
    if (args.has(s.flag) && std::find(s.kinds.begin(), s.kinds.end(), kind) == s.kinds.end())
      return Error{std::string(s.flag) + " does not apply to " + kindName(kind)};
  return Ok{};
}

}  // namespace

int runRender(int argc, char** argv) {
  auto args = parse(argc, argv, 2,
                    {"--out", "--clip", "--time", "--size", "--device", "--camera", "--look-at",
                     "--asset-root", "--frames"},
                    {"--validation"});
  if (!args) return usageError("render", args.error().message);
  if (args->positional.size() != 1) return usageError("render", "expected one INPUT file");
  auto outFlag = args->get("--out");
  if (!outFlag) return usageError("render", "--out OUT.png is required");
  // Usage errors in flags are reported before any file is read or any device started.
  auto out = OutputName::parse(*outFlag);
  if (!out) return usageError("render", out.error().message);
  SceneFlags flags;
  if (auto f = args->get("--frames")) {
    auto v = parseUint("--frames", *f, 1, 100000);
    if (!v) return usageError("render", v.error().message);
    flags.frames = *v;
  }
  if (auto f = args->get("--size")) {
    auto v = parseSize("--size", *f);
    if (!v) return usageError("render", v.error().message);
    flags.size = *v;
  }
  if (auto f = args->get("--time")) {
    auto v = parseFloat("--time", *f);
    if (!v) return usageError("render", v.error().message);
    flags.time = *v;
  }
  for (const char* flag : {"--camera", "--look-at"})
    if (auto v = args->get(flag); v && !parseVec3(flag, *v))
      return usageError("render", parseVec3(flag, *v).error().message);
  const std::string& input = args->positional[0];
  auto kind = documentKind(input);
  if (!kind) return inputError(kind.error());
  if (auto st = checkFlagsApply(*args, *kind, {{"--clip", {DocumentKind::kCharacter}},
                                               {"--camera", {DocumentKind::kViewSpace}},
                                               {"--look-at", {DocumentKind::kViewSpace}},
                                               {"--frames", {DocumentKind::kScene}},
                                               {"--asset-root", {DocumentKind::kViewSpace, DocumentKind::kScene}}});
      !st)
    return usageError("render", st.error().message);
  if (*kind == DocumentKind::kScene) {  // a crowd scene: frames along its camera path
    if (out->kind() == OutputKind::kOnePng && flags.frames.value_or(1) != 1)
      return usageError("render", "--out " + *outFlag + " holds one frame; " + std::to_string(*flags.frames) +
                                      " frames need a numbered pattern (frame_%04d.png), a folder or an .mp4");
    return renderScene(*args, input, *out, flags);
  }
  if (out->kind() != OutputKind::kOnePng)
    return usageError("render", "--out " + *outFlag + ": " + kindName(*kind) + " renders one PNG (NAME.png)");
  const Size size = flags.size.value_or(Size{1024, 1024});
  const float aspect = float(size.width) / float(size.height);
  // The output's folder made before the work, once the flags are known good.
  if (auto st = makeParentFolder(out->file()); !st) return inputError(st.error());

  std::optional<Character> character;
  std::optional<LoadedViewSpace> viewSpace;
  PosedCharacter posed;
  Result<Shot> shot = Error{""};
  if (*kind == DocumentKind::kViewSpace) {
    ViewSpaceLoadOptions options;
    options.assetRoot = args->get("--asset-root").value_or("");
    auto loaded = loadViewSpace(input, options);
    if (!loaded) return inputError(loaded.error());
    viewSpace = std::move(loaded).value();
    shot = viewSpaceShot(*viewSpace, *args);
    if (!shot) return inputError(Error{input + ": " + shot.error().message});
  } else {
    auto loaded = loadCharacter(input);
    if (!loaded) return inputError(loaded.error());
    character = std::move(loaded).value();
    shot = clipShot(*character, *args, aspect, posed);
    if (!shot) return inputError(shot.error());
  }

  Stopwatch sw;
  auto ctx = makeContext(*args, false);
  if (!ctx) return inputError(ctx.error());
  gpu::Context& gpu = **ctx;
  render::OffscreenTarget target(gpu, {size.width, size.height});
  render::CharacterRenderer renderer(gpu, *shot->character, target.colorFormat(),
                                     render::kDepthFormat, 1);
  renderer.update(0, shot->palette, shot->morphWeights,
                  render::makeFrameUniforms(shot->camera, aspect, Lighting{}));
  gpu.submitAndWait([&](VkCommandBuffer cb) {
    renderer.recordSkin(cb, 0);
    target.begin(cb, kBackground);
    renderer.recordDraw(cb, 0, glm::mat4(1.0f));
    target.endAndCopy(cb);
  });
  const std::vector<std::uint8_t> pixels = target.pixels();
  if (auto st = gpu::writePng(out->file(), size.width, size.height, pixels); !st)
    return inputError(st.error());
  VANTAGE_INFO("wrote %s (%ux%u, %s) in %.1f ms", out->file().c_str(), size.width, size.height,
               shot->description.c_str(), sw.elapsedMs());
  return validationResult(gpu);
}

int runValidate(int argc, char** argv) {
  auto args = parse(argc, argv, 2, {}, {});
  if (!args) return usageError("validate", args.error().message);
  if (args->positional.size() != 1) return usageError("validate", "expected one FILE");
  auto c = importGltf(args->positional[0]);
  if (!c) return inputError(c.error());
  std::printf("%s: ok: %zu nodes, %zu palette entries, %zu vertices, %zu triangles, %zu "
              "materials, %zu clips, %u morph weights, %u levels of detail\n",
              args->positional[0].c_str(), c->nodes.size(), c->palette.size(), c->vertices.size(),
              c->indices.size() / 3, c->materials.size(), c->clips.size(), c->morphWeightCount,
              c->lodCount);
  return kExitOk;
}

int runDevices(int argc, char** argv) {
  auto args = parse(argc, argv, 2, {}, {});
  if (!args) return usageError("devices", args.error().message);
  auto list = gpu::listDevices();
  if (!list) return inputError(list.error());
  for (const std::string& line : *list) std::printf("%s\n", line.c_str());
  return kExitOk;
}

namespace {

// One character playing its clip, the camera circling it.
int viewCharacter(gpu::Context& gpu, GLFWwindow* window, const Character& character,
                  std::uint32_t clip, std::uint32_t maxFrames, std::uint32_t resizeAt,
                  const std::string& screenshot) {
  auto swapchain = gpu::Swapchain::create(gpu, window);
  if (!swapchain) return inputError(swapchain.error());
  gpu::FrameRing frames(gpu);
  render::CharacterRenderer renderer(gpu, character, (*swapchain)->format(), render::kDepthFormat,
                                     frames.size());
  PosedCharacter posed;
  poseAt(character, clip, 0.0f, posed, true);
  const glm::vec3 center = 0.5f * (posed.boundsMin + posed.boundsMax);
  const float duration = clip == kNoIndex ? 0.0f : character.clips[clip].duration;
  return windowLoop(gpu, window, **swapchain, frames, maxFrames, resizeAt,
                    [&](gpu::FrameSlot& slot, VkExtent2D extent, float t, const BeginRendering& begin) {
    poseAt(character, clip, duration > 0.0f ? std::fmod(t, duration) : 0.0f, posed, false);
    const float aspect = float(extent.width) / float(extent.height);
    Camera camera = render::frameBox(posed.boundsMin, posed.boundsMax, aspect,
                                             glm::vec3(-std::sin(0.3f * t), -0.2f, -std::cos(0.3f * t)));
    camera.lookAt = center;
    renderer.update(slot.index, posed.palette, posed.pose.morphWeights,
                    render::makeFrameUniforms(camera, aspect, Lighting{}));
    renderer.recordSkin(slot.cmd, slot.index);
    begin(kBackground);
    renderer.recordDraw(slot.cmd, slot.index, glm::mat4(1.0f));
  }, screenshot);
}

}  // namespace

int runView(int argc, char** argv) {
  auto args = parse(argc, argv, 2,
                    {"--clip", "--size", "--frames", "--device", "--resize-at", "--asset-root",
                     "--screenshot", "--click", "--orbit"},
                    {"--validation", "--global-path"});
  if (!args) return usageError("view", args.error().message);
  if (args->positional.size() != 1) return usageError("view", "expected one INPUT file");
  Size size{960, 720};
  if (auto s = args->get("--size")) {
    auto v = parseSize("--size", *s);
    if (!v) return usageError("view", v.error().message);
    size = *v;
  }
  std::uint32_t maxFrames = 0, resizeAt = 0;
  if (auto f = args->get("--frames")) {
    auto v = parseUint("--frames", *f, 1, 1u << 30);
    if (!v) return usageError("view", v.error().message);
    maxFrames = *v;
  }
  if (auto f = args->get("--resize-at")) {  // test hook: shrink the window at this frame
    auto v = parseUint("--resize-at", *f, 1, 1u << 30);
    if (!v) return usageError("view", v.error().message);
    resizeAt = *v;
  }
  ViewerOptions vo;
  vo.globalPath = args->has("--global-path");
  vo.maxFrames = maxFrames;
  vo.resizeAt = resizeAt;
  if (auto shot = args->get("--screenshot")) {
    auto name = parsePngName("--screenshot", *shot);
    if (!name) return usageError("view", name.error().message);
    vo.screenshot = *name;
  }
  if (!vo.screenshot.empty() && !maxFrames) return usageError("view", "--screenshot needs --frames N");
  if (auto c = args->get("--click")) {  // test hook: a click at this pixel on frame 2
    auto v = parseVec3("--click", *c + ",0");
    if (!v) return usageError("view", "--click: expected X,Y");
    vo.click = glm::vec2(*v);
  }
  if (auto o = args->get("--orbit")) {  // test hook: orbit this many degrees per frame
    auto v = parseFloat("--orbit", *o);
    if (!v) return usageError("view", v.error().message);
    vo.orbitDegreesPerFrame = *v;
  }
  // A crowd scene, a view space, or one character.
  std::optional<Scene> scene;
  std::optional<LoadedViewSpace> viewSpace;
  std::optional<Character> character;
  std::uint32_t clip = kNoIndex;
  auto kind = documentKind(args->positional[0]);
  if (!kind) return inputError(kind.error());
  if (auto st = checkFlagsApply(*args, *kind, {{"--clip", {DocumentKind::kCharacter}},
                                               {"--asset-root", {DocumentKind::kViewSpace, DocumentKind::kScene}},
                                               {"--global-path", {DocumentKind::kScene}}});
      !st)
    return usageError("view", st.error().message);
  if (*kind == DocumentKind::kScene) {
    SceneLoadOptions so;
    so.assetRoot = args->get("--asset-root").value_or("");
    auto s = loadScene(args->positional[0], so);
    if (!s) return inputError(s.error());
    scene = std::move(s).value();
  } else if (*kind == DocumentKind::kViewSpace) {
    ViewSpaceLoadOptions vso;
    vso.assetRoot = args->get("--asset-root").value_or("");
    auto v = loadViewSpace(args->positional[0], vso);
    if (!v) return inputError(v.error());
    viewSpace = std::move(v).value();
  } else {
    auto c = loadCharacter(args->positional[0]);
    if (!c) return inputError(c.error());
    character = std::move(c).value();
    auto chosen = chooseClip(*character, *args);
    if (!chosen) return inputError(chosen.error());
    clip = *chosen;
  }

  if (!glfwInit()) return inputError(Error{"no display: cannot open a window (use vantage render)"});
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  GLFWwindow* window = glfwCreateWindow(static_cast<int>(size.width),
                                        static_cast<int>(size.height), "Vantage", nullptr, nullptr);
  int code = kExitBadInput;
  if (!window) {
    inputError(Error{"cannot create a window"});
  } else {
    auto ctx = makeContext(*args, true);
    if (!ctx) code = inputError(ctx.error());
    else if (scene) code = viewScene(**ctx, window, *scene, vo);
    else if (viewSpace) code = viewViewSpace(**ctx, window, *viewSpace, vo);
    else code = viewCharacter(**ctx, window, *character, clip, maxFrames, resizeAt, vo.screenshot);
    glfwDestroyWindow(window);
  }
  glfwTerminate();
  return code;
}

}  // namespace vantage::cli
