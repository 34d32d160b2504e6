#include "crowd/reference.h"

#include <algorithm>
#include <cmath>

#include "viewspace/evaluator.h"

namespace vantage {

Frustum frustumFromViewProj(const glm::mat4& m) {
  // Rows of the matrix (GLM is column-major: m[col][row]).
  auto row = [&](int r) { return glm::vec4(m[0][r], m[1][r], m[2][r], m[3][r]); };
  const glm::vec4 r0 = row(0), r1 = row(1), r2 = row(2), r3 = row(3);
  Frustum f;
  f.planes = {r3 + r0, r3 - r0, r3 + r1, r3 - r1, r2, r3 - r2};  // depth 0..1: near is r2
  for (glm::vec4& p : f.planes) p /= glm::length(glm::vec3(p));
  return f;
}

bool sphereIntersectsFrustum(const Frustum& f, const glm::vec3& c, float radius) {
  for (const glm::vec4& p : f.planes)
    if (glm::dot(glm::vec3(p), c) + p.w < -radius) return false;
  return true;
}

BoundingSphere worldBound(const Archetype& a, const Instance& in) {
  const glm::vec3 c = glm::vec3(placementMatrix(in) * glm::vec4(a.bound.center, 1.0f));
  return {c, a.bound.radius * in.scale};
}

std::uint32_t chooseLod(float px, std::uint32_t previous, std::uint32_t lodCount,
                        const LodThresholds& t) {
  const std::uint32_t last = std::min<std::uint32_t>(lodCount, 3) - 1;
  auto level = [&](float factor) {
    for (std::uint32_t k = 0; k < last; ++k)
      if (px >= t.pixels[k] * factor) return k;
    return last;
  };
  std::uint32_t lod = std::min(previous, last);
  if (level(1.0f - kLodHysteresis) > lod) lod = level(1.0f - kLodHysteresis);       // coarser
  else if (level(1.0f + kLodHysteresis) < lod) lod = level(1.0f + kLodHysteresis);  // finer
  return lod;
}

float projectedRadiusPixels(const GlobalCamera& camera, float viewportHeight,
                            const BoundingSphere& s) {
  const float d = glm::length(s.center - camera.position);
  if (d <= s.radius) return 1e9f;  // the camera is inside the bound
  const float t = std::tan(glm::radians(camera.fovYDegrees) * 0.5f);
  return s.radius / (d * t) * 0.5f * viewportHeight;
}

namespace {

float wrapPi(float a) {
  const float twoPi = 6.28318530718f;
  a = std::fmod(a + 3.14159265359f, twoPi);
  if (a < 0.0f) a += twoPi;
  return a - 3.14159265359f;
}

}  // namespace

float waveAzimuth(const Crowd& crowd, const glm::vec3& point) {
  const glm::vec3 d = point - crowd.waveCenter;
  return std::atan2(d.x, d.z);
}

ViewCamera mapCamera(const Crowd& crowd, const Instance& in, const GlobalCamera& camera) {
  const Archetype& a = crowd.archetypes[in.archetype];
  if (in.mapping == MappingKind::kWave) {
    const float phi =
        wrapPi(waveAzimuth(crowd, in.position) - waveAzimuth(crowd, camera.lookAt) + in.phase);
    // Ahead of the look-at (phi > 0) the crest has yet to come: the path's first half.
    return waveCamera(a.waveSamples, std::clamp(0.5f - phi / in.waveWidth, 0.0f, 1.0f));
  }
  // Rigid: the global camera in the character's frame, looking at the view space's centre.
  const glm::mat4 toLocal = glm::inverse(placementMatrix(in));
  const glm::vec3 p = glm::vec3(toLocal * glm::vec4(camera.position, 1.0f));
  const glm::vec3 lookAt = a.viewSpace->defaultLookAt();
  const glm::vec3 offset = lookAt - p;
  const float d = glm::length(offset);
  ViewCamera c;
  c.lookAt = lookAt;
  c.direction = d > 1e-6f ? offset / d : a.viewSpace->keyViews()[0].direction;
  c.distance = d;
  c.time = camera.time + in.phase;
  return c;
}

PosedMesh posedCharacter(const Crowd& crowd, const Instance& in, const GlobalCamera& camera) {
  const Archetype& a = crowd.archetypes[in.archetype];
  const Character& c = *a.character;
  Evaluation e;
  prepareEvaluation(c, e);
  evaluate(c, *a.viewSpace, mapCamera(crowd, in, camera), a.stencil, e);
  std::vector<SkinnedVertex> skinned(c.vertices.size());
  skinVertices(c, e.pose, e.palette, skinned);
  PosedMesh m;
  const glm::mat4 placement = placementMatrix(in);
  m.positions.reserve(skinned.size());
  for (const SkinnedVertex& v : skinned) m.positions.push_back(glm::vec3(placement * glm::vec4(v.position, 1.0f)));
  for (const Primitive& p : c.primitives)
    if (p.lod == 0) m.indices.insert(m.indices.end(), c.indices.begin() + p.firstIndex, c.indices.begin() + p.firstIndex + p.indexCount);
  return m;
}

}  // namespace vantage
