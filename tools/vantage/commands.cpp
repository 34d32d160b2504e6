#include "commands.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>
#include <optional>

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include "anim/pose.h"
#include "asset/gltf_import.h"
#include "cli.h"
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

const glm::vec4 kBackground{0.42f, 0.50f, 0.60f, 1.0f};  // linear; a soft blue-grey

int usageError(const std::string& command, const std::string& message) {
  std::fprintf(stderr, "vantage %s: %s (see vantage --help)\n", command.c_str(), message.c_str());
  return kExitUsage;
}

int inputError(const Error& e) {
  std::fprintf(stderr, "error: %s\n", e.message.c_str());
  return kExitBadInput;
}

// With --validation, any validation message fails the command (it is a bug, reported as such).
int validationResult(const gpu::Context& gpu) {
  const std::uint32_t n = gpu.validationMessageCount();
  if (n == 0) return kExitOk;
  std::fprintf(stderr, "error: %u Vulkan validation message(s) (see above)\n", n);
  return kExitBadInput;
}

const std::vector<std::string> kGpuFlags = {"--device"};

Result<std::unique_ptr<gpu::Context>> makeContext(const Args& args, bool presentation) {
  gpu::ContextOptions options;
  options.device = args.get("--device").value_or("");
  const char* env = std::getenv("VANTAGE_VALIDATION");
  options.validation = args.has("--validation") || (env && *env && std::string(env) != "0");
  options.presentation = presentation;
  options.pipelineCachePath = gpu::defaultPipelineCachePath();
  auto ctx = gpu::Context::create(options);
  if (ctx) {
    const gpu::DeviceInfo& info = (*ctx)->info();
    VANTAGE_INFO("device: %s (%s, %s)", info.name.c_str(), info.driverName.c_str(),
                 info.driverVersion.c_str());
  }
  return ctx;
}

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
  render::Camera camera;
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
  shot.camera.target = lookAt;
  shot.camera.nearPlane = std::max(0.01f, 0.02f * camera->distance);
  shot.camera.farPlane = 100.0f * std::max(1.0f, camera->distance);
  char distanceText[32];
  std::snprintf(distanceText, sizeof distanceText, "%.3f", camera->distance);
  shot.description = std::string("view-space camera at distance ") + distanceText;
  return shot;
}

bool isJson(const std::string& path) {
  return path.size() >= 5 && path.compare(path.size() - 5, 5, ".json") == 0;
}

}  // namespace

int renderScene(const Args& args, const std::string& input, gpu::Context& gpu, const std::string& out);

