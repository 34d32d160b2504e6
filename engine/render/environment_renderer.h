// Static scenery and the sky: the stands and pitch of a crowd scene, baked once into world-space
// vertices (the rest pose) and lit by the sun with the crowd's shadows, then a sky gradient drawn
// behind everything. Per frame in flight: the frame constants.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

#include "asset/character.h"
#include "gpu/pipeline.h"
#include "gpu/resources.h"
#include "vantage/gpu_types.h"

namespace vantage::render {

class EnvironmentRenderer {
 public:
  // `scenery` may be null (sky only). `shadowMaps`: one per frame in flight, sampled in
  // DEPTH_STENCIL_READ_ONLY_OPTIMAL through `shadowSampler` (a depth-comparison sampler).
  EnvironmentRenderer(gpu::Context& ctx, const Character* scenery, VkFormat colorFormat,
                      VkFormat depthFormat, std::span<const VkImageView> shadowMaps,
                      VkSampler shadowSampler);
  ~EnvironmentRenderer();
  EnvironmentRenderer(const EnvironmentRenderer&) = delete;
  EnvironmentRenderer& operator=(const EnvironmentRenderer&) = delete;

  // The scenery's world-space box (empty: min > max).
  glm::vec3 boundsMin() const { return boundsMin_; }
  glm::vec3 boundsMax() const { return boundsMax_; }
  std::uint32_t triangleCount() const { return indexCount_ / 3; }

  void update(std::uint32_t slot, const gpu::EnvironmentFrameGpu& frame);
  // Inside dynamic rendering: the scenery, then the sky where nothing was drawn (after the
  // crowd, so the depth test rejects what the crowd already covers).
  void recordDraw(VkCommandBuffer cb, std::uint32_t slot);

 private:
  gpu::Context& ctx_;
  std::uint32_t indexCount_ = 0;
  glm::vec3 boundsMin_{INFINITY}, boundsMax_{-INFINITY};
  gpu::Buffer vertices_, indices_;
  std::vector<gpu::Buffer> frames_;
  gpu::PipelineSet scenery_;
  VkPipeline sky_ = VK_NULL_HANDLE;  // scenery_'s layout
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  std::vector<VkDescriptorSet> sets_;
};

}  // namespace vantage::render
