// Internal to vantage_humanoid: the rest-pose skeleton and the LOD0 body mesh built from params,
// and the LOD chain. Format-independent; gltf_out.cpp turns it into glTF.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "humanoid.h"

namespace vantage::humanoid {

// Joint positions in model space (rest pose: T-pose, every joint rotation identity).
struct Skeleton {
  std::array<glm::vec3, kJointCount> position{};
  float scale = 1.0f;  // metres per unit of the default figure (1 at the default height)
};

struct BodyVertex {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f, 1.0f, 0.0f};
  std::array<std::uint8_t, 4> joints{};  // unused slots are joint 0 with weight 0
  glm::vec4 weights{1.0f, 0.0f, 0.0f, 0.0f};
};

// One material's geometry: closed, outward-facing (counter-clockwise) triangle meshes.
struct Region {
  std::vector<BodyVertex> vertices;
  std::vector<std::uint32_t> indices;
};

enum RegionKind : std::uint8_t { kSkin, kShirt, kTrousers, kShoes, kRegionCount };
inline constexpr std::array<const char*, kRegionCount> kRegionNames = {"skin", "shirt", "trousers",
                                                                       "shoes"};

using Body = std::array<Region, kRegionCount>;

// Preconditions: validate(params) succeeded.
Skeleton buildSkeleton(const HumanoidParams& params);
Body buildBody(const HumanoidParams& params, const Skeleton& skeleton);

// lods[0] is `body` (vertex-cache and fetch optimised), lods[1] is simplified to about 1/4 of its
// triangles region by region (meshoptimizer), lods[2] is a stick figure of crossed quads, about
// 50 triangles, that still shows the pose from any side.
std::array<Body, kLodCount> buildLods(Body body, const Skeleton& skeleton);

}  // namespace vantage::humanoid
