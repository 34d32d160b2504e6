// A perspective camera in Vulkan's clip conventions (right-handed view, y down, depth 0..1): the
// crowd's global camera (crowd/crowd.h GlobalCamera adds its animation time) and every
// renderer's. Only the conventions live here, no Vulkan.
#pragma once

#include <glm/glm.hpp>

namespace vantage {

struct Camera {
  glm::vec3 position{0.0f, 2.0f, 10.0f};
  glm::vec3 lookAt{0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float fovYDegrees = 45.0f;
  float nearPlane = 0.1f;
  float farPlane = 500.0f;

  glm::mat4 view() const;
  // Right-handed, depth 0..1, y flipped for Vulkan's framebuffer.
  glm::mat4 projection(float aspect) const;
};

}  // namespace vantage
