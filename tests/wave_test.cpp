// The Mexican wave, measured from the GPU's persisted per-character state (not by eye): at two
// camera times the crest (characters whose local camera is at the crest key view) stands in
// front of the global camera's look-at, at different places; characters that left the frustum
// kept their local camera.
#include <array>
#include <cmath>

#include <gtest/gtest.h>

#include "crowd/far_poses.h"
#include "crowd/reference.h"
#include "crowd_frame.h"
#include "gpu_fixture.h"
#include "io/scene_json.h"
#include "render/crowd_instruments.h"
#include "render/crowd_renderer.h"
#include "render/impostor_atlas.h"
#include "render/target.h"
#include "viewspace/evaluator.h"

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

namespace vantage {
namespace {

// What the far level drew over consecutive frames of the demo path, against the CPU reference's
// blended pose of each far character's local camera (viewspace/evaluator.h).
struct FarPoseTrack {
  std::uint32_t samples = 0;     // (far character, frame) pairs compared with the reference
  PoseDistance worstError;       // drawn pose against the reference, beyond the atlas's stated bound
  std::uint32_t steps = 0;       // (far character, consecutive frames) pairs
  std::uint32_t snaps = 0;       // of those, where the drawn pose moved more than the far level allows
  float worstSnap = 0.0f;        // radians beyond what it allows
};

FarPoseTrack trackFarPoses(gpu::Context& ctx, const Scene& scene, FarPose farPose) {
  const Crowd& crowd = scene.crowd;
  render::CrowdRenderOptions options;
  options.farPose = farPose;
  render::CrowdRenderer renderer(ctx, crowd, render::kOffscreenColorFormat, render::kDepthFormat, 1, options);
  const render::ImpostorAtlas& atlas = *renderer.impostorAtlas();
  render::OffscreenTarget target(ctx, {320, 180});
  render::CrowdFrameSettings settings;
  settings.lod = scene.lod;
  std::vector<Evaluation> evals(crowd.archetypes.size());
  for (std::size_t a = 0; a < evals.size(); ++a) prepareEvaluation(*crowd.archetypes[a].character, evals[a]);
  // Per instance: the pose drawn and the reference's, the frame before (far characters only).
  std::vector<const Pose*> drawnBefore(crowd.instances.size(), nullptr);
  std::vector<Pose> exactBefore(crowd.instances.size());
  FarPoseTrack track;
  for (const float start : {0.0f, 5.0f, 10.0f}) {  // three stretches of the path
    std::fill(drawnBefore.begin(), drawnBefore.end(), nullptr);
    for (int f = 0; f < 8; ++f) {
      const render::CrowdReadback rb =
          test::renderCrowdFrame(ctx, renderer, target, scene.camera(start + float(f) / 30.0f), settings);
      std::vector<const Pose*> drawnNow(crowd.instances.size(), nullptr);
      for (std::uint32_t slot = 0; slot < rb.counters.visible.x; ++slot) {
        if (rb.slots[slot].info.y % VANTAGE_MAX_LODS != render::kFarLod) continue;
        const std::uint32_t index = rb.stencils[slot].header.y;
        const Instance& in = crowd.instances[index];
        if (in.mapping != MappingKind::kWave) continue;
        const Archetype& arch = crowd.archetypes[in.archetype];
        const gpu::InstanceStateGpu& st = rb.states[index];
        const ViewCamera local{glm::vec3(st.lookAtTime), glm::vec3(st.directionDistance), st.directionDistance.w,
                               st.lookAtTime.w};
        evaluate(*arch.character, *arch.viewSpace, local, arch.stencil, evals[in.archetype]);
        const Pose& exact = evals[in.archetype].pose;
        const Pose* drawn = &atlas.poses[atlas.archetypes[in.archetype].rows.x + rb.stencils[slot].header.z];
        const PoseDistance stated = atlas.farPoseWorst[in.archetype];
        const PoseDistance error = poseDistance(*drawn, exact);
        ++track.samples;
        track.worstError.radians = std::max(track.worstError.radians, error.radians - 1.1f * stated.radians);
        track.worstError.metres = std::max(track.worstError.metres, error.metres - 1.1f * stated.metres);
        // No snapping: from one frame to the next the drawn pose moves no more than the pose it
        // stands for did, plus twice the far level's stated error (none stated: key poses only).
        if (drawnBefore[index]) {
          ++track.steps;
          const float moved = poseDistance(*drawnBefore[index], *drawn).radians;
          const float allowed = poseDistance(exactBefore[index], exact).radians + 2.2f * stated.radians + 1e-3f;
          if (moved > allowed) {
            ++track.snaps;
            track.worstSnap = std::max(track.worstSnap, moved - allowed);
          }
        }
        drawnNow[index] = drawn;
        exactBefore[index] = exact;
      }
      drawnBefore = drawnNow;
    }
  }
  return track;
}

// The far level shows each far character its own blended pose, within the atlas's stated
// bound, and never snaps from frame to frame; the nearest-key-pose far level does.
TEST_F(WaveScene, FarCharactersShowTheirOwnPoseAndNeverSnap) {
  const Scene scene = test::loadWaveScene(4000);
  const FarPoseTrack wave = trackFarPoses(*ctx_, scene, FarPose::kWavePoses);
  std::printf("wave poses: %u far samples, %u steps, %u snaps\n", wave.samples, wave.steps, wave.snaps);
  EXPECT_GE(wave.samples, 200u);
  EXPECT_GE(wave.steps, 200u);
  EXPECT_LE(wave.worstError.radians, 1e-3f);
  EXPECT_LE(wave.worstError.metres, 1e-4f);
  EXPECT_EQ(wave.snaps, 0u) << "worst " << wave.worstSnap << " rad beyond the bound";
  const FarPoseTrack keys = trackFarPoses(*ctx_, scene, FarPose::kKeyPose);
  std::printf("key poses: %u far samples, %u steps, %u snaps (worst %.2f rad beyond)\n", keys.samples, keys.steps,
              keys.snaps, keys.worstSnap);
  EXPECT_GT(keys.snaps, 0u) << "the check cannot tell the key-pose far level's snapping";
}

}  // namespace
}  // namespace vantage

