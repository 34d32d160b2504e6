#include "render/environment_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "anim/pose.h"
#include "crowd/shadow_receivers.h"
#include "gpu/check.h"
#include "render/target.h"
#include "vantage_shaders.h"

namespace vantage::render {
namespace {

// Rows of the sky's clear: fine enough that neighbouring bands differ by about one 8-bit step.
constexpr std::uint32_t kSkyBands = 64;

}  // namespace

using gpu::Buffer;
using gpu::MemoryDomain;

EnvironmentRenderer::EnvironmentRenderer(gpu::Context& ctx, const Character* scenery,
                                         VkFormat colorFormat, VkFormat depthFormat,
                                         std::span<const VkImageView> shadowMaps,
                                         VkSampler shadowSampler)
    : ctx_(ctx), colorFormat_(colorFormat) {
  const VkDevice dev = ctx.device();
  // World-space vertices with their material's base colour; LOD 0 only.
  std::vector<gpu::EnvironmentVertexGpu> verts;
  std::vector<std::uint32_t> indices;
  if (scenery) {
    const std::vector<SkinnedVertex> rest = restVertices(*scenery);
    verts.resize(rest.size());
    for (const Primitive& p : scenery->primitives) {
      const glm::vec4 color = scenery->materials[p.material].baseColorFactor;
      for (std::uint32_t v = p.firstVertex; v < p.firstVertex + p.vertexCount; ++v) {
        verts[v] = {glm::vec4(rest[v].position, 1.0f), glm::vec4(rest[v].normal, 0.0f), color};
        boundsMin_ = glm::min(boundsMin_, rest[v].position);
        boundsMax_ = glm::max(boundsMax_, rest[v].position);
      }
      if (p.lod != 0) continue;
      for (std::uint32_t i = p.firstIndex; i < p.firstIndex + p.indexCount; ++i)
        indices.push_back(scenery->indices[i]);  // absolute
    }
  }
  indexCount_ = shadowedIndexCount_ = std::uint32_t(indices.size());
  for (const gpu::EnvironmentVertexGpu& v : verts) positions_.push_back(glm::vec3(v.position));
  triangles_ = indices;
  if (verts.empty()) verts.resize(1);
  if (indices.empty()) indices.resize(1);
  vertices_ = gpu::uploadBuffer<gpu::EnvironmentVertexGpu>(ctx, verts, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  indices_ = gpu::uploadBuffer<std::uint32_t>(ctx, indices, VK_BUFFER_USAGE_INDEX_BUFFER_BIT);

  constexpr VkShaderStageFlags kVs = VK_SHADER_STAGE_VERTEX_BIT, kFs = VK_SHADER_STAGE_FRAGMENT_BIT;
  scenery_.device = dev;
  scenery_.setLayout = gpu::createSetLayout(dev, {{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, kVs | kFs},
                                                  {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, kVs},
                                                  {2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kFs}});
  scenery_.layout = gpu::createPipelineLayout(dev, scenery_.setLayout, 0, 0);
  gpu::GraphicsPipelineDesc desc;
  desc.vertex = shaders::environment_vert;
  desc.fragment = shaders::environment_frag;
  desc.layout = scenery_.layout;
  desc.colorFormat = colorFormat;
  desc.depthFormat = depthFormat;
  desc.cache = ctx.pipelineCache();
  const FragmentConstants fragment(colorFormat), unshadowed(colorFormat, true, false);
  desc.fragmentSpecialization = fragment.info();
  scenery_.pipeline = gpu::createGraphicsPipeline(dev, desc);
  desc.fragmentSpecialization = unshadowed.info();
  unshadowed_ = gpu::createGraphicsPipeline(dev, desc);

  const auto slots = std::uint32_t(shadowMaps.size());
  const VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, slots},
                                        {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, slots},
                                        {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, slots}};
  VkDescriptorPoolCreateInfo pci{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pci.maxSets = slots;
  pci.poolSizeCount = 3;
  pci.pPoolSizes = sizes;
  VK_CHECK(vkCreateDescriptorPool(dev, &pci, nullptr, &pool_));
  for (std::uint32_t i = 0; i < slots; ++i) {
    frames_.emplace_back(ctx, sizeof(gpu::EnvironmentFrameGpu), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                         MemoryDomain::kUpload);
    const VkDescriptorSet set = gpu::allocateSet(dev, pool_, scenery_.setLayout);
    gpu::DescriptorWriter{set}.ubo(frames_.back()).ssbo(vertices_)
        .sampledAt(2, shadowSampler, shadowMaps[i], VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL)
        .write(dev);
    sets_.push_back(set);
  }
  sky_.resize(slots);
}

EnvironmentRenderer::~EnvironmentRenderer() {
  // The owner retires every frame that used these resources before destroying the renderer.
  vkDestroyDescriptorPool(ctx_.device(), pool_, nullptr);
  vkDestroyPipeline(ctx_.device(), unshadowed_, nullptr);
  scenery_.destroy();
}

void EnvironmentRenderer::update(std::uint32_t slot, const gpu::EnvironmentFrameGpu& frame,
                                 const GlobalCamera& camera, VkExtent2D extent, const Lighting& lighting) {
  std::memcpy(frames_[slot].mapped(), &frame, sizeof frame);
  const glm::mat4 inverseViewProj = glm::inverse(frame.viewProj);
  // Each band's colour is the sky's at the elevation of the ray through its middle row.
  std::vector<SkyBand>& bands = sky_[slot];
  bands.clear();
  const glm::vec3 eye = camera.position;
  for (std::uint32_t i = 0; i < kSkyBands; ++i) {
    const std::uint32_t y0 = extent.height * i / kSkyBands, y1 = extent.height * (i + 1) / kSkyBands;
    if (y1 <= y0) continue;
    const float ndcY = (float(y0 + y1) / float(extent.height)) - 1.0f;  // the band's middle
    const glm::vec4 far = inverseViewProj * glm::vec4(0.0f, ndcY, 1.0f, 1.0f);
    const glm::vec3 d = glm::normalize(glm::vec3(far) / far.w - eye);
    const float up = std::clamp(d.y, 0.0f, 1.0f);
    const glm::vec4 c = targetColor(colorFormat_, glm::vec4(glm::mix(lighting.skyHorizon, lighting.skyZenith,
                                                                     up * (2.0f - up)), 1.0f));
    SkyBand b;
    b.rect = {{{0, std::int32_t(y0)}, {extent.width, y1 - y0}}, 0, 1};
    b.color = {{c.r, c.g, c.b, 1.0f}};
    bands.push_back(b);
  }
}

void EnvironmentRenderer::recordSky(VkCommandBuffer cb, std::uint32_t slot) {
  for (const SkyBand& b : sky_[slot]) {
    VkClearAttachment a{VK_IMAGE_ASPECT_COLOR_BIT, 0, {}};
    a.clearValue.color = b.color;
    vkCmdClearAttachments(cb, 1, &a, 1, &b.rect);
  }
}

void EnvironmentRenderer::splitShadowReceivers(std::span<const BoundingSphere> casters,
                                               const glm::mat4& lightViewProj, float margin) {
  const std::vector<bool> receives = shadowReceivers(positions_, triangles_, casters, lightViewProj, margin);
  std::vector<std::uint32_t> ordered;
  ordered.reserve(triangles_.size());
  for (bool pass : {true, false})
    for (std::size_t t = 0; t < receives.size(); ++t)
      if (receives[t] == pass)
        ordered.insert(ordered.end(), triangles_.begin() + 3 * t, triangles_.begin() + 3 * t + 3);
  shadowedIndexCount_ = 3 * std::uint32_t(std::count(receives.begin(), receives.end(), true));
  triangles_ = ordered;
  if (!ordered.empty())
    indices_ = gpu::uploadBuffer<std::uint32_t>(ctx_, ordered, VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
}

void EnvironmentRenderer::recordScenery(VkCommandBuffer cb, std::uint32_t slot) {
  if (indexCount_ == 0) return;
  vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, scenery_.layout, 0, 1, &sets_[slot], 0,
                          nullptr);
  vkCmdBindIndexBuffer(cb, indices_.handle(), 0, VK_INDEX_TYPE_UINT32);
  if (shadowedIndexCount_ > 0) {
    vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, scenery_.pipeline);
    vkCmdDrawIndexed(cb, shadowedIndexCount_, 1, 0, 0, 0);
  }
  if (shadowedIndexCount_ < indexCount_) {  // out of every shadow's reach: no lookup
    vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, unshadowed_);
    vkCmdDrawIndexed(cb, indexCount_ - shadowedIndexCount_, 1, shadowedIndexCount_, 0, 0);
  }
}

}  // namespace vantage::render
