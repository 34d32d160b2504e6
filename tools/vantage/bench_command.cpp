// `vantage bench`: the GPU crowd pipeline on a stadium-like grid, with the ratios that make its
// figures meaningful measured in the same run: a naive baseline (CPU evaluation + one draw call
// per character), the raster ceiling (the same triangles through a pass-through vertex shader)
// and the bandwidth ceiling (a plain compute copy).
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <ctime>
#include <functional>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "app.h"
#include "cli.h"
#include "commands.h"
#include "core/file.h"
#include "core/log.h"
#include "crowd/scenes.h"
#include "gpu/commands.h"
#include "gpu/image_io.h"
#include "io/scene_json.h"
#include "io/viewspace_json.h"
#include "render/ceilings.h"
#include "render/crowd_instruments.h"
#include "render/crowd_renderer.h"
#include "render/scene_renderer.h"
#include "render/target.h"

namespace vantage::cli {
namespace {

struct BenchOptions {
  std::vector<std::uint32_t> counts{1000, 10000};
  std::uint32_t frames = 30;      // measured frames (or -br seconds)
  double warmupSeconds = 0.5;     // -bw
  double runSeconds = 0.0;        // -br: 0 = use frames
  Size size{1280, 720};
  std::string json, csv, png;
  bool frameTimes = false;        // -bt
  bool naive = true;
  bool shadows = true;            // --no-shadows: without the sun's shadow pass
  bool layers = false;            // --layers: what each part of the frame costs
  std::optional<FarPose> farPose;  // --far: the far level's pose (default: the scene's)
};

// Start-up's milestones, ms from process start: the scene file read (view spaces, characters,
// stands), the Vulkan context created, every crowd laid out, the first crowd's renderer built
// (impostor atlas, buffers, pipelines), its first frame finished (startup_ms).
struct StartupStamps {
  double scene = 0, context = 0, layout = 0, renderer = 0, firstFrame = 0;
  // The consecutive parts, in order (they add up to firstFrame).
  std::vector<std::pair<const char*, double>> phases() const {
    return {{"scene", scene}, {"context", context - scene}, {"layout", layout - context},
            {"renderer", renderer - layout}, {"first_frame", firstFrame - renderer}};
  }
};

struct BenchResult {
  std::uint32_t characters = 0;
  std::vector<double> frameMs;
  double medianMs = 0, p95Ms = 0;
  // The process's CPU time per measured frame, every thread (lavapipe's included): steadier than
  // wall time on a shared machine, and up to the core count times the frame's wall time.
  double cpuMsPerFrame = 0;
  render::CrowdRenderer::PassTimes passes;
  std::uint32_t visible = 0;
  // Of the last measured frame's visible characters: those whose pose was blended (every one
  // drawn as a mesh), and how many each level drew (full mesh, simplified mesh, impostor).
  std::uint32_t blended = 0;
  std::array<std::uint32_t, VANTAGE_MAX_LODS> lodCounts{};
  PoseDistance farPoseError;  // wave poses: the largest the atlas met over its archetypes
  std::uint64_t triangles = 0;
  std::uint64_t pointSprites = 0;  // far characters drawn as one point each (not in triangles)
  std::uint64_t lineSprites = 0;   // or as one wide line each
  double memoryMb = 0, naiveMs = 0, ceilingMs = 0, blendGBps = 0, copyGBps = 0;
  double otherSkinningMs = 0;  // median frame with the other skinning mode, same scene
  // --layers: median frame with each part left out ("all": nothing left out), same run.
  std::vector<std::pair<std::string, double>> layerFrameMs;
  std::string pngError;  // --png could not be written
};

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, std::size_t(p * double(v.size() - 1) + 0.5))];
}

Result<std::vector<std::uint32_t>> parseCounts(const std::string& text) {
  std::vector<std::uint32_t> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    VANTAGE_TRY(n, parseUint("--characters", item, 1, 500000));
    out.push_back(*n);
  }
  if (out.empty()) return Error{"--characters: expected a list like 1000,10000"};
  return out;
}

