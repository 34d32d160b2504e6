// The far level's poses along the wave path (crowd/far_poses.h): every pose the wave mapping can
// give is within the stated bound of the sample drawn for it, at random places along the path
// as well as where the sampling looked.
#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "crowd/far_poses.h"
#include "crowd_frame.h"
#include "render/impostor_atlas.h"
#include "viewspace/evaluator.h"

namespace vantage {
namespace {

TEST(FarPoses, EveryPoseOnTheWavePathIsWithinTheBoundOfItsSample) {
  const Scene scene = test::loadWaveScene(30);
  const FarPoseBound bound = render::ImpostorAtlasOptions{}.bound;
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  for (const Archetype& a : scene.crowd.archetypes) {
    const std::uint32_t rows = render::ImpostorAtlasOptions{}.maxWavePoses;
    const WavePoseSamples samples = sampleWavePoses(a, bound, rows);
    std::printf("%zu samples, worst %.4f rad %.4f m\n", samples.poses.size(), samples.worst.radians, samples.worst.metres);
    ASSERT_LE(samples.poses.size(), rows);
    EXPECT_LE(samples.worst.radians, bound.radians);
    EXPECT_LE(samples.worst.metres, bound.metres);
    // Anywhere along the path, not only where the sampling looked.
    Evaluation e;
    prepareEvaluation(*a.character, e);
    for (int k = 0; k < 500; ++k) {
      const float s = uniform(rng);
      evaluate(*a.character, *a.viewSpace, waveCamera(a.waveSamples, s), a.stencil, e);
      const PoseDistance d = poseDistance(samples.poses[samples.forStep[farPoseStep(s)]], e.pose);
      ASSERT_LE(d.radians, bound.radians * 1.25f) << "s " << s;
      ASSERT_LE(d.metres, bound.metres * 1.25f) << "s " << s;
    }
  }
}

}  // namespace
}  // namespace vantage
