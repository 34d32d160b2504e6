// The GPU crowd pipeline held to the CPU reference: stencils and skin palettes of 10,000 random
// characters under several global cameras, culling in all four screen quadrants and at the near
// and far planes, empty LOD buckets, conservative bounds, and a rendered frame; validation on
// (synchronization validation in one suite).
#include <cmath>
#include <cstring>
#include <map>
#include <random>

#include <gtest/gtest.h>

#include "crowd/far_poses.h"
#include "crowd/reference.h"
#include "gpu/commands.h"
#include "crowd_frame.h"
#include "gpu_fixture.h"
#include "io/viewspace_json.h"
#include "render/crowd_instruments.h"
#include "render/crowd_renderer.h"
#include "render/impostor_atlas.h"
#include "render/target.h"
#include "viewspace/evaluator.h"

namespace vantage {
namespace {

const std::string kViewSpaces = std::string(VANTAGE_DEMOS_DIR) + "/viewspaces";

Archetype archetypeFrom(const std::string& file) {
  auto loaded = loadViewSpace(kViewSpaces + "/" + file);
  EXPECT_TRUE(loaded.ok()) << (loaded.ok() ? "" : loaded.error().message);
  auto vs = std::make_shared<const ViewSpace>(std::move(loaded->viewSpace));
  auto a = makeArchetype(loaded->character, vs, loaded->stencil);
  EXPECT_TRUE(a.ok()) << (a.ok() ? "" : a.error().message);
  return std::move(a).value();
}

Crowd sampleArchetypes() {
  Crowd crowd;
  for (const char* f : {"sphere_1a.json", "same_place_1c.json", "two_lookats_2.json", "high_jump_1b.json"})
    crowd.archetypes.push_back(archetypeFrom(f));
  return crowd;
}

Crowd randomCrowd(std::uint32_t count, std::uint32_t seed) {
  Crowd crowd = sampleArchetypes();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> pos(-60.0f, 60.0f), unit(0.0f, 1.0f);
  for (std::uint32_t i = 0; i < count; ++i) {
    Instance in;
    in.archetype = i % crowd.archetypes.size();
    in.position = {pos(rng), 0.0f, pos(rng)};
    in.yaw = 6.283f * unit(rng);
    in.scale = 0.8f + 0.4f * unit(rng);
    in.mapping = (i / 4) % 2 ? MappingKind::kWave : MappingKind::kRigid;
    in.phase = 2.0f * unit(rng) - 1.0f;
    in.waveWidth = 0.5f + 1.5f * unit(rng);
    crowd.instances.push_back(in);
  }
  return crowd;
}

// A camera somewhere over the random crowd, looking near its middle, at a random time.
GlobalCamera randomCamera(std::mt19937& rng, float minHeight) {
  std::uniform_real_distribution<float> pos(-80.0f, 80.0f), h(minHeight, 30.0f), t(0.0f, 3.0f);
  GlobalCamera cam;
  cam.position = {pos(rng), h(rng), pos(rng)};
  cam.lookAt = {pos(rng) * 0.3f, 1.0f, pos(rng) * 0.3f};
  cam.time = t(rng);
  return cam;
}

class GpuCrowd : public test::GpuTest {
 protected:
  // Runs one frame (compute + draw into an offscreen target) and reads the results back.
  render::CrowdReadback frame(render::CrowdRenderer& r, const GlobalCamera& cam,
                                        const render::CrowdFrameSettings& settings,
                                        std::vector<std::uint8_t>* pixels = nullptr) {
    render::OffscreenTarget target(*ctx_, VkExtent2D{160, 120});
    return test::renderCrowdFrame(*ctx_, r, target, cam, settings, pixels);
  }
};

// Pixels that are not the pure-blue clear colour of frame().
std::size_t coveredPixels(const std::vector<std::uint8_t>& px) {
  std::size_t covered = 0;
  for (std::size_t i = 0; i < px.size(); i += 4) covered += !(px[i] == 0 && px[i + 1] == 0 && px[i + 2] == 255);
  return covered;
}

float relativeError(const glm::mat4& gpu, const glm::mat4& cpu) {
  float worst = 0.0f;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      worst = std::max(worst, std::abs(gpu[c][r] - cpu[c][r]) / std::max(1.0f, std::abs(cpu[c][r])));
  return worst;
}

TEST_F(GpuCrowd, MappingStencilsAndPalettesMatchCpuReferenceForTenThousandCharacters) {
  const Crowd crowd = randomCrowd(10000, 17);
  render::CrowdRenderOptions options;
  options.impostors = false;  // impostor characters need no palette; here every one is checked
  render::CrowdRenderer renderer(*ctx_, crowd, render::kOffscreenColorFormat, render::kDepthFormat, 1, options);
  render::CrowdFrameSettings settings;
  settings.cull = false;  // every character is evaluated
  std::mt19937 rng(5);
  for (int f = 0; f < 3; ++f) {
    const GlobalCamera cam = randomCamera(rng, 0.5f);
    const auto rb = frame(renderer, cam, settings);
    ASSERT_EQ(rb.counters.visible.x, crowd.instances.size());
    std::vector<bool> seen(crowd.instances.size(), false);
    float worstWeight = 0.0f, worstPalette = 0.0f, worstCamera = 0.0f;
    int stationMismatches = 0;
    for (std::uint32_t slot = 0; slot < rb.counters.visible.x; ++slot) {
      const gpu::StencilGpu& g = rb.stencils[slot];
      const std::uint32_t index = g.header.y;
      ASSERT_LT(index, crowd.instances.size());
      ASSERT_FALSE(seen[index]);
      seen[index] = true;
      const Instance& in = crowd.instances[index];
      const Archetype& a = crowd.archetypes[in.archetype];
      // Mapping is held to the CPU separately (below); the stencil and palette are compared for
      // the local camera the GPU used, because near-equidistant keys make weights sensitive to
      // the last bit of the camera.
      const ViewCamera cpuLocal = mapCamera(crowd, in, cam);
      const gpu::InstanceStateGpu& st = rb.states[index];
      const ViewCamera local{glm::vec3(st.lookAtTime), glm::vec3(st.directionDistance),
                             st.directionDistance.w, st.lookAtTime.w};
      worstCamera = std::max({worstCamera, glm::length(local.lookAt - cpuLocal.lookAt),
                              glm::length(local.direction - cpuLocal.direction),
                              std::abs(local.distance - cpuLocal.distance) / std::max(1.0f, cpuLocal.distance),
                              std::abs(local.time - cpuLocal.time)});
      Evaluation eval;
      prepareEvaluation(*a.character, eval);
      evaluate(*a.character, *a.viewSpace, local, a.stencil, eval);
      std::map<std::uint32_t, const StencilEntry*> cpu;
      for (std::uint32_t e = 0; e < eval.stencil.count; ++e) cpu[eval.stencil.entries[e].view] = &eval.stencil.entries[e];
      std::map<std::uint32_t, float> gpuWeights;
      for (std::uint32_t e = 0; e < g.header.x; ++e) {
        float w, beta;
        std::memcpy(&w, &g.entries[e].z, 4);
        std::memcpy(&beta, &g.entries[e].w, 4);
        gpuWeights[g.entries[e].x] = w;
        const auto it = cpu.find(g.entries[e].x);
        const float cw = it == cpu.end() ? 0.0f : it->second->weight;
        worstWeight = std::max(worstWeight, std::abs(w - cw));
        if (it != cpu.end() && cw > 1e-3f &&
            (it->second->station != g.entries[e].y || std::abs(it->second->beta - beta) > 1e-4f))
          ++stationMismatches;
      }
      for (const auto& [view, e] : cpu)
        if (!gpuWeights.count(view)) worstWeight = std::max(worstWeight, e->weight);
      for (std::size_t e = 0; e < eval.palette.size(); ++e)
        worstPalette = std::max(worstPalette, relativeError(rb.palettes[slot * renderer.paletteStride() + e], eval.palette[e]));
    }
    EXPECT_LE(worstCamera, 1e-5f) << "frame " << f;  // path mapping f_r
    EXPECT_LE(worstWeight, 1e-4f) << "frame " << f;
    EXPECT_LE(worstPalette, 1e-4f) << "frame " << f;
    EXPECT_EQ(stationMismatches, 0) << "frame " << f;
  }
}

// The viewer's override of r and the weighting mode: the GPU's stencils are the CPU's with those
// options (barycentric only for archetypes with a hull; the others keep their own mode).
TEST_F(GpuCrowd, StencilOverrideMatchesCpuWithThoseOptions) {
  const Crowd crowd = randomCrowd(400, 23);
  render::CrowdRenderOptions options;
  options.impostors = false;
  render::CrowdRenderer renderer(*ctx_, crowd, render::kOffscreenColorFormat, render::kDepthFormat, 1, options);
  GlobalCamera cam;
  cam.position = {20.0f, 12.0f, 35.0f};
  cam.time = 0.7f;
  for (const StencilOptions override : {StencilOptions{2, WeightingMode::kPlainInverseDistance},
                                        StencilOptions{3, WeightingMode::kBarycentric}}) {
    render::CrowdFrameSettings settings;
    settings.cull = false;
    settings.stencil = override;
    const auto rb = frame(renderer, cam, settings);
    ASSERT_EQ(rb.counters.visible.x, crowd.instances.size());
    float worst = 0.0f;
    std::uint32_t barycentric = 0;
    for (std::uint32_t slot = 0; slot < rb.counters.visible.x; ++slot) {
      const gpu::StencilGpu& g = rb.stencils[slot];
      const Archetype& a = crowd.archetypes[crowd.instances[g.header.y].archetype];
      StencilOptions o = a.stencil;
      o.r = override.r;
      if (override.mode != WeightingMode::kBarycentric || a.viewSpace->isSingleViewSphere()) o.mode = override.mode;
      barycentric += o.mode == WeightingMode::kBarycentric;
      const gpu::InstanceStateGpu& st = rb.states[g.header.y];
      const ViewCamera local{glm::vec3(st.lookAtTime), glm::vec3(st.directionDistance),
                             st.directionDistance.w, st.lookAtTime.w};
      const BlendStencil cpu = computeStencil(*a.viewSpace, local, o);
      ASSERT_EQ(g.header.x, cpu.count) << "slot " << slot;
      for (std::uint32_t e = 0; e < cpu.count; ++e) {
        float w;
        std::memcpy(&w, &g.entries[e].z, 4);
        float cw = 0.0f;
        for (std::uint32_t c = 0; c < cpu.count; ++c)
          if (cpu.entries[c].view == g.entries[e].x) cw = cpu.entries[c].weight;
        worst = std::max(worst, std::abs(w - cw));
      }
    }
    EXPECT_LE(worst, 1e-4f);
    if (override.mode == WeightingMode::kBarycentric) {
      EXPECT_GT(barycentric, 0u);  // some archetypes have a hull, some do not
      EXPECT_LT(barycentric, crowd.instances.size());
    }
  }
}

// One character per case, seen by a camera at the origin looking down -Z (60 degree fov).
struct CullCase {
  const char* name;
  glm::vec3 position;
  bool visible;
};

class GpuCulling : public GpuCrowd, public ::testing::WithParamInterface<CullCase> {};

TEST_P(GpuCulling, ConservativeAgainstTheFrustum) {
  Crowd crowd = sampleArchetypes();
  crowd.archetypes.resize(1);
  Instance in;
  in.position = GetParam().position;
  crowd.instances = {in};
  render::CrowdRenderer renderer(*ctx_, crowd, render::kOffscreenColorFormat, render::kDepthFormat, 1);
  GlobalCamera cam;
  cam.position = {0.0f, 0.0f, 0.0f};
  cam.lookAt = {0.0f, 0.0f, -1.0f};
  cam.fovYDegrees = 60.0f;
  cam.nearPlane = 0.5f;
  cam.farPlane = 100.0f;
  const auto rb = frame(renderer, cam, {});
  // The CPU reference agrees, and so does the expectation of the case.
  const BoundingSphere s = worldBound(crowd.archetypes[0], in);
  const bool cpu = sphereIntersectsFrustum(frustumFromViewProj(cam.projection(160.0f / 120.0f) * cam.view()), s.center, s.radius);
  EXPECT_EQ(cpu, GetParam().visible);
  EXPECT_EQ(rb.counters.visible.x, GetParam().visible ? 1u : 0u);
  EXPECT_EQ(rb.states[0].info.y != VANTAGE_NONE, GetParam().visible);
  // Empty buckets are dropped: one record (mesh, impostor quads, points or lines) when visible,
  // none otherwise.
  EXPECT_EQ(rb.counters.drawCount.x + rb.counters.drawCount.y + rb.counters.drawCount.z + rb.lineDraws.size(),
            GetParam().visible ? 1u : 0u);
}

// Bound radius of the humanoid archetype is ~2.5: "outside" cases clear the planes by more.
INSTANTIATE_TEST_SUITE_P(
    Cases, GpuCulling,
    ::testing::Values(CullCase{"TopLeft", {-8.0f, 6.0f, -20.0f}, true},
                      CullCase{"TopRight", {8.0f, 6.0f, -20.0f}, true},
                      CullCase{"BottomLeft", {-8.0f, -6.0f, -20.0f}, true},
                      CullCase{"BottomRight", {8.0f, -6.0f, -20.0f}, true},
                      CullCase{"OutsideLeft", {-30.0f, 0.0f, -20.0f}, false},
                      CullCase{"OutsideRight", {30.0f, 0.0f, -20.0f}, false},
                      CullCase{"OutsideTop", {0.0f, 25.0f, -20.0f}, false},
                      CullCase{"OutsideBottom", {0.0f, -25.0f, -20.0f}, false},
                      CullCase{"JustInsideFar", {0.0f, 0.0f, -99.0f}, true},
                      CullCase{"BeyondFar", {0.0f, 0.0f, -110.0f}, false},
                      CullCase{"StraddlingNear", {0.0f, -1.0f, 0.5f}, true},
                      CullCase{"BehindCamera", {0.0f, 0.0f, 10.0f}, false}),
    [](const auto& param) { return std::string(param.param.name); });

TEST_F(GpuCrowd, CulledCharactersKeepTheirLocalCamera) {
  Crowd crowd = sampleArchetypes();
  crowd.archetypes.resize(1);
  Instance a, b;
  a.position = {0.0f, 0.0f, -20.0f};  // visible in both frames
  b.position = {40.0f, 0.0f, -20.0f}; // visible only in the first
  crowd.instances = {a, b};
  render::CrowdRenderer renderer(*ctx_, crowd, render::kOffscreenColorFormat, render::kDepthFormat, 1);
  GlobalCamera cam;
  cam.position = {20.0f, 0.0f, 20.0f};
  cam.lookAt = {20.0f, 0.0f, -20.0f};
  cam.fovYDegrees = 90.0f;
  const auto first = frame(renderer, cam, {});
  ASSERT_EQ(first.counters.visible.x, 2u);
  cam.position = {-30.0f, 0.0f, 20.0f};
  cam.lookAt = {-30.0f, 0.0f, -20.0f};
  const auto second = frame(renderer, cam, {});
  EXPECT_EQ(second.counters.visible.x, 1u);
  EXPECT_EQ(second.states[1].info.y, VANTAGE_NONE);
  EXPECT_EQ(second.states[1].directionDistance, first.states[1].directionDistance);  // kept
  EXPECT_NE(second.states[0].directionDistance, first.states[0].directionDistance);  // followed
}

// An impostor quad spans the part of its tile that has any alpha: the bounding box of those
// texels (as fractions of the tile), a faint edge texel included; an empty tile covers nothing.
TEST(ImpostorAtlas, CoveredTileRectBoundsTheTexelsWithAnyAlpha) {
  constexpr std::uint32_t kTile = 8, kStride = 3 * kTile * 4;  // a tile inside a wider atlas row
  std::vector<std::uint8_t> pixels(kStride * kTile, 0);
  const std::uint8_t* tile = &pixels[kTile * 4];  // the middle tile of three
  EXPECT_EQ(render::coveredTileRect(tile, kStride, kTile), glm::vec4(0.5f));
  auto alphaAt = [&](std::uint32_t x, std::uint32_t y, std::uint8_t a) { pixels[y * kStride + (kTile + x) * 4 + 3] = a; };
  pixels[3] = 255;                        // the tile to the left: not this one's
  pixels[kStride - 1] = 255;              // the tile to the right
  alphaAt(2, 1, 255);
  alphaAt(5, 6, 1);                       // barely covered still counts
  pixels[(1 * kStride) + (kTile + 7) * 4] = 255;  // colour without alpha does not
  EXPECT_EQ(render::coveredTileRect(tile, kStride, kTile), glm::vec4(2.0f, 1.0f, 6.0f, 7.0f) / float(kTile));
  alphaAt(0, 7, 128);
  EXPECT_EQ(render::coveredTileRect(tile, kStride, kTile), glm::vec4(0.0f, 1.0f, 6.0f, 8.0f) / float(kTile));
}


// A smaller atlas level: each texel the mean of a 2x2 block, its colour weighted by alpha, so a
// transparent texel's colour never tints the character's edge; a block without alpha stays empty.
TEST(ImpostorAtlas, HalvingAveragesBlocksWeightingColourByAlpha) {
  // 4 x 2 texels: the left block half covered by red and blue, the right one empty but coloured.
  std::vector<std::uint8_t> rgba(4 * 2 * 4, 0);
  auto texel = [&](std::uint32_t x, std::uint32_t y, std::uint8_t r, std::uint8_t g, std::uint8_t b, std::uint8_t a) {
    std::uint8_t* t = &rgba[(y * 4 + x) * 4];
    t[0] = r, t[1] = g, t[2] = b, t[3] = a;
  };
  texel(0, 0, 255, 0, 0, 255);
  texel(1, 0, 0, 0, 255, 85);
  texel(0, 1, 0, 255, 0, 0);  // green without alpha: no colour in the mean
  texel(2, 0, 200, 200, 200, 0);
  const std::vector<std::uint8_t> half = render::halveRgba8(rgba, 4, 2);
  ASSERT_EQ(half.size(), 2u * 1u * 4u);
  // (255 * 255 + 0 * 85) / 340 = 191; blue 255 * 85 / 340 = 64; alpha (255 + 85) / 4 = 85.
  EXPECT_EQ(std::vector<int>(half.begin(), half.begin() + 4), (std::vector<int>{191, 0, 64, 85}));
  EXPECT_EQ(std::vector<int>(half.begin() + 4, half.end()), (std::vector<int>{0, 0, 0, 0}));
}
// Far characters: the pose the map pass chose for each impostor is, on the wave, within the
// atlas's bound of the CPU reference's blended pose for its local camera (the wave poses:
// render/impostor_atlas.h), elsewhere the CPU reference's nearest key pose (viewspace/stencil.h
// nearestKeyPose); its quad is that row's frame placed by the character's placement, with the
// frame's size on screen (what the shadow pass compares with Lighting::shadowPixels): the side
// of its square, projected, plus a spare pixel.
TEST_F(GpuCrowd, ImpostorsShowTheCpuReferencePoseInTheirPlacedFrame) {
  const Crowd crowd = randomCrowd(4000, 23);
  render::CrowdRenderer renderer(*ctx_, crowd, render::kOffscreenColorFormat, render::kDepthFormat, 1);
  ASSERT_NE(renderer.impostorAtlas(), nullptr);
  const render::ImpostorAtlas& atlas = *renderer.impostorAtlas();
  render::CrowdFrameSettings settings;
  settings.cull = false;  // every character evaluated; at 160x120 nearly all are impostors
  std::mt19937 rng(9);
  std::uint32_t impostors = 0, onTheWave = 0, poseMismatches = 0;
  float worstCenter = 0.0f, worstHeading = 0.0f, worstSize = 0.0f, worstPixels = 0.0f;
  PoseDistance worstWavePose;
  std::vector<Evaluation> evals(crowd.archetypes.size());
  for (std::size_t a = 0; a < evals.size(); ++a) prepareEvaluation(*crowd.archetypes[a].character, evals[a]);
  for (int f = 0; f < 3; ++f) {
    const GlobalCamera cam = randomCamera(rng, 2.0f);
    const auto rb = frame(renderer, cam, settings);
    ASSERT_EQ(rb.impostorQuads.size(), rb.stencils.size());
    for (std::uint32_t slot = 0; slot < rb.counters.visible.x; ++slot) {
      if (rb.slots[slot].info.y % VANTAGE_MAX_LODS != 2) continue;
      ++impostors;
      const std::uint32_t index = rb.stencils[slot].header.y;
      const Instance& in = crowd.instances[index];
      // The local camera the GPU mapped (held to the CPU mapping by the test above).
      const gpu::InstanceStateGpu& st = rb.states[index];
      const ViewCamera local{glm::vec3(st.lookAtTime), glm::vec3(st.directionDistance), st.directionDistance.w,
                             st.lookAtTime.w};
      const std::uint32_t pose = rb.stencils[slot].header.z;
      const std::uint32_t row = atlas.archetypes[in.archetype].rows.x + pose;
      const Archetype& arch = crowd.archetypes[in.archetype];
      if (in.mapping == MappingKind::kWave && atlas.archetypes[in.archetype].rows.w != 0) {
        ++onTheWave;
        evaluate(*arch.character, *arch.viewSpace, local, arch.stencil, evals[in.archetype]);
        // Within what the atlas states it met for the archetype (with this many archetypes the
        // rows left for wave poses are few), and the float difference of the GPU's path
        // parameter (an entry's neighbour).
        const PoseDistance d = poseDistance(atlas.poses[row], evals[in.archetype].pose);
        const PoseDistance stated = atlas.farPoseWorst[in.archetype];
        worstWavePose = {std::max(worstWavePose.radians, d.radians - 1.1f * stated.radians),
                         std::max(worstWavePose.metres, d.metres - 1.1f * stated.metres)};
      } else {
        poseMismatches += pose != nearestKeyPose(*arch.viewSpace, local);
      }
      const gpu::ImpostorQuadGpu& q = rb.impostorQuads[slot];
      EXPECT_EQ(q.tile.x, row);
      const gpu::ImpostorRowGpu& tile = atlas.rows[row];
      const glm::vec3 center = glm::vec3(placementMatrix(in) * glm::vec4(glm::vec3(tile.frame), 1.0f));
      worstCenter = std::max(worstCenter, glm::length(glm::vec3(q.center) - center));
      const float turn = std::remainder(q.center.w - in.yaw, 6.2831853f);
      worstHeading = std::max(worstHeading, std::abs(turn));
      worstSize = std::max({worstSize, std::abs(q.size.x - tile.frame.w * in.scale),
                            std::abs(q.size.y - tile.size.x * in.scale)});
      // The frame's square: its centre's and top edge's rows on the 160x120 screen.
      const glm::mat4 viewProj = cam.projection(160.0f / 120.0f) * cam.view();
      const float half = 0.5f * std::max(q.size.x, q.size.y);
      auto screenY = [&](float dy) {
        const glm::vec4 p = viewProj * glm::vec4(center + glm::vec3(0.0f, dy, 0.0f), 1.0f);
        return p.w > 0.0f ? 60.0f * p.y / p.w : NAN;
      };
      const float side = std::abs(screenY(half) - screenY(0.0f)) * 2.0f + 2.0f;
      if (std::isfinite(side)) worstPixels = std::max(worstPixels, std::abs(q.size.z - side) / side);
      else EXPECT_TRUE(std::isinf(q.size.z));
    }
  }
  EXPECT_GT(impostors, 6000u);
  EXPECT_GT(onTheWave, impostors / 4);
  EXPECT_LT(onTheWave, impostors);
  EXPECT_LE(poseMismatches, impostors / 1000) << poseMismatches << " of " << impostors;  // near-ties only
  EXPECT_LE(worstWavePose.radians, 1e-3f);
  EXPECT_LE(worstWavePose.metres, 1e-4f);
  EXPECT_LT(worstCenter, 1e-3f);
  EXPECT_LT(worstHeading, 1e-4f);
  EXPECT_LT(worstSize, 1e-5f);
  EXPECT_LT(worstPixels, 1e-4f);
}

// Far characters read the atlas level for their size (64, 32, 16 or 8 texels a tile), which
// must show the same character as the full mesh drawn in its place: its silhouette on screen
// (pixels other than the clear) overlaps the mesh's by most of their union at every size. A
// level's tiles misplaced in the image, or read at the wrong place, would show another tile's
// pose or side, or nothing.
TEST_F(GpuCrowd, ImpostorsAtEverySizeShowTheMeshesSilhouette) {
  Crowd crowd = sampleArchetypes();
  crowd.instances.resize(1);
  crowd.instances[0].mapping = MappingKind::kRigid;
  render::CrowdRenderer renderer(*ctx_, crowd, render::kOffscreenColorFormat, render::kDepthFormat, 1);
  render::OffscreenTarget target(*ctx_, VkExtent2D{320, 240});
  auto silhouette = [&](const GlobalCamera& cam, bool impostor, float* framePixels) {
    render::CrowdFrameSettings settings;
    for (float& p : settings.lod.pixels) p = impostor ? 1e9f : 0.0f;
    std::vector<std::uint8_t> px;
    const auto rb = test::renderCrowdFrame(*ctx_, renderer, target, cam, settings, &px);
    EXPECT_EQ(rb.slots.at(0).info.y % VANTAGE_MAX_LODS, impostor ? 2u : 0u);
    if (impostor) *framePixels = rb.impostorQuads.at(0).size.z;
    std::vector<bool> on(px.size() / 4);
    for (std::size_t i = 0; i < on.size(); ++i)
      on[i] = !(px[4 * i] == 0 && px[4 * i + 1] == 0 && px[4 * i + 2] == 255);
    return on;
  };
  for (const float distance : {4.0f, 9.0f, 18.0f, 36.0f, 72.0f}) {
    GlobalCamera cam;
    cam.lookAt = {0.0f, 0.9f, 0.0f};
    cam.position = {0.3f * distance, 1.2f, distance};
    float framePixels = 0.0f;
    const auto imp = silhouette(cam, true, &framePixels), mesh = silhouette(cam, false, nullptr);
    std::size_t both = 0, either = 0;
    for (std::size_t i = 0; i < imp.size(); ++i) both += imp[i] && mesh[i], either += imp[i] || mesh[i];
    ASSERT_GT(either, 0u);
    const double overlap = double(both) / double(either);
    EXPECT_GT(overlap, 0.5) << "distance " << distance << ", frame " << framePixels << " px";
  }
}

// Pass times come from the frames asked to be timed and only from them: an untimed frame
// reports none, not an earlier frame's (the bench times a sample of its frames).
TEST_F(GpuCrowd, PassTimesComeOnlyFromTimedFrames) {
  const Crowd crowd = randomCrowd(200, 3);
  render::CrowdRenderer renderer(*ctx_, crowd, render::kOffscreenColorFormat, render::kDepthFormat, 1);
  if (!ctx_->limits().timestampComputeAndGraphics) GTEST_SKIP() << "no timestamps on this device";
  GlobalCamera cam;
  cam.position = {0.0f, 3.0f, 12.0f};
  render::CrowdFrameSettings timed;
  timed.timePasses = true;
  render::CrowdRenderer::PassTimes t;
  frame(renderer, cam, {});
  EXPECT_FALSE(renderer.passTimes(0, &t));  // untimed: the default
  frame(renderer, cam, timed);
  ASSERT_TRUE(renderer.passTimes(0, &t));
  EXPECT_GE(std::min({t.cull, t.finalize, t.blend, t.draw}), 0.0);
  EXPECT_GT(t.cull + t.finalize + t.blend + t.draw, 0.0);
  frame(renderer, cam, {});
  EXPECT_FALSE(renderer.passTimes(0, &t));
}

// The viewer's LOD colouring: each level in its own colour (full mesh green, impostor red), chosen
// by the GPU's LOD pass; off, the characters keep their own colours.
TEST_F(GpuCrowd, LodColoursShowEachCharactersLevel) {
  Crowd crowd = sampleArchetypes();
  crowd.instances.resize(2);
  crowd.instances[1].position = {0.0f, 0.0f, -60.0f};  // far: an impostor
  render::CrowdRenderer renderer(*ctx_, crowd, render::kOffscreenColorFormat, render::kDepthFormat, 1);
  GlobalCamera cam;
  cam.position = {0.6f, 1.2f, 2.0f};  // near the first: its full mesh
  cam.lookAt = {0.0f, 1.0f, -20.0f};
  render::CrowdFrameSettings settings;
  settings.lodColors = true;
  std::vector<std::uint8_t> on, off;
  const auto rb = frame(renderer, cam, settings, &on);
  ASSERT_EQ(rb.counters.visible.x, 2u);
  ASSERT_EQ(rb.states[0].info.x, 0u);
  ASSERT_EQ(rb.states[1].info.x, 2u);
  frame(renderer, cam, {}, &off);
  auto count = [](const std::vector<std::uint8_t>& px, int dominant) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < px.size(); i += 4) {
      const int r = px[i], g = px[i + 1], b = px[i + 2];
      if (b == 255 && r == 0 && g == 0) continue;  // the clear
      n += dominant == 1 ? (g > 2 * r && g > 2 * b) : (r > 2 * g && r > 2 * b);
    }
    return n;
  };
  EXPECT_GT(count(on, 1), 100u);  // the near character, green
  EXPECT_GT(count(on, 0), 0u);    // the far one, red
  EXPECT_LT(count(off, 1), count(on, 1) / 10);
}

