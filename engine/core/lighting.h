// How a scene is lit: plain data shared by the scene format (io/scene_json.h, "lights") and the
// renderers. Colours are linear RGB.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

namespace vantage {

struct Lighting {
  glm::vec3 direction = glm::normalize(glm::vec3(0.45f, -0.8f, -0.55f));  // the sun's travel direction
  glm::vec3 color{1.0f, 0.96f, 0.9f};
  float intensity = 1.6f;
  glm::vec3 ambient{0.16f, 0.15f, 0.14f};  // hemisphere ambient from below
  glm::vec3 sky{0.32f, 0.36f, 0.42f};      // and from above
  glm::vec3 skyHorizon{0.62f, 0.70f, 0.80f};  // the background's gradient
  glm::vec3 skyZenith{0.18f, 0.32f, 0.58f};
  bool shadows = true;                // the sun's shadow map (crowd scenes)
  std::uint32_t shadowMapSize = 1024;  // texels per side
  float shadowStrength = 0.85f;        // 1: shadowed surfaces get ambient light only
  // Far characters (impostors) whose frame is smaller on screen than this (pixels: the side of
  // its square) cast no shadow: theirs falls a pixel or two beside them, mostly hidden by the
  // row in front. On the wave scene at 1280x720, 16 px changes 61-119 pixels of a
  // 10,000-character frame (24 px: thousands) and 0.1-0.6 % of a 100,000-character one, for
  // about 5 ms less CPU time a 100,000-character frame (docs/perf/journal.md). 0: all cast.
  float shadowPixels = 16.0f;
};

}  // namespace vantage
