// Placing a crowd on a stadium by ray casts (Embree): each seat candidate casts a ray straight
// down onto the stands; the hit is the seat. Works for the procedural stadium and for a user's
// own stadium mesh alike.
#pragma once

#include <vector>

#include "asset/character.h"
#include "core/result.h"
#include "crowd/stadium.h"

namespace vantage {

struct Seat {
  glm::vec3 position;  // on the stands' surface
  float yaw;           // facing the pitch
};

// Seats for the candidates whose ray hits the stadium's LOD-0 triangles (rest pose). Errors: the
// stadium has no triangles, or no ray hits it.
Result<std::vector<Seat>> placeOnStadium(const Character& stadium,
                                         const std::vector<SeatCandidate>& candidates);

}  // namespace vantage
