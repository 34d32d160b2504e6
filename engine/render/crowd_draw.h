// The crowd's draws: the mesh records (vertex-shader skinning, or compute skinning's output) and
// the far level's impostors (quads, point sprites, wide-line sprites), each a pipeline over its
// descriptor set as the shaders declare it (reflected: vantage_sets/crowd_draw*.h,
// crowd_impostor.h), with a set per frame in flight reading that frame's constants; and the same
// records into the sun's shadow map, through sets reading the frame seen from the light.
#pragma once

#include <cstdint>
#include <vector>

#include "gpu/descriptors.h"
#include "gpu/handle.h"
#include "gpu/pipeline.h"
#include "render/crowd_options.h"
#include "render/crowd_resources.h"

namespace vantage::render {

class CrowdDraw {
 public:
  CrowdDraw(gpu::Context& ctx, const CrowdResources& r, const CrowdRenderOptions& options,
            VkFormat colorFormat, VkFormat depthFormat, std::uint32_t framesInFlight);

  // Into the colour pass (dynamic rendering with the formats given at construction); `mesh`:
  // another pipeline of meshLayout() for the meshes (the raster ceiling's).
  void record(VkCommandBuffer cb, std::uint32_t slot, CrowdParts parts, VkPipeline mesh = VK_NULL_HANDLE) const;
  // Into the shadow map (depth-only dynamic rendering with kDepthFormat): the casters.
  void recordShadow(VkCommandBuffer cb, std::uint32_t slot, CrowdParts parts) const;

  // For the benchmarks' baselines (render/crowd_instruments.h), which draw with other pipelines
  // or sets of the meshes' layout: that layout, the colour pass's mesh pipeline, and one like it
  // but for the vertex shader's skinning (false: the raster ceiling's pass-through; vertex-shader
  // skinning only).
  const gpu::PipelineLayout& meshLayout() const { return meshLayout_; }
  VkPipeline meshPipeline() const { return mesh_.get(); }
  gpu::UniquePipeline createMeshPipeline(bool skinned) const;

 private:
  struct Sets {
    VkDescriptorSet mesh, impostor;
    VkDescriptorSet shadowMesh, shadowImpostor;  // reading the frame seen from the light
  };
  struct Pipelines {
    VkPipeline mesh, impostor, points, lines;
    const gpu::PipelineLayout* meshLayout;
  };
  void recordRecords(VkCommandBuffer cb, const Pipelines& p, VkDescriptorSet meshSet,
                     VkDescriptorSet impostorSet, CrowdParts parts, bool shadowPass) const;
  void writeSets(VkDevice dev, const gpu::Buffer& frame, VkImageView shadowMap, Sets& s,
                 VkDescriptorSet Sets::*mesh, VkDescriptorSet Sets::*impostor) const;

  gpu::Context& ctx_;
  const CrowdResources& r_;
  VkSampler shadowSampler_;
  VkFormat colorFormat_, depthFormat_;
  bool computeSkinning_, shadows_;
  // The meshes' layout: vertex-shader skinning's (crowd.vert) or compute skinning's
  // (crowd_skinned.vert), with the shadow map at its binding when there are shadow maps.
  gpu::PipelineLayout meshLayout_, impostorLayout_;
  gpu::UniquePipeline mesh_, impostor_, impostorPoints_, impostorLines_;
  // Depth-only, into the shadow map (with shadow maps).
  gpu::UniquePipeline shadowMesh_, shadowImpostor_, shadowImpostorPoints_;
  gpu::DescriptorPool pool_;
  std::vector<Sets> sets_;  // per frame in flight
};

}  // namespace vantage::render
