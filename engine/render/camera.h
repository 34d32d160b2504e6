// Framing a bounding box for single-character renders (the camera itself: core/camera.h).
#pragma once

#include <glm/glm.hpp>

#include "core/camera.h"

namespace vantage::render {

// A camera looking along `viewDirection` (from camera toward the box) that fits the box's
// bounding sphere in view with a small margin (35 degrees vertical field); near/far planes
// bracket the sphere.
Camera frameBox(const glm::vec3& boxMin, const glm::vec3& boxMax, float aspect,
                const glm::vec3& viewDirection = glm::vec3(-0.35f, -0.2f, -1.0f));

}  // namespace vantage::render
