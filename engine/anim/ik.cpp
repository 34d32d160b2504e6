#include "anim/ik.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "core/text.h"

namespace vantage {
namespace {

struct Chain {
  std::uint32_t root, mid, end;
};

glm::vec3 positionOf(const glm::mat4& m) { return glm::vec3(m[3]); }

glm::quat rotationOf(const glm::mat4& m) {
  // Remove scale before extracting the rotation (the hierarchy may scale).
  glm::mat3 r(m);
  for (int i = 0; i < 3; ++i) r[i] = glm::normalize(r[i]);
  return glm::normalize(glm::quat_cast(r));
}

float angleBetween(const glm::vec3& a, const glm::vec3& b) {
  return std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0f, 1.0f));
}

// Rotates joint j so that a model-space rotation `world` is applied to its subtree.
void rotateWorld(const std::vector<glm::mat4>& model, const Character& c, std::uint32_t j,
                 const glm::quat& world, Pose& pose) {
  const std::uint32_t parent = c.nodes[j].parent;
  const glm::quat parentWorld = parent == kNoIndex ? glm::quat(1, 0, 0, 0) : rotationOf(model[parent]);
  // local' = parentWorld^-1 * world * parentWorld * local
  pose.locals[j].rotation = glm::normalize(glm::inverse(parentWorld) * world * parentWorld *
                                           pose.locals[j].rotation);
}

}  // namespace

Status solveTwoBoneIk(const Character& c, const TwoBoneIkTarget& goal, Pose& pose) {
  if (pose.locals.size() != c.nodes.size()) return Error{"ik: pose does not fit the skeleton"};
  if (goal.end >= c.nodes.size()) return Error{"ik: no such joint"};
  const std::uint32_t mid = c.nodes[goal.end].parent;
  if (mid == kNoIndex || c.nodes[mid].parent == kNoIndex)
    return Error{"ik: joint " + quoteText(c.nodes[goal.end].name) + " needs a parent and a grandparent"};
  const Chain ch{c.nodes[mid].parent, mid, goal.end};
  std::vector<glm::mat4> model(c.nodes.size());

  // Step 1: a straight limb has no bend plane. Pre-bend the middle joint slightly toward the pole
  // (or the default direction) so the analytic step below has one.
  computeModelMatrices(c, pose, model);
  glm::vec3 a = positionOf(model[ch.root]), b = positionOf(model[ch.mid]),
            e = positionOf(model[ch.end]);
  const glm::vec3 limb = e - a;
  glm::vec3 bendNormal = glm::cross(limb, b - a);
  const bool straight = glm::length(bendNormal) < 1e-4f * glm::dot(limb, limb);
  const bool leg = e.y < a.y - 0.5f * glm::length(limb);  // points down: a leg
  // Where the middle joint should point: the pole, else (straight limbs) elbows back, knees
  // forward; a bent limb without a pole keeps its bend.
  std::optional<glm::vec3> pole = goal.pole;
  if (!pole && straight) pole = a + glm::vec3(0.0f, 0.0f, leg ? 1.0f : -1.0f);
  if (pole) {
    const glm::vec3 poleDir = *pole - a;
    const glm::vec3 axis = glm::cross(poleDir, limb);
    if (glm::length(axis) > 1e-8f) {
      // Rotating the lower bone about pole x limb swings the end away from the pole, so the
      // middle joint sticks out toward it.
      rotateWorld(model, c, ch.mid, glm::angleAxis(0.05f, glm::normalize(axis)), pose);
      computeModelMatrices(c, pose, model);
      a = positionOf(model[ch.root]);
      b = positionOf(model[ch.mid]);
      e = positionOf(model[ch.end]);
    }
  }

  // Step 2: analytic solve in the chain's plane (law of cosines), then swing toward the target.
  const float lab = glm::length(b - a), lbe = glm::length(e - b);
  if (lab < 1e-6f || lbe < 1e-6f) return Error{"ik: zero-length bone above " + quoteText(c.nodes[ch.end].name)};
  const float eps = 1e-4f * (lab + lbe);
  const float lo = std::abs(lab - lbe) + eps, hi = std::max(lo, lab + lbe - eps);
  const float lat = std::clamp(glm::length(goal.target - a), lo, hi);
  const float aeAb0 = angleBetween(e - a, b - a);
  const float baBe0 = angleBetween(a - b, e - b);
  const float aeAb1 = std::acos(std::clamp((lbe * lbe - lab * lab - lat * lat) / (-2 * lab * lat), -1.0f, 1.0f));
  const float baBe1 = std::acos(std::clamp((lat * lat - lab * lab - lbe * lbe) / (-2 * lab * lbe), -1.0f, 1.0f));
  glm::vec3 axis0 = glm::cross(e - a, b - a);
  if (glm::length(axis0) < 1e-12f) return Ok{};  // still degenerate: leave the pose
  axis0 = glm::normalize(axis0);
  // Opening the elbow/knee: both joints rotate about the plane normal.
  rotateWorld(model, c, ch.root, glm::angleAxis(aeAb1 - aeAb0, axis0), pose);
  computeModelMatrices(c, pose, model);
  rotateWorld(model, c, ch.mid, glm::angleAxis(baBe1 - baBe0, axis0), pose);
  computeModelMatrices(c, pose, model);
  // Swing the whole limb so the end points at the target.
  a = positionOf(model[ch.root]);
  e = positionOf(model[ch.end]);
  const glm::vec3 axis1 = glm::cross(e - a, goal.target - a);
  if (glm::length(axis1) > 1e-12f) {
    const float swing = angleBetween(e - a, goal.target - a);
    rotateWorld(model, c, ch.root, glm::angleAxis(swing, glm::normalize(axis1)), pose);
    computeModelMatrices(c, pose, model);
  }
  // Step 3: the swing turned the bend plane; twist the limb about root -> end so the middle
  // joint points toward the pole.
  if (pole) {
    a = positionOf(model[ch.root]);
    b = positionOf(model[ch.mid]);
    e = positionOf(model[ch.end]);
    const glm::vec3 axis = e - a;
    if (glm::length(axis) > 1e-8f) {
      const glm::vec3 n = glm::normalize(axis);
      const glm::vec3 bend = (b - a) - glm::dot(b - a, n) * n;
      const glm::vec3 want = (*pole - a) - glm::dot(*pole - a, n) * n;
      if (glm::length(bend) > 1e-8f && glm::length(want) > 1e-8f) {
        const float twist = std::atan2(glm::dot(glm::cross(bend, want), n), glm::dot(bend, want));
        rotateWorld(model, c, ch.root, glm::angleAxis(twist, n), pose);
      }
    }
  }
  return Ok{};
}

}  // namespace vantage
