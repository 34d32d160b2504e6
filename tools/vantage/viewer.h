// `vantage view` for crowd scenes and view spaces: a GLFW window with Dear ImGui controls.
// Scenes: play, pause and scrub the camera path, fly the global camera, r and the weighting
// mode, LOD colouring, shadows, a stats overlay, and a click picks a character (Embree) whose
// local view space is drawn in the scene (paper Fig. 12a, 13). View spaces: the character with
// its envelope and key viewpoints; dragging orbits the camera, traces its path, and the pose and
// the stencil follow live (paper Fig. 2-4).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "gpu/context.h"
#include "io/scene_json.h"
#include "io/viewspace_json.h"

struct GLFWwindow;

namespace vantage::cli {

struct ViewerOptions {
  std::uint32_t maxFrames = 0;  // 0: until the window closes
  std::uint32_t resizeAt = 0;   // test hook: shrink the window at this frame
  std::string screenshot;       // with maxFrames: the last frame as PNG
  bool globalPath = false;      // scenes: draw the global camera's path and look-at from the start
  // Test hooks (scripted input): a click at this pixel on frame 2; orbit by this many degrees
  // per frame as if dragged (view spaces).
  std::optional<glm::vec2> click;
  float orbitDegreesPerFrame = 0.0f;
};

int viewScene(gpu::Context& gpu, GLFWwindow* window, const Scene& scene, const ViewerOptions& options);
int viewViewSpace(gpu::Context& gpu, GLFWwindow* window, const LoadedViewSpace& viewSpace,
                  const ViewerOptions& options);

}  // namespace vantage::cli
