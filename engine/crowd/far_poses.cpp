#include "crowd/far_poses.h"

#include <algorithm>
#include <cmath>

#include "viewspace/evaluator.h"

namespace vantage {

const char* farPoseName(FarPose pose) { return pose == FarPose::kKeyPose ? "key-pose" : "wave-poses"; }

PoseDistance poseDistance(const Pose& a, const Pose& b) {
  PoseDistance d;
  for (std::size_t n = 0; n < a.locals.size() && n < b.locals.size(); ++n) {
    const float dot = std::min(1.0f, std::abs(glm::dot(a.locals[n].rotation, b.locals[n].rotation)));
    d.radians = std::max(d.radians, 2.0f * std::acos(dot));
    d.metres = std::max(d.metres, glm::length(a.locals[n].translation - b.locals[n].translation));
  }
  return d;
}

namespace {

bool within(const PoseDistance& d, const FarPoseBound& b) { return d.radians <= b.radians && d.metres <= b.metres; }

}  // namespace

WavePoseSamples sampleWavePoses(const Archetype& a, const FarPoseBound& bound, std::uint32_t maxSamples) {
  const Character& c = *a.character;
  // The blended pose at every table entry and halfway between: entry j is point 2j, and serves
  // points 2j - 1 to 2j + 1.
  const std::uint32_t points = 2 * (kFarPoseSteps - 1) + 1;
  std::vector<Pose> path(points);
  Evaluation e;
  prepareEvaluation(c, e);
  for (std::uint32_t p = 0; p < points; ++p) {
    evaluate(c, *a.viewSpace, waveCamera(a.waveSamples, float(p) / float(points - 1)), a.stencil, e);
    path[p] = e.pose;
  }
  auto first = [](std::uint32_t step) { return step == 0 ? 0u : 2 * step - 1; };
  auto last = [&](std::uint32_t step) { return std::min(2 * step + 1, points - 1); };
  auto serves = [&](const Pose& sample, std::uint32_t step) {
    for (std::uint32_t p = first(step); p <= last(step); ++p)
      if (!within(poseDistance(sample, path[p]), bound)) return false;
    return true;
  };
  WavePoseSamples out;
  out.forStep.assign(kFarPoseSteps, 0);
  // Greedy along the path: from the first entry not yet served, the farthest point still within
  // the bound of where it starts; the sample halfway there serves a run of entries around it.
  for (std::uint32_t step = 0; step < kFarPoseSteps && out.poses.size() <= maxSamples;) {
    const std::uint32_t start = first(step);
    std::uint32_t reach = start;
    while (reach + 1 < points && within(poseDistance(path[start], path[reach + 1]), bound)) ++reach;
    const Pose& sample = path[(start + reach) / 2];
    std::uint32_t end = step;
    while (end < kFarPoseSteps && serves(sample, end)) ++end;
    if (end == step) end = step + 1;  // not even its own entry (the path jumps): it alone
    out.poses.push_back(sample);
    for (std::uint32_t i = step; i < end; ++i) out.forStep[i] = std::uint32_t(out.poses.size() - 1);
    step = end;
  }
  if (out.poses.size() > maxSamples) {  // the bound needs more rows than allowed: even spacing
    out.poses.clear();
    for (std::uint32_t k = 0; k < maxSamples; ++k) {
      const std::uint32_t begin = k * kFarPoseSteps / maxSamples, end = (k + 1) * kFarPoseSteps / maxSamples;
      out.poses.push_back(path[begin + end - 1]);  // point 2 * midpoint
      for (std::uint32_t i = begin; i < end; ++i) out.forStep[i] = k;
    }
  }
  for (std::uint32_t i = 0; i < kFarPoseSteps; ++i)
    for (std::uint32_t p = first(i); p <= last(i); ++p) {
      const PoseDistance d = poseDistance(out.poses[out.forStep[i]], path[p]);
      out.worst.radians = std::max(out.worst.radians, d.radians);
      out.worst.metres = std::max(out.worst.metres, d.metres);
    }
  return out;
}

}  // namespace vantage
