// `vantage render SCENE.json`: the crowd scene rendered headless, frame by frame along its
// camera path, to PNG frames or an MP4 (through ffmpeg), with a progress line on stderr and a
// stats JSON beside the output (frame times, visible counts, LOD histogram). SIGINT or SIGTERM
// stops it after the frame in progress: what was rendered is written, the stats too.
#include <chrono>
#include <csignal>
#include <cstdio>
#include <memory>

#include <nlohmann/json.hpp>

#include "app.h"
#include "cli.h"
#include "commands.h"
#include "core/file.h"
#include "core/log.h"
#include "frame_sink.h"
#include "gpu/commands.h"
#include "gpu/image_io.h"
#include "interrupt.h"
#include "io/json_read.h"
#include "io/scene_json.h"
#include "render/scene_renderer.h"
#include "render/target.h"

namespace vantage::cli {
namespace {

void progress(std::uint32_t done, std::uint32_t total, double elapsedMs) {
  const int width = 30, filled = int(double(width) * done / std::max(total, 1u));
  const double perFrame = done ? elapsedMs / done : 0.0;
  std::fprintf(stderr, "\r[%.*s%*s] %u/%u frames, %.1f fps, ETA %.0f s ", filled,
               "==============================", width - filled, "", done, total,
               perFrame > 0 ? 1000.0 / perFrame : 0.0, perFrame * (total - done) * 1e-3);
  if (done == total) std::fputc('\n', stderr);
}

}  // namespace

int renderScene(const Args& args, const std::string& input, const OutputName& out, const SceneFlags& flags) {
  SceneLoadOptions so;
  so.assetRoot = args.get("--asset-root").value_or("");
  auto loaded = loadScene(input, so);
  if (!loaded) return inputError(loaded.error());
  const Scene& scene = *loaded;
  const float start = flags.time.value_or(scene.cameraPath.startTime());
  if (start < scene.cameraPath.startTime() || start > scene.cameraPath.endTime())
    return usageError("render", "--time " + json::number(start) + ": the camera path runs from " +
                                    json::number(scene.cameraPath.startTime()) + " to " +
                                    json::number(scene.cameraPath.endTime()) + " s");
  // One PNG holds one frame (runRender refused more): the first of the path, or of --time.
  const std::uint32_t frames = flags.frames.value_or(out.kind() == OutputKind::kOnePng ? 1 : scene.frames);
  const VkExtent2D extent = flags.size ? VkExtent2D{flags.size->width, flags.size->height}
                                       : VkExtent2D{scene.width, scene.height};
  auto ctx = makeContext(args, false);
  if (!ctx) return inputError(ctx.error());
  gpu::Context& gpu = **ctx;
  const Character* scenery = scene.hasStadium ? &scene.stadium : nullptr;
  if (auto st = render::SceneRenderer::checkLimits(gpu, scene.crowd, scenery); !st)
    return inputError(Error{input + ": " + st.error().message});
  // The output's folder made before the work, once the flags are known good (a folder named as
  // the output is made by the sink).
  if (auto st = makeParentFolder(out.kind() == OutputKind::kNumberedPngs ? out.frame(0) : out.file()); !st)
    return inputError(st.error());
  auto sink = FrameSink::open(out, extent.width, extent.height, scene.fps);
  if (!sink) return inputError(sink.error());
  InterruptScope interrupt;

  gpu::FrameRing ring(gpu);
  const render::SceneRenderOptions ro = sceneRenderOptions(scene);
  render::SceneRenderer sceneRenderer(gpu, scene.crowd, scenery,
                                      render::kOffscreenColorFormat, render::kDepthFormat, ring.size(), ro);
  render::CrowdRenderer& renderer = sceneRenderer.crowd();
  std::vector<std::unique_ptr<render::OffscreenTarget>> targets;
  for (std::uint32_t i = 0; i < ring.size(); ++i)
    targets.push_back(std::make_unique<render::OffscreenTarget>(gpu, extent));
  // Declared after what the frames use, so destroyed before it: a return with frames in flight
  // (a frame that could not be written) waits for them first.
  struct RetireOnReturn {
    gpu::FrameRing& ring;
    ~RetireOnReturn() { ring.waitAll(); }
  } retire{ring};
  std::vector<std::int64_t> inSlot(ring.size(), -1);  // frame index last rendered in each slot
  std::vector<double> frameMs;
  std::vector<std::uint32_t> visible;
  std::uint64_t lodHistogram[VANTAGE_MAX_LODS] = {};
  const auto begun = std::chrono::steady_clock::now();
  auto last = begun;
  // Frames leave in order: a slot's finished frame is written when the slot comes round again.
  auto flush = [&](std::uint32_t slot) -> Status {
    if (inSlot[slot] < 0) return Ok{};
    const render::CrowdRenderer::FrameCounts counts = renderer.frameCounts(slot);
    visible.push_back(counts.visible);
    for (std::size_t b = 0; b < counts.perBucket.size(); ++b) lodHistogram[b % VANTAGE_MAX_LODS] += counts.perBucket[b];
    return (*sink)->write(std::uint32_t(inSlot[slot]), targets[slot]->pixels());
  };
  std::uint32_t rendered = 0;
  const glm::vec4 sky(0.42f, 0.50f, 0.60f, 1.0f);
  for (std::uint32_t f = 0; f < frames && !InterruptScope::received(); ++f) {
    gpu::FrameSlot& slot = ring.begin();
    if (auto st = flush(slot.index); !st) return std::fputc('\n', stderr), inputError(st.error());
    const float t = start + float(f) / scene.fps;
    const GlobalCamera cam = scene.camera(std::min(t, scene.cameraPath.endTime()));
    sceneRenderer.update(slot.index, cam, extent);
    sceneRenderer.recordBeforeRendering(slot.cmd, slot.index);
    targets[slot.index]->begin(slot.cmd, sceneRenderer.targetClear(slot.index, sky));
    sceneRenderer.recordDraw(slot.cmd, slot.index);
    targets[slot.index]->endAndCopy(slot.cmd);
    ring.submit(slot);
    inSlot[slot.index] = f;
    rendered = f + 1;
    const auto now = std::chrono::steady_clock::now();
    frameMs.push_back(std::chrono::duration<double, std::milli>(now - last).count());
    last = now;
    progress(f + 1, frames, std::chrono::duration<double, std::milli>(now - begun).count());
  }
  ring.waitAll();
  // The frames still in flight, oldest first.
  for (std::uint32_t k = 0; k < ring.size(); ++k) {
    std::uint32_t oldest = 0;
    std::int64_t best = -1;
    for (std::uint32_t s = 0; s < ring.size(); ++s)
      if (inSlot[s] >= 0 && (best < 0 || inSlot[s] < best)) best = inSlot[s], oldest = s;
    if (best < 0) break;
    if (auto st = flush(oldest); !st) return inputError(st.error());
    inSlot[oldest] = -1;
  }
  const int signal = InterruptScope::received();
  if (signal && rendered < frames) std::fputc('\n', stderr);  // end the progress line
  if (auto st = (*sink)->close(); !st) return inputError(st.error());

  nlohmann::json stats;
  stats["scene"] = input;
  stats["device"] = gpu.info().name;
  stats["driver"] = gpu.info().driverVersion;
  stats["frames"] = rendered;
  stats["size"] = {extent.width, extent.height};
  stats["frame_ms"] = frameMs;
  stats["visible"] = visible;
  stats["lod_histogram"] = {{"0", lodHistogram[0]}, {"1", lodHistogram[1]}, {"2", lodHistogram[2]}};
  stats["start_time"] = start;
  if (signal) stats["interrupted_by"] = signal == SIGINT ? "SIGINT" : "SIGTERM";
  if (auto st = writeTextFile(out.statsPath(), stats.dump(2) + "\n"); !st) return inputError(st.error());
  if (signal && rendered < frames) {
    std::fprintf(stderr, "interrupted after %u frames: %s is complete up to frame %u\n", rendered,
                 out.text().c_str(), rendered);
    return 128 + signal;
  }
  VANTAGE_INFO("wrote %s (%u frames, %ux%u) and %s", out.text().c_str(), rendered, extent.width, extent.height,
               out.statsPath().c_str());
  return validationResult(gpu);
}

}  // namespace vantage::cli
