// Selecting and weighting key views for a camera: the paper's r-closest key viewpoints on the
// envelope, their blending weights, and (section 3.2) the station bracket along each selected
// key direction. The result, a BlendStencil, is all the blend needs.
//
// Metric (docs/VIEWSPACE.md): a camera looking at L along unit direction u at sampling time tau
// sits on the envelope at e = L - u. Key k sits at e_k = L_k - v_k at time tau_k. Their distance
// is delta_k = sqrt(|e - e_k|^2 + (s (tau - tau_k))^2) with s = ViewSpace::timeScale(). With one
// common look-at point |e - e_k| = 2 sin(theta/2), theta the angle between u and v_k.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "core/result.h"
#include "viewspace/view_space.h"

namespace vantage {

// Largest supported r (stencil width).
inline constexpr std::uint32_t kMaxStencilKeys = 8;

enum class WeightingMode : std::uint8_t {
  // Franke-Little inverse-distance weights over the r closest keys that fall to zero at the
  // distance R of the (r+1)-th closest, so the pose is continuous when the set changes.
  kContinuous,
  // Rademacher: barycentric coordinates in the convex-hull triangle the view direction passes
  // through (single view sphere only; r is then 3).
  kBarycentric,
  // Plain normalised inverse-distance weights over the r closest keys. Discontinuous whenever the
  // r-closest set changes: kept only to show why kContinuous exists (tests, comparisons).
  kPlainInverseDistance,
};

struct StencilOptions {
  std::uint32_t r = 3;
  WeightingMode mode = WeightingMode::kContinuous;
};

// A camera in view-space coordinates.
struct ViewCamera {
  glm::vec3 lookAt{0.0f};
  glm::vec3 direction{0.0f, 0.0f, -1.0f};  // unit, from the camera toward lookAt
  float distance = 1.0f;                   // >= 0
  float time = 0.0f;                       // sampling-time coordinate (configuration 1c)

  glm::vec3 position() const { return lookAt - distance * direction; }
};

// A camera at `position` looking at `lookAt`. Error when the two coincide (no direction).
Result<ViewCamera> cameraLookingAt(const glm::vec3& position, const glm::vec3& lookAt,
                                   float time = 0.0f);

struct StencilEntry {
  std::uint32_t view = 0;     // index into ViewSpace::keyViews()
  std::uint32_t station = 0;  // the lower bracketing station, index within the view (0-based)
  float weight = 0.0f;        // w_k: weights of one stencil are >= 0 and sum to 1
  float beta = 0.0f;          // in [0, 1]: blend toward station + 1 (0 when there is none)
  float delta = 0.0f;         // the metric distance used for the weight
};

struct BlendStencil {
  std::uint32_t count = 0;
  StencilEntry entries[kMaxStencilKeys];
};

// Computes the stencil. Never produces NaN: a non-finite or zero direction is replaced by the
// first key view's direction, a non-finite distance or time by 0. Preconditions: options.r in
// [1, kMaxStencilKeys]; kBarycentric only when viewSpace.isSingleViewSphere().
BlendStencil computeStencil(const ViewSpace& viewSpace, const ViewCamera& camera,
                            const StencilOptions& options);

// The one key pose that stands for the camera where a single pose is shown (a far character's
// impostor, render/impostor_atlas.h): the nearest key view's station nearer the camera's
// distance. An index into viewSpace.poses().
std::uint32_t nearestKeyPose(const ViewSpace& viewSpace, const ViewCamera& camera);

// Checks that `options` can be used with `viewSpace` (messages suitable for a CLI flag error).
Status checkStencilOptions(const ViewSpace& viewSpace, const StencilOptions& options);

}  // namespace vantage
