#include "crowd/placement.h"

#include "anim/pose.h"
#include "crowd/embree_mesh.h"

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
  std::vector<glm::vec3> positions;
  float top = -INFINITY;
  for (const SkinnedVertex& v : verts) {
    positions.push_back(v.position);
    top = std::max(top, v.position.y);
  }
  attachTriangles(device, scene, positions, tris);
  rtcCommitScene(scene);

  std::vector<Seat> seats;
  for (const SeatCandidate& c : candidates) {
    const RayHit hit = castRay(scene, glm::vec3(c.x, top + 10.0f, c.z), glm::vec3(0.0f, -1.0f, 0.0f));
    if (hit.geometry == RTC_INVALID_GEOMETRY_ID) continue;
    seats.push_back({glm::vec3(c.x, top + 10.0f - hit.distance, c.z), c.yaw});
  }
  rtcReleaseScene(scene);
  rtcReleaseDevice(device);
  if (seats.empty()) return Error{stadium.sourcePath + ": no seat ray hits the stadium"};
  return seats;
}

}  // namespace vantage
