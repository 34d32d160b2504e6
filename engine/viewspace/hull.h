// Convex hull of unit vectors (key directions on one view sphere), through Qhull.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "core/result.h"
#include "viewspace/view_space.h"

namespace vantage {

// Triangulated hull, each triangle counter-clockwise seen from outside. Errors when there are
// fewer than 4 points, the points are coplanar, or the hull does not strictly contain the
// origin (the directions do not surround the look-at point).
Result<std::vector<HullTriangle>> convexHullOfUnitVectors(const std::vector<glm::dvec3>& points);

}  // namespace vantage