int runRender(int argc, char** argv) {
  auto args = parse(argc, argv, 2,
                    {"--out", "--clip", "--time", "--size", "--device", "--camera", "--look-at",
                     "--asset-root", "--frames"},
                    {"--validation"});
  if (!args) return usageError("render", args.error().message);
  if (args->positional.size() != 1) return usageError("render", "expected one INPUT file");
  auto out = args->get("--out");
  if (!out) return usageError("render", "--out OUT.png is required");
  if (looksLikeScene(args->positional[0])) {  // a crowd scene: frames along its camera path
    auto ctx = makeContext(*args, false);
    if (!ctx) return inputError(ctx.error());
    return renderScene(*args, args->positional[0], **ctx, *out);
  }
  Size size{1024, 1024};
  if (auto s = args->get("--size")) {
    auto v = parseSize("--size", *s);
    if (!v) return usageError("render", v.error().message);
    size = *v;
  }
  const float aspect = float(size.width) / float(size.height);
  const std::string& input = args->positional[0];

  // Usage errors in flags are reported before any file is read.
  for (const char* flag : {"--time"})
    if (auto v = args->get(flag); v && !parseFloat(flag, *v))
      return usageError("render", parseFloat(flag, *v).error().message);
  for (const char* flag : {"--camera", "--look-at"})
    if (auto v = args->get(flag); v && !parseVec3(flag, *v))
      return usageError("render", parseVec3(flag, *v).error().message);

  std::optional<Character> character;
  std::optional<LoadedViewSpace> viewSpace;
  PosedCharacter posed;
  Result<Shot> shot = Error{""};
  if (isJson(input)) {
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
  if (auto st = gpu::writePng(*out, size.width, size.height, pixels); !st)
    return inputError(st.error());
  VANTAGE_INFO("wrote %s (%ux%u, %s) in %.1f ms", out->c_str(), size.width, size.height,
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

// What a window frame draws. `record` gets the frame slot, the swapchain extent, the time since
// start and `begin`, which begins rendering into the acquired image: passes outside rendering
// (compute) go before calling it, draws after.
using RecordFrame = std::function<void(gpu::FrameSlot&, VkExtent2D, float, const std::function<void()>& begin)>;

// The window loop: frames in flight, swapchain recreation on resize, no device idling.
// With `screenshot` set and a frame limit, the last frame is also copied out and written as PNG.
int windowLoop(gpu::Context& gpu, GLFWwindow* window, gpu::Swapchain& sc, gpu::FrameRing& frames,
               std::uint32_t maxFrames, std::uint32_t resizeAt, const RecordFrame& record,
               const std::string& screenshot) {
  std::vector<gpu::Image> depth;  // one per frame slot, sized to the swapchain
  gpu::Buffer shot;
  VkExtent2D shotExtent{};
  Stopwatch clock;
  std::uint32_t presented = 0;
  while (!glfwWindowShouldClose(window) && (maxFrames == 0 || presented < maxFrames)) {
    glfwPollEvents();
    if (resizeAt && presented == resizeAt) glfwSetWindowSize(window, 480, 360);
    gpu::FrameSlot& slot = frames.begin();
    std::uint32_t imageIndex = 0;
    if (!sc.acquire(slot.imageAcquired, &imageIndex)) continue;  // recreated or minimised
    if (depth.size() != frames.size() || depth[slot.index].extent().width != sc.extent().width ||
        depth[slot.index].extent().height != sc.extent().height) {
      depth.resize(frames.size());
      depth[slot.index] = gpu::Image(gpu, sc.extent(), render::kDepthFormat,
                                     VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                                     VK_IMAGE_ASPECT_DEPTH_BIT);
    }
    const gpu::Image& d = depth[slot.index];
    record(slot, sc.extent(), static_cast<float>(clock.elapsedMs() * 1e-3), [&] {
      render::beginRendering(slot.cmd, sc.image(imageIndex), sc.view(imageIndex), d.handle(),
                             d.view(), sc.extent(), kBackground);
    });
    vkCmdEndRendering(slot.cmd);
    VkImageLayout layout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    VkPipelineStageFlags2 stage = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
    VkAccessFlags2 access = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
    if (!screenshot.empty() && sc.readable() && maxFrames && presented + 1 == maxFrames) {
      shotExtent = sc.extent();
      shot = gpu::Buffer(gpu, VkDeviceSize{shotExtent.width} * shotExtent.height * 4,
                         VK_BUFFER_USAGE_TRANSFER_DST_BIT, gpu::MemoryDomain::kReadback);
      // Colour writes finish before the copy reads the image.
      gpu::imageBarrier(slot.cmd, sc.image(imageIndex), VK_IMAGE_ASPECT_COLOR_BIT, layout,
                        VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, stage, access,
                        VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
      VkBufferImageCopy region{};
      region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
      region.imageExtent = {shotExtent.width, shotExtent.height, 1};
      vkCmdCopyImageToBuffer(slot.cmd, sc.image(imageIndex), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                             shot.handle(), 1, &region);
      // The copy lands before the host reads it after the final fence.
      gpu::memoryBarrier(slot.cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                         VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
      layout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
      stage = VK_PIPELINE_STAGE_2_COPY_BIT;
      access = 0;  // a read: nothing to make available
    }
    // Writes (or the screenshot's read) finish before the presentation engine reads the image.
    gpu::imageBarrier(slot.cmd, sc.image(imageIndex), VK_IMAGE_ASPECT_COLOR_BIT, layout,
                      VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, stage, access, VK_PIPELINE_STAGE_2_NONE, 0);
    frames.submit(slot, sc.renderFinished(imageIndex));
    sc.present(imageIndex, sc.renderFinished(imageIndex));
    ++presented;
  }
  frames.waitAll();
  VANTAGE_INFO("presented %u frames in %.1f ms, %u swapchain recreations", presented,
               clock.elapsedMs(), sc.recreateCount());
  if (!screenshot.empty()) {
    if (!shot.mapped()) return inputError(Error{screenshot + ": no frame could be copied out of this window"});
    shot.invalidate();
    std::vector<std::uint8_t> px(static_cast<const std::uint8_t*>(shot.mapped()),
                                 static_cast<const std::uint8_t*>(shot.mapped()) + shot.size());
    const bool bgra = sc.format() == VK_FORMAT_B8G8R8A8_SRGB || sc.format() == VK_FORMAT_B8G8R8A8_UNORM;
    for (std::size_t i = 0; i < px.size(); i += 4) {
      if (bgra) std::swap(px[i], px[i + 2]);
      px[i + 3] = 255;
    }
    if (auto st = gpu::writePng(screenshot, shotExtent.width, shotExtent.height, px); !st)
      return inputError(st.error());
    VANTAGE_INFO("wrote %s", screenshot.c_str());
  }
  return validationResult(gpu);
}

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
                    [&](gpu::FrameSlot& slot, VkExtent2D extent, float t, const std::function<void()>& begin) {
    poseAt(character, clip, duration > 0.0f ? std::fmod(t, duration) : 0.0f, posed, false);
    const float aspect = float(extent.width) / float(extent.height);
    render::Camera camera = render::frameBox(posed.boundsMin, posed.boundsMax, aspect,
                                             glm::vec3(-std::sin(0.3f * t), -0.2f, -std::cos(0.3f * t)));
    camera.target = center;
    renderer.update(slot.index, posed.palette, posed.pose.morphWeights,
                    render::makeFrameUniforms(camera, aspect, Lighting{}));
    renderer.recordSkin(slot.cmd, slot.index);
    begin();
    renderer.recordDraw(slot.cmd, slot.index, glm::mat4(1.0f));
  }, screenshot);
}

// A crowd scene playing along its camera path (looping), with its stands.
int viewScene(gpu::Context& gpu, GLFWwindow* window, const Scene& scene, std::uint32_t maxFrames,
              std::uint32_t resizeAt, const std::string& screenshot) {
  if (auto st = render::CrowdRenderer::checkLimits(gpu, scene.crowd); !st) return inputError(st.error());
  auto swapchain = gpu::Swapchain::create(gpu, window);
  if (!swapchain) return inputError(swapchain.error());
  gpu::FrameRing frames(gpu);
  render::SceneRenderOptions ro;
  ro.lighting = scene.lighting;
  render::SceneRenderer renderer(gpu, scene.crowd, scene.hasStadium ? &scene.stadium : nullptr,
                                 (*swapchain)->format(), render::kDepthFormat, frames.size(), ro);
  return windowLoop(gpu, window, **swapchain, frames, maxFrames, resizeAt,
                    [&](gpu::FrameSlot& slot, VkExtent2D extent, float t, const std::function<void()>& begin) {
    const GlobalCamera cam = scene.camera(scene.cameraPath.startTime() + std::fmod(t, std::max(scene.duration(), 1e-3f)));
    renderer.update(slot.index, cam, extent);
    renderer.recordBeforeRendering(slot.cmd, slot.index);
    begin();
    renderer.recordDraw(slot.cmd, slot.index);
  }, screenshot);
}

}  // namespace

int runView(int argc, char** argv) {
  auto args = parse(argc, argv, 2,
                    {"--clip", "--size", "--frames", "--device", "--resize-at", "--asset-root",
                     "--screenshot"},
                    {"--validation"});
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
  // A crowd scene, or one character.
  std::optional<Scene> scene;
  std::optional<Character> character;
  std::uint32_t clip = kNoIndex;
  if (looksLikeScene(args->positional[0])) {
    SceneLoadOptions so;
    so.assetRoot = args->get("--asset-root").value_or("");
    auto s = loadScene(args->positional[0], so);
    if (!s) return inputError(s.error());
    scene = std::move(s).value();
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
    const std::string shotPath = args->get("--screenshot").value_or("");
    if (!shotPath.empty() && !maxFrames) code = usageError("view", "--screenshot needs --frames N");
    else if (scene) code = viewScene(**ctx, window, *scene, maxFrames, resizeAt, shotPath);
    else code = viewCharacter(**ctx, window, *character, clip, maxFrames, resizeAt, shotPath);
    glfwDestroyWindow(window);
  }
  glfwTerminate();
  return code;
}

}  // namespace vantage::cli
