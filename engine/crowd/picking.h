// Picking a character under the cursor: the ray against every character's conservative bound,
// then, nearest first, against the CPU-posed geometry of those it enters (Embree), so a click
// between two spectators picks the one actually hit.
#pragma once

#include <cstdint>
#include <optional>

#include <glm/glm.hpp>

#include "crowd/crowd.h"

namespace vantage {

struct PickResult {
  std::uint32_t instance;
  float distance;  // along the ray (world units)
};

// The first character the ray (origin, unit direction) hits, posed as `camera` makes it (the
// CPU reference: mapping, stencil, blend, skinning at LOD 0). Nothing hit: nullopt.
std::optional<PickResult> pickCharacter(const Crowd& crowd, const GlobalCamera& camera,
                                        const glm::vec3& origin, const glm::vec3& direction);

// The world ray through a pixel (x right, y down, in [0, width) x [0, height)).
void pixelRay(const GlobalCamera& camera, float x, float y, float width, float height,
              glm::vec3* origin, glm::vec3* direction);

}  // namespace vantage
