// The LOD chain: meshoptimizer for the middle level, a crossed-quad stick figure for the far one. The generator emits shared (indexed) vertices from the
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

// Two crossed quads along a bone from `a` to `b`, `width` wide, rigidly bound to `joint`: from
// any side the segment shows as a strip, so limbs (arms up, arms down) still read at a distance.
void addCrossedQuads(Region& r, const glm::vec3& a, const glm::vec3& b, float width, Joint joint) {
  const glm::vec3 axis = glm::normalize(b - a);
  const glm::vec3 ref = std::abs(axis.z) < 0.9f ? glm::vec3(0, 0, 1) : glm::vec3(1, 0, 0);
  const glm::vec3 across[2] = {glm::normalize(glm::cross(axis, ref)),
                               glm::normalize(glm::cross(axis, glm::cross(axis, ref)))};
  for (const glm::vec3& side : across) {
    const glm::vec3 h = 0.5f * width * side;
    const glm::vec3 normal = glm::normalize(glm::cross(axis, side));
    const std::uint32_t base = std::uint32_t(r.vertices.size());
    for (const glm::vec3& p : {a - h, a + h, b + h, b - h}) {
      BodyVertex v;
      v.position = p;
      v.normal = normal;
      v.joints = {std::uint8_t(joint), 0, 0, 0};
      v.weights = {1.0f, 0.0f, 0.0f, 0.0f};
      r.vertices.push_back(v);
    }
    for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) r.indices.push_back(base + i);
  }
}

// The far level: 4 triangles per body segment, about 50 in all, bound rigidly to the segment's
// joint.
Body stickFigure(const Skeleton& sk) {
  const auto& at = sk.position;
  const float m = sk.scale;
  Body body;
  auto seg = [&](RegionKind region, Joint from, Joint to, float width, Joint bind) {
    addCrossedQuads(body[region], at[from], at[to], width * m, bind);
  };
  seg(kTrousers, kHips, kSpine, 0.30f, kHips);
  seg(kShirt, kSpine, kNeck, 0.34f, kChest);
  addCrossedQuads(body[kSkin], at[kNeck], at[kHead] + glm::vec3(0.0f, 0.205f * m, 0.0f), 0.2f * m, kHead);
  for (int side = 0; side < 2; ++side) {
    const bool l = side == 0;
    seg(kShirt, l ? kUpperArmL : kUpperArmR, l ? kLowerArmL : kLowerArmR, 0.10f, l ? kUpperArmL : kUpperArmR);
    seg(kShirt, l ? kLowerArmL : kLowerArmR, l ? kHandL : kHandR, 0.09f, l ? kLowerArmL : kLowerArmR);
    seg(kTrousers, l ? kUpperLegL : kUpperLegR, l ? kLowerLegL : kLowerLegR, 0.15f, l ? kUpperLegL : kUpperLegR);
    seg(kTrousers, l ? kLowerLegL : kLowerLegR, l ? kFootL : kFootR, 0.12f, l ? kLowerLegL : kLowerLegR);
    const Joint foot = l ? kFootL : kFootR;
    const glm::vec3 toe(at[foot].x, 0.02f * m, at[foot].z + 0.14f * m);  // stays above the floor
    addCrossedQuads(body[kShoes], at[foot], toe, 0.1f * m, foot);
  }
  return body;
}

}  // namespace

std::array<Body, kLodCount> buildLods(Body body, const Skeleton& skeleton) {
  // LOD1: meshoptimizer at 8 % of the triangles (drawn 60-135 pixels tall); LOD2: the stick figure.
  std::array<Body, kLodCount> lods;
  for (Region& r : body) optimise(r);
  lods[0] = std::move(body);
  for (int region = 0; region < kRegionCount; ++region)
    lods[1][region] = simplified(lods[0][region], 0.08f, 0.1f);
  lods[2] = stickFigure(skeleton);
  // Keep the far level inside the full body's height: no quad corner below the floor or above
  // the head (the bound and the floor contact stay those of LOD0).
  float top = 0.0f;
  for (const Region& r : lods[0])
    for (const BodyVertex& v : r.vertices) top = std::max(top, v.position.y);
  for (Region& r : lods[2])
    for (BodyVertex& v : r.vertices) v.position.y = std::clamp(v.position.y, 0.0f, top);
  return lods;
}

}  // namespace vantage::humanoid
