#include "viewspace/hull.h"

#include <cstdio>
#include <memory>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace vantage {

Result<std::vector<HullTriangle>> convexHullOfUnitVectors(const std::vector<glm::dvec3>& points) {
  if (points.size() < 4)
    return Error{"barycentric weighting needs at least 4 key views around the look-at point (has " +
                 std::to_string(points.size()) + ")"};
  std::vector<coordT> coords;
  for (const glm::dvec3& p : points) coords.insert(coords.end(), {p.x, p.y, p.z});

  // Qhull reports problems on a stream; they become our error message instead.
  std::unique_ptr<FILE, int (*)(FILE*)> sink(std::fopen("/dev/null", "w"), &std::fclose);
  if (!sink) return Error{"barycentric weighting: cannot open /dev/null for Qhull's messages"};
  qhT qhData;
  qhT* qh = &qhData;
  qh_zero(qh, sink.get());
  char options[] = "qhull Qt";  // Qt: triangulate facets with more than three vertices
  const int code = qh_new_qhull(qh, 3, static_cast<int>(points.size()), coords.data(), False,
                                options, nullptr, sink.get());
  std::vector<HullTriangle> triangles;
  bool surrounds = true;
  if (code == 0) {
    facetT* facet;
    FORALLfacets {
      std::uint32_t ids[3];
      int n = 0;
      vertexT *vertex, **vertexp;
      FOREACHvertex_(facet->vertices) {
        if (n < 3) ids[n] = static_cast<std::uint32_t>(qh_pointid(qh, vertex->point));
        ++n;
      }
      if (n != 3) continue;
      // Qhull's facet hyperplane: outward unit normal n and offset o with n.x + o = 0 on the
      // face. The origin lies strictly inside the hull iff o < 0 for every facet.
      const glm::dvec3 outward(facet->normal[0], facet->normal[1], facet->normal[2]);
      if (facet->offset > -1e-6) surrounds = false;
      const glm::dvec3 a = points[ids[0]], b = points[ids[1]], c = points[ids[2]];
      if (glm::dot(glm::cross(b - a, c - a), outward) < 0.0) std::swap(ids[1], ids[2]);
      triangles.push_back({ids[0], ids[1], ids[2]});
    }
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  if (code != 0 || triangles.empty())
    return Error{"barycentric weighting: the key directions are coplanar (no convex hull)"};
  if (!surrounds)
    return Error{"barycentric weighting: the key directions do not surround the look-at point "
                 "(their convex hull must contain it)"};
  return triangles;
}

}  // namespace vantage
