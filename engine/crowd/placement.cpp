#include "crowd/placement.h"

#include <embree3/rtcore.h>

#include "anim/pose.h"

namespace vantage {

Result<std::vector<Seat>> placeOnStadium(const Character& stadium,
                                         const std::vector<SeatCandidate>& candidates) {
  // The stands in the rest pose, in model space.
  const std::vector<SkinnedVertex> verts = restVertices(stadium);
  std::vector<std::uint32_t> tris;
  for (const Primitive& p : stadium.primitives)
    if (p.lod == 0) tris.insert(tris.end(), stadium.indices.begin() + p.firstIndex, stadium.indices.begin() + p.firstIndex + p.indexCount);
  if (tris.empty()) return Error{stadium.sourcePath + ": the stadium has no triangles"};

  RTCDevice device = rtcNewDevice(nullptr);
  if (!device) return Error{"Embree: cannot create a device"};
  RTCScene scene = rtcNewScene(device);
  RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                        3 * sizeof(float), verts.size()));
  float top = -INFINITY;
  for (std::size_t i = 0; i < verts.size(); ++i) {
    v[3 * i] = verts[i].position.x, v[3 * i + 1] = verts[i].position.y, v[3 * i + 2] = verts[i].position.z;
    top = std::max(top, verts[i].position.y);
  }
  auto* idx = static_cast<std::uint32_t*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                   3 * sizeof(std::uint32_t), tris.size() / 3));
  std::copy(tris.begin(), tris.end(), idx);
  rtcCommitGeometry(g);
  rtcAttachGeometry(scene, g);
  rtcReleaseGeometry(g);
  rtcCommitScene(scene);

  std::vector<Seat> seats;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  for (const SeatCandidate& c : candidates) {
    RTCRayHit rh{};
    rh.ray.org_x = c.x, rh.ray.org_y = top + 10.0f, rh.ray.org_z = c.z;
    rh.ray.dir_y = -1.0f;
    rh.ray.tfar = INFINITY;
    rh.ray.mask = 0xFFFFFFFFu;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene, &context, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;
    seats.push_back({glm::vec3(c.x, top + 10.0f - rh.ray.tfar, c.z), c.yaw});
  }
  rtcReleaseScene(scene);
  rtcReleaseDevice(device);
  if (seats.empty()) return Error{stadium.sourcePath + ": no seat ray hits the stadium"};
  return seats;
}

}  // namespace vantage
