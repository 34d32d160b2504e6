// The view-space core (paper section 3) held to its promises: key poses come out exactly at key
// views, weights are a partition of unity, poses are continuous along camera paths (and plain
// inverse-distance weights are not), Rademacher's barycentric special case, distance stations,
// camera paths, IK authoring, and bad input.
#include <cmath>
#include <fstream>
#include <random>
#include <string>

#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include "anim/ik.h"
#include "asset/gltf_import.h"
#include "io/viewspace_json.h"
#include "viewspace/blend.h"
#include "viewspace/camera_path.h"
#include "viewspace/evaluator.h"
#include "viewspace/stencil.h"

namespace vantage {
namespace {

const std::string kViewSpaces = std::string(VANTAGE_DEMOS_DIR) + "/viewspaces";

LoadedViewSpace load(const std::string& file) {
  auto vs = loadViewSpace(kViewSpaces + "/" + file);
  EXPECT_TRUE(vs.ok()) << (vs.ok() ? "" : vs.error().message);
  return std::move(vs).value();
}

float rotationAngle(const glm::quat& a, const glm::quat& b) {
  const float d = std::min(1.0f, std::abs(glm::dot(a, b)));
  return 2.0f * std::acos(d);
}

// Largest difference between two poses: rotation angle, translation and scale components.
float poseDifference(const Pose& a, const Pose& b) {
  float worst = 0.0f;
  for (std::size_t j = 0; j < a.locals.size(); ++j) {
    const Transform &x = a.locals[j], &y = b.locals[j];
    worst = std::max(worst, 1.0f - std::abs(glm::dot(x.rotation, y.rotation)));
    for (int i = 0; i < 3; ++i) {
      worst = std::max(worst, std::abs(x.translation[i] - y.translation[i]));
      worst = std::max(worst, std::abs(x.scale[i] - y.scale[i]));
    }
  }
  for (std::size_t m = 0; m < a.morphWeights.size(); ++m)
    worst = std::max(worst, std::abs(a.morphWeights[m] - b.morphWeights[m]));
  return worst;
}

Pose blended(const LoadedViewSpace& l, const ViewCamera& c, const StencilOptions& o) {
  Evaluation e;
  prepareEvaluation(*l.character, e);
  evaluate(*l.character, l.viewSpace, c, o, e);
  return e.pose;
}

const char* const kAllSamples[] = {"sphere_1a.json", "high_jump_1b.json", "same_place_1c.json",
                                   "two_lookats_2.json"};

TEST(ViewSpaceConfigurations, EveryPaperCaseIsRepresented) {
  const LoadedViewSpace a = load("sphere_1a.json");
  EXPECT_EQ(a.viewSpace.sampleCount(), 1u);
  EXPECT_TRUE(a.viewSpace.isSingleViewSphere());  // 1a: Rademacher applies
  const LoadedViewSpace b = load("high_jump_1b.json");
  EXPECT_GT(b.viewSpace.sampleCount(), 1u);  // 1b: several samples, distinct look-at points
  EXPECT_NE(b.viewSpace.keyViews()[0].lookAt, b.viewSpace.keyViews()[1].lookAt);
  const LoadedViewSpace c = load("same_place_1c.json");
  EXPECT_GT(c.viewSpace.sampleCount(), 1u);  // 1c: several samples, one look-at point
  for (const KeyView& k : c.viewSpace.keyViews()) EXPECT_EQ(k.lookAt, c.viewSpace.keyViews()[0].lookAt);
  const LoadedViewSpace d = load("two_lookats_2.json");
  EXPECT_EQ(d.viewSpace.sampleCount(), 1u);  // 2: one instant, several look-at points
  EXPECT_FALSE(d.viewSpace.isSingleViewSphere());
  for (const LoadedViewSpace* l : {&b, &c, &d})
    EXPECT_FALSE(checkStencilOptions(l->viewSpace, {3, WeightingMode::kBarycentric}).ok());
}

// At every key view (every station of every key view) the evaluated pose is the key pose.
TEST(ViewSpaceKeyViews, KeyPoseComesOutExactlyInEveryMode) {
  for (const char* file : kAllSamples) {
    const LoadedViewSpace l = load(file);
    const ViewSpace& vs = l.viewSpace;
    std::vector<WeightingMode> modes = {WeightingMode::kContinuous,
                                        WeightingMode::kPlainInverseDistance};
    if (vs.isSingleViewSphere()) modes.push_back(WeightingMode::kBarycentric);
    for (WeightingMode mode : modes) {
      for (std::uint32_t r = 1; r <= 4; ++r) {
        for (const KeyView& k : vs.keyViews()) {
          for (std::uint32_t s = 0; s < k.stationCount; ++s) {
            const Station& st = vs.stations()[k.firstStation + s];
            const ViewCamera cam{k.lookAt, k.direction, st.distance, k.time};
            const Pose p = blended(l, cam, {mode == WeightingMode::kBarycentric ? 3 : r, mode});
            EXPECT_LE(poseDifference(p, vs.poses()[st.pose]), 1e-6f)
                << file << " view " << k.id << " station " << s << " mode " << int(mode);
          }
        }
      }
    }
  }
}

glm::vec3 randomUnit(std::mt19937& rng) {
  std::normal_distribution<float> n;
  glm::vec3 v;
  do v = {n(rng), n(rng), n(rng)};
  while (glm::length(v) < 1e-3f);
  return glm::normalize(v);
}

TEST(ViewSpaceWeights, NonNegativeAndSumToOneEverywhere) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> dist(0.2f, 9.0f), time(-1.0f, 3.0f);
  for (const char* file : kAllSamples) {
    const LoadedViewSpace l = load(file);
    std::vector<WeightingMode> modes = {WeightingMode::kContinuous,
                                        WeightingMode::kPlainInverseDistance};
    if (l.viewSpace.isSingleViewSphere()) modes.push_back(WeightingMode::kBarycentric);
    for (WeightingMode mode : modes) {
      for (int i = 0; i < 2000; ++i) {
        const ViewCamera cam{l.viewSpace.defaultLookAt() + 0.5f * randomUnit(rng), randomUnit(rng),
                             dist(rng), time(rng)};
        const BlendStencil s = computeStencil(l.viewSpace, cam, {3, mode});
        ASSERT_GT(s.count, 0u);
        float sum = 0.0f;
        for (std::uint32_t e = 0; e < s.count; ++e) {
          EXPECT_GE(s.entries[e].weight, 0.0f);
          EXPECT_GE(s.entries[e].beta, 0.0f);
          EXPECT_LE(s.entries[e].beta, 1.0f);
          sum += s.entries[e].weight;
        }
        EXPECT_NEAR(sum, 1.0f, 1e-5f) << file;
      }
    }
  }
}

// A synthetic single-sphere view space: 16 random key directions, each with a random pose.
struct Synthetic {
  std::shared_ptr<const Character> character;
  ViewSpace viewSpace;
};

Synthetic makeSynthetic(std::uint32_t keys, std::uint32_t seed) {
  auto c = importGltf(kViewSpaces + "/humanoid.glb");
  EXPECT_TRUE(c.ok());
  auto character = std::make_shared<const Character>(std::move(c).value());
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> angle(-1.0f, 1.0f);
  ViewSpaceDesc desc;
  desc.jointCount = static_cast<std::uint32_t>(character->nodes.size());
  desc.morphWeightCount = character->morphWeightCount;
  ViewSampleDesc sample;
  for (std::uint32_t k = 0; k < keys; ++k) {
    Pose p = restPose(*character);
    for (Transform& t : p.locals) {  // two statements: the draws' order may not depend on the compiler
      const float a = angle(rng);
      t.rotation = glm::angleAxis(a, randomUnit(rng));
    }
    desc.poses.push_back(p);
    KeyViewDesc v;
    v.id = "k" + std::to_string(k);
    v.direction = randomUnit(rng);
    v.stations = {{3.0f, k, 0.0f}};
    sample.views.push_back(v);
  }
  desc.samples = {sample};
  auto vs = buildViewSpace(std::move(desc));
  EXPECT_TRUE(vs.ok()) << (vs.ok() ? "" : vs.error().message);
  return {character, std::move(vs).value()};
}

// Along a smooth camera path, the largest joint-rotation change per step divided by the step on
// the envelope. Paths: random great-circle arcs with a random slow twist of the axis.
float worstRatioAlongPaths(const Synthetic& s, WeightingMode mode, int paths, int steps,
                           float stepLength, std::uint32_t seed) {
  std::mt19937 rng(seed);
  Pose prev = restPose(*s.character), cur = prev;
  float worst = 0.0f;
  for (int p = 0; p < paths; ++p) {
    glm::vec3 u = randomUnit(rng), axis = glm::normalize(glm::cross(u, randomUnit(rng)));
    const glm::vec3 twist = randomUnit(rng);
    for (int i = 0; i <= steps; ++i) {
      const ViewCamera cam{glm::vec3(0.0f), u, 3.0f, 0.0f};
      blendPose(s.viewSpace, computeStencil(s.viewSpace, cam, {3, mode}), cur);
      if (i > 0) {
        float change = 0.0f;
        for (std::size_t j = 0; j < cur.locals.size(); ++j)
          change = std::max(change, rotationAngle(cur.locals[j].rotation, prev.locals[j].rotation));
        worst = std::max(worst, change / stepLength);
      }
      std::swap(prev, cur);
      const glm::vec3 next = glm::normalize(glm::angleAxis(stepLength, axis) * u);
      axis = glm::normalize(glm::angleAxis(0.3f * stepLength, twist) * axis);
      axis = glm::normalize(axis - glm::dot(axis, next) * next);  // keep it a great circle locally
      u = next;
    }
  }
  return worst;
}

// The stated bound: a joint rotates by at most kLipschitz radians per radian of camera motion
// (envelope chord ~ angle for small steps). Continuous weights stay under it on 10,000 paths
// (this key set's steepest spot: about 107); plain inverse-distance weights jump when the
// r-closest set changes and break it.
constexpr float kLipschitz = 150.0f;

// A jump J shows as J / step: the ratio grows as the step shrinks. A continuous blend's ratio
// tends to its steepest slope instead. Both paths cover the same arcs, one in steps 4x finer.
struct Refinement {
  float coarse, fine;
};
Refinement refineSteps(const Synthetic& s, WeightingMode mode, int paths) {
  return {worstRatioAlongPaths(s, mode, paths, 60, 2e-3f, 3), worstRatioAlongPaths(s, mode, paths, 240, 5e-4f, 3)};
}

TEST(ViewSpaceContinuity, PoseNeverJumpsAlongTenThousandSmoothPaths) {
  const Synthetic s = makeSynthetic(16, 11);
  const Refinement r = refineSteps(s, WeightingMode::kContinuous, 10000);
  RecordProperty("worst_rotation_per_camera_radian", std::to_string(r.coarse));
  std::printf("continuous: worst joint rotation per camera radian = %.2f, %.2f at 4x finer steps (bound %.0f)\n",
              r.coarse, r.fine, kLipschitz);
  EXPECT_LT(r.coarse, kLipschitz);
  EXPECT_LT(r.fine, 1.25f * r.coarse) << "the worst change grows as the steps shrink: a jump";
}

TEST(ViewSpaceContinuity, PlainInverseDistanceWeightsDoJump) {
  const Synthetic s = makeSynthetic(16, 11);
  const Refinement r = refineSteps(s, WeightingMode::kPlainInverseDistance, 2000);
  std::printf("inverse-distance: worst joint rotation per camera radian = %.2f, %.2f at 4x finer steps\n",
              r.coarse, r.fine);
  EXPECT_GT(r.coarse, kLipschitz) << "the continuity test would not catch a discontinuous weighting";
  EXPECT_GT(r.fine, 2.0f * r.coarse) << "the refinement test would not catch a discontinuous weighting";
}

// Barycentric mode against an independent computation: locate the spherical triangle by
// orientation tests (no ray cast) and solve for barycentric coordinates by areas.
TEST(ViewSpaceBarycentric, ReproducesIndependentBarycentricBlend) {
  const LoadedViewSpace l = load("sphere_1a.json");
  const Synthetic s = makeSynthetic(16, 5);
  for (const ViewSpace* vs : {&l.viewSpace, &s.viewSpace}) {
    ASSERT_TRUE(vs->isSingleViewSphere()) << vs->hullUnavailableReason();
    std::mt19937 rng(21);
    for (int i = 0; i < 3000; ++i) {
      const glm::vec3 u = randomUnit(rng);
      const glm::dvec3 p = -glm::dvec3(u);  // camera side
      bool found = false;
      for (const HullTriangle& t : vs->hull()) {
        const glm::dvec3 a = -glm::dvec3(vs->keyViews()[t.a].direction);
        const glm::dvec3 b = -glm::dvec3(vs->keyViews()[t.b].direction);
        const glm::dvec3 c = -glm::dvec3(vs->keyViews()[t.c].direction);
        if (glm::dot(p, glm::cross(a, b)) < 0 || glm::dot(p, glm::cross(b, c)) < 0 ||
            glm::dot(p, glm::cross(c, a)) < 0)
          continue;
        const glm::dvec3 n = glm::cross(b - a, c - a);
        const glm::dvec3 x = p * (glm::dot(n, a) / glm::dot(n, p));  // ray meets the plane
        const double area = glm::dot(n, n);
        const double wa = glm::dot(glm::cross(b - x, c - x), n) / area;
        const double wb = glm::dot(glm::cross(c - x, a - x), n) / area;
        const double wc = 1.0 - wa - wb;
        const BlendStencil st =
            computeStencil(*vs, {vs->defaultLookAt(), u, 3.0f, 0.0f}, {3, WeightingMode::kBarycentric});
        auto weightOf = [&](std::uint32_t view) {
          for (std::uint32_t e = 0; e < st.count; ++e)
            if (st.entries[e].view == view) return double(st.entries[e].weight);
          return 0.0;
        };
        EXPECT_NEAR(weightOf(t.a), wa, 1e-5);
        EXPECT_NEAR(weightOf(t.b), wb, 1e-5);
        EXPECT_NEAR(weightOf(t.c), wc, 1e-5);
        found = true;
        break;
      }
      EXPECT_TRUE(found);
    }
  }
}

TEST(ViewSpaceBarycentric, HullEnclosesEveryKeyDirection) {
  const Synthetic s = makeSynthetic(16, 5);
  const auto& views = s.viewSpace.keyViews();
  for (const HullTriangle& t : s.viewSpace.hull()) {
    const glm::dvec3 a = -glm::dvec3(views[t.a].direction), b = -glm::dvec3(views[t.b].direction),
                     c = -glm::dvec3(views[t.c].direction);
    const glm::dvec3 n = glm::normalize(glm::cross(b - a, c - a));
    EXPECT_GT(glm::dot(n, a), 0.0);  // outward, origin inside
    for (const KeyView& k : views) EXPECT_LE(glm::dot(n, -glm::dvec3(k.direction) - a), 1e-9);
  }
}

// Section 3.2: halfway between two stations the pose is the midpoint blend; outside the range
// it clamps to the nearest station.
TEST(ViewSpaceStations, MidpointBetweenStationsAndClampOutside) {
  const LoadedViewSpace l = load("sphere_1a.json");
  const ViewSpace& vs = l.viewSpace;
  const KeyView* front = nullptr;
  for (const KeyView& k : vs.keyViews())
    if (k.id == "front") front = &k;
  ASSERT_NE(front, nullptr);
  ASSERT_EQ(front->stationCount, 2u);
  const Station& near = vs.stations()[front->firstStation];
  const Station& far = vs.stations()[front->firstStation + 1];
  const StencilOptions o{3, WeightingMode::kContinuous};
  const float mid = 0.5f * (near.distance + far.distance);
  const BlendStencil s = computeStencil(vs, {front->lookAt, front->direction, mid, 0.0f}, o);
  ASSERT_EQ(s.count, 1u);
  EXPECT_NEAR(s.entries[0].beta, 0.5f, 1e-6f);
  const Pose& a = vs.poses()[near.pose];
  const Pose& b = vs.poses()[far.pose];
  const Pose m = blended(l, {front->lookAt, front->direction, mid, 0.0f}, o);
  for (std::size_t j = 0; j < m.locals.size(); ++j) {
    const glm::quat expect = glm::normalize(glm::quat(
        0.5f * (a.locals[j].rotation.w + b.locals[j].rotation.w),
        0.5f * (a.locals[j].rotation.x + b.locals[j].rotation.x),
        0.5f * (a.locals[j].rotation.y + b.locals[j].rotation.y),
        0.5f * (a.locals[j].rotation.z + b.locals[j].rotation.z)));
    EXPECT_LE(rotationAngle(m.locals[j].rotation, expect), 1e-5f);
    EXPECT_LE(glm::length(m.locals[j].scale - 0.5f * (a.locals[j].scale + b.locals[j].scale)), 1e-6f);
  }
  EXPECT_LE(poseDifference(blended(l, {front->lookAt, front->direction, 4.0f * far.distance, 0.0f}, o), b), 1e-6f);
  EXPECT_LE(poseDifference(blended(l, {front->lookAt, front->direction, 0.25f * near.distance, 0.0f}, o), a), 1e-6f);
}

TEST(ViewSpaceMetric, TimeSeparatesViewsOfOnePlace) {
  // 1c: the same direction at two sampling times gives the pose of the nearer time.
  const LoadedViewSpace l = load("same_place_1c.json");
  const KeyView& t0 = l.viewSpace.keyViews()[0];
  const StencilOptions o{1, WeightingMode::kContinuous};
  for (const KeyView& k : l.viewSpace.keyViews()) {
    if (k.direction != t0.direction) continue;
    const BlendStencil s = computeStencil(l.viewSpace, {k.lookAt, k.direction, 3.0f, k.time + 0.1f}, o);
    EXPECT_EQ(l.viewSpace.keyViews()[s.entries[0].view].id, k.id);
  }
}

TEST(ViewSpaceCamera, CameraAtLookAtPointIsAnError) {
  EXPECT_FALSE(cameraLookingAt({0, 1, 0}, {0, 1, 0}).ok());
  EXPECT_FALSE(cameraLookingAt({0, NAN, 0}, {0, 1, 0}).ok());
  EXPECT_TRUE(cameraLookingAt({0, 1, 3}, {0, 1, 0}).ok());
}

TEST(ViewSpaceCamera, DegenerateCameraNeverProducesNaN) {
  const LoadedViewSpace l = load("two_lookats_2.json");
  for (const ViewCamera& cam : {ViewCamera{{0, 1, 0}, {0, 0, 0}, 0.0f, 0.0f},
                                ViewCamera{{NAN, 0, 0}, {NAN, 1, 0}, NAN, INFINITY},
                                ViewCamera{{0, 1, 0}, {0, 0, -1}, -5.0f, 0.0f}}) {
    const Pose p = blended(l, cam, {3, WeightingMode::kContinuous});
    for (const Transform& t : p.locals) {
      EXPECT_TRUE(std::isfinite(t.rotation.w) && std::isfinite(t.rotation.x));
      EXPECT_TRUE(std::isfinite(t.translation.x) && std::isfinite(t.scale.y));
    }
  }
}

TEST(CameraPathTest, PassesThroughKeysAndIsC1) {
  const LoadedViewSpace l = load("high_jump_1b.json");
  const CameraPath path = CameraPath::throughKeyViews(l.viewSpace, 0.5f);
  for (std::size_t i = 0; i < path.keys().size(); ++i) {
    const ViewCamera c = path.evaluate(path.keys()[i].time);
    const KeyView& k = l.viewSpace.keyViews()[i];
    EXPECT_LE(glm::length(c.lookAt - k.lookAt), 1e-5f);
    EXPECT_LE(glm::length(c.direction - k.direction), 1e-5f);
    // Evaluated along the path at a key's time, the view space gives that key's pose.
    EXPECT_LE(poseDifference(blended(l, c, l.stencil), l.viewSpace.poses()[l.viewSpace.stations()[k.firstStation].pose]), 1e-5f);
  }
  // C1 at the interior keys: one-sided difference quotients agree.
  const float h = 1e-3f;
  for (std::size_t i = 1; i + 1 < path.keys().size(); ++i) {
    const float t = path.keys()[i].time;
    const glm::vec3 left = (path.evaluate(t).lookAt - path.evaluate(t - h).lookAt) / h;
    const glm::vec3 right = (path.evaluate(t + h).lookAt - path.evaluate(t).lookAt) / h;
    EXPECT_LE(glm::length(left - right), 0.05f * std::max(1.0f, glm::length(left)));
  }
}

TEST(CameraPathTest, RejectsBadKeyframes) {
  EXPECT_FALSE(CameraPath::create({}).ok());
  EXPECT_FALSE(CameraPath::create({CameraKey{0.0f, {}}}).ok());
  CameraKey a{0.0f, {{0, 0, 0}, {0, 0, -1}, 2.0f, 0.0f}}, b = a;
  EXPECT_FALSE(CameraPath::create({a, b}).ok());  // equal times
  b.time = 1.0f;
  b.camera.direction = glm::vec3(0.0f);
  EXPECT_FALSE(CameraPath::create({a, b}).ok());
  b.camera.direction = {1, 0, 0};
  b.camera.distance = NAN;
  EXPECT_FALSE(CameraPath::create({a, b}).ok());
}

TEST(TwoBoneIk, HandReachesReachableTarget) {
  auto c = importGltf(kViewSpaces + "/humanoid.glb");
  ASSERT_TRUE(c.ok());
  const std::uint32_t hand = c->findNode("hand_r");
  ASSERT_NE(hand, kNoIndex);
  std::vector<glm::mat4> model(c->nodes.size());
  Pose rest = restPose(*c);
  computeModelMatrices(*c, rest, model);
  const std::uint32_t root = c->nodes[c->nodes[hand].parent].parent;
  const glm::vec3 shoulder(model[root][3]);
  const float reach = glm::length(glm::vec3(model[hand][3]) - shoulder);  // straight arm
  std::mt19937 rng(4);
  for (int i = 0; i < 200; ++i) {
    const float fraction = 0.3f + 0.65f * float(i) / 200.0f;  // 30 %..95 % of the reach
    const glm::vec3 target = shoulder + fraction * reach * randomUnit(rng);
    Pose p = rest;
    ASSERT_TRUE(solveTwoBoneIk(*c, {hand, target, std::nullopt}, p).ok());
    computeModelMatrices(*c, p, model);
    EXPECT_LE(glm::length(glm::vec3(model[hand][3]) - target), 1e-3f * reach) << i;
  }
  // Out of reach: the arm points at the target, stretched.
  const glm::vec3 far = shoulder + glm::vec3(-2.0f, 1.0f, 0.5f);
  Pose p = rest;
  ASSERT_TRUE(solveTwoBoneIk(*c, {hand, far, std::nullopt}, p).ok());
  computeModelMatrices(*c, p, model);
  const glm::vec3 reached = glm::vec3(model[hand][3]) - shoulder;
  EXPECT_GT(glm::dot(glm::normalize(reached), glm::normalize(far - shoulder)), 0.9999f);
  EXPECT_NEAR(glm::length(reached), reach, 1e-3f * reach);
}

TEST(TwoBoneIk, MiddleJointBendsTowardThePole) {
  auto c = importGltf(kViewSpaces + "/humanoid.glb");
  ASSERT_TRUE(c.ok());
  const std::uint32_t hand = c->findNode("hand_l");
  const std::uint32_t elbow = c->nodes[hand].parent, shoulder = c->nodes[elbow].parent;
  Pose rest = restPose(*c);
  std::vector<glm::mat4> model(c->nodes.size());
  computeModelMatrices(*c, rest, model);
  const glm::vec3 root(model[shoulder][3]);
  const float reach = glm::length(glm::vec3(model[hand][3]) - root);
  std::mt19937 rng(8);
  for (int i = 0; i < 200; ++i) {
    const glm::vec3 target = root + 0.7f * reach * randomUnit(rng);
    const glm::vec3 pole = root + 2.0f * reach * randomUnit(rng);
    Pose p = rest;
    ASSERT_TRUE(solveTwoBoneIk(*c, {hand, target, pole}, p).ok());
    computeModelMatrices(*c, p, model);
    const glm::vec3 e(model[hand][3]), m(model[elbow][3]);
    EXPECT_LE(glm::length(e - target), 1e-3f * reach);
    const glm::vec3 n = glm::normalize(e - root);
    const glm::vec3 bend = (m - root) - glm::dot(m - root, n) * n;
    const glm::vec3 want = (pole - root) - glm::dot(pole - root, n) * n;
    if (glm::length(want) < 0.1f * reach) continue;  // pole almost on the limb's line
    EXPECT_GT(glm::dot(glm::normalize(bend), glm::normalize(want)), 0.99f) << i;
  }
}

// Bad input through the JSON loader: each error names the JSON path and the problem.
const std::string kDeepPose = "\"t_pose\": " + std::string(10000, '[') + std::string(10000, ']') + ",";
struct BadCase {
  const char* name;
  const char* patch;     // python-style: replaced text -> replacement, applied to sphere_1a.json
  const char* replace;
  const char* expected;  // substring of the error
};

class ViewSpaceBadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(ViewSpaceBadInput, ClearErrorNamingThePath) {
  std::ifstream in(kViewSpaces + "/sphere_1a.json");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const BadCase& bc = GetParam();
  const std::size_t at = text.find(bc.patch);
  ASSERT_NE(at, std::string::npos) << bc.patch;
  text.replace(at, std::string(bc.patch).size(), bc.replace);
  auto character = importGltf(kViewSpaces + "/humanoid.glb");
  ASSERT_TRUE(character.ok());
  auto vs = parseViewSpace(text, "bad.json",
                           std::make_shared<const Character>(std::move(character).value()));
  ASSERT_FALSE(vs.ok());
  EXPECT_NE(vs.error().message.find(bc.expected), std::string::npos) << vs.error().message;
  EXPECT_EQ(vs.error().message.find('\n'), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ViewSpaceBadInput,
    ::testing::Values(
        BadCase{"ZeroDirection", "\"direction\": [\n            0,\n            0,\n            -1\n          ]",
                "\"direction\": [0, 0, 0]", "samples[0].views[0].direction: zero-length direction"},
        BadCase{"NegativeDistance", "\"distance\": 2.5", "\"distance\": -2.5",
                "samples[0].views[0].stations[0].distance: must be > 0"},
        BadCase{"UnsortedDistances", "\"distance\": 6.0", "\"distance\": 1.0",
                "samples[0].views[0].stations[1].distance: stations must be sorted"},
        BadCase{"InfiniteAsFloat", "\"distance\": 2.5", "\"distance\": 1e39",
                "samples[0].views[0].stations[0].distance: must be finite"},
        BadCase{"InfiniteAsDouble", "\"distance\": 2.5", "\"distance\": 1e999",
                "number overflow"},
        BadCase{"NaNLiteral", "\"distance\": 2.5", "\"distance\": NaN", "invalid JSON at byte"},
        BadCase{"UnknownJoint", "\"upper_arm_l\"", "\"upper_arm_x\"", "unknown joint 'upper_arm_x'"},
        BadCase{"UnknownPose", "\"pose\": \"crouch\"", "\"pose\": \"dance\"", "no pose named 'dance'"},
        BadCase{"DuplicateView", "\"id\": \"back\",\n          \"lookAt\": [\n            0,\n            1,\n            0\n          ],\n          \"direction\": [\n            0,\n            0,\n            1\n          ]",
                "\"id\": \"back\", \"lookAt\": [0, 1, 0], \"direction\": [0, 0, -1]",
                "duplicate key view"},
        BadCase{"NoSamples", "\"samples\": [", "\"samples\": [], \"x\": [", "x: unknown key"},
        BadCase{"EmptySamples", "\"samples\": [\n    {", "\"samples\": [ {\"views\": []}, {", "samples[0].views: needs at least one key view"},
        BadCase{"TypoKey", "\"lookAt\"", "\"lookat\"", "lookat: unknown key"},
        BadCase{"PoseCycle", "\"arms_down\": {", "\"arms_down\": { \"base\": \"wave\",", "cycle"},
        // A pose that no station uses is checked all the same.
        BadCase{"UnusedPoseTypo", "\"t_pose\": {},", "\"t_pose\": {}, \"spare\": {\"jionts\": {}},",
                "poses.spare.jionts: unknown key"},
        BadCase{"DuplicateKey", "\"t_pose\": {},", "\"t_pose\": {}, \"t_pose\": {},", "poses: duplicate key 't_pose'"},
        BadCase{"DeepNesting", "\"t_pose\": {},", kDeepPose.c_str(), "poses.t_pose[0][0]"},
        // A key holding a newline, an ANSI escape and a NUL is printed escaped.
        BadCase{"ControlCharactersInAKey", "\"lookAt\"", "\"look\\u001b[2JAt\\nwrote fake.png\\u0000\"",
                "look\\x1b[2JAt\\nwrote fake.png\\x00: unknown key"}),
    [](const auto& param) { return std::string(param.param.name); });

// Programmatic view spaces get the same checks (a pose for another skeleton, zero key views).
TEST(ViewSpaceBuild, RejectsZeroViewsAndForeignPoses) {
  ViewSpaceDesc empty;
  empty.jointCount = 3;
  EXPECT_FALSE(buildViewSpace(empty).ok());
  ViewSpaceDesc foreign;
  foreign.jointCount = 3;
  Pose p;
  p.locals.resize(5);  // another skeleton
  foreign.poses = {p};
  KeyViewDesc v;
  v.id = "a";
  v.stations = {{2.0f, 0, 0.0f}};
  foreign.samples = {{0.0f, {v}}};
  auto r = buildViewSpace(foreign);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("skeleton has 3"), std::string::npos) << r.error().message;
  foreign.poses[0].locals.resize(3);
  foreign.poses[0].locals[1].translation.y = NAN;
  r = buildViewSpace(foreign);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("non-finite"), std::string::npos);
}

}  // namespace
}  // namespace vantage
