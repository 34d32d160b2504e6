#include "render/environment_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "anim/pose.h"
#include "crowd/reference.h"
#include "crowd/shadow_receivers.h"
#include "gpu/check.h"
#include "render/target.h"
#include "vantage_sets/scenery.h"
#include "vantage_shaders.h"

namespace vantage::render {
namespace {

// Rows of the sky's clear: fine enough that neighbouring bands differ by about one 8-bit step.
constexpr std::uint32_t kSkyBands = 64;
// The scenery's chunks: a kChunkGrid x kChunkGrid grid over its ground-plane (x, z) box; a
// triangle belongs to the cell of its centroid.
constexpr std::uint32_t kChunkGrid = 8;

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
      const Material& m = scenery->materials[p.material];
      const bool relief = m.reliefRise > 0.0f;
      for (std::uint32_t v = p.firstVertex; v < p.firstVertex + p.vertexCount; ++v) {
        // Relief steps carry their row coordinate, its gradient and the rows a metre upward.
        const glm::vec2 uv = scenery->vertices[v].uv;
        verts[v] = {glm::vec4(rest[v].position, relief ? uv.x : 1.0f),
                    glm::vec4(rest[v].normal, relief ? uv.y : 0.0f),
                    glm::vec4(glm::vec3(m.baseColorFactor), relief ? 1.0f / m.reliefRise
                                                                   : m.baseColorFactor.a)};
        boundsMin_ = glm::min(boundsMin_, rest[v].position);
        boundsMax_ = glm::max(boundsMax_, rest[v].position);
      }
      if (p.lod != 0) continue;
      for (std::uint32_t i = p.firstIndex; i < p.firstIndex + p.indexCount; ++i)
        indices.push_back(scenery->indices[i]);  // absolute
      twoSided_.insert(twoSided_.end(), p.indexCount / 3, m.doubleSided && !relief);
      relief_.insert(relief_.end(), p.indexCount / 3, relief);
    }
  }
  indexCount_ = std::uint32_t(indices.size());
  for (const gpu::EnvironmentVertexGpu& v : verts) positions_.push_back(glm::vec3(v.position));
  triangles_ = indices;
  if (verts.empty()) verts.resize(1);
  vertices_ = gpu::uploadBuffer<gpu::EnvironmentVertexGpu>(ctx, verts, VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT);
  vertexTexels_ = gpu::createTexelView(dev, vertices_, VK_FORMAT_R32G32B32A32_SFLOAT);
  uploadChunks(std::vector<bool>(indexCount_ / 3, true));

  namespace set = shaders::scenery;
  layout_ = gpu::PipelineLayout(dev, set::kLayout);
  gpu::GraphicsPipelineDesc desc;
  desc.vertex = shaders::environment_vert;
  desc.fragment = shaders::environment_frag;
  desc.layout = &layout_;
  desc.colorFormat = colorFormat;
  desc.depthFormat = depthFormat;
  desc.cache = ctx.pipelineCache();
  const FragmentConstants fragment(colorFormat), unshadowed(colorFormat, true, false);
  for (const bool shadowed : {false, true})
    for (const bool twoSided : {false, true}) {
      desc.fragmentSpecialization = shadowed ? fragment.info() : unshadowed.info();
      desc.cullMode = twoSided ? VK_CULL_MODE_NONE : VK_CULL_MODE_BACK_BIT;
      pipelines_[shadowed][twoSided] = gpu::createGraphicsPipeline(dev, desc);
    }
  if (std::find(relief_.begin(), relief_.end(), true) != relief_.end()) {
    const FragmentConstants relief(colorFormat, true, true, true),
        reliefUnshadowed(colorFormat, true, false, true);
    desc.cullMode = VK_CULL_MODE_BACK_BIT;
    for (const bool shadowed : {false, true}) {
      const VkSpecializationInfo* constants = shadowed ? relief.info() : reliefUnshadowed.info();
      desc.vertexSpecialization = desc.fragmentSpecialization = constants;
      reliefPipelines_[shadowed] = gpu::createGraphicsPipeline(dev, desc);
    }
  }

  const auto slots = std::uint32_t(shadowMaps.size());
  const std::pair<const gpu::SetLayoutDesc*, std::uint32_t> sets[] = {{&set::kLayout, slots}};
  pool_ = gpu::DescriptorPool(dev, sets);
  for (std::uint32_t i = 0; i < slots; ++i) {
    frames_.emplace_back(ctx, sizeof(gpu::EnvironmentFrameGpu), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                         MemoryDomain::kUpload);
    sets_.push_back(pool_.allocate(layout_));
    gpu::DescriptorWriter(sets_.back(), set::kLayout).uniform(set::Frame, frames_.back())
        .texels(set::vertexTexels, vertexTexels_.get())
        .sampled(set::shadowMap, shadowSampler, shadowMaps[i], VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL)
        .write(dev);
  }
  sky_.resize(slots);
  draws_.resize(slots);
}