namespace vantage {
namespace {

// A far character drawn alone about 24 px tall covers what its full mesh covers at the same
// blended pose and size: intersection over union at least 0.75, for each archetype, seated,
// rising and at the crest (the wave parameter s at 0, 0.25 and 0.5: phase and the look-at set
// it), seen from the front and from a three-quarter view.
TEST_F(WaveScene, FarCharactersAt24PixelsHaveTheirMeshesSilhouette) {
  const Scene scene = test::loadWaveScene(30);
  const VkExtent2D extent{240, 240};
  render::OffscreenTarget target(*ctx_, extent);
  for (std::uint32_t a = 0; a < scene.crowd.archetypes.size(); ++a) {
    for (const float s : {0.0f, 0.25f, 0.5f}) {
      Crowd crowd;
      crowd.archetypes = {scene.crowd.archetypes[a]};
      crowd.waveCenter = {0.0f, 0.0f, -50.0f};  // the character and the look-at share an azimuth
      Instance in;
      in.mapping = MappingKind::kWave;
      in.waveWidth = 0.8f;
      in.phase = (0.5f - s) * in.waveWidth;  // s = 0.5 - phase / width
      crowd.instances = {in};
      render::CrowdRenderer renderer(*ctx_, crowd, render::kOffscreenColorFormat, render::kDepthFormat, 1);
      for (const float side : {0.0f, 0.7f}) {
        // 24 px for 1.8 m on 240 px with a 60 degree field of view: about 15.6 m away.
        const float distance = 1.8f * float(extent.height) / (2.0f * 24.0f * std::tan(glm::radians(30.0f)));
        GlobalCamera cam;
        cam.lookAt = {0.0f, 0.9f, 0.0f};
        cam.position = cam.lookAt + distance * glm::vec3(std::sin(side), 0.05f, std::cos(side));
        auto silhouette = [&](bool far) {
          render::CrowdFrameSettings settings;
          for (float& p : settings.lod.pixels) p = far ? 1e9f : 0.0f;
          std::vector<std::uint8_t> px;
          const auto rb = test::renderCrowdFrame(*ctx_, renderer, target, cam, settings, &px);
          EXPECT_EQ(rb.slots.at(0).info.y % VANTAGE_MAX_LODS, far ? render::kFarLod : 0u);
          std::vector<bool> on(px.size() / 4);
          for (std::size_t i = 0; i < on.size(); ++i) on[i] = !(px[4 * i] == 0 && px[4 * i + 1] == 0 && px[4 * i + 2] == 255);
          return on;
        };
        const auto far = silhouette(true), mesh = silhouette(false);
        std::size_t both = 0, either = 0, meshPixels = 0;
        for (std::size_t i = 0; i < far.size(); ++i) both += far[i] && mesh[i], either += far[i] || mesh[i], meshPixels += mesh[i];
        ASSERT_GT(meshPixels, 40u);
        const double iou = double(both) / double(either);
        EXPECT_GE(iou, 0.75) << "archetype " << a << ", s " << s << ", side " << side;
        std::printf("archetype %u s %.2f side %.1f: IoU %.3f (%zu mesh pixels)\n", a, s, side, iou, meshPixels);
      }
    }
  }
}

}  // namespace
}  // namespace vantage