TEST_F(GpuCrowd, BoundEnclosesEveryKeyPoseAndRandomBlends) {
  const Crowd crowd = sampleArchetypes();
  std::mt19937 rng(3);
  std::normal_distribution<float> n;
  for (const Archetype& a : crowd.archetypes) {
    Evaluation eval;
    prepareEvaluation(*a.character, eval);
    for (int i = 0; i < 300; ++i) {
      const glm::vec3 dir = glm::normalize(glm::vec3{n(rng), n(rng), n(rng)});
      const ViewCamera cam{a.viewSpace->defaultLookAt(), dir, 1.0f + 6.0f * std::abs(n(rng)), 2.0f * std::abs(n(rng))};
      evaluate(*a.character, *a.viewSpace, cam, a.stencil, eval);
      std::vector<SkinnedVertex> verts(a.character->vertices.size());
      skinVertices(*a.character, eval.pose, eval.palette, verts);
      for (const SkinnedVertex& v : verts) ASSERT_LE(glm::length(v.position - a.bound.center), a.bound.radius);
    }
  }
}

TEST_F(GpuCrowd, RendersVisibleCharactersAndNothingWhenAllCulled) {
  const Crowd crowd = randomCrowd(200, 9);
  render::CrowdRenderer renderer(*ctx_, crowd, render::kOffscreenColorFormat, render::kDepthFormat, 1);
  GlobalCamera cam;
  cam.position = {0.0f, 25.0f, 90.0f};
  cam.lookAt = {0.0f, 0.0f, 0.0f};
  std::vector<std::uint8_t> px;
  const auto rb = frame(renderer, cam, {}, &px);
  EXPECT_GT(rb.counters.visible.x, 20u);
  EXPECT_GT(coveredPixels(px), 200u);
  cam.position = {0.0f, 25.0f, 300.0f};
  cam.lookAt = {0.0f, 25.0f, 400.0f};  // looking away
  const auto none = frame(renderer, cam, {}, &px);
  EXPECT_EQ(none.counters.visible.x, 0u);
  EXPECT_EQ(none.counters.drawCount.x + none.counters.drawCount.y, 0u);
  EXPECT_EQ(coveredPixels(px), 0u);
}