// The owner retires every frame that used these resources before destroying the renderer.
EnvironmentRenderer::~EnvironmentRenderer() = default;

void EnvironmentRenderer::update(std::uint32_t slot, const gpu::EnvironmentFrameGpu& frame,
                                 const GlobalCamera& camera, VkExtent2D extent, const Lighting& lighting,
                                 bool cull, VkOffset2D origin) {
  std::memcpy(frames_[slot].mapped(), &frame, sizeof frame);
  // The chunks in view; neighbours in upload order (the same pipeline) become one draw.
  const Frustum frustum = frustumFromViewProj(frame.viewProj);
  std::vector<Draw>& draws = draws_[slot];
  draws.clear();
  for (const Chunk& c : chunks_) {
    if (cull && !sphereIntersectsFrustum(frustum, c.bound.center, c.bound.radius)) continue;
    if (!draws.empty() && draws.back().shadowed == c.shadowed && draws.back().twoSided == c.twoSided &&
        draws.back().relief == c.relief && draws.back().firstIndex + draws.back().indexCount == c.firstIndex)
      draws.back().indexCount += c.indexCount;
    else
      draws.push_back({c.firstIndex, c.indexCount, c.shadowed, c.twoSided, c.relief});
  }
  // Each band's colour is the sky's at the elevation of the ray through its middle row: in view
  // space (0, -ndcY tan(fovY / 2), -1) (core/math.h perspectiveVulkan flips y), turned to the
  // world by the view's rotation — not unprojected, which the depth range would make imprecise.
  const glm::mat3 viewToWorld = glm::transpose(glm::mat3(camera.view()));
  const float tanHalfFov = std::tan(0.5f * glm::radians(camera.fovYDegrees));
  std::vector<SkyBand>& bands = sky_[slot];
  bands.clear();
  for (std::uint32_t i = 0; i < kSkyBands; ++i) {
    const std::uint32_t y0 = extent.height * i / kSkyBands, y1 = extent.height * (i + 1) / kSkyBands;
    if (y1 <= y0) continue;
    const float ndcY = (float(y0 + y1) / float(extent.height)) - 1.0f;  // the band's middle
    const glm::vec3 d = glm::normalize(viewToWorld * glm::vec3(0.0f, -ndcY * tanHalfFov, -1.0f));
    const float up = std::clamp(d.y, 0.0f, 1.0f);
    const glm::vec4 c = targetColor(colorFormat_, glm::vec4(glm::mix(lighting.skyHorizon, lighting.skyZenith,
                                                                     up * (2.0f - up)), 1.0f));
    SkyBand b;
    b.rect = {{{origin.x, origin.y + std::int32_t(y0)}, {extent.width, y1 - y0}}, 0, 1};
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
  uploadChunks(shadowReceivers(positions_, triangles_, casters, lightViewProj, margin));
}

void EnvironmentRenderer::uploadChunks(const std::vector<bool>& receives) {
  const std::size_t triangleCount = triangles_.size() / 3;
  auto vertex = [&](std::size_t t, int k) { return positions_[triangles_[3 * t + k]]; };
  auto cell = [&](std::size_t t) {  // of the triangle's centroid
    const glm::vec3 c = (vertex(t, 0) + vertex(t, 1) + vertex(t, 2)) / 3.0f;
    const glm::vec3 extent = glm::max(boundsMax_ - boundsMin_, glm::vec3(1e-6f));
    const auto at = [](float f) {
      return std::min(std::uint32_t(std::max(f, 0.0f) * kChunkGrid), kChunkGrid - 1);
    };
    return at((c.x - boundsMin_.x) / extent.x) * kChunkGrid + at((c.z - boundsMin_.z) / extent.z);
  };
  constexpr std::uint32_t kCells = kChunkGrid * kChunkGrid;
  // The cells of each pipeline: shadowed one-sided, two-sided, relief, then the unshadowed three.
  std::vector<std::vector<std::size_t>> runs(6 * kCells);
  for (std::size_t t = 0; t < triangleCount; ++t)
    runs[((receives[t] ? 0 : 3) + (relief_[t] ? 2 : twoSided_[t] ? 1 : 0)) * kCells + cell(t)].push_back(t);
  std::vector<bool> twoSided, relief;
  twoSided.reserve(triangleCount);
  relief.reserve(triangleCount);
  std::vector<std::uint32_t> ordered;
  ordered.reserve(triangles_.size());
  chunks_.clear();
  for (std::size_t r = 0; r < runs.size(); ++r) {
    if (runs[r].empty()) continue;
    Chunk c;
    c.firstIndex = std::uint32_t(ordered.size());
    c.shadowed = r < 3 * kCells;
    c.twoSided = r / kCells % 3 == 1;
    c.relief = r / kCells % 3 == 2;
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (std::size_t t : runs[r]) {
      twoSided.push_back(c.twoSided);
      relief.push_back(c.relief);
      for (int k = 0; k < 3; ++k) {
        ordered.push_back(triangles_[3 * t + k]);
        lo = glm::min(lo, vertex(t, k));
        hi = glm::max(hi, vertex(t, k));
      }
    }
    c.indexCount = std::uint32_t(ordered.size()) - c.firstIndex;
    c.bound = {0.5f * (lo + hi), 0.5f * glm::length(hi - lo)};
    chunks_.push_back(c);
  }
  triangles_ = ordered;
  twoSided_ = std::move(twoSided);
  relief_ = std::move(relief);
  if (ordered.empty()) ordered.resize(1);
  indices_ = gpu::uploadBuffer<std::uint32_t>(ctx_, ordered, VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
}

std::uint32_t EnvironmentRenderer::drawnTriangleCount(std::uint32_t slot) const {
  std::uint32_t n = 0;
  for (const Draw& d : draws_[slot]) n += d.indexCount / 3;
  return n;
}

void EnvironmentRenderer::recordScenery(VkCommandBuffer cb, std::uint32_t slot) {
  if (indexCount_ == 0) return;
  vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.get(), 0, 1, &sets_[slot], 0,
                          nullptr);
  vkCmdBindIndexBuffer(cb, indices_.handle(), 0, VK_INDEX_TYPE_UINT32);
  VkPipeline bound = VK_NULL_HANDLE;
  for (const Draw& d : draws_[slot]) {
    // Out of every shadow's reach: the pipeline without the lookup.
    const VkPipeline p = (d.relief ? reliefPipelines_[d.shadowed] : pipelines_[d.shadowed][d.twoSided]).get();
    if (p != bound) vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, bound = p);
    vkCmdDrawIndexed(cb, d.indexCount, 1, d.firstIndex, 0, 0);
  }
}

}  // namespace vantage::render
