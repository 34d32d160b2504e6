// What a crowd renderer is built with (CrowdRenderOptions) and given each frame
// (CrowdFrameSettings, CrowdShadow), and which of its draws a pass records (CrowdParts).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

#include "core/lighting.h"
#include "crowd/crowd.h"
#include "crowd/far_poses.h"
#include "crowd/reference.h"

namespace vantage::render {

// Where crowd vertices are skinned. Measured on lavapipe in the same runs, the two are within
// noise of each other at 1,000, 10,000 and 100,000 characters in the wave scene
// (docs/perf/journal.md, 2026-12-14). The vertex shader is the default: no extra pass or buffer.
enum class CrowdSkinning { kVertexShader, kCompute };


struct CrowdRenderOptions {
  CrowdSkinning skinning = CrowdSkinning::kVertexShader;
  // Compute skinning's output, in vertices (32 bytes each); 0 = instances * 48, within
  // [65,536, 3,000,000]. Characters beyond it are not drawn (Readback::counters.visible.y tells).
  std::uint32_t maxSkinnedVertices = 0;
  // Draw the far level (LOD 2) as camera-facing impostors from a pose atlas rendered at start-up
  // (render/impostor_atlas.h): 2 triangles per character instead of a mesh.
  bool impostors = true;
  FarPose farPose = FarPose::kWavePoses;  // the far level's pose (crowd/far_poses.h)
  // Impostors at most this many pixels tall whose square lies wholly in view are drawn as one
  // point sprite each (one vertex instead of a quad's four and two triangles: on lavapipe quads
  // only cost a third more at 100,000 characters; up to 40 px rather than 24, 13 % less at 10,000).
  // The default takes every impostor of the default LOD thresholds. 0, or a device without large
  // points: quads only.
  float pointSpritePixels = 40.0f;
  // Of those, draw the ones narrower than the widest line as wide lines instead (a device with
  // wideLines): lavapipe rasterizes a line as one rectangle as tall as the character and only
  // as wide, where a point's square is as wide as it is tall (docs/PERFORMANCE.md).
  bool lineSprites = true;
  // And draw two neighbours (instances 2k, 2k + 1: seats side by side) that are both line
  // sprites side by side on screen as one line around both: a fifth fewer of the sprites' 4x4
  // blocks at 100,000 characters (docs/perf/journal.md). Where they overlap, the split between
  // them cuts what reaches across (a far character's hand).
  bool pairSprites = true;
  // The sun's shadow map for each frame in flight (render/scene_renderer.h: one map for all), in
  // DEPTH_STENCIL_READ_ONLY_OPTIMAL when the colour pass samples it, with a depth-comparison
  // sampler. Empty: no shadows (nothing sampled, recordShadow unavailable).
  std::vector<VkImageView> shadowMaps;
  VkSampler shadowSampler = VK_NULL_HANDLE;
  // What the shadow pass's own sets hold at the shadow map's binding (never read; required with
  // shadow maps): any depth image in DEPTH_STENCIL_READ_ONLY_OPTIMAL other than the map being
  // drawn (binding that one makes llvmpipe recompile its shaders every frame).
  VkImageView shadowPassImage = VK_NULL_HANDLE;
};

// The sun's shadow map for one frame: the crowd is drawn into it from the light (recordShadow)
// and the colour pass samples it.
struct CrowdShadow {
  glm::mat4 viewProj{1.0f};  // world -> shadow map clip space (orthographic)
  glm::vec3 eye{0.0f};       // a point far back along the light: impostors face it
  float strength = 0.0f;     // 0: unshadowed
  float depthBias = 0.0f;    // in shadow-map depth units
  float normalOffset = 0.0f; // world units
  glm::vec2 mapSize{1.0f};   // the shadow map's width and height (pixels)
};

// What a host or viewer chooses for a frame of the crowd (a scene's frame settings are these
// and more: render/scene_renderer.h).
struct CrowdViewSettings {
  bool cull = true;  // off: every instance is visible (tests of the evaluation passes)
  // The viewer's controls: every archetype's r and weighting mode (barycentric only where the
  // view space has a hull), and colouring by LOD.
  std::optional<StencilOptions> stencil;
  bool lodColors = false;
  // Where recordDraw's viewport starts in the framebuffer (line sprites place their texels by
  // pixel position); its size is update's `viewport`.
  VkOffset2D viewportOffset{0, 0};
  // Write this frame's pass timestamps (passTimes). Not free on lavapipe: each timestamp flushes
  // what was recorded before it, and the one after the draws splits the colour pass in two
  // (about 1 ms of a 100,000-character frame; docs/perf/journal.md): time a sample of frames.
  bool timePasses = false;
};

// A frame of the crowd: the choices above, and what the scene gives (SceneRenderer fills these
// from its scene).
struct CrowdFrameSettings : CrowdViewSettings {
  LodThresholds lod;
  // The sun and sky; with shadow maps, impostors smaller on screen than
  // lighting.shadowPixels cast no shadow (core/lighting.h).
  Lighting lighting;
  CrowdShadow shadow;  // used when the renderer was given shadow maps
};

// Which of the crowd's draws a pass records (all by default).
struct CrowdParts {
  bool meshes = true, impostors = true;
};

}  // namespace vantage::render
