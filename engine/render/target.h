// Where a frame is drawn: an offscreen colour+depth target with readback (headless renders and
// tests), or a swapchain image. Both begin dynamic rendering the same way.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

#include "gpu/resources.h"

namespace vantage::render {

// Colour targets hold sRGB-encoded 8-bit colour. Vantage's own are UNORM and its fragment shaders
// write encoded values (vantage/srgb.glsl): lavapipe's encode on store into an _SRGB target costs
// more than the shaders' (3-5 ms of a 10,000-character frame at 1280x720). Renderers accept any
// colour format and ask shadersEncodeSrgb(): _SRGB targets encode themselves, float (HDR) targets
// get linear colour.
inline constexpr VkFormat kOffscreenColorFormat = VK_FORMAT_R8G8B8A8_UNORM;
inline constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

// Whether fragment shaders encode sRGB themselves for this colour format (the UNORM display
// formats: 8-bit RGBA/BGRA and 10-bit).
bool shadersEncodeSrgb(VkFormat colorFormat);
// A linear colour as the target stores it: what clears write.
glm::vec4 targetColor(VkFormat colorFormat, const glm::vec4& linear);

// The fragment shaders' specialization constants: id 0 kEncodeSrgb (vantage/srgb.glsl, every
// colour pass), id 1 kTextured (mesh.frag), id 2 kShadowed (environment.frag), id 3 kRelief
// (environment.vert and .frag: the scenery's relief steps). info() points into the object.
struct FragmentConstants {
  VkBool32 encodeSrgb = VK_FALSE;
  VkBool32 textured = VK_TRUE;
  VkBool32 shadowed = VK_TRUE;
  VkBool32 relief = VK_FALSE;  // the scenery's relief steps (environment.vert/.frag, both stages)
  VkSpecializationMapEntry entries[4] = {{0, 0, sizeof(VkBool32)},
                                         {1, sizeof(VkBool32), sizeof(VkBool32)},
                                         {2, 2 * sizeof(VkBool32), sizeof(VkBool32)},
                                         {3, 3 * sizeof(VkBool32), sizeof(VkBool32)}};
  VkSpecializationInfo spec{4, entries, 4 * sizeof(VkBool32), &encodeSrgb};

  explicit FragmentConstants(VkFormat colorFormat, bool withTextures = true, bool withShadows = true,
                             bool withRelief = false);
  FragmentConstants(const FragmentConstants&) = delete;
  FragmentConstants& operator=(const FragmentConstants&) = delete;
  const VkSpecializationInfo* info() const { return &spec; }
};

// Transitions `color` (from UNDEFINED: its old contents are discarded) and `depth` to attachment
// layouts, begins dynamic rendering clearing the depth and, given `clearColor` (linear, stored as
// the format says), the colour, and sets a full-extent viewport and scissor. Without a clear
// colour the colour stays undefined: for draws that paint every pixel (SceneRenderer's sky),
// sparing lavapipe a clear it would finish, and wait for, before the first of them.
void beginRendering(VkCommandBuffer cb, VkImage color, VkImageView colorView, VkFormat colorFormat,
                    VkImage depth, VkImageView depthView, VkExtent2D extent,
                    const std::optional<glm::vec4>& clearColor);

class OffscreenTarget {
 public:
  OffscreenTarget(gpu::Context& ctx, VkExtent2D extent, VkFormat colorFormat = kOffscreenColorFormat);

  VkExtent2D extent() const { return color_.extent(); }
  VkFormat colorFormat() const { return color_.format(); }

  void begin(VkCommandBuffer cb, const std::optional<glm::vec4>& clearColor);  // as beginRendering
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
