// Where a frame is drawn: an offscreen colour+depth target with readback (headless renders and
// tests), or a swapchain image. Both begin dynamic rendering the same way.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

#include "gpu/resources.h"

namespace vantage::render {

inline constexpr VkFormat kOffscreenColorFormat = VK_FORMAT_R8G8B8A8_SRGB;
inline constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

// Transitions `color` (from UNDEFINED: its old contents are discarded) and `depth` to attachment
// layouts, begins dynamic rendering with clears, and sets a full-extent viewport and scissor.
void beginRendering(VkCommandBuffer cb, VkImage color, VkImageView colorView, VkImage depth,
                    VkImageView depthView, VkExtent2D extent, const glm::vec4& clearColor);

class OffscreenTarget {
 public:
  OffscreenTarget(gpu::Context& ctx, VkExtent2D extent);

  VkExtent2D extent() const { return color_.extent(); }
  VkFormat colorFormat() const { return color_.format(); }

  void begin(VkCommandBuffer cb, const glm::vec4& clearColor);
  // Ends rendering and copies the colour image into the readback buffer.
  void endAndCopy(VkCommandBuffer cb);
  // Ends rendering without a copy (benchmarks: the frame is drawn, not read back).
  void end(VkCommandBuffer cb) { vkCmdEndRendering(cb); }
  // RGBA8 pixels, row 0 at the top. Valid after the command buffer from endAndCopy has retired.
  std::vector<std::uint8_t> pixels();

 private:
  gpu::Image color_;
  gpu::Image depth_;
  gpu::Buffer readback_;
};

}  // namespace vantage::render
