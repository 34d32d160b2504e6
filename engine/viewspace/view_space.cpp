#include "viewspace/view_space.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "core/text.h"
#include "viewspace/hull.h"

namespace vantage {
namespace {

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::string viewPath(std::size_t s, std::size_t v) {
  return "samples[" + std::to_string(s) + "].views[" + std::to_string(v) + "]";
}

// Limits that keep validation linear-ish and every product in the hierarchy finite.
constexpr std::size_t kMaxKeyViews = 4096;
constexpr std::size_t kMaxStations = 64;
constexpr float kMaxMagnitude = 1e6f;

Status checkPose(const Pose& pose, const std::string& path, std::uint32_t joints,
                 std::uint32_t morphs) {
  if (pose.locals.size() != joints)
    return Error{path + ": pose has " + std::to_string(pose.locals.size()) +
                 " joints, the skeleton has " + std::to_string(joints)};
  if (pose.morphWeights.size() != morphs)
    return Error{path + ": pose has " + std::to_string(pose.morphWeights.size()) +
                 " morph weights, the character has " + std::to_string(morphs)};
  for (std::size_t j = 0; j < pose.locals.size(); ++j) {
    const Transform& t = pose.locals[j];
    const glm::quat& q = t.rotation;
    if (!finite(t.translation) || !finite(t.scale) || !std::isfinite(q.x) || !std::isfinite(q.y) ||
        !std::isfinite(q.z) || !std::isfinite(q.w))
      return Error{path + ": joint " + std::to_string(j) + ": non-finite transform"};
    if (glm::length(glm::vec4(q.x, q.y, q.z, q.w)) < 1e-6f)
      return Error{path + ": joint " + std::to_string(j) + ": zero rotation quaternion"};
    for (int i = 0; i < 3; ++i)
      if (std::abs(t.translation[i]) > kMaxMagnitude || std::abs(t.scale[i]) > kMaxMagnitude)
        return Error{path + ": joint " + std::to_string(j) + ": translation or scale beyond 1e6"};
  }
  for (float w : pose.morphWeights)
    if (!std::isfinite(w)) return Error{path + ": non-finite morph weight"};
  return Ok{};
}

Status checkView(const KeyViewDesc& v, const std::string& path, std::size_t poseCount) {
  if (v.id.empty()) return Error{path + ".id: must not be empty"};
  if (!finite(v.lookAt)) return Error{path + ".lookAt: must be finite"};
  if (!finite(v.direction)) return Error{path + ".direction: must be finite"};
  if (glm::length(v.direction) < 1e-6f) return Error{path + ".direction: zero-length direction"};
  if (v.stations.empty()) return Error{path + ".stations: needs at least one station"};
  if (v.stations.size() > kMaxStations)
    return Error{path + ".stations: more than " + std::to_string(kMaxStations) + " stations"};
  for (int i = 0; i < 3; ++i)
    if (std::abs(v.lookAt[i]) > kMaxMagnitude) return Error{path + ".lookAt: beyond 1e6"};
  for (std::size_t l = 0; l < v.stations.size(); ++l) {
    const StationDesc& st = v.stations[l];
    const std::string sp = path + ".stations[" + std::to_string(l) + "]";
    if (!std::isfinite(st.distance)) return Error{sp + ".distance: must be finite"};
    if (st.distance <= 0.0f) return Error{sp + ".distance: must be > 0"};
    if (l > 0 && st.distance <= v.stations[l - 1].distance)
      return Error{sp + ".distance: stations must be sorted by strictly increasing distance"};
    if (!std::isfinite(st.focalLength) || st.focalLength < 0.0f)
      return Error{sp + ".focalLength: must be >= 0"};
    if (st.pose >= poseCount) return Error{sp + ".pose: no such pose"};
  }
  return Ok{};
}

// Rademacher's special case: one sample, one look-at point, directions surrounding it.
void buildHull(ViewSpace& vs, std::vector<HullTriangle>& hull, std::string& reason) {
  const std::vector<KeyView>& views = vs.keyViews();
  if (vs.sampleCount() != 1) {
    reason = "barycentric weighting needs a single view sphere (the view space has " +
             std::to_string(vs.sampleCount()) + " samples)";
    return;
  }
  for (const KeyView& k : views)
    if (glm::length(k.lookAt - views[0].lookAt) > 1e-5f) {
      reason = "barycentric weighting needs one common look-at point (key view " + quoteText(k.id) +
               " looks elsewhere)";
      return;
    }
  // Camera sides of the key views on the unit sphere around the look-at point.
  std::vector<glm::dvec3> points;
  for (const KeyView& k : views) points.push_back(-glm::dvec3(k.direction));
  auto triangles = convexHullOfUnitVectors(points);
  if (!triangles) {
    reason = triangles.error().message;
    return;
  }
  hull = std::move(triangles).value();
}

}  // namespace

Result<ViewSpace> buildViewSpace(ViewSpaceDesc desc) {
  if (!std::isfinite(desc.timeScale) || desc.timeScale < 0.0f)
    return Error{"timeScale: must be a finite number >= 0"};
  if (desc.samples.empty()) return Error{"samples: needs at least one sample"};
  if (desc.poseNames.size() != desc.poses.size()) desc.poseNames.resize(desc.poses.size());
  for (std::size_t p = 0; p < desc.poses.size(); ++p) {
    const std::string name = desc.poseNames[p].empty() ? std::to_string(p) : desc.poseNames[p];
    if (auto st = checkPose(desc.poses[p], "poses." + name, desc.jointCount,
                            desc.morphWeightCount);
        !st)
      return st.error();
  }

  std::size_t total = 0;
  for (const ViewSampleDesc& sample : desc.samples) total += sample.views.size();
  if (total > kMaxKeyViews)
    return Error{"samples: more than " + std::to_string(kMaxKeyViews) + " key views"};
  ViewSpace vs;
  std::size_t viewCount = 0;
  glm::vec3 lookAtSum(0.0f);
  for (std::size_t s = 0; s < desc.samples.size(); ++s) {
    const ViewSampleDesc& sample = desc.samples[s];
    const std::string sp = "samples[" + std::to_string(s) + "]";
    if (!std::isfinite(sample.time)) return Error{sp + ".time: must be finite"};
    if (s > 0 && sample.time <= desc.samples[s - 1].time)
      return Error{sp + ".time: samples must be ordered by strictly increasing sampling time"};
    if (sample.views.empty()) return Error{sp + ".views: needs at least one key view"};
    for (std::size_t v = 0; v < sample.views.size(); ++v) {
      const KeyViewDesc& kd = sample.views[v];
      const std::string path = viewPath(s, v);
      if (auto st = checkView(kd, path, desc.poses.size()); !st) return st.error();
      KeyView k;
      k.id = kd.id;
      k.lookAt = kd.lookAt;
      k.direction = glm::normalize(kd.direction);
      k.time = sample.time;
      k.sample = static_cast<std::uint32_t>(s);
      k.firstStation = static_cast<std::uint32_t>(vs.stations_.size());
      k.stationCount = static_cast<std::uint32_t>(kd.stations.size());
      for (const KeyView& other : vs.views_) {
        if (other.id == k.id) return Error{path + ".id: " + quoteText(k.id) + " is used twice"};
        if (other.time == k.time && glm::length(other.lookAt - k.lookAt) < 1e-6f &&
            glm::length(other.direction - k.direction) < 1e-6f)
          return Error{path + ": duplicate key view (same look-at, direction and time as " +
                       quoteText(other.id) + ")"};
      }
      for (const StationDesc& st : kd.stations)
        vs.stations_.push_back({st.distance, st.pose, st.focalLength});
      vs.views_.push_back(std::move(k));
      lookAtSum += kd.lookAt;
      ++viewCount;
    }
  }
  // One hemisphere per joint across all key poses (q and -q are the same rotation): blends then
  // never mix signs, whichever key is nearest.
  for (std::size_t j = 0; j < desc.jointCount; ++j)
    for (Pose& p : desc.poses)
      if (glm::dot(p.locals[j].rotation, desc.poses[0].locals[j].rotation) < 0.0f)
        p.locals[j].rotation = -p.locals[j].rotation;
  vs.poses_ = std::move(desc.poses);
  vs.poseNames_ = std::move(desc.poseNames);
  vs.sampleCount_ = static_cast<std::uint32_t>(desc.samples.size());
  vs.jointCount_ = desc.jointCount;
  vs.morphWeightCount_ = desc.morphWeightCount;
  vs.timeScale_ = desc.timeScale;
  vs.defaultLookAt_ = lookAtSum / static_cast<float>(viewCount);
  buildHull(vs, vs.hull_, vs.hullReason_);
  return vs;
}

}  // namespace vantage