// "Skin once": the compute pass's world-space vertices equal the CPU reference (evaluate the
// character, skin its level's vertices, place them) for every visible character.
TEST_F(GpuCrowd, ComputeSkinningMatchesCpuReference) {
  const Crowd crowd = randomCrowd(600, 23);
  render::CrowdRenderOptions options;
  options.skinning = render::CrowdSkinning::kCompute;
  options.impostors = false;  // every visible character is skinned
  render::CrowdRenderer renderer(*ctx_, crowd, render::kOffscreenColorFormat, render::kDepthFormat, 1, options);
  GlobalCamera cam;
  cam.position = {0.0f, 15.0f, 70.0f};
  cam.lookAt = {0.0f, 0.0f, 0.0f};
  std::vector<std::uint8_t> px;
  const auto rb = frame(renderer, cam, {}, &px);
  ASSERT_GT(rb.counters.visible.x, 50u);
  ASSERT_LE(rb.counters.visible.y, renderer.skinnedCapacity());
  float worst = 0.0f;
  for (std::uint32_t slot = 0; slot < rb.counters.visible.x; ++slot) {
    const gpu::CrowdSlotGpu& s = rb.slots[slot];
    const Instance& in = crowd.instances[s.info.x];
    const Archetype& a = crowd.archetypes[in.archetype];
    const std::uint32_t lod = s.info.y % VANTAGE_MAX_LODS;
    const gpu::InstanceStateGpu& st = rb.states[s.info.x];
    const ViewCamera local{glm::vec3(st.lookAtTime), glm::vec3(st.directionDistance),
                           st.directionDistance.w, st.lookAtTime.w};
    Evaluation eval;
    prepareEvaluation(*a.character, eval);
    evaluate(*a.character, *a.viewSpace, local, a.stencil, eval);
    std::vector<SkinnedVertex> cpu(a.character->vertices.size());
    skinVertices(*a.character, eval.pose, eval.palette, cpu);
    // The level's vertices in first-use order of its indices, as the renderer lays them out.
    std::vector<bool> seen(cpu.size(), false);
    std::uint32_t v = 0;
    const glm::mat4 place = placementMatrix(in);
    for (const Primitive& prim : a.character->primitives) {
      if (prim.lod != lod) continue;
      for (std::uint32_t i = prim.firstIndex; i < prim.firstIndex + prim.indexCount; ++i) {
        const std::uint32_t src = a.character->indices[i];
        if (seen[src]) continue;
        seen[src] = true;
        const glm::vec3 expected = glm::vec3(place * glm::vec4(cpu[src].position, 1.0f));
        const glm::vec3 got(rb.skinned[s.info.z + v].position);
        worst = std::max(worst, glm::length(got - expected) / std::max(1.0f, glm::length(expected)));
        ++v;
      }
    }
    EXPECT_EQ(v, s.info.w);
  }
  EXPECT_LE(worst, 1e-4f);
  EXPECT_GT(coveredPixels(px), 200u);
}

