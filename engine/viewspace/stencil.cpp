#include "viewspace/stencil.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace vantage {
namespace {

// Below this metric distance the camera is at a key view: that key alone, weight 1 (keeps the
// Franke-Little weights finite and makes key poses come out exactly).
constexpr float kAtKey = 1e-6f;

struct Candidate {
  std::uint32_t view;
  float delta;
};

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

ViewCamera sanitize(const ViewSpace& vs, ViewCamera c) {
  const float len = finite(c.direction) ? glm::length(c.direction) : 0.0f;
  c.direction = len > 1e-12f ? c.direction / len : vs.keyViews()[0].direction;
  if (!finite(c.lookAt)) c.lookAt = vs.defaultLookAt();
  if (!std::isfinite(c.distance) || c.distance < 0.0f) c.distance = 0.0f;
  if (!std::isfinite(c.time)) c.time = 0.0f;
  return c;
}

// (L - L_k) - (u - v_k) rather than (L - u) - (L_k - v_k): look-at points far from the origin
// would otherwise cancel catastrophically in float.
float metric(const ViewSpace& vs, const KeyView& k, const ViewCamera& c) {
  const glm::vec3 d = (c.lookAt - k.lookAt) - (c.direction - k.direction);
  const float dt = vs.timeScale() * (c.time - k.time);
  return std::sqrt(glm::dot(d, d) + dt * dt);
}

// The n closest keys, ascending by delta (ties by index, so the result is deterministic).
std::uint32_t closest(const ViewSpace& vs, const ViewCamera& c, std::uint32_t n, Candidate* out) {
  std::uint32_t count = 0;
  const auto& views = vs.keyViews();
  for (std::uint32_t i = 0; i < views.size(); ++i) {
    const Candidate cand{i, metric(vs, views[i], c)};
    if (count == n && cand.delta >= out[n - 1].delta) continue;
    std::uint32_t pos = count < n ? count++ : n - 1;
    while (pos > 0 && out[pos - 1].delta > cand.delta) {
      out[pos] = out[pos - 1];
      --pos;
    }
    out[pos] = cand;
  }
  return count;
}

// Lower station and beta along key direction v for a camera at distance d along u (section 3.2):
// project onto v, bracket between stations, clamp outside their range.
void bracket(const ViewSpace& vs, const KeyView& k, const ViewCamera& c, StencilEntry& e) {
  const float projected = c.distance * glm::dot(c.direction, k.direction);
  const Station* st = &vs.stations()[k.firstStation];
  e.station = 0;
  e.beta = 0.0f;
  if (k.stationCount == 1 || projected <= st[0].distance) return;
  if (projected >= st[k.stationCount - 1].distance) {
    e.station = k.stationCount - 1;
    return;
  }
  std::uint32_t l = 0;
  while (l + 2 < k.stationCount && projected >= st[l + 1].distance) ++l;
  e.station = l;
  e.beta = (projected - st[l].distance) / (st[l + 1].distance - st[l].distance);
}

void weightsInverseDistance(const Candidate* cand, std::uint32_t count, std::uint32_t r,
                            bool continuous, BlendStencil& s) {
  s.count = std::min(count, r);
  for (std::uint32_t i = 0; i < s.count; ++i) {
    s.entries[i].view = cand[i].view;
    s.entries[i].delta = cand[i].delta;
  }
  if (cand[0].delta < kAtKey) {  // at a key view: exactly its pose
    s.count = 1;
    s.entries[0].weight = 1.0f;
    return;
  }
  // Franke-Little: R is the distance of the (r+1)-th key, so a key's weight is already zero when
  // it leaves the set. With no (r+1)-th key the set never changes and R = infinity (Shepard).
  const bool bounded = continuous && count > r;
  const float R = bounded ? cand[r].delta : std::numeric_limits<float>::infinity();
  float sum = 0.0f;
  for (std::uint32_t i = 0; i < s.count; ++i) {
    const float d = cand[i].delta;
    const float w = bounded ? std::max(R - d, 0.0f) / (R * d) : 1.0f / d;
    s.entries[i].weight = w * w;
    sum += w * w;
  }
  if (!(sum > 1e-30f)) {
    // All r+1 closest keys equidistant: every weight vanished. The defined answer is the
    // symmetric one, equal weights over the r selected (docs/VIEWSPACE.md discusses this
    // measure-zero set).
    for (std::uint32_t i = 0; i < s.count; ++i) s.entries[i].weight = 1.0f / float(s.count);
    return;
  }
  for (std::uint32_t i = 0; i < s.count; ++i) s.entries[i].weight /= sum;
}

// Ray from the look-at point toward the camera side (-u) against the hull; Moller-Trumbore in
// double precision. A hull that strictly contains the origin is always hit; at shared edges and
// vertices rounding is resolved by taking the triangle with the largest smallest coordinate.
void weightsBarycentric(const ViewSpace& vs, const ViewCamera& c, BlendStencil& s) {
  const glm::dvec3 dir = -glm::dvec3(c.direction);
  const auto& views = vs.keyViews();
  double best = -std::numeric_limits<double>::infinity();
  glm::dvec3 bestBary(1.0, 0.0, 0.0);
  HullTriangle bestTri = vs.hull()[0];
  for (const HullTriangle& t : vs.hull()) {
    const glm::dvec3 a = -glm::dvec3(views[t.a].direction);
    const glm::dvec3 e1 = -glm::dvec3(views[t.b].direction) - a;
    const glm::dvec3 e2 = -glm::dvec3(views[t.c].direction) - a;
    const glm::dvec3 p = glm::cross(dir, e2);
    const double det = glm::dot(e1, p);
    // det = -dir . (e1 x e2): negative for the faces the ray leaves through (their outward normal
    // faces along dir). The origin is inside, so those are the only candidates.
    if (det >= -1e-15) continue;
    const glm::dvec3 o = -a;     // ray origin (0) minus a
    const double b1 = glm::dot(o, p) / det;
    const glm::dvec3 q = glm::cross(o, e1);
    const double b2 = glm::dot(dir, q) / det;
    // Score = the smallest barycentric coordinate: >= 0 inside; the largest score wins, which
    // also resolves hits exactly on shared edges and vertices.
    const double score = std::min({1.0 - b1 - b2, b1, b2});
    if (score > best) {
      best = score;
      bestBary = {1.0 - b1 - b2, b1, b2};
      bestTri = t;
    }
  }
  const std::uint32_t ids[3] = {bestTri.a, bestTri.b, bestTri.c};
  double w[3];
  double sum = 0.0;
  for (int i = 0; i < 3; ++i) {
    w[i] = bestBary[i] < 1e-7 ? 0.0 : bestBary[i];  // snap: key views come out exactly
    sum += w[i];
  }
  s.count = 0;
  for (int i = 0; i < 3; ++i) {
    if (w[i] == 0.0) continue;
    StencilEntry& e = s.entries[s.count++];
    e.view = ids[i];
    e.weight = static_cast<float>(w[i] / sum);
    e.delta = metric(vs, views[ids[i]], c);
  }
}

}  // namespace

