// The crowd's compute passes, each a pipeline over its descriptor set as the shaders declare it
// (reflected: vantage_sets/crowd_*.h), written once per frame in flight with the passes' named
// inputs and outputs (crowd_compute.cpp lists them). Each method records one dispatch with its
// pipeline, set and push constants bound; the barriers between passes are the caller's
// (CrowdRenderer::recordCompute).
#pragma once

#include <cstdint>
#include <vector>

#include "gpu/descriptors.h"
#include "gpu/handle.h"
#include "render/crowd_resources.h"

namespace vantage::render {

class CrowdCompute {
 public:
  CrowdCompute(gpu::Context& ctx, const CrowdResources& r, bool computeSkinning,
               std::uint32_t framesInFlight);

  // One thread per instance: the frustum test, the visible list (crowd_cull.comp).
  void cull(VkCommandBuffer cb, std::uint32_t slot, const gpu::CrowdCullPush& push) const;
  // One thread per visible character, sized by culling: LOD, path mapping, draw lists, the far
  // level's pose and quad (crowd_map.comp).
  void map(VkCommandBuffer cb, std::uint32_t slot, const gpu::CrowdCullPush& push) const;
  // The far sprites classed by width, neighbours paired (crowd_pair.comp).
  void pair(VkCommandBuffer cb, std::uint32_t slot, const gpu::CrowdCullPush& push) const;
  // Non-empty records compacted, dispatches sized (crowd_finalize.comp).
  void finalize(VkCommandBuffer cb, std::uint32_t slot) const;
  // The sprites into their classes' entries (crowd_place.comp).
  void place(VkCommandBuffer cb, std::uint32_t slot, const gpu::CrowdCullPush& push) const;
  // Stencil, blend, hierarchy and palette for each character with a mesh (crowd_blend.comp).
  void blend(VkCommandBuffer cb, std::uint32_t slot) const;
  // Compute skinning ("skin once"): each mesh character's vertices (crowd_skin.comp).
  void skin(VkCommandBuffer cb, std::uint32_t slot) const;

 private:
  void bind(VkCommandBuffer cb, const gpu::PipelineLayout& layout, const gpu::UniquePipeline& pipeline,
            VkDescriptorSet set, const gpu::CrowdCullPush* push = nullptr) const;
  void dispatchIndirect(VkCommandBuffer cb, VkDeviceSize counterOffset) const;

  const CrowdResources& r_;
  gpu::PipelineLayout cullLayout_, finalizeLayout_, blendLayout_, skinLayout_;
  // Culling's set is also the map, pair and place passes' (they read and write what it holds).
  gpu::UniquePipeline cull_, map_, pair_, place_, finalize_, blend_, skin_;
  gpu::DescriptorPool pool_;
  struct Sets {
    VkDescriptorSet cull, finalize, blend, skin;
  };
  std::vector<Sets> sets_;  // per frame in flight (each reads its frame's constants)
};

}  // namespace vantage::render
