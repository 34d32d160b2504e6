// The far level's poses along an archetype's wave path: blended poses sampled so densely that
// every pose the wave mapping can give lies within a stated bound of the sample chosen for it.
// The far level draws the sample's impostor (render/impostor_atlas.h), so a far character shows
// its own blended pose within that bound instead of the nearest key pose. The wave mapping
// gives every character of an archetype a local camera on the archetype's one path (its
// parameter s in [0, 1]), so the poses it can produce form one curve, and samples along that
// curve cover them all. CPU only (viewspace/evaluator.h, the reference the GPU is held to).
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "anim/pose.h"
#include "crowd/crowd.h"

namespace vantage {

// What pose a far character (an impostor) shows. kWavePoses: a wave-mapped character shows its
// own blended pose, within a stated bound (the wave poses below, an impostor row each:
// render/impostor_atlas.h); other mappings the nearest key pose. kKeyPose: every far character
// the nearest key pose. A scene's "render.farPose": "wave-poses" or "key-pose"; `vantage bench
// --far` reruns the comparison.
enum class FarPose { kWavePoses, kKeyPose };
const char* farPoseName(FarPose pose);  // "wave-poses", "key-pose"

// How far one pose is from another: per node, the angle between their local rotations
// (radians) and the distance between their local translations (metres, in the node's parent
// space); the largest of each over the skeleton.
struct PoseDistance {
  float radians = 0.0f, metres = 0.0f;
};
PoseDistance poseDistance(const Pose& a, const Pose& b);

struct FarPoseBound {
  float radians = 0.05f;  // every joint's rotation within this of the drawn pose's
  float metres = 0.02f;   // and its translation (the hips rise with the wave) within this
};

// The far level looks its pose up by the wave parameter s: entry j = round(s * (kFarPoseSteps -
// 1)) of the archetype's table (= VANTAGE_FAR_POSE_STEPS), so entry j serves s within half a step
// of j / (kFarPoseSteps - 1).
inline constexpr std::uint32_t kFarPoseSteps = 1024;
inline std::uint32_t farPoseStep(float s) {
  return std::uint32_t(std::clamp(s, 0.0f, 1.0f) * float(kFarPoseSteps - 1) + 0.5f);
}

struct WavePoseSamples {
  std::vector<Pose> poses;  // the sampled blended poses, in path order
  std::vector<std::uint32_t> forStep;  // per table entry (kFarPoseSteps): the pose drawn there
  // The largest distance measured between a pose on the path (checked at each entry and
  // halfway to its neighbours) and the sample drawn for it: within the bound asked for.
  PoseDistance worst;
};

// At most `maxSamples` poses (the atlas's rows); fewer when the bound allows. If the bound
// needs more, the samples are spread evenly by s and `worst` says what was met.
WavePoseSamples sampleWavePoses(const Archetype& archetype, const FarPoseBound& bound, std::uint32_t maxSamples);

}  // namespace vantage