Result<BenchOptions> parseOptions(const Args& args) {
  BenchOptions o;
  if (auto v = args.get("--characters")) {
    VANTAGE_TRY(c, parseCounts(*v));
    o.counts = *c;
  }
  if (auto v = args.get("--frames")) {
    VANTAGE_TRY(f, parseUint("--frames", *v, 1, 100000));
    o.frames = *f;
  }
  if (auto v = args.get("--size")) {
    VANTAGE_TRY(s, parseSize("--size", *v));
    o.size = *s;
  }
  // Seconds, at most an hour each.
  for (auto [flag, seconds] : {std::pair{"-bw", &o.warmupSeconds}, std::pair{"-br", &o.runSeconds}})
    if (auto v = args.get(flag)) {
      VANTAGE_TRY(s, parseFloat(flag, *v));
      if (*s < 0.0f || *s > 3600.0f) return Error{std::string(flag) + " '" + *v + "': expected seconds in [0, 3600]"};
      *seconds = *s;
    }
  o.json = args.get("--json").value_or("");
  o.csv = args.get("--csv").value_or(args.get("-bf").value_or(""));
  if (auto png = args.get("--png")) {
    VANTAGE_TRY(name, parsePngName("--png", *png));
    o.png = *name;
  }
  o.frameTimes = args.has("-bt");
  o.naive = !args.has("--no-naive");
  o.shadows = !args.has("--no-shadows");
  o.layers = args.has("--layers");
  if (auto v = args.get("--far")) {
    if (*v == "wave-poses") o.farPose = FarPose::kWavePoses;
    else if (*v == "key-pose") o.farPose = FarPose::kKeyPose;
    else return Error{"--far '" + *v + "': expected wave-poses or key-pose"};
  }
  return o;
}

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

double processCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

// Frames through the ring; `record` fills one frame's command buffer. Returns `frames` per-frame
// wall times at steady state (intervals between successive frame starts once the ring is full,
// each waiting on the frame two back: the pipeline's throughput).
template <class Record>
std::vector<double> runFrames(gpu::FrameRing& ring, const BenchOptions& o, Record&& record,
                              std::uint32_t frames, bool warm) {
  std::vector<double> times;
  auto phaseStart = Clock::now();
  auto last = Clock::now();
  for (std::uint32_t i = 0;; ++i) {
    if (warm && msSince(phaseStart) >= o.warmupSeconds * 1e3 && i >= 3) break;
    if (!warm && (o.runSeconds > 0 ? msSince(phaseStart) >= o.runSeconds * 1e3 && !times.empty()
                                    : times.size() >= frames))
      break;
    gpu::FrameSlot& slot = ring.begin();
    const auto now = Clock::now();
    // Until the ring is full, begin() does not wait: those intervals say nothing about throughput.
    if (i > ring.size()) times.push_back(std::chrono::duration<double, std::milli>(now - last).count());
    last = now;
    record(slot, i);
    ring.submit(slot);
  }
  ring.waitAll();
  return times;
}

// What a bench run draws: the archetypes, their layout and the global camera over time (from a
// scene file, or the synthetic stadium and its circling camera).
struct BenchScene {
  std::vector<Archetype> archetypes;
  std::function<Status(Crowd&, std::uint32_t)> layout;  // places `count` instances
  std::function<GlobalCamera(float)> camera;
  float pathSeconds = 0.0f;  // one loop of the camera path (0: the camera has none)
  const Character* stadium = nullptr;  // drawn with the crowd when set
  Lighting lighting;
  LodThresholds lod;
  FarPose farPose = FarPose::kWavePoses;
};

