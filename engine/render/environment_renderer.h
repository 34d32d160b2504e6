// Static scenery and the sky: the stands and pitch of a crowd scene, baked once into world-space
// vertices (the rest pose) and lit by the sun with the crowd's shadows, and a horizon-to-zenith
// sky. The sky is cleared, not drawn: horizontal bands of vkCmdClearAttachments, each its
// elevation's colour (on lavapipe a shaded full-screen sky costs milliseconds, a clear almost
// nothing; the camera never rolls, so rows share an elevation). The scenery is cut into chunks (a
// grid over the ground) and only the chunks in the camera's view are drawn: a stadium's stands
// surround the camera, and lavapipe's one-threaded vertex stage shades and clips every triangle
// it is given. One-sided materials (glTF's default) are drawn with their back faces culled (a
// stand's treads seen from below are never rasterized: docs/PERFORMANCE.md). Relief steps
// (Material::reliefRise, the procedural stands) have pipelines of their own: the triangles are
// slopes, and the fragment shader shows the tread or riser under each pixel. Per frame in flight:
// the frame constants and the chunks drawn.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

#include "asset/character.h"
#include "core/lighting.h"
#include "crowd/crowd.h"
#include "gpu/pipeline.h"
#include "gpu/resources.h"
#include "vantage/gpu_types.h"

namespace vantage::render {

class EnvironmentRenderer {
 public:
  // `scenery` may be null (sky only). `shadowMaps`: one per frame in flight (may be the same), sampled in
  // DEPTH_STENCIL_READ_ONLY_OPTIMAL through `shadowSampler` (a depth-comparison sampler).
  EnvironmentRenderer(gpu::Context& ctx, const Character* scenery, VkFormat colorFormat,
                      VkFormat depthFormat, std::span<const VkImageView> shadowMaps,
                      VkSampler shadowSampler);
  ~EnvironmentRenderer();
  EnvironmentRenderer(const EnvironmentRenderer&) = delete;
  EnvironmentRenderer& operator=(const EnvironmentRenderer&) = delete;

  // The scenery's world-space box (empty: min > max).
  glm::vec3 boundsMin() const { return boundsMin_; }
  glm::vec3 boundsMax() const { return boundsMax_; }
  std::uint32_t triangleCount() const { return indexCount_ / 3; }
  // The triangles slot `slot`'s frame draws (those of the chunks in its view).
  std::uint32_t drawnTriangleCount(std::uint32_t slot) const;
  // Draws the triangles no caster's shadow can reach (crowd/shadow_receivers.h) without the
  // shadow lookup. Outside any frame's use of the renderer (it re-uploads the indices).
  void splitShadowReceivers(std::span<const BoundingSphere> casters, const glm::mat4& lightViewProj,
                            float margin);

  // The scenery's constants, the chunks in the view of `frame.viewProj` (every chunk when `cull`
  // is false), and the sky for `camera` over the viewport `extent` at `origin` in the framebuffer
  // (its gradient from `lighting`).
  void update(std::uint32_t slot, const gpu::EnvironmentFrameGpu& frame, const GlobalCamera& camera,
              VkExtent2D extent, const Lighting& lighting, bool cull = true, VkOffset2D origin = {0, 0});
  // Inside dynamic rendering, first: the sky over the viewport.
  void recordSky(VkCommandBuffer cb, std::uint32_t slot);
  // Inside dynamic rendering: the scenery (after the crowd, so the depth test rejects what the
  // crowd already covers).
  void recordScenery(VkCommandBuffer cb, std::uint32_t slot);

 private:
  gpu::Context& ctx_;
  VkFormat colorFormat_;  // the sky's clear colours are stored as it says
  // Orders the triangles by (looks up the shadow map, two-sided, chunk) and uploads them;
  // `receives[t]`: triangle t of triangles_ looks up the shadow map.
  void uploadChunks(const std::vector<bool>& receives);

  std::uint32_t indexCount_ = 0;
  std::vector<glm::vec3> positions_;    // world space, for splitShadowReceivers
  std::vector<std::uint32_t> triangles_;  // LOD 0 indices as uploaded
  std::vector<bool> twoSided_;            // per triangle of triangles_: its material is double-sided
  std::vector<bool> relief_;              // per triangle of triangles_: relief steps (one-sided)
  // A run of uploaded indices: one chunk's triangles drawn by one pipeline (those that look up the
  // shadow map or do not, two-sided or not).
  struct Chunk {
    std::uint32_t firstIndex = 0, indexCount = 0;
    bool shadowed = true, twoSided = false, relief = false;
    BoundingSphere bound;  // around its triangles
  };
  std::vector<Chunk> chunks_;  // in upload order: the shadowed ones first
  struct Draw {
    std::uint32_t firstIndex, indexCount;
    bool shadowed, twoSided, relief;
  };
  std::vector<std::vector<Draw>> draws_;  // per slot: neighbouring chunks in view, merged
  glm::vec3 boundsMin_{INFINITY}, boundsMax_{-INFINITY};
  gpu::Buffer vertices_, indices_;
  gpu::UniqueBufferView vertexTexels_;  // vertices_ as texels (three per vertex)
  std::vector<gpu::Buffer> frames_;
  gpu::PipelineLayout layout_;  // the scenery's; the pipelines are these, all with its layout:
  gpu::UniquePipeline pipelines_[2][2];  // [shadowed: looks up the shadow map][two-sided: no culling]
  gpu::UniquePipeline reliefPipelines_[2];  // [shadowed]: relief steps (one-sided), if there are any
  struct SkyBand {
    VkClearRect rect;
    VkClearColorValue color;
  };
  std::vector<std::vector<SkyBand>> sky_;  // per slot
  gpu::DescriptorPool pool_;
  std::vector<VkDescriptorSet> sets_;
};

}  // namespace vantage::render
