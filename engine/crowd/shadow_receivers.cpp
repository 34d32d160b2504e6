#include "crowd/shadow_receivers.h"

#include <algorithm>
#include <cmath>

namespace vantage {
namespace {

// Casters' nearest depths on a grid over the light's clip square [-1, 1]^2.
class DepthGrid {
 public:
  static constexpr int kSize = 256;
  DepthGrid() : nearest_(kSize * kSize, INFINITY) {}

  int cell(float ndc) const {
    const float u = std::clamp(ndc * 0.5f + 0.5f, 0.0f, 1.0f);  // outside the map: its border cells
    return std::min(int(u * float(kSize)), kSize - 1);
  }
  // Every cell the box [lo, hi] touches takes `depth` if it is nearer.
  void cover(glm::vec2 lo, glm::vec2 hi, float depth) {
    for (int y = cell(lo.y); y <= cell(hi.y); ++y)
      for (int x = cell(lo.x); x <= cell(hi.x); ++x) {
        float& nearest = nearest_[y * kSize + x];
        nearest = std::min(nearest, depth);
      }
  }
  // Whether some cell the box touches holds a caster nearer than `depth`.
  bool anyNearer(glm::vec2 lo, glm::vec2 hi, float depth) const {
    for (int y = cell(lo.y); y <= cell(hi.y); ++y)
      for (int x = cell(lo.x); x <= cell(hi.x); ++x)
        if (nearest_[y * kSize + x] < depth) return true;
    return false;
  }

 private:
  std::vector<float> nearest_;
};

}  // namespace

std::vector<bool> shadowReceivers(std::span<const glm::vec3> positions,
                                  std::span<const std::uint32_t> indices,
                                  std::span<const BoundingSphere> casters,
                                  const glm::mat4& lightViewProj, float margin) {
  // No casters, no shadow: nothing to test (with a wide margin each triangle would scan the
  // whole grid: without shadows the scene renderer's margin is a 1x1 map's 8 texels).
  if (casters.empty()) return std::vector<bool>(indices.size() / 3, false);
  // A sphere of radius r spans r times each row's length in an affine (orthographic) projection.
  const glm::mat4 t = glm::transpose(lightViewProj);
  const glm::vec3 scale(glm::length(glm::vec3(t[0])), glm::length(glm::vec3(t[1])),
                        glm::length(glm::vec3(t[2])));
  auto project = [&](const glm::vec3& p) { return glm::vec3(lightViewProj * glm::vec4(p, 1.0f)); };
  DepthGrid grid;
  for (const BoundingSphere& s : casters) {
    const glm::vec3 c = project(s.center), r = s.radius * scale;
    if (!(std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z) && std::isfinite(r.x)))
      grid.cover(glm::vec2(-1.0f), glm::vec2(1.0f), -INFINITY);  // anywhere, nearest of all
    else
      grid.cover(glm::vec2(c) - glm::vec2(r), glm::vec2(c) + glm::vec2(r), c.z - r.z);
  }
  std::vector<bool> out(indices.size() / 3, false);
  for (std::size_t i = 0; i < out.size(); ++i) {
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    bool valid = true;
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = indices[3 * i + k];
      valid = valid && v < positions.size();
      if (!valid) break;
      const glm::vec3 p = project(positions[v]);
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
    // Not a triangle of these positions, or not finite: keep it shadowed.
    if (!valid || !(std::isfinite(lo.x) && std::isfinite(lo.y) && std::isfinite(hi.x) &&
                    std::isfinite(hi.y) && std::isfinite(hi.z))) {
      out[i] = true;
      continue;
    }
    out[i] = grid.anyNearer(glm::vec2(lo) - margin, glm::vec2(hi) + margin, hi.z);
  }
  return out;
}

}  // namespace vantage