// The two skinning modes draw the same frame: compute skinning's vertices, pulled by the draw,
// land where vertex-shader skinning puts them (up to the order of the floating-point sums).
TEST_F(GpuCrowd, BothSkinningModesDrawTheSameFrame) {
  const Crowd crowd = randomCrowd(600, 23);
  GlobalCamera cam;
  cam.position = {0.0f, 15.0f, 70.0f};
  cam.lookAt = {0.0f, 0.0f, 0.0f};
  std::vector<std::uint8_t> frames[2];
  for (int mode = 0; mode < 2; ++mode) {
    render::CrowdRenderOptions options;
    options.skinning = mode ? render::CrowdSkinning::kCompute : render::CrowdSkinning::kVertexShader;
    options.impostors = false;  // every visible character is a mesh
    render::CrowdRenderer renderer(*ctx_, crowd, render::kOffscreenColorFormat, render::kDepthFormat, 1, options);
    frame(renderer, cam, {}, &frames[mode]);
  }
  ASSERT_EQ(frames[0].size(), frames[1].size());
  ASSERT_GT(coveredPixels(frames[0]), 500u);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < frames[0].size(); i += 4)
    for (int c = 0; c < 3; ++c)
      if (std::abs(int(frames[0][i + c]) - int(frames[1][i + c])) > 2) {
        ++differ;
        break;
      }
  EXPECT_LT(differ, coveredPixels(frames[0]) / 100) << differ;  // edge pixels where a sum rounds differently
}