BenchResult benchOne(gpu::Context& gpu, const BenchScene& scene, const Crowd& crowd,
                     const BenchOptions& o, StartupStamps* startup, Clock::time_point processStart,
                     render::CrowdSkinning skinning, bool full) {
  BenchResult r;
  const auto count = std::uint32_t(crowd.instances.size());
  r.characters = count;
  const VkExtent2D extent{o.size.width, o.size.height};
  gpu::FrameRing ring(gpu);
  render::SceneRenderOptions so;
  so.crowd.skinning = skinning;
  so.crowd.farPose = scene.farPose;
  so.lighting = scene.lighting;
  so.lighting.shadows = scene.lighting.shadows && o.shadows;
  so.lod = scene.lod;
  render::SceneRenderer sceneRenderer(gpu, crowd, scene.stadium, render::kOffscreenColorFormat,
                                      render::kDepthFormat, ring.size(), so);
  render::CrowdRenderer& renderer = sceneRenderer.crowd();
  std::vector<std::unique_ptr<render::OffscreenTarget>> targets;
  for (std::uint32_t i = 0; i < ring.size(); ++i)
    targets.push_back(std::make_unique<render::OffscreenTarget>(gpu, extent));
  const glm::vec4 sky(0.42f, 0.50f, 0.60f, 1.0f);  // the clear; the sky pass paints over it
  // Frames advance the scene 1/30 s each, as a 30 fps playback would; the measured frames of a
  // scene with a camera path are spread evenly over one loop of it (consecutive frames once
  // there are as many as the loop holds), so that a short run stands for the whole path, not
  // for its first seconds.
  constexpr float kFrameStep = 1.0f / 30.0f;
  float t = 0.0f, step = kFrameStep;
  std::vector<render::CrowdRenderer::PassTimes> passes;
  bool copyPixels = false;
  render::SceneFrameSettings frameSettings;
  auto crowdFrame = [&](gpu::FrameSlot& slot, std::uint32_t) {
    render::CrowdRenderer::PassTimes p;
    if (renderer.passTimes(slot.index, &p)) passes.push_back(p);  // that slot's previous frame
    const GlobalCamera cam = scene.camera(t);
    sceneRenderer.update(slot.index, cam, extent, frameSettings);
    t += step;
    sceneRenderer.recordBeforeRendering(slot.cmd, slot.index);
    targets[slot.index]->begin(slot.cmd, sceneRenderer.targetClear(slot.index, sky));
    sceneRenderer.recordDraw(slot.cmd, slot.index);
    // Frames are drawn, not read back; the copy is made only for --png.
    if (copyPixels) targets[slot.index]->endAndCopy(slot.cmd);
    else targets[slot.index]->end(slot.cmd);
  };
  if (startup) {  // startup: process start to the first finished frame
    startup->renderer = msSince(processStart);
    gpu::FrameSlot& slot = ring.begin();
    crowdFrame(slot, 0);
    ring.submit(slot);
    ring.waitAll();
    startup->firstFrame = msSince(processStart);
  }
  runFrames(ring, o, crowdFrame, 0, true);
  passes.clear();
  if (scene.pathSeconds > 0.0f && o.runSeconds == 0.0) {
    t = 0.0f;
    step = std::max(kFrameStep, scene.pathSeconds / float(o.frames + ring.size() + 1));
  }
  const double cpuBefore = processCpuMs();
  std::uint32_t recorded = 0;  // every frame the run records, the ring's first ones included
  // Every fourth frame's passes are timed: on lavapipe the timestamps cost the frame about a
  // millisecond at 100,000 characters (CrowdFrameSettings::timePasses), which the other three
  // quarters of the frames leave out, as the viewer's and a host's frames would.
  constexpr std::uint32_t kTimedEvery = 4;
  std::uint32_t lastSlot = 0;
  r.frameMs = runFrames(ring, o, [&](gpu::FrameSlot& slot, std::uint32_t i) {
    ++recorded;
    lastSlot = slot.index;
    frameSettings.timePasses = i % kTimedEvery == 0;
    crowdFrame(slot, i);
    frameSettings.timePasses = false;
  }, o.frames, false);
  r.cpuMsPerFrame = (processCpuMs() - cpuBefore) / std::max(recorded, 1u);
  step = kFrameStep;
  r.medianMs = percentile(r.frameMs, 0.5);
  r.p95Ms = percentile(r.frameMs, 0.95);
  for (const auto& p : passes) {
    r.passes.cull += p.cull / passes.size();
    r.passes.finalize += p.finalize / passes.size();
    r.passes.blend += p.blend / passes.size();
    r.passes.draw += p.draw / passes.size();
  }
  const auto rb = render::readBackCrowd(renderer);  // the last frame's state, as lastSlot's counts
  r.visible = rb.counters.visible.x;
  r.blended = rb.counters.visible.z;
  const render::CrowdRenderer::FrameCounts counts = renderer.frameCounts(lastSlot);
  for (std::size_t b = 0; b < counts.perBucket.size(); ++b) r.lodCounts[b % VANTAGE_MAX_LODS] += counts.perBucket[b];
  if (const render::ImpostorAtlas* atlas = renderer.impostorAtlas())
    for (const PoseDistance& d : atlas->farPoseWorst)
      r.farPoseError = {std::max(r.farPoseError.radians, d.radians), std::max(r.farPoseError.metres, d.metres)};
  if (skinning == render::CrowdSkinning::kCompute && rb.counters.visible.y > renderer.skinnedCapacity())
    VANTAGE_WARN("%u characters: compute skinning output full (%u of %u vertices wanted): some "
                 "characters were not drawn", count, rb.counters.visible.y, renderer.skinnedCapacity());
  if (!full) return r;
  if (o.layers) {
    // What each part of the frame costs: the same frames with one part left out, in rounds
    // interleaved with whole frames, so that the machine's drift falls on every variant alike.
    std::vector<std::pair<std::string, render::SceneLayers>> variants(1, {"all", {}});
    auto without = [&](const char* name, auto&& drop) {
      render::SceneLayers l;
      drop(l);
      variants.emplace_back(name, l);
    };
    without("sky", [](render::SceneLayers& l) { l.sky = false; });
    without("scenery", [](render::SceneLayers& l) { l.scenery = false; });
    without("meshes", [](render::SceneLayers& l) { l.crowd.meshes = false; });
    without("impostors", [](render::SceneLayers& l) { l.crowd.impostors = false; });
    without("mesh_shadows", [](render::SceneLayers& l) { l.shadowCasters.meshes = false; });
    without("impostor_shadows", [](render::SceneLayers& l) { l.shadowCasters.impostors = false; });
    // Nothing drawn: what is left is the compute passes, the clears and the submission.
    without("drawing", [](render::SceneLayers& l) {
      l.sky = l.scenery = false;
      l.crowd = l.shadowCasters = {false, false};
    });
    BenchOptions round = o;
    round.runSeconds = 0.0;
    // Every variant of a round draws the same frames; the rounds start along the camera path.
    const std::uint32_t perRound = std::max(6u, o.frames / 6);
    std::vector<std::vector<double>> times(variants.size());
    for (int k = 0; k < 6; ++k) {
      const float start = scene.pathSeconds > 0.0f ? scene.pathSeconds * float(k) / 6.0f : t;
      for (std::size_t v = 0; v < variants.size(); ++v) {
        t = start;
        frameSettings.layers = variants[v].second;
        const auto ms = runFrames(ring, round, crowdFrame, perRound, false);
        times[v].insert(times[v].end(), ms.begin(), ms.end());
      }
    }
    frameSettings.layers = {};
    for (std::size_t v = 0; v < variants.size(); ++v)
      r.layerFrameMs.emplace_back(variants[v].first, percentile(times[v], 0.5));
  }
  for (const auto& d : rb.draws) r.triangles += std::uint64_t(d.indexCount / 3) * d.instanceCount;
  for (const auto& d : rb.impostorDraws) r.triangles += d.indexCount / 3;
  for (const auto& d : rb.pointDraws) r.pointSprites += d.indexCount;  // vertexCount
  for (const auto& d : rb.lineDraws) r.lineSprites += d.indexCount / 2;
  r.memoryMb = double(renderer.memoryBytes()) / (1 << 20);
  if (!o.png.empty() && count == o.counts.back()) {  // one more frame, read back
    copyPixels = true;
    gpu::FrameSlot& slot = ring.begin();
    crowdFrame(slot, 0);
    ring.submit(slot);
    ring.waitAll();
    copyPixels = false;
    auto px = targets[slot.index]->pixels();
    if (auto st = gpu::writePng(o.png, extent.width, extent.height, px); !st) r.pngError = st.error().message;
  }
  // Raster ceiling: the same records (the last frame's draw lists) with a pass-through shader.
  render::CrowdRasterCeiling rasterCeiling(renderer);
  const auto ceiling = runFrames(ring, o, [&](gpu::FrameSlot& slot, std::uint32_t) {
    targets[slot.index]->begin(slot.cmd, sky);
    rasterCeiling.record(slot.cmd, slot.index);
    targets[slot.index]->end(slot.cmd);
  }, std::max(5u, o.frames / 3), false);
  r.ceilingMs = percentile(ceiling, 0.5);
  if (o.naive) {
    // The naive frames draw only the characters (the shadow map keeps the last GPU frame's).
    render::NaiveCrowdBaseline baseline(renderer, ring.size());
    const auto naive = runFrames(ring, o, [&](gpu::FrameSlot& slot, std::uint32_t) {
      const GlobalCamera cam = scene.camera(t);
      sceneRenderer.update(slot.index, cam, extent);
      targets[slot.index]->begin(slot.cmd, sky);
      baseline.record(slot.cmd, slot.index, cam, extent);
      targets[slot.index]->end(slot.cmd);
    }, std::max(3u, o.frames / 5), false);
    r.naiveMs = percentile(naive, 0.5);
  }
  // Bandwidth: what blend moves (stencil, key-pose transforms, palette entries in; palettes out)
  // against a plain copy of a buffer the size of the palettes.
  std::uint64_t blendBytes = 0;
  for (std::uint32_t i = 0; i < std::min<std::uint32_t>(r.visible, std::uint32_t(rb.stencils.size())); ++i) {
    if (renderer.impostors() && rb.slots[i].info.y % VANTAGE_MAX_LODS == 2) continue;  // not blended
    const Archetype& a = crowd.archetypes[crowd.instances[rb.stencils[i].header.y].archetype];
    const std::uint64_t nodes = a.character->nodes.size(), entries = a.character->palette.size();
    blendBytes += sizeof(gpu::StencilGpu) + 2 * rb.stencils[i].header.x * nodes * sizeof(gpu::JointTransformGpu) +
                  entries * (sizeof(gpu::PaletteEntryGpu) + sizeof(glm::mat4));
  }
  r.copyGBps = render::measureCopyBandwidthGBps(gpu, std::max<std::uint64_t>(blendBytes, 64ull << 20));
  r.blendGBps = r.passes.blend > 0 ? double(blendBytes) / (r.passes.blend * 1e-3) * 1e-9 : 0.0;
  return r;
}

}  // namespace

