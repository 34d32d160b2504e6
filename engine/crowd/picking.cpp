#include "crowd/picking.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "crowd/embree_mesh.h"
#include "crowd/reference.h"

namespace vantage {
namespace {

// Entry distance of the ray into the sphere, or a negative value when it misses.
float enterSphere(const glm::vec3& o, const glm::vec3& d, const BoundingSphere& s) {
  const glm::vec3 oc = o - s.center;
  const float b = glm::dot(oc, d), c = glm::dot(oc, oc) - s.radius * s.radius;
  const float disc = b * b - c;
  if (disc < 0.0f) return -1.0f;
  const float far = -b + std::sqrt(disc);
  if (far < 0.0f) return -1.0f;
  return std::max(-b - std::sqrt(disc), 0.0f);
}

// Distance to the posed character's nearest triangle along the ray, or INFINITY.
float hitPosed(RTCDevice device, const Crowd& crowd, const Instance& in, const GlobalCamera& camera,
               const glm::vec3& o, const glm::vec3& d) {
  const PosedMesh mesh = posedCharacter(crowd, in, camera);
  if (mesh.indices.empty()) return INFINITY;
  RTCScene scene = rtcNewScene(device);
  attachTriangles(device, scene, mesh.positions, mesh.indices);
  rtcCommitScene(scene);
  const RayHit hit = castRay(scene, o, d);
  rtcReleaseScene(scene);
  return hit.distance;
}

}  // namespace

std::optional<PickResult> pickCharacter(const Crowd& crowd, const GlobalCamera& camera,
                                        const glm::vec3& origin, const glm::vec3& direction) {
  std::vector<std::pair<float, std::uint32_t>> entered;
  for (std::uint32_t i = 0; i < crowd.instances.size(); ++i) {
    const Instance& in = crowd.instances[i];
    const float t = enterSphere(origin, direction, worldBound(crowd.archetypes[in.archetype], in));
    if (t >= 0.0f) entered.push_back({t, i});
  }
  std::sort(entered.begin(), entered.end());
  RTCDevice device = rtcNewDevice(nullptr);
  if (!device) return std::nullopt;
  std::optional<PickResult> best;
  for (const auto& [enter, i] : entered) {
    if (best && enter > best->distance) break;  // every later character starts farther away
    const float t = hitPosed(device, crowd, crowd.instances[i], camera, origin, direction);
    if (t < INFINITY && (!best || t < best->distance)) best = PickResult{i, t};
  }
  rtcReleaseDevice(device);
  return best;
}

void pixelRay(const GlobalCamera& camera, float x, float y, float width, float height,
              glm::vec3* origin, glm::vec3* direction) {
  const glm::mat4 inverse = glm::inverse(camera.projection(width / std::max(height, 1.0f)) * camera.view());
  const glm::vec2 ndc(2.0f * (x + 0.5f) / width - 1.0f, 2.0f * (y + 0.5f) / height - 1.0f);
  const glm::vec4 nearPoint = inverse * glm::vec4(ndc, 0.0f, 1.0f);
  const glm::vec4 farPoint = inverse * glm::vec4(ndc, 1.0f, 1.0f);
  *origin = glm::vec3(nearPoint) / nearPoint.w;
  *direction = glm::normalize(glm::vec3(farPoint) / farPoint.w - *origin);
}

}  // namespace vantage