class GpuCrowdSync : public GpuCrowd {
 protected:
  bool syncValidation() const override { return true; }
};

class GpuCrowdSyncModes : public GpuCrowdSync,
                          public ::testing::WithParamInterface<render::CrowdSkinning> {};

TEST_P(GpuCrowdSyncModes, FramesInFlightHaveNoHazards) {
  const Crowd crowd = randomCrowd(500, 4);
  gpu::FrameRing frames(*ctx_);
  render::CrowdRenderOptions options;
  options.skinning = GetParam();
  render::CrowdRenderer renderer(*ctx_, crowd, render::kOffscreenColorFormat, render::kDepthFormat,
                                 frames.size(), options);
  std::vector<std::unique_ptr<render::OffscreenTarget>> targets;
  for (std::uint32_t i = 0; i < frames.size(); ++i)
    targets.push_back(std::make_unique<render::OffscreenTarget>(*ctx_, VkExtent2D{96, 64}));
  GlobalCamera cam;
  cam.lookAt = {0.0f, 0.0f, 0.0f};
  for (int f = 0; f < 6; ++f) {
    cam.position = {60.0f * std::sin(0.3f * f), 20.0f, 60.0f * std::cos(0.3f * f)};
    cam.time = 0.2f * f;
    gpu::FrameSlot& slot = frames.begin();
    renderer.update(slot.index, cam, {96, 64}, {});
    renderer.recordCompute(slot.cmd, slot.index);
    targets[slot.index]->begin(slot.cmd, glm::vec4(0.2f));
    renderer.recordDraw(slot.cmd, slot.index);
    targets[slot.index]->endAndCopy(slot.cmd);
    frames.submit(slot);
  }
  frames.waitAll();
}

INSTANTIATE_TEST_SUITE_P(Skinning, GpuCrowdSyncModes, test::kSkinningModes, test::skinningName);

}  // namespace
}  // namespace vantage
