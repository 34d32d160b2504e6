// The GPU crowd pipeline: per frame, compute passes cull (one thread per instance:
// the frustum test, a list of the visible), map (one thread per visible character, dispatched
// indirectly: LOD, path mapping, the impostors' pose and quad, compaction into per-(archetype,
// LOD) draw lists, per-archetype lists of the point sprites that cast a shadow, and a list of the
// characters with a mesh), finalize (compacts non-empty draw records, sizes the blend dispatch),
// stencil + blend + hierarchy + palette (one thread per character with a mesh, dispatched
// indirectly), then one vkCmdDrawIndexedIndirectCount over the
// non-empty (archetype, LOD) records with vertex-shader skinning. Each pass runs over only the
// characters that need its work: lavapipe executes every statement for every 8 invocations,
// whichever branch their lanes take. CPU reference: crowd/reference.h and viewspace/evaluator.h.
//
// The parts: the crowd flattened into tables (crowd_tables.h, CPU only), the buffers and views
// made from them (crowd_resources.h), the compute passes (crowd_compute.h) and the draws
// (crowd_draw.h); this class records them in order. The benchmarks' baselines and the tests'
// readback live beside it (crowd_instruments.h).
//
// Resources: the frame uniforms exist per frame in flight (the CPU writes them); the GPU-written
// buffers (stencils, palettes, draw lists, records, counters) are single and ordered by a barrier
// at the start of each frame against the previous frame's reads, which costs nothing on lavapipe
// (it executes submissions in order) and keeps memory at one copy. Instance state (local camera,
// LOD) persists across frames: a culled character keeps its local camera.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <vulkan/vulkan.h>

#include "core/result.h"
#include "crowd/crowd.h"
#include "gpu/context.h"
#include "gpu/handle.h"
#include "render/crowd_compute.h"
#include "render/crowd_draw.h"
#include "render/crowd_options.h"
#include "render/crowd_resources.h"

namespace vantage::render {

class CrowdRenderer {
 public:
  // Whether this device can hold `crowd`: every storage buffer within maxStorageBufferRange, the
  // instances, palettes, draw lists and skinned vertices within maxTexelBufferElements (as
  // texels), skeletons within
  // VANTAGE_MAX_NODES, the impostor atlas within maxImageDimension2D. The constructor's
  // precondition; the error says what to reduce.
  static Status checkLimits(const gpu::Context& ctx, const Crowd& crowd,
                            const CrowdRenderOptions& options = {});

  // `crowd` must outlive the renderer.
  CrowdRenderer(gpu::Context& ctx, const Crowd& crowd, VkFormat colorFormat, VkFormat depthFormat,
                std::uint32_t framesInFlight, const CrowdRenderOptions& options = {});
  ~CrowdRenderer();
  CrowdRenderer(const CrowdRenderer&) = delete;
  CrowdRenderer& operator=(const CrowdRenderer&) = delete;

  std::uint32_t instanceCount() const { return resources_.instanceCount; }
  std::uint32_t bucketCount() const { return resources_.bucketCount; }
  std::uint32_t paletteStride() const { return resources_.paletteStride; }
  CrowdSkinning skinning() const { return options_.skinning; }
  bool impostors() const { return resources_.atlas != nullptr; }
  std::uint32_t skinnedCapacity() const { return resources_.skinnedCapacity; }

  // Writes slot's frame constants. The slot's previous submission must have retired.
  void update(std::uint32_t slot, const GlobalCamera& camera, VkExtent2D viewport,
              const CrowdFrameSettings& settings);
  // Records the compute passes (outside rendering).
  void recordCompute(VkCommandBuffer cb, std::uint32_t slot);
  // Records the draw (inside dynamic rendering with the formats given at construction); `parts`
  // leaves meshes or impostors out (benchmarks measure what each costs).
  void recordDraw(VkCommandBuffer cb, std::uint32_t slot, CrowdParts parts = {});
  // Records the same records into the shadow map (inside depth-only dynamic rendering with
  // kDepthFormat), seen from the light: the skinned poses of the colour pass, impostors facing
  // the light and cut out by their alpha. After recordCompute; needs shadow maps.
  void recordShadow(VkCommandBuffer cb, std::uint32_t slot, CrowdParts parts = {});
  bool shadows() const { return !options_.shadowMaps.empty(); }
  // The far level's atlas (null without impostors).
  const ImpostorAtlas* impostorAtlas() const { return resources_.atlas.get(); }

  // GPU time per pass of the frame last recorded in `slot`, from timestamp queries (ms). Valid
  // once that frame has retired; false if it was not timed (CrowdFrameSettings::timePasses) or
  // without timestamp support.
  struct PassTimes {
    double cull = 0, finalize = 0, blend = 0, draw = 0;
  };
  bool passTimes(std::uint32_t slot, PassTimes* out) const;

  // Counts of the frame last recorded in `slot`, copied to host memory by that frame: visible
  // characters and characters per (archetype, LOD) bucket. Valid once that frame has retired.
  struct FrameCounts {
    std::uint32_t visible = 0;
    std::vector<std::uint32_t> perBucket;  // bucket = archetype * VANTAGE_MAX_LODS + lod
  };
  FrameCounts frameCounts(std::uint32_t slot);

  // Bytes of device memory the renderer allocated (every buffer and the atlas).
  std::uint64_t memoryBytes() const { return resources_.bytes(); }

  // For the instruments beside it (crowd_instruments.h: the benchmarks' baselines, readback).
  gpu::Context& context() const { return ctx_; }
  const Crowd& crowd() const { return crowd_; }
  const CrowdRenderOptions& options() const { return options_; }
  const CrowdResources& resources() const { return resources_; }
  const CrowdDraw& draws() const { return draw_; }

 private:
  void beginFrame(VkCommandBuffer cb, std::uint32_t slot);
  void stamp(VkCommandBuffer cb, std::uint32_t slot, std::uint32_t query) const;

  gpu::Context& ctx_;
  const Crowd& crowd_;  // must outlive the renderer
  CrowdRenderOptions options_;
  CrowdResources resources_;
  CrowdCompute compute_;
  CrowdDraw draw_;
  gpu::UniqueQueryPool timestamps_;      // 5 per frame slot
  std::vector<bool> timePasses_;         // the slot's frame is timed (update's settings)
  std::vector<float> casterPixels_;      // the slot's smallest impostor casting a shadow (pixels)
  std::vector<bool> timestampsWritten_;  // the slot's last frame wrote all five
  std::vector<bool> timestampsOpen_;     // reset by recordCompute, awaiting recordDraw's stamp
  double timestampPeriodNs_ = 0.0;
};

}  // namespace vantage::render
