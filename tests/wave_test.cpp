// The Mexican wave, measured from the GPU's persisted per-character state (not by eye): at two
// camera times the crest (characters whose local camera is at the crest key view) stands in
// front of the global camera's look-at, at different places; characters that left the frustum
// kept their local camera.
#include <cmath>

#include <gtest/gtest.h>

#include "crowd/reference.h"
#include "crowd_frame.h"
#include "gpu_fixture.h"
#include "io/scene_json.h"
#include "render/crowd_instruments.h"
#include "render/crowd_renderer.h"
#include "render/target.h"

namespace vantage {
namespace {

class WaveScene : public test::GpuTest {};

float angleDiff(float a, float b) {
  return std::abs(std::remainder(a - b, 6.28318530718f));
}

TEST_F(WaveScene, CrestFollowsTheLookAtAndCulledCharactersKeepTheirCamera) {
  const Scene scene = test::loadWaveScene(3000);
  ASSERT_FALSE(scene.crowd.instances.empty());
  const Crowd& crowd = scene.crowd;
  render::CrowdRenderer renderer(*ctx_, crowd, render::kOffscreenColorFormat, render::kDepthFormat, 1);
  const VkExtent2D extent{160, 90};
  render::OffscreenTarget target(*ctx_, extent);
  auto frame = [&](float t) { return test::renderCrowdFrame(*ctx_, renderer, target, scene.camera(t)); };
  // Azimuth (around the wave centre) of the visible characters whose local camera is nearest
  // the crest key view.
  auto crestAzimuth = [&](const render::CrowdReadback& rb, std::size_t* count) {
    float sx = 0.0f, sz = 0.0f;
    *count = 0;
    for (std::size_t i = 0; i < crowd.instances.size(); ++i) {
      if (rb.states[i].info.y == VANTAGE_NONE) continue;
      const glm::vec3 dir(rb.states[i].directionDistance);
      const ViewSpace& vs = *crowd.archetypes[crowd.instances[i].archetype].viewSpace;
      const KeyView* nearest = &vs.keyViews()[0];
      for (const KeyView& k : vs.keyViews())
        if (glm::length(k.direction - dir) < glm::length(nearest->direction - dir)) nearest = &k;
      if (nearest->id != "crest") continue;
      const float a = waveAzimuth(crowd, crowd.instances[i].position);
      sx += std::sin(a), sz += std::cos(a);
      ++*count;
    }
    return std::atan2(sx, sz);
  };
  const float t0 = 0.0f, t1 = 4.0f;  // the camera turns a quarter round the bowl in between
  const auto a = frame(t0);
  std::size_t n0 = 0, n1 = 0;
  const float crest0 = crestAzimuth(a, &n0);
  const auto b = frame(t1);
  const float crest1 = crestAzimuth(b, &n1);
  ASSERT_GT(n0, 10u);
  ASSERT_GT(n1, 10u);
  const float look0 = waveAzimuth(crowd, scene.camera(t0).lookAt);
  const float look1 = waveAzimuth(crowd, scene.camera(t1).lookAt);
  const float width = crowd.instances[0].waveWidth;
  EXPECT_LT(angleDiff(crest0, look0), 0.25f * width) << "crest not in front of the look-at at t0";
  EXPECT_LT(angleDiff(crest1, look1), 0.25f * width) << "crest not in front of the look-at at t1";
  EXPECT_GT(angleDiff(crest0, crest1), 0.5f * width) << "the crest did not move";
  std::printf("crest azimuth %.2f -> %.2f rad (look-at %.2f -> %.2f), %zu / %zu characters at the crest\n",
              crest0, crest1, look0, look1, n0, n1);

  // Visible at t0, culled at t1: the persisted local camera is the one from t0.
  std::size_t kept = 0;
  for (std::size_t i = 0; i < crowd.instances.size(); ++i) {
    if (a.states[i].info.y == VANTAGE_NONE || b.states[i].info.y != VANTAGE_NONE) continue;
    EXPECT_EQ(b.states[i].directionDistance, a.states[i].directionDistance) << i;
    EXPECT_EQ(b.states[i].lookAtTime, a.states[i].lookAtTime) << i;
    ++kept;
  }
  EXPECT_GT(kept, 10u);
}

}  // namespace
}  // namespace vantage
