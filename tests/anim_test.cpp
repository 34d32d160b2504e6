// Posing: clip sampling (STEP, LINEAR, CUBICSPLINE), the hierarchy, the palette and the CPU
// skinning reference, checked against hand computations and against the shipped characters.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "anim/pose.h"
#include "asset/gltf_import.h"

namespace vantage {
namespace {

constexpr float kPi = 3.14159265358979f;

std::string assetPath(const std::string& rel) {
  return std::string(VANTAGE_ASSETS_DIR) + "/" + rel;
}

Character load(const std::string& rel) {
  Result<Character> r = importGltf(assetPath(rel), {.loadImages = false});
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
  return r.ok() ? std::move(r).value() : Character{};
}

void expectMatNear(const glm::mat4& a, const glm::mat4& b, float tol) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      EXPECT_NEAR(a[c][r], b[c][r], tol) << "element [" << c << "][" << r << "]";
}

void expectVecNear(const glm::vec3& a, const glm::vec3& b, float tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

// Angle of the rotation q, in radians, and whether it is about +axis.
float angleAbout(const glm::quat& q, const glm::vec3& axis) {
  const glm::quat u = glm::normalize(q);
  return 2.0f * std::atan2(glm::dot(glm::vec3(u.x, u.y, u.z), axis), u.w);
}

struct Posed {
  std::vector<glm::mat4> model, palette;
  std::vector<SkinnedVertex> skinned;
};

Posed evaluate(const Character& c, const Pose& pose) {
  Posed p;
  p.model.resize(c.nodes.size());
  p.palette.resize(c.palette.size());
  p.skinned.resize(c.vertices.size());
  computeModelMatrices(c, pose, p.model);
  computeSkinPalette(c, p.model, p.palette);
  skinVertices(c, pose, p.palette, p.skinned);
  return p;
}

// ---------------------------------------------------------------------------------------------
// Synthetic characters.

// `n` nodes in a chain (node i's parent is i - 1), one clip with `channels`.
Character chain(int n, std::vector<Channel> channels = {}) {
  Character c;
  for (int i = 0; i < n; ++i) {
    Node node;
    node.name = "n" + std::to_string(i);
    node.parent = i == 0 ? kNoIndex : std::uint32_t(i - 1);
    node.sourceIndex = std::uint32_t(i);
    c.nodes.push_back(node);
  }
  Clip clip;
  clip.name = "clip";
  for (const Channel& ch : channels) clip.duration = std::max(clip.duration, ch.times.back());
  clip.channels = std::move(channels);
  c.clips.push_back(std::move(clip));
  return c;
}

Channel translationChannel(Interpolation interp, std::vector<float> times, std::vector<float> xs) {
  Channel ch;
  ch.node = 0;
  ch.path = ChannelPath::kTranslation;
  ch.interpolation = interp;
  ch.components = 3;
  ch.times = std::move(times);
  for (float x : xs) ch.values.insert(ch.values.end(), {x, 2.0f * x, -x});
  return ch;
}

float sampledX(const Character& c, float t) {
  Pose pose = restPose(c);
  sampleClip(c, c.clips[0], t, pose);
  const glm::vec3 v = pose.locals[0].translation;
  EXPECT_FLOAT_EQ(v.y, 2.0f * v.x);  // every component is sampled, not just x
  EXPECT_FLOAT_EQ(v.z, -v.x);
  return v.x;
}

TEST(SampleClip, StepHoldsEachKeyUntilTheNext) {
  const Character c =
      chain(1, {translationChannel(Interpolation::kStep, {0.0f, 1.0f, 2.0f}, {0.0f, 1.0f, 3.0f})});
  EXPECT_FLOAT_EQ(sampledX(c, 0.0f), 0.0f);
  EXPECT_FLOAT_EQ(sampledX(c, 0.99f), 0.0f);
  EXPECT_FLOAT_EQ(sampledX(c, 1.0f), 1.0f);
  EXPECT_FLOAT_EQ(sampledX(c, 1.5f), 1.0f);
  EXPECT_FLOAT_EQ(sampledX(c, 2.0f), 3.0f);
  EXPECT_FLOAT_EQ(sampledX(c, -4.0f), 0.0f);  // clamped to 0
  EXPECT_FLOAT_EQ(sampledX(c, 9.0f), 3.0f);   // clamped to the duration
}

TEST(SampleClip, LinearIsExactAtKeysAndLerpsBetween) {
  const Character c = chain(
      1, {translationChannel(Interpolation::kLinear, {0.0f, 1.0f, 3.0f}, {0.0f, 1.0f, 5.0f})});
  EXPECT_FLOAT_EQ(sampledX(c, 0.0f), 0.0f);
  EXPECT_FLOAT_EQ(sampledX(c, 1.0f), 1.0f);
  EXPECT_FLOAT_EQ(sampledX(c, 3.0f), 5.0f);
  EXPECT_FLOAT_EQ(sampledX(c, 0.5f), 0.5f);
  EXPECT_FLOAT_EQ(sampledX(c, 2.0f), 3.0f);  // midpoint of the longer interval
  EXPECT_FLOAT_EQ(sampledX(c, 2.5f), 4.0f);
  EXPECT_FLOAT_EQ(sampledX(c, 100.0f), 5.0f);
}

TEST(SampleClip, RepeatedKeyTimesDoNotDivideByZero) {
  const Character c = chain(1, {translationChannel(Interpolation::kLinear, {0.0f, 1.0f, 1.0f, 2.0f},
                                                   {0.0f, 1.0f, 7.0f, 8.0f})});
  EXPECT_FLOAT_EQ(sampledX(c, 0.5f), 0.5f);
  EXPECT_FLOAT_EQ(sampledX(c, 1.0f), 7.0f);  // the later of the two keys at t = 1
  EXPECT_FLOAT_EQ(sampledX(c, 1.5f), 7.5f);
}

TEST(SampleClip, FirstKeyAfterZeroHoldsUntilIt) {
  const Character c =
      chain(1, {translationChannel(Interpolation::kLinear, {0.5f, 1.5f}, {2.0f, 4.0f})});
  EXPECT_FLOAT_EQ(sampledX(c, 0.0f), 2.0f);
  EXPECT_FLOAT_EQ(sampledX(c, 1.0f), 3.0f);
}

// Keys at t = 1 and t = 3 (interval 2); per key (in-tangent, value, out-tangent).
Character cubicCharacter() {
  Channel ch;
  ch.node = 0;
  ch.path = ChannelPath::kTranslation;
  ch.interpolation = Interpolation::kCubicSpline;
  ch.components = 3;
  ch.times = {1.0f, 3.0f};
  ch.values = {9,  9, 9, 0, 0, 0, 1, 0, 0,   // key 0: a0 (unused), v0, b0
               -2, 0, 0, 4, 0, 0, 9, 9, 9};  // key 1: a1, v1, b1 (unused)
  return chain(1, {ch});
}

TEST(SampleClip, CubicSplineMatchesHandComputedHermite) {
  const Character c = cubicCharacter();
  auto x = [&](float t) {
    Pose pose = restPose(c);
    sampleClip(c, c.clips[0], t, pose);
    return pose.locals[0].translation.x;
  };
  EXPECT_FLOAT_EQ(x(1.0f), 0.0f);
  EXPECT_FLOAT_EQ(x(3.0f), 4.0f);
  EXPECT_FLOAT_EQ(x(0.0f), 0.0f);  // before the first key: its value, not its tangent
  EXPECT_FLOAT_EQ(x(5.0f), 4.0f);
  // s = 0.5: h00 = 0.5, h10 = 0.125, h01 = 0.5, h11 = -0.125, dt = 2:
  // 0.5*0 + 0.125*2*1 + 0.5*4 + (-0.125)*2*(-2) = 2.75
  EXPECT_NEAR(x(2.0f), 2.75f, 1e-6f);
  // s = 0.25: h00 = 0.84375, h10 = 0.140625, h01 = 0.15625, h11 = -0.046875:
  // 0.140625*2*1 + 0.15625*4 + (-0.046875)*2*(-2) = 1.09375
  EXPECT_NEAR(x(1.5f), 1.09375f, 1e-6f);
}

Channel rotationChannel(Interpolation interp, std::vector<float> times,
                        std::vector<glm::quat> keys) {
  Channel ch;
  ch.node = 0;
  ch.path = ChannelPath::kRotation;
  ch.interpolation = interp;
  ch.components = 4;
  ch.times = std::move(times);
  for (const glm::quat& q : keys) ch.values.insert(ch.values.end(), {q.x, q.y, q.z, q.w});
  return ch;
}

TEST(SampleClip, LinearRotationSlerpsAlongTheShortPath) {
  const glm::vec3 y(0, 1, 0);
  // The second key is stored negated: the same 90-degree rotation, in the other hemisphere.
  const glm::quat q90 = glm::angleAxis(kPi / 2, y);
  const Character c = chain(
      1, {rotationChannel(Interpolation::kLinear, {0.0f, 1.0f}, {glm::quat(1, 0, 0, 0), -q90})});
  for (float s : {0.25f, 0.5f, 0.75f}) {
    Pose pose = restPose(c);
    sampleClip(c, c.clips[0], s, pose);
    const glm::quat r = pose.locals[0].rotation;
    EXPECT_NEAR(glm::length(r), 1.0f, 1e-6f);
    // Slerp: constant angular speed; shortest path: 90 degrees in total, not 270.
    const float angle = std::abs(angleAbout(r.w < 0 ? -r : r, y));
    EXPECT_NEAR(angle, s * kPi / 2, 1e-5f) << "s = " << s;
  }
}

TEST(SampleClip, CubicRotationIsNormalised) {
  Channel ch =
      rotationChannel(Interpolation::kLinear, {0.0f, 1.0f},
                      {glm::quat(1, 0, 0, 0), glm::angleAxis(kPi / 2, glm::vec3(1, 0, 0))});
  ch.interpolation = Interpolation::kCubicSpline;
  std::vector<float> cubic;
  for (int k = 0; k < 2; ++k) {
    cubic.insert(cubic.end(), {0, 0, 0, 0});  // zero tangents
    cubic.insert(cubic.end(), ch.values.begin() + 4 * k, ch.values.begin() + 4 * k + 4);
    cubic.insert(cubic.end(), {0, 0, 0, 0});
  }
  ch.values = cubic;
  const Character c = chain(1, {ch});
  Pose pose = restPose(c);
  sampleClip(c, c.clips[0], 0.5f, pose);
  EXPECT_NEAR(glm::length(pose.locals[0].rotation), 1.0f, 1e-6f);
  // Zero tangents, s = 0.5: the raw blend is the average, normalised -> 45 degrees.
  EXPECT_NEAR(angleAbout(pose.locals[0].rotation, glm::vec3(1, 0, 0)), kPi / 4, 1e-5f);
}

TEST(SampleClip, WeightsChannelWritesItsNodesMorphSlot) {
  Channel ch;
  ch.node = 0;
  ch.path = ChannelPath::kWeights;
  ch.interpolation = Interpolation::kLinear;
  ch.components = 2;
  ch.times = {0.0f, 1.0f};
  ch.values = {0.0f, 0.0f, 1.0f, 0.5f};
  Character c = chain(2, {ch});
  // Slot 0 belongs to node 1, slot 1 (offset 1) to node 0: the channel must find slot 1.
  c.morphSlots = {{1, 1, 0, {0.25f}}, {0, 2, 1, {0.0f, 0.0f}}};
  c.morphWeightCount = 3;
  Pose pose = restPose(c);
  ASSERT_EQ(pose.morphWeights.size(), 3u);
  EXPECT_FLOAT_EQ(pose.morphWeights[0], 0.25f);
  sampleClip(c, c.clips[0], 0.5f, pose);
  EXPECT_FLOAT_EQ(pose.morphWeights[0], 0.25f);  // untouched
  EXPECT_FLOAT_EQ(pose.morphWeights[1], 0.5f);
  EXPECT_FLOAT_EQ(pose.morphWeights[2], 0.25f);
}

TEST(SampleClip, UntargetedNodesKeepThePoseTheyHad) {
  const Character c =
      chain(2, {translationChannel(Interpolation::kLinear, {0.0f, 1.0f}, {0.0f, 1.0f})});
  Pose pose = restPose(c);
  pose.locals[1].translation = glm::vec3(7.0f);
  sampleClip(c, c.clips[0], 0.5f, pose);
  EXPECT_EQ(pose.locals[1].translation, glm::vec3(7.0f));
}

// ---------------------------------------------------------------------------------------------
// Hierarchy, palette, skinning.

TEST(Hierarchy, ModelMatricesComposeParentFirst) {
  Character c = chain(3);
  c.nodes[0].rest.translation = glm::vec3(1, 0, 0);
  c.nodes[1].rest.rotation = glm::angleAxis(kPi / 2, glm::vec3(0, 0, 1));
  c.nodes[1].rest.translation = glm::vec3(0, 2, 0);
  c.nodes[2].rest.translation = glm::vec3(3, 0, 0);
  c.nodes[2].rest.scale = glm::vec3(2.0f);
  const Pose pose = restPose(c);
  std::vector<glm::mat4> model(3);
  computeModelMatrices(c, pose, model);
  const glm::mat4 m0 = glm::translate(glm::mat4(1), glm::vec3(1, 0, 0));
  const glm::mat4 m1 = m0 * glm::translate(glm::mat4(1), glm::vec3(0, 2, 0)) *
                       glm::rotate(glm::mat4(1), kPi / 2, glm::vec3(0, 0, 1));
  const glm::mat4 m2 = m1 * glm::translate(glm::mat4(1), glm::vec3(3, 0, 0)) *
                       glm::scale(glm::mat4(1), glm::vec3(2.0f));
  expectMatNear(model[0], m0, 1e-6f);
  expectMatNear(model[1], m1, 1e-6f);
  expectMatNear(model[2], m2, 1e-6f);
  // Node 2's origin: (1,0,0) + (0,2,0) + R90z * (3,0,0) = (1, 5, 0).
  expectVecNear(glm::vec3(model[2][3]), glm::vec3(1, 5, 0), 1e-5f);
}

TEST(Hierarchy, ImportedNodesAreParentBeforeChild) {
  for (const char* rel : {"SimpleSkin/SimpleSkin.gltf", "RiggedFigure/RiggedFigure.glb",
                          "RobotExpressive/RobotExpressive.glb", "KayKit_Knight/Knight.glb",
                          "Fox/Fox.glb", "CesiumMan/CesiumMan.glb"}) {
    const Character c = load(rel);
    ASSERT_FALSE(c.nodes.empty()) << rel;
    for (std::size_t i = 0; i < c.nodes.size(); ++i)
      EXPECT_TRUE(c.nodes[i].parent == kNoIndex || c.nodes[i].parent < i) << rel << " node " << i;
  }
}

// Two triangles, one morph slot with two targets, one joint that moves everything by (0,0,10).
Character morphCharacter() {
  Character c = chain(1);
  c.nodes[0].rest.translation = glm::vec3(0, 0, 10);
  c.palette = {{0, glm::mat4(1.0f)}};
  for (int i = 0; i < 3; ++i) {
    Vertex v;
    v.position = glm::vec3(float(i), 0, 0);
    v.normal = glm::vec3(0, 0, 1);
    c.vertices.push_back(v);
  }
  c.indices = {0, 1, 2};
  Primitive p;
  p.vertexCount = 3;
  p.indexCount = 3;
  p.morphSlot = 0;
  c.primitives.push_back(p);
  c.morphSlots = {{0, 2, 0, {0.0f, 0.0f}}};
  c.morphWeightCount = 2;
  c.morphDeltas.resize(6);
  for (int v = 0; v < 3; ++v) {
    c.morphDeltas[0 * 3 + v].position = glm::vec3(0, 1, 0);         // target 0: lift
    c.morphDeltas[1 * 3 + v].position = glm::vec3(0, 0, float(v));  // target 1: shear
    c.morphDeltas[1 * 3 + v].normal = glm::vec3(1, 0, 0);
  }
  return c;
}

TEST(SkinVertices, MorphWeightsApplyDeltasBeforeSkinning) {
  const Character c = morphCharacter();
  Pose pose = restPose(c);
  Posed rest = evaluate(c, pose);
  for (int v = 0; v < 3; ++v) expectVecNear(rest.skinned[v].position, glm::vec3(v, 0, 10), 1e-6f);
  pose.morphWeights = {0.5f, 2.0f};
  Posed posed = evaluate(c, pose);
  for (int v = 0; v < 3; ++v) {
    // base + 0.5 * (0,1,0) + 2 * (0,0,v), then the joint's (0,0,10).
    expectVecNear(posed.skinned[v].position, glm::vec3(v, 0.5f, 2.0f * v + 10.0f), 1e-6f);
    // (0,0,1) + 2 * (1,0,0), normalised.
    expectVecNear(posed.skinned[v].normal, glm::normalize(glm::vec3(2, 0, 1)), 1e-6f);
  }
}

TEST(SkinVertices, BlendsFourInfluencesAndNormalisesNormals) {
  Character c = chain(2);
  c.nodes[1].parent = kNoIndex;
  c.nodes[0].rest.translation = glm::vec3(2, 0, 0);
  c.nodes[1].rest.rotation = glm::angleAxis(kPi / 2, glm::vec3(0, 0, 1));
  c.palette = {{0, glm::mat4(1.0f)}, {1, glm::mat4(1.0f)}};
  Vertex v;
  v.position = glm::vec3(1, 0, 0);
  v.normal = glm::vec3(1, 0, 0);
  v.joints = glm::u16vec4(0, 1, 0, 0);
  v.weights = glm::vec4(0.25f, 0.75f, 0, 0);
  c.vertices = {v};
  Primitive p;
  p.vertexCount = 1;
  c.primitives = {p};
  const Posed posed = evaluate(c, restPose(c));
  // 0.25 * (3,0,0) + 0.75 * (0,1,0)
  expectVecNear(posed.skinned[0].position, glm::vec3(0.75f, 0.75f, 0), 1e-6f);
  expectVecNear(posed.skinned[0].normal, glm::normalize(glm::vec3(0.25f, 0.75f, 0)), 1e-6f);
}

TEST(SkinVertices, DegenerateNormalKeepsTheInputNormal) {
  Character c = morphCharacter();
  c.morphSlots.clear();
  c.morphWeightCount = 0;
  c.primitives[0].morphSlot = kNoIndex;
  c.vertices[0].normal = glm::vec3(0, 0, 3);  // not unit on input
  const Pose pose = restPose(c);
  std::vector<glm::mat4> zero(1, glm::mat4(0.0f));
  std::vector<SkinnedVertex> out(3);
  skinVertices(c, pose, zero, out);
  expectVecNear(out[0].normal, glm::vec3(0, 0, 1), 1e-6f);
  expectVecNear(out[0].position, glm::vec3(0), 1e-6f);
}

// ---------------------------------------------------------------------------------------------
// The shipped characters.

// SimpleSkin by hand: joints are node 1 (translation (0,1,0)) and its child node 2, both with
// inverse bind translate(0,-1,0); the clip rotates node 2 about Z through 0, 45, 90, 45, 0, 0,
// -45, -90, -90, -45, 0 degrees at t = 0, 0.5, ..., 5.5 (SOURCE.md).
TEST(SimpleSkin, JointMatricesByHand) {
  const Character c = load("SimpleSkin/SimpleSkin.gltf");
  ASSERT_EQ(c.palette.size(), 2u);
  ASSERT_EQ(c.clips.size(), 1u);
  const glm::mat4 up = glm::translate(glm::mat4(1), glm::vec3(0, 1, 0));
  const glm::mat4 down = glm::translate(glm::mat4(1), glm::vec3(0, -1, 0));
  expectMatNear(c.palette[0].inverseBind, down, 0.0f);
  expectMatNear(c.palette[1].inverseBind, down, 0.0f);
  EXPECT_EQ(c.nodes[c.palette[1].node].parent, c.palette[0].node);

  Pose pose = restPose(c);
  Posed rest = evaluate(c, pose);
  expectMatNear(rest.palette[0], glm::mat4(1.0f), 1e-6f);  // bind pose == rest pose
  expectMatNear(rest.palette[1], glm::mat4(1.0f), 1e-6f);

  const struct {
    float t, degrees;
  } keys[] = {{0.0f, 0},   {0.5f, 45}, {1.0f, 90},     {1.5f, 90},  {2.0f, 45},
              {2.5f, 0},   {3.0f, 0},  {3.5f, -45},    {4.0f, -90}, {4.5f, -90},
              {5.0f, -45}, {5.5f, 0},  {0.25f, 22.5f}, {7.0f, 0}};
  for (const auto& key : keys) {
    sampleClip(c, c.clips[0], key.t, pose);
    const Posed posed = evaluate(c, pose);
    const glm::mat4 bend =
        up * glm::rotate(glm::mat4(1), key.degrees * kPi / 180.0f, glm::vec3(0, 0, 1)) * down;
    expectMatNear(posed.palette[0], glm::mat4(1.0f), 1e-5f);
    // The file stores the 45-degree keys to 3 decimals (0.383, 0.924): ~0.03 degrees off.
    expectMatNear(posed.palette[1], bend, 1e-3f);
  }
  // At 90 degrees the top corner (0.5, 2, 0), bound fully to joint 2, swings to (-1, 1.5, 0);
  // the vertex at height 1.5 (weights 0.25 / 0.75) lands at the 0.75-weighted blend.
  sampleClip(c, c.clips[0], 1.0f, pose);
  const Posed posed = evaluate(c, pose);
  for (std::size_t v = 0; v < c.vertices.size(); ++v) {
    const glm::vec3 p = c.vertices[v].position;
    const glm::vec3 swung(-(p.y - 1.0f), 1.0f + p.x, 0.0f);
    const float w1 = c.vertices[v].joints.y == 1 ? c.vertices[v].weights.y : 0.0f;
    expectVecNear(posed.skinned[v].position, (1.0f - w1) * p + w1 * swung, 1e-3f);
    if (p == glm::vec3(0.5f, 2.0f, 0.0f))
      expectVecNear(posed.skinned[v].position, {-1, 1.5f, 0}, 1e-3f);
  }
}

// At rest, model * inverseBind is one common matrix for every skinned joint when the file's
// rest pose is its bind pose: identity for SimpleSkin, Fox and Knight, the Z_UP root for the
// COLLADA exports (RiggedFigure, CesiumMan). Skinning then reproduces that matrix times the
// bind positions. RobotExpressive's rest pose is not its bind pose (see its SOURCE.md), so it is
// not listed.
TEST(RestPose, SkinningReproducesBindPose) {
  for (const char* rel : {"SimpleSkin/SimpleSkin.gltf", "RiggedFigure/RiggedFigure.glb",
                          "CesiumMan/CesiumMan.glb", "Fox/Fox.glb", "KayKit_Knight/Knight.glb"}) {
    const Character c = load(rel);
    const Posed rest = evaluate(c, restPose(c));
    int common = -1;
    for (std::size_t i = 0; i < c.palette.size(); ++i) {
      if (c.palette[i].inverseBind == glm::mat4(1.0f)) continue;  // rigid entries
      if (common < 0) common = int(i);
      expectMatNear(rest.palette[i], rest.palette[std::size_t(common)], 2e-5f);
    }
    ASSERT_GE(common, 0) << rel;
    const glm::mat4 m = rest.palette[std::size_t(common)];
    float size = 0.0f;
    for (const Vertex& v : c.vertices) size = std::max(size, glm::length(v.position));
    for (std::size_t v = 0; v < c.vertices.size(); ++v) {
      const Vertex& in = c.vertices[v];
      if (c.palette[in.joints.x].inverseBind == glm::mat4(1.0f)) continue;
      const glm::vec3 expected = glm::vec3(m * glm::vec4(in.position, 1.0f));
      ASSERT_NEAR(glm::length(rest.skinned[v].position - expected), 0.0f, 1e-4f * size)
          << rel << " vertex " << v;
    }
    if (std::string(rel).starts_with("SimpleSkin") || std::string(rel).starts_with("Fox"))
      expectMatNear(m, glm::mat4(1.0f), 2e-5f);
  }
}

TEST(RestPose, RigidMeshesFollowTheirNode) {
  const Character c = load("RobotExpressive/RobotExpressive.glb");
  const Posed rest = evaluate(c, restPose(c));
  std::size_t checked = 0;
  for (const Primitive& p : c.primitives) {
    const Vertex& in = c.vertices[p.firstVertex];
    const PaletteEntry& e = c.palette[in.joints.x];
    if (e.inverseBind != glm::mat4(1.0f)) continue;
    const glm::vec3 expected = glm::vec3(rest.model[e.node] * glm::vec4(in.position, 1.0f));
    expectVecNear(rest.skinned[p.firstVertex].position, expected, 1e-4f);
    ++checked;
  }
  EXPECT_EQ(checked, 15u);
}

// Every clip of every character samples to finite, unit rotations and finite positions.
TEST(SampleClip, ShippedClipsStayFinite) {
  for (const char* rel : {"RiggedFigure/RiggedFigure.glb", "CesiumMan/CesiumMan.glb",
                          "RobotExpressive/RobotExpressive.glb", "Fox/Fox.glb"}) {
    const Character c = load(rel);
    for (const Clip& clip : c.clips) {
      Pose pose = restPose(c);
      for (float f : {0.0f, 0.33f, 0.5f, 0.9f, 1.0f}) {
        sampleClip(c, clip, f * clip.duration, pose);
        for (const Transform& t : pose.locals) {
          ASSERT_NEAR(glm::length(t.rotation), 1.0f, 1e-4f) << rel << " " << clip.name;
          ASSERT_TRUE(std::isfinite(t.translation.x + t.translation.y + t.translation.z));
        }
        for (float w : pose.morphWeights) ASSERT_TRUE(std::isfinite(w));
        const Posed posed = evaluate(c, pose);
        for (const SkinnedVertex& v : posed.skinned) {
          ASSERT_TRUE(std::isfinite(v.position.x + v.position.y + v.position.z));
          ASSERT_NEAR(glm::length(v.normal), 1.0f, 1e-3f);
        }
      }
    }
  }
}

// RobotExpressive's clips all carry weights channels for the three face meshes, but every key
// is 0 (the expressions are meant to be driven by hand). So: the channels overwrite whatever
// the pose held, and hand-set expression weights move the face through its real deltas.
TEST(SampleClip, RobotExpressiveWeightsChannelsAndExpressions) {
  const Character c = load("RobotExpressive/RobotExpressive.glb");
  ASSERT_EQ(c.morphWeightCount, 9u);
  Pose pose = restPose(c);
  std::fill(pose.morphWeights.begin(), pose.morphWeights.end(), 0.7f);
  sampleClip(c, c.clips[c.findClip("Wave")], 1.0f, pose);
  for (float w : pose.morphWeights) EXPECT_EQ(w, 0.0f);

  const Posed neutral = evaluate(c, pose);
  std::fill(pose.morphWeights.begin(), pose.morphWeights.end(), 1.0f);
  const Posed expressive = evaluate(c, pose);
  std::size_t moved = 0, movedElsewhere = 0;
  for (const Primitive& p : c.primitives)
    for (std::uint32_t v = p.firstVertex; v < p.firstVertex + p.vertexCount; ++v) {
      const bool differs =
          glm::length(expressive.skinned[v].position - neutral.skinned[v].position) > 1e-6f;
      (p.morphSlot != kNoIndex ? moved : movedElsewhere) += differs;
    }
  EXPECT_GT(moved, 0u);
  EXPECT_EQ(movedElsewhere, 0u);
}

}  // namespace
}  // namespace vantage