Result<ViewCamera> cameraLookingAt(const glm::vec3& position, const glm::vec3& lookAt,
                                   float time) {
  if (!finite(position) || !finite(lookAt) || !std::isfinite(time))
    return Error{"camera: position, look-at and time must be finite"};
  const glm::vec3 offset = lookAt - position;
  const float distance = glm::length(offset);
  if (!finite(offset) || !std::isfinite(distance))
    return Error{"camera: position and look-at are too far apart"};
  if (distance < 1e-6f * std::max(1.0f, glm::length(lookAt)))
    return Error{"camera: the camera is at its look-at point (no view direction)"};
  return ViewCamera{lookAt, offset / distance, distance, time};
}

Status checkStencilOptions(const ViewSpace& vs, const StencilOptions& options) {
  if (options.r < 1 || options.r > kMaxStencilKeys)
    return Error{"r must be in [1, " + std::to_string(kMaxStencilKeys) + "]"};
  // r = 1 is nearest-key selection: the pose jumps when the nearest key changes (documented).
  if (options.mode == WeightingMode::kBarycentric && !vs.isSingleViewSphere())
    return Error{vs.hullUnavailableReason()};
  return Ok{};
}

std::uint32_t nearestKeyPose(const ViewSpace& vs, const ViewCamera& camera) {
  const BlendStencil s = computeStencil(vs, camera, StencilOptions{1, WeightingMode::kContinuous});
  const StencilEntry& e = s.entries[0];
  const KeyView& k = vs.keyViews()[e.view];
  const std::uint32_t station = e.beta > 0.5f && e.station + 1 < k.stationCount ? e.station + 1 : e.station;
  return vs.stations()[k.firstStation + station].pose;
}

BlendStencil computeStencil(const ViewSpace& vs, const ViewCamera& camera,
                            const StencilOptions& options) {
  assert(options.r >= 1 && options.r <= kMaxStencilKeys);
  assert(options.mode != WeightingMode::kBarycentric || vs.isSingleViewSphere());
  const ViewCamera c = sanitize(vs, camera);
  BlendStencil s;
  if (options.mode == WeightingMode::kBarycentric) {
    weightsBarycentric(vs, c, s);
  } else {
    Candidate cand[kMaxStencilKeys + 1] = {};
    const std::uint32_t n = closest(vs, c, options.r + 1, cand);
    weightsInverseDistance(cand, n, options.r, options.mode == WeightingMode::kContinuous, s);
  }
  for (std::uint32_t i = 0; i < s.count; ++i) bracket(vs, vs.keyViews()[s.entries[i].view], c, s.entries[i]);
  return s;
}

}  // namespace vantage
