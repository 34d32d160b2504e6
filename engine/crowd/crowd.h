// The crowd model (the paper's section 4.2): archetypes (a character, its LOD meshes, its local
// view space and a conservative bound over every pose that view space can produce) and
// instances (placement g_r, archetype, path-mapping kind and parameters, tint, scale, phase),
// driven by one global camera. CPU only: the GPU pipeline (render/crowd_renderer.h) uploads
// this, and crowd/reference.h computes what every GPU pass must produce.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "asset/character.h"
#include "core/camera.h"
#include "core/result.h"
#include "viewspace/camera_path.h"
#include "viewspace/stencil.h"
#include "viewspace/view_space.h"

namespace vantage {

// A sphere in some frame.
struct BoundingSphere {
  glm::vec3 center{0.0f};
  float radius = 0.0f;
};

struct Archetype {
  std::shared_ptr<const Character> character;
  std::shared_ptr<const ViewSpace> viewSpace;  // built for character's skeleton
  StencilOptions stencil;
  // Local path of the wave mapping: runtime t in [start, end] walks the key views in sampling
  // order (seated -> rising -> crest -> sitting). Built from the view space by default; the
  // mapping reads it through waveSamples (tabulateWavePath: call again after changing it).
  CameraPath wavePath;
  std::vector<ViewCamera> waveSamples;
  // Encloses every pose the view space can produce (character space): computeConservativeBound.
  BoundingSphere bound;
};

// How an instance's local camera follows the global camera (f_r = h_r after g_r; h_r is the
// identity: a character's local frame is its view space's frame).
enum class MappingKind : std::uint32_t {
  // The global camera expressed in the character's frame, looking at the view space's default
  // look-at point: each character poses according to how the viewer sees it.
  kRigid = 0,
  // The local camera walks the archetype's wave path as a function of the character's angular
  // offset from the global camera's look-at around the crowd's wave centre: the crest stands in
  // front of the look-at.
  kWave = 1,
};

struct Instance {
  std::uint32_t archetype = 0;
  glm::vec3 position{0.0f};  // placement: translation ...
  float yaw = 0.0f;          // ... rotation about +Y (radians) ...
  float scale = 1.0f;        // ... and uniform scale, > 0
  MappingKind mapping = MappingKind::kRigid;
  float phase = 0.0f;        // rigid: sampling-time offset (s); wave: angular offset (radians)
  float waveWidth = 1.0f;    // wave: angular width of the whole wave (radians), > 0
  glm::vec3 tint{1.0f};
};

// The camera every character's local camera is mapped from, at an animation time.
struct GlobalCamera : Camera {
  float time = 0.0f;  // animation runtime (s)
};

struct Crowd {
  std::vector<Archetype> archetypes;
  std::vector<Instance> instances;
  glm::vec3 waveCenter{0.0f};  // the wave's angular offsets are measured around this point
};

// g_r: character space -> world.
// wavePath at kWaveSamples uniform steps of the wave parameter s in [0, 1].
inline constexpr std::uint32_t kWaveSamples = 256;  // = VANTAGE_WAVE_SAMPLES
std::vector<ViewCamera> tabulateWavePath(const CameraPath& path);
// The wave mapping's local camera at parameter s in [0, 1]: the two nearest samples mixed
// linearly (the direction renormalised), exactly as crowd_map.glsl does.
ViewCamera waveCamera(const std::vector<ViewCamera>& samples, float s);

glm::mat4 placementMatrix(const Instance& instance);

// A sphere around every vertex of every pose the view space can produce: the root joint stays
// inside the box of its key positions; every other joint lies within the summed lengths of its
// chain (blends are convex in translation and scale, arbitrary in rotation); every vertex within
// its bind offset from each influencing joint, times the largest scale on the way; morph deltas
// add their largest total. Conservative by construction, looser than any one pose.
BoundingSphere computeConservativeBound(const Character& character, const ViewSpace& viewSpace);

// An archetype from a character and its view space: bound and wave path computed.
Result<Archetype> makeArchetype(std::shared_ptr<const Character> character,
                                std::shared_ptr<const ViewSpace> viewSpace,
                                StencilOptions stencil);

}  // namespace vantage
