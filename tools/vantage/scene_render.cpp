// `vantage render SCENE.json`: the crowd scene rendered headless, frame by frame along its
// camera path, to PNG frames or an MP4 (through ffmpeg), with a progress line on stderr and a
// stats JSON beside the output (frame times, visible counts, LOD histogram).
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>

#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include "cli.h"
#include "commands.h"
#include "core/file.h"
#include "core/log.h"
#include "gpu/commands.h"
#include "gpu/image_io.h"
#include "io/scene_json.h"
#include "render/scene_renderer.h"
#include "render/target.h"

namespace vantage::cli {
namespace {

// Where frames go: numbered PNGs (a printf pattern, or frame_%04d.png in a folder), one PNG
// (a single frame), or one MP4.
class FrameSink {
 public:
  // A name ending in .png without a pattern holds one frame.
  static bool singlePng(const std::string& out) {
    return out.size() > 4 && out.compare(out.size() - 4, 4, ".png") == 0 && out.find('%') == std::string::npos;
  }

  static Result<std::unique_ptr<FrameSink>> open(const std::string& out, std::uint32_t w,
                                                 std::uint32_t h, float fps) {
    std::unique_ptr<FrameSink> s(new FrameSink);
    s->width_ = w;
    s->height_ = h;
    if (singlePng(out)) {
      s->pattern_ = out;  // no conversion in it: written as it is
      s->statsPath_ = out + ".stats.json";
    } else if (out.size() > 4 && out.compare(out.size() - 4, 4, ".mp4") == 0) {
      // Raw RGBA on ffmpeg's stdin; yuv420p so every player can show it.
      const std::string cmd = "ffmpeg -loglevel error -y -f rawvideo -pix_fmt rgba -s " +
                              std::to_string(w) + "x" + std::to_string(h) + " -r " +
                              std::to_string(fps) + " -i - -c:v libx264 -pix_fmt yuv420p '" + out + "'";
      if (out.find('\'') != std::string::npos) return Error{out + ": quote in the output name"};
      // An ffmpeg that exits early (a bad output, a full disk) makes the next write fail, not
      // SIGPIPE end the process without a word.
      std::signal(SIGPIPE, SIG_IGN);
      s->pipe_ = popen(cmd.c_str(), "w");
      if (!s->pipe_) return Error{out + ": cannot start ffmpeg (install ffmpeg)"};
      s->movie_ = out;
      s->statsPath_ = out + ".stats.json";
    } else if (out.find('%') != std::string::npos) {
      s->pattern_ = out;
      s->statsPath_ = std::filesystem::path(out).parent_path().string();
      s->statsPath_ = (s->statsPath_.empty() ? std::string(".") : s->statsPath_) + "/stats.json";
    } else {
      std::error_code ec;
      std::filesystem::create_directories(out, ec);
      if (ec) return Error{out + ": cannot create folder (" + ec.message() + ")"};
      s->pattern_ = out + "/frame_%04d.png";
      s->statsPath_ = out + "/stats.json";
    }
    return s;
  }
  ~FrameSink() {
    if (pipe_) pclose(pipe_);
  }
  Status write(std::uint32_t index, const std::vector<std::uint8_t>& rgba) {
    if (pipe_) {
      if (std::fwrite(rgba.data(), 1, rgba.size(), pipe_) != rgba.size())
        return Error{movie_ + ": ffmpeg stopped accepting frames"};
      return Ok{};
    }
    char name[4096];
    std::snprintf(name, sizeof name, pattern_.c_str(), index);
    return gpu::writePng(name, width_, height_, rgba);
  }
  Status close() {
    if (!pipe_) return Ok{};
    const int rc = pclose(pipe_);  // a wait status
    pipe_ = nullptr;
    if (rc == 0) return Ok{};
    return Error{WIFEXITED(rc) ? "ffmpeg failed (exit " + std::to_string(WEXITSTATUS(rc)) + ")"
                               : "ffmpeg failed (status " + std::to_string(rc) + ")"};
  }
  const std::string& statsPath() const { return statsPath_; }

