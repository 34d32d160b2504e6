// Two-bone inverse kinematics for limbs (upper arm - forearm - hand, thigh - shin - foot), used
// to author key poses as the paper poses its skeleton: by end-effector targets.
#pragma once

#include <cstdint>
#include <optional>

#include <glm/glm.hpp>

#include "anim/pose.h"
#include "asset/character.h"
#include "core/result.h"

namespace vantage {

struct TwoBoneIkTarget {
  std::uint32_t end = 0;  // the end joint (hand, foot); its parent and grandparent bend
  glm::vec3 target{0.0f};                // model-space position for the end joint
  std::optional<glm::vec3> pole;         // model-space point the middle joint bends toward
};

// Rewrites the local rotations of end's grandparent (root) and parent (mid) so that the end
// joint reaches the target, or points at it fully stretched when it is out of reach. With a
// straight limb the bend direction comes from `pole` (default: the current bend plane, else the
// character's -Z for arms and +Z for legs, i.e. elbows back and knees forward).
// Errors: the end joint has no parent or grandparent; the pose has the wrong size.
Status solveTwoBoneIk(const Character& character, const TwoBoneIkTarget& goal, Pose& pose);

}  // namespace vantage
