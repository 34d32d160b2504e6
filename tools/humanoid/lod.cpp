// The LOD chain, built with meshoptimizer. The generator emits shared (indexed) vertices from the
// start, so meshopt_generateVertexRemap would find nothing to merge and is not used. Simplifying
// by edge collapse keeps a subset of the original vertices, so their skin weights and smooth
// normals stay valid as they are.
#include <algorithm>
#include <utility>
#include <vector>

#include <meshoptimizer.h>

#include "body.h"

namespace vantage::humanoid {
namespace {

// Vertex cache order for the indices, then vertices reordered to first use (which also drops
// vertices that no triangle references any more).
void optimise(Region& r) {
  std::vector<std::uint32_t> indices(r.indices.size());
  meshopt_optimizeVertexCache(indices.data(), r.indices.data(), r.indices.size(),
                              r.vertices.size());
  std::vector<BodyVertex> vertices(r.vertices.size());
  const std::size_t used =
      meshopt_optimizeVertexFetch(vertices.data(), indices.data(), indices.size(),
                                  r.vertices.data(), r.vertices.size(), sizeof(BodyVertex));
  vertices.resize(used);
  r.vertices = std::move(vertices);
  r.indices = std::move(indices);
}

// `ratio` of the triangles, or fewer triangles where the error bound (relative to the region's
// extent) stops the simplifier first.
Region simplified(const Region& src, float ratio, float maxError) {
  Region out;
  out.vertices = src.vertices;
  out.indices.resize(src.indices.size());
  const std::size_t target =
      std::max<std::size_t>(3, std::size_t(float(src.indices.size() / 3) * ratio) * 3);
  float error = 0.0f;
  const std::size_t n = meshopt_simplify(out.indices.data(), src.indices.data(), src.indices.size(),
                                         &src.vertices[0].position.x, src.vertices.size(),
                                         sizeof(BodyVertex), target, maxError, 0, &error);
  out.indices.resize(n);
  optimise(out);
  return out;
}

}  // namespace

std::array<Body, kLodCount> buildLods(Body body) {
  // Error bounds are generous: the far LODs exist to be cheap at a few dozen pixels tall.
  constexpr std::array<float, kLodCount> kRatio = {1.0f, 0.25f, 1.0f / 16.0f};
  constexpr std::array<float, kLodCount> kMaxError = {0.0f, 0.05f, 0.25f};
  std::array<Body, kLodCount> lods;
  for (Region& r : body) optimise(r);
  lods[0] = std::move(body);
  for (int lod = 1; lod < kLodCount; ++lod)
    for (int region = 0; region < kRegionCount; ++region)
      lods[lod][region] = simplified(lods[0][region], kRatio[lod], kMaxError[lod]);
  return lods;
}

}  // namespace vantage::humanoid