 private:
  FILE* pipe_ = nullptr;
  std::string movie_;  // the MP4 ffmpeg writes
  std::string pattern_, statsPath_;
  std::uint32_t width_ = 0, height_ = 0;
};

void progress(std::uint32_t done, std::uint32_t total, double elapsedMs) {
  const int width = 30, filled = int(double(width) * done / std::max(total, 1u));
  const double perFrame = done ? elapsedMs / done : 0.0;
  std::fprintf(stderr, "\r[%.*s%*s] %u/%u frames, %.1f fps, ETA %.0f s ", filled,
               "==============================", width - filled, "", done, total,
               perFrame > 0 ? 1000.0 / perFrame : 0.0, perFrame * (total - done) * 1e-3);
  if (done == total) std::fputc('\n', stderr);
}

}  // namespace

int renderScene(const Args& args, const std::string& input, gpu::Context& gpu, const std::string& out) {
  SceneLoadOptions so;
  so.assetRoot = args.get("--asset-root").value_or("");
  auto loaded = loadScene(input, so);
  if (!loaded) return std::fprintf(stderr, "error: %s\n", loaded.error().message.c_str()), kExitBadInput;
  const Scene& scene = *loaded;
  // One PNG named without a pattern holds one frame: the first of the path unless told.
  std::uint32_t frames = FrameSink::singlePng(out) ? 1 : scene.frames;
  if (auto f = args.get("--frames")) {
    auto v = parseUint("--frames", *f, 1, 100000);
    if (!v) return std::fprintf(stderr, "vantage render: %s\n", v.error().message.c_str()), kExitUsage;
    frames = *v;
  }
  VkExtent2D extent{scene.width, scene.height};
  if (auto s = args.get("--size")) {
    auto v = parseSize("--size", *s);
    if (!v) return std::fprintf(stderr, "vantage render: %s\n", v.error().message.c_str()), kExitUsage;
    extent = {v->width, v->height};
  }
  const Character* scenery = scene.hasStadium ? &scene.stadium : nullptr;
  if (auto st = render::SceneRenderer::checkLimits(gpu, scene.crowd, scenery); !st)
    return std::fprintf(stderr, "error: %s: %s\n", input.c_str(), st.error().message.c_str()), kExitBadInput;
  if (FrameSink::singlePng(out) && frames != 1)
    return std::fprintf(stderr, "vantage render: --out %s holds one frame; %u frames need a numbered "
                        "pattern (frame_%%04d.png), a folder or an .mp4\n", out.c_str(), frames), kExitUsage;
  // The output's folder made before the work, once the flags are known good (a folder named as
  // the output is made by the sink).
  if (auto st = makeParentFolder(out); !st)
    return std::fprintf(stderr, "error: %s\n", st.error().message.c_str()), kExitBadInput;
  auto sink = FrameSink::open(out, extent.width, extent.height, scene.fps);
  if (!sink) return std::fprintf(stderr, "error: %s\n", sink.error().message.c_str()), kExitBadInput;

  gpu::FrameRing ring(gpu);
  render::SceneRenderOptions ro;
  ro.lighting = scene.lighting;
  ro.lod = scene.lod;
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
  const auto start = std::chrono::steady_clock::now();
  auto last = start;
  // Frames leave in order: a slot's finished frame is written when the slot comes round again.
  auto flush = [&](std::uint32_t slot) -> Status {
    if (inSlot[slot] < 0) return Ok{};
    const render::CrowdRenderer::FrameCounts counts = renderer.frameCounts(slot);
    visible.push_back(counts.visible);
    for (std::size_t b = 0; b < counts.perBucket.size(); ++b) lodHistogram[b % VANTAGE_MAX_LODS] += counts.perBucket[b];
    return (*sink)->write(std::uint32_t(inSlot[slot]), targets[slot]->pixels());
  };
  const glm::vec4 sky(0.42f, 0.50f, 0.60f, 1.0f);
  for (std::uint32_t f = 0; f < frames; ++f) {
    gpu::FrameSlot& slot = ring.begin();
    if (auto st = flush(slot.index); !st) return std::fprintf(stderr, "\nerror: %s\n", st.error().message.c_str()), kExitBadInput;
    const float t = scene.cameraPath.startTime() + float(f) / scene.fps;
    const GlobalCamera cam = scene.camera(std::min(t, scene.cameraPath.endTime()));
    sceneRenderer.update(slot.index, cam, extent);
    sceneRenderer.recordBeforeRendering(slot.cmd, slot.index);
    targets[slot.index]->begin(slot.cmd, sceneRenderer.targetClear(slot.index, sky));
    sceneRenderer.recordDraw(slot.cmd, slot.index);
    targets[slot.index]->endAndCopy(slot.cmd);
    ring.submit(slot);
    inSlot[slot.index] = f;
    const auto now = std::chrono::steady_clock::now();
    frameMs.push_back(std::chrono::duration<double, std::milli>(now - last).count());
    last = now;
    progress(f + 1, frames, std::chrono::duration<double, std::milli>(now - start).count());
  }
  ring.waitAll();
  // The frames still in flight, oldest first.
  for (std::uint32_t k = 0; k < ring.size(); ++k) {
    std::uint32_t oldest = 0;
    std::int64_t best = -1;
    for (std::uint32_t s = 0; s < ring.size(); ++s)
      if (inSlot[s] >= 0 && (best < 0 || inSlot[s] < best)) best = inSlot[s], oldest = s;
    if (best < 0) break;
    if (auto st = flush(oldest); !st) return std::fprintf(stderr, "error: %s\n", st.error().message.c_str()), kExitBadInput;
    inSlot[oldest] = -1;
  }
  if (auto st = (*sink)->close(); !st) return std::fprintf(stderr, "error: %s: %s\n", out.c_str(), st.error().message.c_str()), kExitBadInput;

  nlohmann::json stats;
  stats["scene"] = input;
  stats["device"] = gpu.info().name;
  stats["driver"] = gpu.info().driverVersion;
  stats["frames"] = frames;
  stats["size"] = {extent.width, extent.height};
  stats["frame_ms"] = frameMs;
  stats["visible"] = visible;
  stats["lod_histogram"] = {{"0", lodHistogram[0]}, {"1", lodHistogram[1]}, {"2", lodHistogram[2]}};
  if (auto st = writeTextFile(sink->get()->statsPath(), stats.dump(2) + "\n"); !st)
    return std::fprintf(stderr, "error: %s\n", st.error().message.c_str()), kExitBadInput;
  VANTAGE_INFO("wrote %s (%u frames, %ux%u) and %s", out.c_str(), frames, extent.width, extent.height,
               sink->get()->statsPath().c_str());
  return gpu.validationMessageCount() ? kExitBadInput : kExitOk;
}

}  // namespace vantage::cli
