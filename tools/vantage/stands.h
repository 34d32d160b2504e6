// Drawing a scene's stadium with its crowd: the stands are a static Character, drawn by
// CharacterRenderer in the crowd's render pass with the global camera.
#pragma once

#include <memory>
#include <vector>

#include "crowd/crowd.h"
#include "render/character_renderer.h"
#include "render/target.h"

namespace vantage::cli {

class Stands {
 public:
  Stands(gpu::Context& ctx, const Character& stadium, std::uint32_t framesInFlight,
         VkFormat colorFormat = render::kOffscreenColorFormat)
      : renderer_(std::make_unique<render::CharacterRenderer>(ctx, stadium, colorFormat,
                                                              render::kDepthFormat, framesInFlight)),
        palette_(stadium.palette.size(), glm::mat4(1.0f)), skinned_(framesInFlight, false) {}

  // Outside rendering: constants for this frame; the static stands are skinned once per slot.
  void record(VkCommandBuffer cb, std::uint32_t slot, const GlobalCamera& camera, VkExtent2D extent) {
    render::Camera c;
    c.position = camera.position;
    c.target = camera.lookAt;
    c.fovYDegrees = camera.fovYDegrees;
    c.nearPlane = camera.nearPlane;
    c.farPlane = camera.farPlane;
    const float aspect = float(extent.width) / float(std::max(extent.height, 1u));
    renderer_->update(slot, palette_, {}, render::makeFrameUniforms(c, aspect, render::Lighting{}));
    if (!skinned_[slot]) renderer_->recordSkin(cb, slot);
    skinned_[slot] = true;
  }
  // Inside rendering.
  void draw(VkCommandBuffer cb, std::uint32_t slot) { renderer_->recordDraw(cb, slot, glm::mat4(1.0f)); }

 private:
  std::unique_ptr<render::CharacterRenderer> renderer_;
  std::vector<glm::mat4> palette_;
  std::vector<bool> skinned_;
};

}  // namespace vantage::cli
