// Camera paths P(v, d, t): keyframes of look-at point, view direction, distance and sampling
// time over the animation's runtime t, interpolated by cubic Hermite splines with Catmull-Rom
// tangents (C1: position and velocity continuous); the direction is interpolated as a vector and
// renormalised. throughKeyViews() joins a view space's key viewpoints in sampling order (the
// paper's Fig. 3).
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

 private:
  std::vector<CameraKey> keys_;
};

}  // namespace vantage
