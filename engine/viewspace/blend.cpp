#include "viewspace/blend.h"

#include <cassert>

namespace vantage {
namespace {

// Up to 2 poses per stencil entry (the two bracketing stations).
struct Term {
  const Pose* pose;
  float weight;
};

std::uint32_t gatherTerms(const ViewSpace& vs, const BlendStencil& s, Term* terms) {
  std::uint32_t n = 0;
  for (std::uint32_t i = 0; i < s.count; ++i) {
    const StencilEntry& e = s.entries[i];
    if (e.weight <= 0.0f) continue;
    const KeyView& k = vs.keyViews()[e.view];
    const Station* st = &vs.stations()[k.firstStation];
    if (e.beta < 1.0f) terms[n++] = {&vs.poses()[st[e.station].pose], e.weight * (1.0f - e.beta)};
    if (e.beta > 0.0f && e.station + 1 < k.stationCount)
      terms[n++] = {&vs.poses()[st[e.station + 1].pose], e.weight * e.beta};
  }
  return n;
}

}  // namespace

void blendJoints(const ViewSpace& vs, const BlendStencil& s, std::uint32_t first,
                 std::uint32_t count, Pose& out) {
  assert(out.locals.size() == vs.jointCount() && first + count <= vs.jointCount());
  Term terms[2 * kMaxStencilKeys];
  const std::uint32_t n = gatherTerms(vs, s, terms);
  if (n == 0) return;  // an empty stencil leaves the pose as it was
  if (n == 1) {        // a single key pose: copied, so it comes out exactly
    for (std::uint32_t j = first; j < first + count; ++j) out.locals[j] = terms[0].pose->locals[j];
    return;
  }
  for (std::uint32_t j = first; j < first + count; ++j) {
    const glm::quat q0 = terms[0].pose->locals[j].rotation;
    glm::vec4 q(0.0f);
    // Key poses are stored in one hemisphere per joint (buildViewSpace), so the sum is
    // continuous in the weights: no per-call sign flip that could change with the nearest key.
    glm::vec3 t(0.0f), sc(0.0f);
    for (std::uint32_t i = 0; i < n; ++i) {
      const Transform& x = terms[i].pose->locals[j];
      const float w = terms[i].weight;
      q += w * glm::vec4(x.rotation.x, x.rotation.y, x.rotation.z, x.rotation.w);
      t += w * x.translation;
      sc += w * x.scale;
    }
    const float len = glm::length(q);
    Transform& o = out.locals[j];
    o.rotation = len > 1e-12f ? glm::quat(q.w / len, q.x / len, q.y / len, q.z / len) : q0;
    o.translation = t;
    o.scale = sc;
  }
}

void blendPose(const ViewSpace& vs, const BlendStencil& s, Pose& out) {
  blendJoints(vs, s, 0, vs.jointCount(), out);
  assert(out.morphWeights.size() == vs.morphWeightCount());
  Term terms[2 * kMaxStencilKeys];
  const std::uint32_t n = gatherTerms(vs, s, terms);
  if (n == 0) return;
  for (std::size_t m = 0; m < out.morphWeights.size(); ++m) {
    float w = 0.0f;
    for (std::uint32_t i = 0; i < n; ++i) w += terms[i].weight * terms[i].pose->morphWeights[m];
    out.morphWeights[m] = n == 1 ? terms[0].pose->morphWeights[m] : w;
  }
}

}  // namespace vantage
