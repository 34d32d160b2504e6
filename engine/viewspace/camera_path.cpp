#include "viewspace/camera_path.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace vantage {
namespace {

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// The Hermite-interpolated quantities of a keyframe, as one vector (the direction is slerped).
struct State {
  glm::vec3 lookAt;
  float distance, sampleTime;
};

State stateOf(const CameraKey& k) {
  return {k.camera.lookAt, k.camera.distance, k.camera.time};
}

State add(const State& a, const State& b, float s) {  // a + s b
  return {a.lookAt + s * b.lookAt, a.distance + s * b.distance, a.sampleTime + s * b.sampleTime};
}

State sub(const State& a, const State& b) { return add(a, b, -1.0f); }

State scale(const State& a, float s) {
  return {s * a.lookAt, s * a.distance, s * a.sampleTime};
}

// The turn from unit a to unit b. Exactly opposite vectors turn about a fixed perpendicular
// axis, so every turn is defined.
CameraPath::Turn turnBetween(const glm::vec3& a, const glm::vec3& b) {
  const float angle = std::acos(std::clamp(glm::dot(a, b), -1.0f, 1.0f));
  glm::vec3 axis = glm::cross(a, b);
  if (glm::length(axis) < 1e-6f)  // parallel or opposite: a deterministic perpendicular
    axis = glm::cross(a, std::abs(a.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0));
  return {glm::normalize(axis), angle};
}

// Unit a turned by fraction e of `turn` (slerp); the same expression runs in crowd_map.glsl.
glm::vec3 turnDirection(const glm::vec3& a, const CameraPath::Turn& turn, float e) {
  return glm::normalize(a * std::cos(e * turn.angle) + glm::cross(turn.axis, a) * std::sin(e * turn.angle));
}

}  // namespace

Result<CameraPath> CameraPath::create(std::vector<CameraKey> keys) {
  if (keys.size() < 2)
    return Error{"keys: a camera path needs at least 2 keyframes (has " +
                 std::to_string(keys.size()) + ")"};
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const std::string path = "keys[" + std::to_string(i) + "]";
    CameraKey& k = keys[i];
    if (!std::isfinite(k.time) || !finite(k.camera.lookAt) || !finite(k.camera.direction) ||
        !std::isfinite(k.camera.distance) || !std::isfinite(k.camera.time))
      return Error{path + ": non-finite value"};
    if (i > 0 && k.time <= keys[i - 1].time)
      return Error{path + ".time: keyframe times must be strictly increasing"};
    const float len = glm::length(k.camera.direction);
    if (len < 1e-6f) return Error{path + ".direction: zero-length direction"};
    k.camera.direction /= len;
    if (k.camera.distance < 0.0f) return Error{path + ".distance: must be >= 0"};
  }
  CameraPath p;
  for (std::size_t i = 0; i + 1 < keys.size(); ++i)
    p.turns_.push_back(turnBetween(keys[i].camera.direction, keys[i + 1].camera.direction));
  p.keys_ = std::move(keys);
  return p;
}

CameraPath CameraPath::throughKeyViews(const ViewSpace& vs, float secondsPerKey, float distance) {
  std::vector<CameraKey> keys;
  const auto& views = vs.keyViews();
  for (std::size_t i = 0; i < views.size(); ++i) {
    const KeyView& k = views[i];
    CameraKey key;
    key.time = static_cast<float>(i) * secondsPerKey;
    const float d = distance > 0.0f ? distance : vs.stations()[k.firstStation].distance;
    key.camera = {k.lookAt, k.direction, d, k.time};
    keys.push_back(key);
  }
  if (keys.size() == 1) {  // a single key view: a path that stays there
    keys.push_back(keys[0]);
    keys[1].time = secondsPerKey;
  }
  return std::move(create(std::move(keys))).value();
}

ViewCamera CameraPath::evaluate(float t) const {
  const std::size_t n = keys_.size();
  if (!(t > keys_.front().time)) return keys_.front().camera;
  if (t >= keys_.back().time) return keys_.back().camera;
  const auto it = std::upper_bound(keys_.begin(), keys_.end(), t,
                                   [](float v, const CameraKey& k) { return v < k.time; });
  const std::size_t i = static_cast<std::size_t>(it - keys_.begin()) - 1;  // keys_[i].time <= t
  // Catmull-Rom tangents for non-uniform spacing; one-sided at the ends.
  auto tangent = [&](std::size_t k) {
    const std::size_t lo = k > 0 ? k - 1 : k, hi = k + 1 < n ? k + 1 : k;
    return scale(sub(stateOf(keys_[hi]), stateOf(keys_[lo])),
                 1.0f / (keys_[hi].time - keys_[lo].time));
  };
  const float t0 = keys_[i].time, t1 = keys_[i + 1].time, h = t1 - t0;
  const float s = (t - t0) / h, s2 = s * s, s3 = s2 * s;
  const float h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2,
              h11 = s3 - s2;
  State r = scale(stateOf(keys_[i]), h00);
  r = add(r, tangent(i), h10 * h);
  r = add(r, stateOf(keys_[i + 1]), h01);
  r = add(r, tangent(i + 1), h11 * h);
  ViewCamera c;
  c.lookAt = r.lookAt;
  // The direction turns on the sphere from key to key (slerp) with smoothstep timing: C1 with
  // zero angular velocity at the keys, and never through a near-zero vector (opposite key views
  // are common: front then back).
  c.direction = turnDirection(keys_[i].camera.direction, turns_[i], h01);
  c.distance = std::max(r.distance, 0.0f);
  c.time = r.sampleTime;
  return c;
}

}  // namespace vantage
