// Embree helpers shared by the crowd's ray casts (seat placement, picking) and the culling
// oracle test. Header-only; the includer links Embree.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>

#include <embree3/rtcore.h>
#include <glm/glm.hpp>

namespace vantage {

// Attaches a triangle mesh to `scene` (to be committed by the caller); returns its geometry id
// (ids follow attachment order).
inline unsigned attachTriangles(RTCDevice device, RTCScene scene, std::span<const glm::vec3> positions,
                                std::span<const std::uint32_t> indices) {
  RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                        3 * sizeof(float), positions.size()));
  for (std::size_t i = 0; i < positions.size(); ++i)
    v[3 * i] = positions[i].x, v[3 * i + 1] = positions[i].y, v[3 * i + 2] = positions[i].z;
  auto* idx = static_cast<std::uint32_t*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                   3 * sizeof(std::uint32_t), indices.size() / 3));
  std::copy(indices.begin(), indices.end(), idx);
  rtcCommitGeometry(g);
  const unsigned id = rtcAttachGeometry(scene, g);
  rtcReleaseGeometry(g);
  return id;
}

// The nearest hit along a ray: its distance and geometry id (RTC_INVALID_GEOMETRY_ID: none).
struct RayHit {
  float distance = INFINITY;
  unsigned geometry = RTC_INVALID_GEOMETRY_ID;
};

inline RayHit castRay(RTCScene scene, const glm::vec3& origin, const glm::vec3& direction,
                      float maxDistance = INFINITY) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh{};
  rh.ray.org_x = origin.x, rh.ray.org_y = origin.y, rh.ray.org_z = origin.z;
  rh.ray.dir_x = direction.x, rh.ray.dir_y = direction.y, rh.ray.dir_z = direction.z;
  rh.ray.tfar = maxDistance;
  rh.ray.mask = 0xFFFFFFFFu;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return {};
  return {rh.ray.tfar, rh.hit.geomID};
}

}  // namespace vantage
