// A perspective camera and Vulkan's clip conventions (y down, depth 0..1), plus framing of a
// bounding box for single-character renders.
#pragma once

#include <glm/glm.hpp>

namespace vantage::render {

struct Camera {
  glm::vec3 position{0.0f, 0.0f, 5.0f};
  glm::vec3 target{0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float fovYDegrees = 35.0f;
  float nearPlane = 0.05f;
  float farPlane = 100.0f;

  glm::mat4 view() const;
  // Right-handed, depth 0..1, y flipped for Vulkan's framebuffer.
  glm::mat4 projection(float aspect) const;
};

// A camera looking along `viewDirection` (from camera toward the box) that fits the box's
// bounding sphere in view with a small margin; near/far planes bracket the sphere.
Camera frameBox(const glm::vec3& boxMin, const glm::vec3& boxMax, float aspect,
                const glm::vec3& viewDirection = glm::vec3(-0.35f, -0.2f, -1.0f));

}  // namespace vantage::render
