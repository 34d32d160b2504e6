// Camera paths P(v, d, t): keyframes of look-at point, view direction, distance and sampling
// time over the animation's runtime t. Look-at, distance and sampling time follow cubic Hermite
// splines with Catmull-Rom tangents (C1); the direction turns on the unit sphere between
// consecutive keys (slerp) with smoothstep timing, which is C1 too (zero angular velocity at the
// keys) and defined even between opposite key views. throughKeyViews() joins a view space's key
// viewpoints in sampling order (the paper's Fig. 3).
#pragma once

#include <vector>

#include "core/result.h"
#include "viewspace/stencil.h"
#include "viewspace/view_space.h"

namespace vantage {

struct CameraKey {
  float time = 0.0f;     // runtime t of this keyframe (seconds), strictly increasing
  ViewCamera camera;     // look-at, unit direction, distance, sampling time
};

class CameraPath {
 public:
  // Errors (one line, naming the keyframe): fewer than 2 keys, non-increasing times, non-finite
  // values, zero directions, negative distances.
  static Result<CameraPath> create(std::vector<CameraKey> keys);

  // A path through every key view in sampling order, one key per `secondsPerKey`, each at its
  // first station's distance (or `distance` when > 0), the sampling time following the keys'.
  static CameraPath throughKeyViews(const ViewSpace& viewSpace, float secondsPerKey = 1.0f,
                                    float distance = 0.0f);

  float startTime() const { return keys_.front().time; }
  float endTime() const { return keys_.back().time; }
  const std::vector<CameraKey>& keys() const { return keys_; }

  // The camera at runtime t (clamped to the path's range).
  ViewCamera evaluate(float t) const;

  // The direction's turn from key i to key i + 1: unit axis and angle (radians). Precomputed so
  // that GPU evaluation needs no inverse trigonometry.
  struct Turn {
    glm::vec3 axis;
    float angle;
  };
  const std::vector<Turn>& turns() const { return turns_; }

 private:
  std::vector<CameraKey> keys_;
  std::vector<Turn> turns_;  // keys_.size() - 1
};

}  // namespace vantage
