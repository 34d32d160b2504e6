// Small math helpers shared by modules that must not depend on each other.
#pragma once

#include <cmath>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace vantage {

// glm::lookAtRH that stays finite when the view is parallel to `up` (top-down cameras).
inline glm::mat4 lookAtSafe(const glm::vec3& eye, const glm::vec3& target, const glm::vec3& up) {
  const glm::vec3 forward = glm::normalize(target - eye);
  const glm::vec3 safeUp = std::abs(glm::dot(forward, glm::normalize(up))) > 0.999f
                               ? glm::vec3(0.0f, 0.0f, forward.y > 0.0f ? 1.0f : -1.0f)
                               : up;
  return glm::lookAtRH(eye, target, safeUp);
}

// Vulkan's perspective: right-handed, depth 0..1, y flipped for the framebuffer.
inline glm::mat4 perspectiveVulkan(float fovYRadians, float aspect, float nearPlane, float farPlane) {
  glm::mat4 p = glm::perspectiveRH_ZO(fovYRadians, aspect, nearPlane, farPlane);
  p[1][1] = -p[1][1];
  return p;
}

}  // namespace vantage
