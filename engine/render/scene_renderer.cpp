#include "render/scene_renderer.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "crowd/reference.h"
#include "gpu/check.h"
#include "render/target.h"

namespace vantage::render {

Status SceneRenderer::checkLimits(const gpu::Context& ctx, const Crowd& crowd, const Character* scenery) {
  VANTAGE_RETURN_IF_ERROR(CrowdRenderer::checkLimits(ctx, crowd));
  const std::uint64_t texels = scenery ? 3 * std::uint64_t(scenery->vertices.size()) : 0;
  if (texels > ctx.limits().maxTexelBufferElements)
    return Error{"the scenery's " + std::to_string(scenery->vertices.size()) + " vertices need " +
                 std::to_string(texels) + " texels in one texel buffer; " + ctx.info().name + " allows " +
                 std::to_string(ctx.limits().maxTexelBufferElements) + ": use simpler scenery"};
  return Ok{};
}

SceneRenderer::SceneRenderer(gpu::Context& ctx, const Crowd& crowd, const Character* scenery,
                             VkFormat colorFormat, VkFormat depthFormat,
                             std::uint32_t framesInFlight, const SceneRenderOptions& options)
    : ctx_(ctx), options_(options) {
  const Lighting& l = options_.lighting;
  const std::uint32_t size = l.shadows ? std::clamp<std::uint32_t>(l.shadowMapSize, 256, 8192) : 1;
  shadowMap_ = gpu::Image(ctx, VkExtent2D{size, size}, kDepthFormat,
                          VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT,
                          VK_IMAGE_ASPECT_DEPTH_BIT);
  // (The attachment usage only because DEPTH_STENCIL_READ_ONLY_OPTIMAL requires it.)
  shadowPassImage_ = gpu::Image(ctx, VkExtent2D{1, 1}, kDepthFormat,
                                VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT,
                                VK_IMAGE_ASPECT_DEPTH_BIT);
  ctx.submitAndWait([&](VkCommandBuffer cb) {  // never written: only its layout matters
    gpu::imageBarrier(cb, shadowPassImage_.handle(), VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                      VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, 0,
                      VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
  });
  const std::vector<VkImageView> views(framesInFlight, shadowMap_.view());
  // Depth comparison with linear filtering: 2x2 percentage-closer filtering.
  VkSamplerCreateInfo sci{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  sci.magFilter = sci.minFilter = VK_FILTER_LINEAR;
  sci.addressModeU = sci.addressModeV = sci.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  sci.compareEnable = VK_TRUE;
  sci.compareOp = VK_COMPARE_OP_LESS_OR_EQUAL;
  VkSampler sampler;
  VK_CHECK(vkCreateSampler(ctx.device(), &sci, nullptr, &sampler));
  shadowSampler_ = gpu::UniqueSampler(ctx.device(), sampler);

  CrowdRenderOptions co = options_.crowd;
  if (l.shadows) {  // without, the crowd's shaders sample nothing (the scenery's find it lit)
    co.shadowMaps = views;
    co.shadowSampler = shadowSampler_.get();
    co.shadowPassImage = shadowPassImage_.view();
  }
  crowd_ = std::make_unique<CrowdRenderer>(ctx, crowd, colorFormat, depthFormat, framesInFlight, co);
  environment_ = std::make_unique<EnvironmentRenderer>(ctx, scenery, colorFormat, depthFormat, views,
                                                       shadowSampler_.get());
  std::vector<BoundingSphere> casters;  // every character's bound over all its poses
  casters.reserve(crowd.instances.size());
  for (const Instance& in : crowd.instances) casters.push_back(worldBound(crowd.archetypes[in.archetype], in));
  fitShadow(casters);
  // Scenery no character's shadow can reach skips the lookup; the margin holds the normal
  // offset and the 2x2 filter (4 texels in clip units). Without shadows none looks up.
  if (!l.shadows) casters.clear();
  environment_->splitShadowReceivers(casters, shadow_.viewProj, 8.0f / float(size));
  drawShadows_.assign(framesInFlight, false);
  shadowPass_.assign(framesInFlight, true);
  layers_.resize(framesInFlight);
}

// The owner retires every frame that used these resources before destroying the renderer (the
// members go in reverse order: the renderers before the sampler and images they use).
SceneRenderer::~SceneRenderer() = default;

void SceneRenderer::fitShadow(std::span<const BoundingSphere> casters) {
  // The box around every character's conservative bound and the scenery.
  glm::vec3 lo = environment_->boundsMin(), hi = environment_->boundsMax();
  for (const BoundingSphere& s : casters) {
    lo = glm::min(lo, s.center - s.radius);
    hi = glm::max(hi, s.center + s.radius);
  }
  if (!(lo.x <= hi.x)) lo = hi = glm::vec3(0.0f);
  const glm::vec3 center = 0.5f * (lo + hi);
  const float radius = std::max(glm::length(hi - lo) * 0.5f, 1.0f);
  const glm::vec3 dir = glm::normalize(options_.lighting.direction);
  const glm::vec3 up = std::abs(dir.y) > 0.99f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  const glm::mat4 view = glm::lookAt(center - dir * (2.0f * radius), center, up);
  // The box's corners in light view space give a tight orthographic box.
  glm::vec3 vlo(INFINITY), vhi(-INFINITY);
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 corner((i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z);
    const glm::vec3 v = glm::vec3(view * glm::vec4(corner, 1.0f));
    vlo = glm::min(vlo, v);
    vhi = glm::max(vhi, v);
  }
  // Right-handed view space looks down -z: near = -max z, far = -min z; depth 0..1 (Vulkan).
  const glm::mat4 proj = glm::orthoRH_ZO(vlo.x, vhi.x, vlo.y, vhi.y, -vhi.z - 1.0f, -vlo.z + 1.0f);
  shadow_.viewProj = proj * view;
  shadow_.eye = center - dir * (1000.0f * radius);
  shadow_.strength = options_.lighting.shadowStrength;
  const float depthRange = (vhi.z - vlo.z) + 2.0f;
  const float texel = std::max(vhi.x - vlo.x, vhi.y - vlo.y) / float(shadowMap_.extent().width);
  shadow_.depthBias = 0.05f / depthRange;     // 5 cm
  shadow_.normalOffset = 1.5f * texel;
  shadow_.mapSize = glm::vec2(shadowMap_.extent().width, shadowMap_.extent().height);
}

void SceneRenderer::update(std::uint32_t slot, const GlobalCamera& camera, VkExtent2D viewport,
                           const SceneFrameSettings& frame) {
  drawShadows_[slot] = options_.lighting.shadows && frame.shadows;
  layers_[slot] = frame.layers;
  // The map is redrawn every other frame: the frame between samples the casters of the one
  // before (they moved by one frame) and records no shadow pass, sparing lavapipe the pass's
  // setup of every caster and the barriers around it, which wait for all earlier work
  // (docs/PERFORMANCE.md). A frame without shadows clears the map (a 1x1 one
  // without the sun's shadows), and the next frame with them redraws it.
  shadowPass_[slot] = !(drawShadows_[slot] && shadowMapDrawn_);
  shadowMapDrawn_ = drawShadows_[slot] && shadowPass_[slot];
  CrowdFrameSettings settings;
  static_cast<CrowdViewSettings&>(settings) = frame;  // the crowd's part of the frame's settings
  settings.lod = options_.lod;
  settings.lighting = options_.lighting;
  settings.shadow = shadow_;
  if (!drawShadows_[slot]) settings.shadow.strength = 0.0f;
  crowd_->update(slot, camera, viewport, settings);

  const Lighting& l = options_.lighting;
  const float aspect = float(viewport.width) / float(std::max(viewport.height, 1u));
  gpu::EnvironmentFrameGpu f{};
  f.viewProj = camera.projection(aspect) * camera.view();
  f.lightViewProj = shadow_.viewProj;
  f.cameraPosition = glm::vec4(camera.position, camera.time);
  f.lightDirection = glm::vec4(glm::normalize(l.direction), 0.0f);
  f.lightColor = glm::vec4(l.color, l.intensity);
  f.ambientColor = glm::vec4(l.ambient, 0.0f);
  f.skyColor = glm::vec4(l.sky, 0.0f);
  f.shadow = glm::vec4(settings.shadow.strength, shadow_.depthBias, shadow_.normalOffset, 0.0f);
  // As vantage/shadow.glsl's shadowCoord (the sun's projection is orthographic): the relief steps
  // find their hits' coordinates from it.
  const glm::vec4 c = shadow_.viewProj * glm::vec4(camera.position, 1.0f);
  f.shadowCamera = glm::vec4(0.5f * glm::vec2(c) + 0.5f, c.z - shadow_.depthBias, 0.0f);
  environment_->update(slot, f, camera, viewport, l, frame.cullScenery, frame.viewportOffset);
}

void SceneRenderer::recordBeforeRendering(VkCommandBuffer cb, std::uint32_t slot) {
  crowd_->recordCompute(cb, slot);
  // Without a shadow pass the colour pass samples the map as the last one left it (its barrier
  // made the writes visible to later fragment shaders; the layout stays the sampled one).
  if (!shadowPass_[slot]) return;
  // The shadow pass. The map was last sampled by earlier frames' colour passes: those reads
  // finish before this frame clears and redraws it (UNDEFINED: its old depths are discarded).
  const gpu::Image& map = shadowMap_;
  const VkRect2D whole{{0, 0}, map.extent()};
  gpu::imageBarrier(cb, map.handle(), VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                    VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, 0,
                    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                        VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);
  VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  depth.imageView = map.view();
  depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  depth.clearValue.depthStencil = {1.0f, 0};
  VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
  ri.renderArea = whole;
  ri.layerCount = 1;
  ri.pDepthAttachment = &depth;
  vkCmdBeginRendering(cb, &ri);
  if (drawShadows_[slot] && crowd_->shadows()) {
    const VkViewport viewport{0.0f, 0.0f, float(map.extent().width), float(map.extent().height), 0.0f, 1.0f};
    vkCmdSetViewport(cb, 0, 1, &viewport);
    vkCmdSetScissor(cb, 0, 1, &whole);
    crowd_->recordShadow(cb, slot, layers_[slot].shadowCasters);
  }
  vkCmdEndRendering(cb);
  // Depth writes finish before the colour pass samples the map.
  gpu::imageBarrier(cb, map.handle(), VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                    VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL,
                    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                    VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
}

void SceneRenderer::recordDraw(VkCommandBuffer cb, std::uint32_t slot) {
  const SceneLayers& layers = layers_[slot];
  if (layers.sky) environment_->recordSky(cb, slot);
  crowd_->recordDraw(cb, slot, layers.crowd);
  if (layers.scenery) environment_->recordScenery(cb, slot);
}

}  // namespace vantage::render
