#include "render/camera.h"

#include <algorithm>
#include <cmath>

namespace vantage::render {

Camera frameBox(const glm::vec3& boxMin, const glm::vec3& boxMax, float aspect,
                const glm::vec3& viewDirection) {
  const glm::vec3 center = 0.5f * (boxMin + boxMax);
  const float radius = std::max(0.5f * glm::length(boxMax - boxMin), 1e-4f);
  Camera cam;
  cam.fovYDegrees = 35.0f;
  const float halfY = glm::radians(cam.fovYDegrees) * 0.5f;
  const float halfX = std::atan(std::tan(halfY) * aspect);
  const float distance = 1.08f * radius / std::sin(std::min(halfX, halfY));
  cam.lookAt = center;
  cam.position = center - glm::normalize(viewDirection) * distance;
  cam.nearPlane = std::max(distance - 2.0f * radius, distance * 0.01f);
  cam.farPlane = distance + 2.0f * radius;
  return cam;
}

}  // namespace vantage::render