namespace vantage {
namespace {

// The wave is there, measured from the poses: at four times along the demo path the visible
// characters, binned by screen x, rise (their hips above the seated pose's, over the standing
// crest's) to a band that peaks at 0.8 or more, while every bin more than two band widths from
// the peak stays at 0.15 or less. The poses are the CPU reference's for the local cameras the GPU
// mapped (held to the GPU's blended poses by the crowd tests).
TEST_F(WaveScene, TheCrestReadsAsANarrowBandOnScreen) {
  const Scene scene = test::loadWaveScene(10000);
  const Crowd& crowd = scene.crowd;
  render::CrowdRenderer renderer(*ctx_, crowd, render::kOffscreenColorFormat, render::kDepthFormat, 1);
  const VkExtent2D extent{320, 180};
  render::OffscreenTarget target(*ctx_, extent);
  render::CrowdFrameSettings settings;
  settings.lod = scene.lod;
  std::vector<Evaluation> evals(crowd.archetypes.size());
  std::vector<float> seatedHips(crowd.archetypes.size()), standingHips(crowd.archetypes.size());
  std::vector<std::uint32_t> hips(crowd.archetypes.size());
  for (std::size_t a = 0; a < crowd.archetypes.size(); ++a) {
    const Archetype& arch = crowd.archetypes[a];
    prepareEvaluation(*arch.character, evals[a]);
    hips[a] = arch.character->findNode("hips");
    ASSERT_NE(hips[a], kNoIndex);
    auto hipsAt = [&](float s) {
      evaluate(*arch.character, *arch.viewSpace, waveCamera(arch.waveSamples, s), arch.stencil, evals[a]);
      return evals[a].pose.locals[hips[a]].translation.y;
    };
    seatedHips[a] = hipsAt(0.0f);
    standingHips[a] = hipsAt(0.5f);
    ASSERT_GT(standingHips[a] - seatedHips[a], 0.1f);
  }
  constexpr int kBins = 32;
  for (const float t : {1.0f, 5.0f, 9.0f, 13.0f}) {
    const GlobalCamera cam = scene.camera(t);
    const render::CrowdReadback rb = test::renderCrowdFrame(*ctx_, renderer, target, cam, settings);
    const glm::mat4 viewProj = cam.projection(float(extent.width) / float(extent.height)) * cam.view();
    std::array<double, kBins> sum{};
    std::array<int, kBins> count{};
    for (std::uint32_t slot = 0; slot < rb.counters.visible.x; ++slot) {
      const std::uint32_t index = rb.slots[slot].info.x;
      const Instance& in = crowd.instances[index];
      const glm::vec4 clip = viewProj * glm::vec4(in.position, 1.0f);
      if (clip.w <= 0.0f || std::abs(clip.x / clip.w) >= 1.0f) continue;
      const int bin = std::min(kBins - 1, int((clip.x / clip.w * 0.5f + 0.5f) * kBins));
      const Archetype& arch = crowd.archetypes[in.archetype];
      const gpu::InstanceStateGpu& st = rb.states[index];
      const ViewCamera local{glm::vec3(st.lookAtTime), glm::vec3(st.directionDistance), st.directionDistance.w,
                             st.lookAtTime.w};
      evaluate(*arch.character, *arch.viewSpace, local, arch.stencil, evals[in.archetype]);
      const float y = evals[in.archetype].pose.locals[hips[in.archetype]].translation.y;
      sum[bin] += (y - seatedHips[in.archetype]) / (standingHips[in.archetype] - seatedHips[in.archetype]);
      ++count[bin];
    }
    std::array<double, kBins> rise{};
    int peak = 0;
    for (int b = 0; b < kBins; ++b) {
      rise[b] = count[b] ? sum[b] / count[b] : 0.0;
      if (rise[b] > rise[peak]) peak = b;
    }
    // The band: the bins around the peak at half its rise or more.
    int lo = peak, hi = peak;
    while (lo > 0 && rise[lo - 1] >= 0.5 * rise[peak]) --lo;
    while (hi + 1 < kBins && rise[hi + 1] >= 0.5 * rise[peak]) ++hi;
    const int width = hi - lo + 1;
    std::printf("t %.0f: peak %.2f at bin %d, band %d bins:", t, rise[peak], peak, width);
    for (int b = 0; b < kBins; ++b) std::printf(" %.2f", rise[b]);
    std::printf("\n");
    EXPECT_GE(rise[peak], 0.8) << "t " << t;
    EXPECT_LE(width, kBins / 3) << "t " << t << ": the band is not narrow";
    for (int b = 0; b < kBins; ++b) {
      if (count[b] > 0 && (b < lo - 2 * width || b > hi + 2 * width)) {
        EXPECT_LE(rise[b], 0.15) << "t " << t << ", bin " << b << " (" << count[b] << " characters)";
      }
    }
  }
}

}  // namespace
}  // namespace vantage
