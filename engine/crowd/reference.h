// The CPU reference of every per-frame crowd pass: frustum culling of conservative bounds, LOD
// choice, path mapping (global camera -> local camera), and — through viewspace/evaluator.h —
// stencils and skin palettes. GPU passes are tested against these functions.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "crowd/crowd.h"
#include "viewspace/stencil.h"

namespace vantage {

// Six planes (a, b, c, d) with a·x + b·y + c·z + d >= 0 inside, normalised, from a Vulkan
// view-projection matrix (depth 0..1): left, right, bottom, top, near, far.
struct Frustum {
  std::array<glm::vec4, 6> planes;
};
Frustum frustumFromViewProj(const glm::mat4& viewProj);

// True unless the sphere lies entirely outside one plane (conservative: may keep a sphere near
// a frustum corner that is outside).
bool sphereIntersectsFrustum(const Frustum& frustum, const glm::vec3& center, float radius);

// World-space bound of an instance.
BoundingSphere worldBound(const Archetype& archetype, const Instance& instance);

// Level of detail from projected size: the bound's projected radius in pixels (height `viewport`)
// against thresholds; `previous` adds hysteresis (a level is left only when the size crosses its
// threshold by kLodHysteresis). Levels beyond the archetype's lodCount clamp to its last level.
inline constexpr float kLodHysteresis = 0.15f;  // fraction of the threshold
struct LodThresholds {
  // Level k while the bound's projected radius (pixels) >= pixels[k]. The bound is conservative
  // (about 1.4x the character's height as a radius), hence the large figures.
  float pixels[3] = {90.0f, 40.0f, 0.0f};
};
std::uint32_t chooseLod(float projectedRadiusPixels, std::uint32_t previous, std::uint32_t lodCount,
                        const LodThresholds& thresholds = {});
float projectedRadiusPixels(const GlobalCamera& camera, float viewportHeight,
                            const BoundingSphere& worldSphere);

// Azimuth (radians) of a point around the wave centre, about +Y: atan2(x, z) of the offset.
float waveAzimuth(const Crowd& crowd, const glm::vec3& point);

// f_r: the instance's local camera for this global camera.
ViewCamera mapCamera(const Crowd& crowd, const Instance& instance, const GlobalCamera& camera);

// One character's LOD-0 mesh in world space, posed by the CPU reference for `camera` (mapping,
// stencil, blend, skinning): what ray casts against a character test (picking, the culling
// oracle).
struct PosedMesh {
  std::vector<glm::vec3> positions;
  std::vector<std::uint32_t> indices;  // triangles
};
PosedMesh posedCharacter(const Crowd& crowd, const Instance& instance, const GlobalCamera& camera);

}  // namespace vantage
