// The GPU crowd pipeline (issue 4): per frame, compute passes cull + map + stencil (one thread
// per instance, compaction into per-(archetype, LOD) draw lists), finalize (compacts non-empty
// draw records, sizes the blend dispatch), blend + hierarchy + palette (one thread per visible
// character, dispatched indirectly), then one vkCmdDrawIndexedIndirectCount over the non-empty
// (archetype, LOD) records with vertex-shader skinning. CPU reference: crowd/reference.h and
// viewspace/evaluator.h.
//
// Resources: the frame uniforms exist per frame in flight (the CPU writes them); the GPU-written
// buffers (stencils, palettes, draw lists, records, counters) are single and ordered by a barrier
// at the start of each frame against the previous frame's reads, which costs nothing on lavapipe
// (it executes submissions in order) and keeps memory at one copy. Instance state (local camera,
// LOD) persists across frames: a culled character keeps its local camera.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

#include "crowd/crowd.h"
#include "crowd/reference.h"
#include "gpu/pipeline.h"
#include "gpu/resources.h"
#include "render/character_renderer.h"
#include "vantage/gpu_types.h"

namespace vantage::render {

struct CrowdFrameSettings {
  bool cull = true;  // off: every instance is visible (tests of the evaluation passes)
  LodThresholds lod;
  Lighting lighting;
};

class CrowdRenderer {
 public:
  // `crowd` must outlive the renderer.
  CrowdRenderer(gpu::Context& ctx, const Crowd& crowd, VkFormat colorFormat, VkFormat depthFormat,
                std::uint32_t framesInFlight);
  ~CrowdRenderer();
  CrowdRenderer(const CrowdRenderer&) = delete;
  CrowdRenderer& operator=(const CrowdRenderer&) = delete;

  std::uint32_t instanceCount() const { return instanceCount_; }
  std::uint32_t bucketCount() const { return bucketCount_; }
  std::uint32_t paletteStride() const { return paletteStride_; }

  // Writes slot's frame constants. The slot's previous submission must have retired.
  void update(std::uint32_t slot, const GlobalCamera& camera, VkExtent2D viewport,
              const CrowdFrameSettings& settings);
  // Records the compute passes (outside rendering).
  void recordCompute(VkCommandBuffer cb, std::uint32_t slot);
  // Records the draw (inside dynamic rendering with the formats given at construction).
  void recordDraw(VkCommandBuffer cb, std::uint32_t slot);

  // What the last frame computed, for tests and tools (submits copies and waits).
  struct Readback {
    gpu::CrowdCountersGpu counters;
    std::vector<gpu::InstanceStateGpu> states;   // per instance
    std::vector<gpu::StencilGpu> stencils;       // per visible slot
    std::vector<glm::mat4> palettes;             // per visible slot * paletteStride()
    std::vector<gpu::DrawCommandGpu> draws;      // the compacted records (counters.drawCount.x)
  };
  Readback readBack();

 private:
  void uploadStatic(const Crowd& crowd);
  void createPipelines(VkFormat colorFormat, VkFormat depthFormat);
  void createDescriptors(std::uint32_t framesInFlight);

  gpu::Context& ctx_;
  const Crowd& crowd_;  // must outlive the renderer
  std::uint32_t instanceCount_ = 0, bucketCount_ = 0, paletteStride_ = 1;
  std::vector<gpu::DrawCommandGpu> bucketTemplate_;
  // Static.
  gpu::Buffer archetypes_, keyViews_, stations_, hull_, pathKeys_, poses_, parents_, entries_,
      vertices_, indices_, instances_;
  // Written by the GPU.
  gpu::Buffer states_, stencils_, palettes_, buckets_, draws_, drawList_, counters_;
  std::vector<gpu::Buffer> frames_;  // per frame in flight
  gpu::PipelineSet cull_, finalize_, blend_, draw_;
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  struct Sets {
    VkDescriptorSet cull, finalize, blend, draw;
  };
  std::vector<Sets> sets_;
};

}  // namespace vantage::render