int runBench(int argc, char** argv, std::chrono::steady_clock::time_point processStart) {
  auto args = parse(argc, argv, 2,
                    {"--characters", "--frames", "--size", "--json", "--csv", "--png", "--device",
                     "-bw", "-br", "-bf", "--far"},
                    {"-b", "-bt", "--validation", "--no-naive", "--no-shadows", "--layers"});
  if (!args) {
    return usageError("bench", args.error().message);
  }
  auto options = parseOptions(*args);
  if (!options) {
    return usageError("bench", options.error().message);
  }
  if (args->positional.size() != 1) {
    return usageError("bench", "expected VIEWSPACE.json[,VIEWSPACE.json...]");
  }
  // The outputs' folders made before the work: a path that cannot be written fails at once.
  for (const std::string* out : {&options->json, &options->csv, &options->png})
    if (!out->empty())
      if (auto st = makeParentFolder(*out); !st)
        return inputError(st.error());
  // A scene file, or a list of view spaces placed on the synthetic stadium grid.
  BenchScene scene;
  std::optional<Scene> loadedScene;
  // One file (a scene or a view space), or a comma-separated list of view spaces.
  const std::string& input = args->positional[0];
  auto kind = documentKind(input);
  if (!kind && input.find(',') == std::string::npos) return inputError(kind.error());
  if (kind && *kind == DocumentKind::kScene) {
    auto s = loadScene(args->positional[0]);
    if (!s) return inputError(s.error());
    loadedScene = std::move(s).value();
    scene.archetypes = loadedScene->crowd.archetypes;
    Scene* sc = &*loadedScene;
    scene.layout = [sc](Crowd& crowd, std::uint32_t count) -> Status {
      VANTAGE_RETURN_IF_ERROR(layoutCrowd(*sc, count));
      crowd.instances = sc->crowd.instances;
      crowd.waveCenter = sc->crowd.waveCenter;
      return Ok{};
    };
    scene.camera = [sc](float t) { return sc->camera(std::fmod(t, std::max(sc->duration(), 1e-3f))); };
    scene.pathSeconds = sc->duration();
    if (sc->hasStadium) scene.stadium = &sc->stadium;
    scene.lighting = sc->lighting;
    scene.lod = sc->lod;
    scene.farPose = sc->farPose;
    if (!args->get("--characters")) options->counts = {loadedScene->layout.characters};
  } else {
    std::stringstream ss(args->positional[0]);
    std::string file;
    while (std::getline(ss, file, ',')) {
      auto loaded = loadViewSpace(file);
      if (!loaded) return inputError(loaded.error());
      auto vs = std::make_shared<const ViewSpace>(std::move(loaded->viewSpace));
      auto a = makeArchetype(loaded->character, vs, loaded->stencil);
      if (!a) return inputError(Error{file + ": " + a.error().message});
      scene.archetypes.push_back(std::move(a).value());
    }
    scene.layout = [](Crowd& crowd, std::uint32_t count) -> Status {
      StadiumGridOptions grid;
      grid.characters = count;
      fillStadiumGrid(crowd, grid);
      return Ok{};
    };
    scene.camera = [](float t) { return stadiumCamera(StadiumGridOptions{}, t); };
    scene.lighting.shadows = false;  // no stands for shadows to fall on
  }
  if (options->farPose) scene.farPose = *options->farPose;
  const std::vector<Archetype>& archetypes = scene.archetypes;

  StartupStamps startup;
  startup.scene = msSince(processStart);
  auto ctx = gpu::Context::create(contextOptions(*args, false));
  if (!ctx) return inputError(ctx.error());
  gpu::Context& gpu = **ctx;
  startup.context = msSince(processStart);
  const char* lp = std::getenv("LP_NUM_THREADS");
  VANTAGE_INFO("device: %s (%s), LP_NUM_THREADS=%s", gpu.info().name.c_str(),
               gpu.info().driverVersion.c_str(), lp ? lp : "unset");

  std::vector<Crowd> crowds;  // one per count: refuse what cannot be laid out or held, up front
  for (std::uint32_t count : options->counts) {
    Crowd& crowd = crowds.emplace_back();
    crowd.archetypes = archetypes;
    if (auto st = scene.layout(crowd, count); !st)
      return inputError(Error{args->positional[0] + ": " + st.error().message}),
             kExitBadInput;
    if (auto st = render::SceneRenderer::checkLimits(gpu, crowd, scene.stadium); !st)
      return inputError(st.error());
  }
  startup.layout = msSince(processStart);
  std::vector<BenchResult> results;
  for (const Crowd& crowd : crowds) {
    results.push_back(benchOne(gpu, scene, crowd, *options, results.empty() ? &startup : nullptr,
                               processStart, render::CrowdRenderOptions{}.skinning, true));
    results.back().otherSkinningMs =
        benchOne(gpu, scene, crowd, *options, nullptr, processStart,
                 render::CrowdSkinning::kCompute, false).medianMs;
    const BenchResult& r = results.back();
    VANTAGE_INFO("%u characters: median %.2f ms, p95 %.2f ms, CPU %.2f ms a frame, visible %u (%u blended: "
                 "%u full, %u simplified, %u impostors), %llu "
                 "triangles, %llu point and %llu line sprites, cull %.2f / finalize %.2f / blend %.2f / draw %.2f ms GPU, "
                 "%.1f MB, naive %.1f ms",
                 r.characters, r.medianMs, r.p95Ms, r.cpuMsPerFrame, r.visible, r.blended, r.lodCounts[0],
                 r.lodCounts[1], r.lodCounts[2], (unsigned long long)r.triangles,
                 (unsigned long long)r.pointSprites, (unsigned long long)r.lineSprites,
                 r.passes.cull, r.passes.finalize, r.passes.blend, r.passes.draw, r.memoryMb, r.naiveMs);
  }

  nlohmann::json out;
  out["device"] = gpu.info().name;
  out["driver"] = gpu.info().driverVersion;
  out["lp_num_threads"] = lp ? std::atoi(lp) : 0;
  out["size"] = std::to_string(options->size.width) + "x" + std::to_string(options->size.height);
  out["input"] = args->positional[0];
  out["shadows"] = scene.lighting.shadows && options->shadows;  // the sun's shadow pass drawn
  out["lod_pixels"] = {scene.lod.pixels[0], scene.lod.pixels[1]};  // render.lodPixels
  out["shadow_pixels"] = scene.lighting.shadowPixels;                // lights.sun.shadowPixels
  out["results"] = nlohmann::json::array();
  for (const BenchResult& r : results) {
    nlohmann::json j;
    j["characters"] = r.characters;
    j["median_frame_ms"] = r.medianMs;
    j["p95_frame_ms"] = r.p95Ms;
    j["cpu_ms_per_frame"] = r.cpuMsPerFrame;
    j["gpu_ms"] = {{"cull", r.passes.cull}, {"finalize", r.passes.finalize},
                   {"blend", r.passes.blend}, {"draw", r.passes.draw}};
    j["skinning"] = "vertex_shader";
    j["compute_skinning_frame_ms"] = r.otherSkinningMs;  // "skin once", same scene and frames
    j["visible"] = r.visible;
    j["blended"] = r.blended;
    j["lod_counts"] = r.lodCounts;  // by level: full mesh, simplified mesh, impostor
    j["far_pose"] = farPoseName(scene.farPose);  // what pose the impostor level shows
    j["far_pose_error_rad"] = r.farPoseError.radians;  // wave poses: the atlas's worst joint error
    j["far_pose_error_m"] = r.farPoseError.metres;
    j["triangles"] = r.triangles;
    j["point_sprites"] = r.pointSprites;
    j["line_sprites"] = r.lineSprites;
    j["gpu_memory_mb"] = r.memoryMb;
    j["naive_frame_ms"] = r.naiveMs;
    j["speedup_vs_naive"] = r.medianMs > 0 && r.naiveMs > 0 ? r.naiveMs / r.medianMs : 0.0;
    j["raster_ceiling_frame_ms"] = r.ceilingMs;
    j["fraction_of_raster_ceiling"] = r.medianMs > 0 ? r.ceilingMs / r.medianMs : 0.0;
    j["blend_gbps"] = r.blendGBps;
    j["copy_gbps"] = r.copyGBps;
    j["blend_fraction_of_copy_bandwidth"] = r.copyGBps > 0 ? r.blendGBps / r.copyGBps : 0.0;
    if (options->frameTimes) j["frame_times_ms"] = r.frameMs;
    if (!r.layerFrameMs.empty()) {
      // Median frame without each part, and what the part costs (whole frame minus that).
      nlohmann::json frames, costs;
      for (const auto& [name, ms] : r.layerFrameMs) {
        frames[name] = ms;
        if (name != "all") costs[name] = r.layerFrameMs.front().second - ms;
      }
      j["layer_frames_ms"] = frames;
      j["layer_cost_ms"] = costs;
    }
    out["results"].push_back(j);
  }
  out["startup_ms"] = startup.firstFrame;
  std::string phaseLog;
  for (const auto& [name, ms] : startup.phases()) {
    out["startup_phases_ms"][name] = ms;
    phaseLog += std::string(phaseLog.empty() ? "" : ", ") + name + " " + std::to_string(std::lround(ms));
  }
  VANTAGE_INFO("startup %.0f ms: %s", startup.firstFrame, phaseLog.c_str());
  std::printf("%s\n", out.dump(2).c_str());
  // Every output is written that can be; the first that could not is the error.
  std::string failure;
  auto record = [&](const Status& st) {
    if (!st && failure.empty()) failure = st.error().message;
  };
  for (const BenchResult& r : results)
    if (!r.pngError.empty()) record(Error{r.pngError});
  if (!options->json.empty()) record(writeTextFile(options->json, out.dump(2) + "\n"));
  if (!options->csv.empty()) {
    std::ostringstream csv;
    csv << "device,driver,lp_num_threads,characters,frames,median_frame_ms,p95_frame_ms,fps,visible,"
           "triangles,speedup_vs_naive\n";
    for (const auto& j : out["results"])
      csv << '"' << gpu.info().name << "\",\"" << gpu.info().driverVersion << "\"," << (lp ? lp : "")
          << ',' << j["characters"] << ',' << results.front().frameMs.size() << ',' << j["median_frame_ms"]
          << ',' << j["p95_frame_ms"] << ',' << 1000.0 / std::max(1e-9, j["median_frame_ms"].get<double>())
          << ',' << j["visible"] << ',' << j["triangles"] << ',' << j["speedup_vs_naive"] << "\n";
    record(writeTextFile(options->csv, csv.str()));
  }
  if (!failure.empty()) return inputError(Error{failure});
  return gpu.validationMessageCount() ? kExitBadInput : kExitOk;
}

}  // namespace vantage::cli
