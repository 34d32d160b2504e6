// A crowd scene's frame, as an application embeds it: the GPU crowd (render/crowd_renderer.h),
// the static scenery it stands on with a sky (render/environment_renderer.h), and the sun's
// shadow map, into which the crowd is drawn from the light with the same skinned poses as the
// colour pass. One map serves every frame in flight, redrawn whole every other frame (the frame
// between samples the previous one's: shadows are at most one frame old), so half the frames
// skip the shadow pass and its barriers. Per frame:
//
//   update(slot, camera, extent)      constants (CPU)
//   recordBeforeRendering(cb, slot)   crowd compute passes, then the shadow pass (every other frame)
//   <begin dynamic rendering: colour + depth, formats given at construction>
//   recordDraw(cb, slot)              sky (cleared), crowd, scenery (front to back: depth
//                                     rejects the scenery the crowd covers)
//   <end rendering>
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include <vulkan/vulkan.h>

#include "core/lighting.h"
#include "crowd/crowd.h"
#include "render/crowd_renderer.h"
#include "render/environment_renderer.h"

namespace vantage::render {

struct SceneRenderOptions {
  Lighting lighting;
  // Its shadowMaps, shadowSampler and shadowPassImage are the scene renderer's own.
  CrowdRenderOptions crowd;
  LodThresholds lod;
};

// What a frame draws, all of it by default: `vantage bench --layers` leaves one part out at a
// time to measure what it costs (lavapipe's timestamps cannot say: its barriers drain the whole
// pipeline, so a pass's stamps include waiting for earlier work).
struct SceneLayers {
  bool sky = true, scenery = true;
  CrowdParts crowd, shadowCasters;
};

// Per-frame choices of a host or an interactive viewer: the crowd's (CrowdViewSettings; its
// viewportOffset places the sky's bands too, and must lie inside the render area: the sky is
// cleared, and vkCmdClearAttachments rects may not leave it) and the scene's.
struct SceneFrameSettings : CrowdViewSettings {
  bool shadows = true;  // false: the shadow map is cleared, not drawn (when built with shadows)
  bool cullScenery = true;  // false: every chunk of the scenery is drawn, in view or not
  SceneLayers layers;
};

class SceneRenderer {
 public:
  // Whether this device can draw `crowd` (CrowdRenderer::checkLimits) and `scenery` (may be null;
  // its vertices, three texels each, within maxTexelBufferElements). The constructor's
  // precondition; the error says what to reduce.
  static Status checkLimits(const gpu::Context& ctx, const Crowd& crowd, const Character* scenery);
  // `crowd` and `scenery` (may be null) must outlive the renderer.
  SceneRenderer(gpu::Context& ctx, const Crowd& crowd, const Character* scenery, VkFormat colorFormat,
                VkFormat depthFormat, std::uint32_t framesInFlight, const SceneRenderOptions& options = {});
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  CrowdRenderer& crowd() { return *crowd_; }
  const CrowdRenderer& crowd() const { return *crowd_; }
  const EnvironmentRenderer& environment() const { return *environment_; }
  const Lighting& lighting() const { return options_.lighting; }
  // The sun's view: world -> shadow-map clip space, fitted once around the crowd and scenery.
  const CrowdShadow& shadow() const { return shadow_; }

  void update(std::uint32_t slot, const GlobalCamera& camera, VkExtent2D viewport,
              const SceneFrameSettings& settings = {});
  void recordBeforeRendering(VkCommandBuffer cb, std::uint32_t slot);
  // The colour to clear the slot's target to before recordDraw (`background`), or none when
  // recordDraw paints every pixel itself (the sky's bands cover the frame): render::beginRendering
  // then leaves the colour undefined, sparing lavapipe a clear it would finish, and wait for,
  // before the first band.
  std::optional<glm::vec4> targetClear(std::uint32_t slot, const glm::vec4& background) const {
    return layers_[slot].sky ? std::nullopt : std::optional(background);
  }
  void recordDraw(VkCommandBuffer cb, std::uint32_t slot);

 private:
  // The sun's orthographic view around the characters' bounds and the scenery.
  void fitShadow(std::span<const BoundingSphere> casters);

  gpu::Context& ctx_;
  SceneRenderOptions options_;
  CrowdShadow shadow_;
  std::vector<bool> drawShadows_;  // per slot: this frame draws the shadow map
  std::vector<SceneLayers> layers_;  // per slot: what this frame draws
  gpu::Image shadowMap_;  // 1x1 without shadows
  // What the shadow pass's sets hold where the colour pass's hold the map (CrowdRenderOptions).
  gpu::Image shadowPassImage_;
  // Per slot: its frame records the shadow pass (the map is cleared, and redrawn with casters
  // unless the frame draws no shadows).
  std::vector<bool> shadowPass_;
  bool shadowMapDrawn_ = false;  // the last frame redrew the map with casters: the next skips it
  gpu::UniqueSampler shadowSampler_;
  std::unique_ptr<CrowdRenderer> crowd_;
  std::unique_ptr<EnvironmentRenderer> environment_;
};

}  // namespace vantage::render
