// What the benchmarks and tests measure a crowd renderer with, outside the production class:
// the GPU's state after a frame read back (readBackCrowd), the naive baseline of `vantage bench`
// (CPU evaluation and one draw call per character) and its raster ceiling (the same records
// drawn with a pass-through vertex shader).
#pragma once

#include <cstdint>
#include <vector>

#include "render/crowd_renderer.h"

namespace vantage::render {

// What the last frame computed (submits copies and waits).
struct CrowdReadback {
  gpu::CrowdCountersGpu counters;
  std::vector<gpu::InstanceStateGpu> states;   // per instance
  std::vector<gpu::StencilGpu> stencils;       // per visible slot
  std::vector<glm::mat4> palettes;             // per visible slot * paletteStride()
  std::vector<gpu::DrawCommandGpu> draws;      // the compacted mesh records (counters.drawCount.x)
  std::vector<gpu::DrawCommandGpu> impostorDraws;  // impostor records (drawCount.y)
  // Point-sprite impostor records (drawCount.z): VkDrawIndirectCommands in the first fields.
  std::vector<gpu::DrawCommandGpu> pointDraws;
  // The shadow pass's point-sprite records (drawCount.w): the casters among the sprites (points
  // and lines alike: the shadow pass draws them all as points).
  std::vector<gpu::DrawCommandGpu> shadowPointDraws;
  // Line-sprite records, class by class (FarSpriteClassGpu; VkDrawIndirectCommands, two
  // vertices per line: a character, or a pair of neighbours); empty without line sprites.
  std::vector<gpu::DrawCommandGpu> lineDraws;
  std::vector<gpu::CrowdSlotGpu> slots;        // per visible slot
  std::vector<gpu::CrowdSkinnedGpu> skinned;   // compute skinning's output (used part)
  std::vector<gpu::ImpostorQuadGpu> impostorQuads;  // per visible slot (impostor slots only)
};
CrowdReadback readBackCrowd(const CrowdRenderer& renderer);

// The naive baseline of `vantage bench`: the CPU reference culls and evaluates every character
// (crowd/reference.h, viewspace/evaluator.h), writes palettes into host memory, and the frame
// issues one draw call per visible character at LOD 0, with the renderer's mesh pipeline.
// Vertex-shader skinning only.
class NaiveCrowdBaseline {
 public:
  NaiveCrowdBaseline(const CrowdRenderer& renderer, std::uint32_t framesInFlight);
  // Records slot's draws (inside the renderer's dynamic rendering); returns the visible count.
  std::uint32_t record(VkCommandBuffer cb, std::uint32_t slot, const GlobalCamera& camera, VkExtent2D viewport);
  std::uint64_t memoryBytes() const;

 private:
  const CrowdRenderer& renderer_;
  gpu::DescriptorPool pool_;
  std::vector<gpu::Buffer> palettes_, drawLists_;  // per frame in flight, host-written
  std::vector<gpu::UniqueBufferView> paletteTexels_, drawListTexels_;  // their texel views
  std::vector<VkDescriptorSet> sets_;
};

// The raster ceiling `vantage bench` compares against: the renderer's records drawn with a
// pass-through vertex shader (with compute skinning the draw already is pass-through).
class CrowdRasterCeiling {
 public:
  explicit CrowdRasterCeiling(CrowdRenderer& renderer);
  void record(VkCommandBuffer cb, std::uint32_t slot);

 private:
  CrowdRenderer& renderer_;
  gpu::UniquePipeline passThrough_;  // vertex-shader skinning only
};

}  // namespace vantage::render
