// Which static scenery triangles the crowd's shadow can reach: a conservative test from every
// character's bound (over every pose its view space can produce), so that the rest of the
// scenery is drawn without a shadow-map lookup (on lavapipe each per-pixel lookup over a pitch
// that no shadow reaches costs milliseconds). No Vulkan here: light space is a matrix.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "crowd/crowd.h"

namespace vantage {

// `lightViewProj`: world -> the sun's orthographic clip space (x, y in [-1, 1], depth z in
// [0, 1] growing away from the sun), as the shadow map uses it. Triangle t (corners
// positions[indices[3t + k]]) may be shadowed when some caster's bound, seen from the sun,
// overlaps the triangle grown by `margin` (clip-space units: the lookup's normal offset and
// filter footprint) and lies nearer the sun than the triangle's farthest point. Without casters
// no triangle is.
std::vector<bool> shadowReceivers(std::span<const glm::vec3> positions,
                                  std::span<const std::uint32_t> indices,
                                  std::span<const BoundingSphere> casters,
                                  const glm::mat4& lightViewProj, float margin);

}  // namespace vantage
