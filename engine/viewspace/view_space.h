// The view space of the paper's section 3: samples ordered by sampling time; each sample holds
// key views; a key view has a look-at point, a unit view direction and one or more stations
// (distance, key pose) sorted by distance. Every configuration of the paper's list is a
// ViewSpace: 1a one view sphere; 1b spheres separated in space and time; 1c one place at several
// times; 2 several look-at points at one instant.
//
// Authoring form vs runtime form (as in ozz-animation): a ViewSpaceDesc is plain data as a file
// or a tool wrote it; buildViewSpace() validates it and produces the immutable ViewSpace that
// the per-frame evaluation reads. No Vulkan, no file formats here.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "anim/pose.h"
#include "core/result.h"

namespace vantage {

struct StationDesc {
  float distance = 1.0f;      // camera distance from the look-at point, > 0
  std::uint32_t pose = 0;     // index into ViewSpaceDesc::poses
  float focalLength = 0.0f;   // informative (mm); 0 = unspecified
};

struct KeyViewDesc {
  std::string id;             // unique within the view space; names the view in messages/output
  glm::vec3 lookAt{0.0f};
  glm::vec3 direction{0.0f, 0.0f, -1.0f};  // from the camera toward lookAt; normalised on build
  std::vector<StationDesc> stations;       // strictly increasing distances
};

struct ViewSampleDesc {
  float time = 0.0f;  // sampling time (seconds); samples strictly increasing
  std::vector<KeyViewDesc> views;
};

struct ViewSpaceDesc {
  std::vector<ViewSampleDesc> samples;
  std::vector<Pose> poses;             // key poses, all for the same skeleton
  std::vector<std::string> poseNames;  // parallel to poses (messages, output)
  std::uint32_t jointCount = 0;        // skeleton size every pose must have
  std::uint32_t morphWeightCount = 0;
  // Metric weight of sampling time against envelope distance (1/seconds): two key views at the
  // same place and direction but different times are this far apart per second. Matters for
  // configuration 1c; 0 ignores time.
  float timeScale = 1.0f;
};

struct Station {
  float distance;
  std::uint32_t pose;
  float focalLength;
};

struct KeyView {
  std::string id;
  glm::vec3 lookAt;
  glm::vec3 direction;     // unit
  float time;              // its sample's sampling time
  std::uint32_t sample;    // index of its sample
  std::uint32_t firstStation, stationCount;  // into ViewSpace::stations()
};

// A triangle of the convex hull of a single view sphere's key directions (Rademacher's
// view-dependent geometry), indices into keyViews(); counter-clockwise seen from outside.
struct HullTriangle {
  std::uint32_t a, b, c;
};

class ViewSpace {
 public:
  const std::vector<KeyView>& keyViews() const { return views_; }
  const std::vector<Station>& stations() const { return stations_; }
  const std::vector<Pose>& poses() const { return poses_; }
  const std::vector<std::string>& poseNames() const { return poseNames_; }
  std::uint32_t sampleCount() const { return sampleCount_; }
  float timeScale() const { return timeScale_; }
  std::uint32_t jointCount() const { return jointCount_; }
  std::uint32_t morphWeightCount() const { return morphWeightCount_; }

  // Rademacher's special case applies: one sample, one look-at point, at least 4 key views whose
  // directions surround the look-at point (their convex hull contains it).
  bool isSingleViewSphere() const { return !hull_.empty(); }
  const std::vector<HullTriangle>& hull() const { return hull_; }
  // Why barycentric weighting is unavailable ("" when it is available).
  const std::string& hullUnavailableReason() const { return hullReason_; }

  // Centroid of the key views' look-at points: the default look-at of a camera given only a
  // position.
  glm::vec3 defaultLookAt() const { return defaultLookAt_; }

 private:
  friend Result<ViewSpace> buildViewSpace(ViewSpaceDesc desc);
  std::vector<KeyView> views_;
  std::vector<Station> stations_;
  std::vector<Pose> poses_;
  std::vector<std::string> poseNames_;
  std::vector<HullTriangle> hull_;
  std::string hullReason_;
  glm::vec3 defaultLookAt_{0.0f};
  std::uint32_t sampleCount_ = 0;
  std::uint32_t jointCount_ = 0;
  std::uint32_t morphWeightCount_ = 0;
  float timeScale_ = 1.0f;
};

// Validates and builds. Errors name the offending element by its JSON path, e.g.
// "samples[2].views[0].stations[1].distance: must be > 0". Checks: at least one key view;
// finite numbers everywhere (poses included); non-zero directions; strictly increasing sample
// times and station distances; positive distances; unique view ids; no duplicate key views (same
// look-at, direction and time); pose indices in range and poses of the right skeleton size.
Result<ViewSpace> buildViewSpace(ViewSpaceDesc desc);

}  // namespace vantage
