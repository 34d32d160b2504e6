#include "core/camera.h"

#include "core/math.h"

namespace vantage {

glm::mat4 Camera::view() const { return lookAtSafe(position, lookAt, up); }

glm::mat4 Camera::projection(float aspect) const {
  return perspectiveVulkan(glm::radians(fovYDegrees), aspect, nearPlane, farPlane);
}

}  // namespace vantage
