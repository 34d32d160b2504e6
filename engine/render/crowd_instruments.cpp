#include "render/crowd_instruments.h"

#include <algorithm>
#include <cassert>
#include <cstring>

#include "gpu/pipeline.h"
#include "vantage_sets/crowd_draw.h"
#include "vantage_sets/crowd_draw_shadowed.h"
#include "viewspace/evaluator.h"

namespace vantage::render {

using gpu::Buffer;
using gpu::MemoryDomain;

CrowdReadback readBackCrowd(const CrowdRenderer& renderer) {
  gpu::Context& ctx = renderer.context();
  const CrowdResources& res = renderer.resources();
  CrowdReadback r;
  auto copy = [&](const Buffer& src, VkDeviceSize bytes, void* dst) {
    Buffer staging(ctx, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryDomain::kReadback);
    ctx.submitAndWait([&](VkCommandBuffer cb) {
      const VkBufferCopy region{0, 0, bytes};
      vkCmdCopyBuffer(cb, src.handle(), staging.handle(), 1, &region);
      gpu::memoryBarrier(cb, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                         VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
    });
    staging.invalidate();
    std::memcpy(dst, staging.mapped(), bytes);
  };
  // Up to `count` elements of `src` into `out` (none: nothing copied).
  auto copyList = [&](const Buffer& src, std::size_t count, auto& out) {
    out.resize(count);
    if (count) copy(src, count * sizeof(out[0]), out.data());
  };
  copy(res.counters, sizeof r.counters, &r.counters);
  const std::uint32_t visible = std::min(r.counters.visible.x, res.instanceCount);
  copyList(res.states, res.instanceCount, r.states);
  copyList(res.stencils, visible, r.stencils);
  copyList(res.palettes, std::size_t{visible} * res.paletteStride, r.palettes);
  copyList(res.slots, visible, r.slots);
  if (res.atlas) copyList(res.impostorQuads, visible, r.impostorQuads);
  copyList(res.skinned, std::min(r.counters.visible.y, res.skinnedCapacity), r.skinned);
  copyList(res.draws, std::min(r.counters.drawCount.x, res.bucketCount), r.draws);
  copyList(res.impostorDraws, std::min(r.counters.drawCount.y, res.bucketCount), r.impostorDraws);
  copyList(res.pointDraws, std::min(r.counters.drawCount.z, res.bucketCount), r.pointDraws);
  copyList(res.shadowPointDraws, std::min(r.counters.drawCount.w, res.bucketCount), r.shadowPointDraws);
  if (const std::uint32_t classes = res.sprites.lineClasses; classes != 0) {
    const std::uint32_t archetypes = res.bucketCount / VANTAGE_MAX_LODS;
    std::vector<gpu::DrawCommandGpu> records;
    std::vector<std::uint32_t> counts;
    copyList(res.lineDraws, std::size_t{classes} * archetypes, records);
    copyList(res.lineDrawCounts, classes, counts);
    for (std::uint32_t c = 0; c < classes; ++c)
      for (std::uint32_t k = 0; k < std::min(counts[c], archetypes); ++k) r.lineDraws.push_back(records[c * archetypes + k]);
  }
  return r;
}

NaiveCrowdBaseline::NaiveCrowdBaseline(const CrowdRenderer& renderer, std::uint32_t framesInFlight)
    : renderer_(renderer) {
  assert(renderer.skinning() == CrowdSkinning::kVertexShader);
  gpu::Context& ctx = renderer.context();
  const VkDevice dev = ctx.device();
  const CrowdResources& r = renderer.resources();
  const gpu::PipelineLayout& layout = renderer.draws().meshLayout();
  const std::pair<const gpu::SetLayoutDesc*, std::uint32_t> counts[] = {{&layout.desc(), framesInFlight}};
  pool_ = gpu::DescriptorPool(dev, counts);
  const std::uint32_t capacity = std::max(r.instanceCount, 1u);
  namespace draw = shaders::crowd_draw;
  for (std::uint32_t i = 0; i < framesInFlight; ++i) {
    palettes_.emplace_back(ctx, VkDeviceSize{capacity} * r.paletteStride * sizeof(glm::mat4),
                           VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT, MemoryDomain::kUpload);
    drawLists_.emplace_back(ctx, VkDeviceSize{capacity} * sizeof(glm::uvec2), VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT,
                            MemoryDomain::kUpload);
    paletteTexels_.push_back(gpu::createTexelView(dev, palettes_.back(), VK_FORMAT_R32G32B32A32_SFLOAT));
    drawListTexels_.push_back(gpu::createTexelView(dev, drawLists_.back(), VK_FORMAT_R32G32_UINT));
    sets_.push_back(pool_.allocate(layout));
    gpu::DescriptorWriter w(sets_.back(), layout.desc());
    w.uniform(draw::Frame, r.frames[i]).texels(draw::vertexTexels, r.texels.vertices.get())
        .texels(draw::vertexTexelsUint, r.texels.verticesUint.get()).texels(draw::instanceTexels, r.texels.instances.get())
        .texels(draw::drawListTexels, drawListTexels_.back().get()).texels(draw::paletteTexels, paletteTexels_.back().get());
    if (renderer.shadows())  // the same fragment shader as the GPU path
      w.sampled(shaders::crowd_draw_shadowed::shadowMap, renderer.options().shadowSampler,
                renderer.options().shadowMaps[i], VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL);
    w.write(dev);
  }
}

std::uint64_t NaiveCrowdBaseline::memoryBytes() const {
  std::uint64_t total = 0;
  for (const auto* list : {&palettes_, &drawLists_})
    for (const Buffer& b : *list) total += b.size();
  return total;
}

std::uint32_t NaiveCrowdBaseline::record(VkCommandBuffer cb, std::uint32_t slot, const GlobalCamera& camera,
                                         VkExtent2D viewport) {
  const Crowd& crowd = renderer_.crowd();
  const CrowdResources& r = renderer_.resources();
  // CPU: cull and evaluate every character with the reference, one palette per visible one.
  const float aspect = float(viewport.width) / float(std::max(viewport.height, 1u));
  const Frustum frustum = frustumFromViewProj(camera.projection(aspect) * camera.view());
  auto* palettes = static_cast<glm::mat4*>(palettes_[slot].mapped());
  auto* list = static_cast<glm::uvec2*>(drawLists_[slot].mapped());
  std::vector<Evaluation> evals(crowd.archetypes.size());
  for (std::size_t a = 0; a < evals.size(); ++a) prepareEvaluation(*crowd.archetypes[a].character, evals[a]);
  const gpu::PipelineLayout& layout = renderer_.draws().meshLayout();
  vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, renderer_.draws().meshPipeline());
  vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, layout.get(), 0, 1, &sets_[slot], 0, nullptr);
  vkCmdBindIndexBuffer(cb, r.indices.handle(), 0, VK_INDEX_TYPE_UINT32);
  std::uint32_t visible = 0;
  for (std::uint32_t i = 0; i < r.instanceCount; ++i) {
    const Instance& in = crowd.instances[i];
    const Archetype& a = crowd.archetypes[in.archetype];
    const BoundingSphere s = worldBound(a, in);
    if (!sphereIntersectsFrustum(frustum, s.center, s.radius)) continue;
    Evaluation& e = evals[in.archetype];
    evaluate(*a.character, *a.viewSpace, mapCamera(crowd, in, camera), a.stencil, e);
    std::memcpy(palettes + std::size_t{visible} * r.paletteStride, e.palette.data(), e.palette.size() * sizeof(glm::mat4));
    list[visible] = glm::uvec2(i, visible);
    const CrowdTables::LodMesh& lod0 = r.lodMeshes[in.archetype * VANTAGE_MAX_LODS];
    vkCmdDrawIndexed(cb, lod0.indexCount, 1, lod0.firstIndex, std::int32_t(lod0.firstVertex), visible);
    ++visible;
  }
  return visible;
}

CrowdRasterCeiling::CrowdRasterCeiling(CrowdRenderer& renderer) : renderer_(renderer) {
  if (renderer.skinning() == CrowdSkinning::kVertexShader) passThrough_ = renderer.draws().createMeshPipeline(false);
}

void CrowdRasterCeiling::record(VkCommandBuffer cb, std::uint32_t slot) {
  renderer_.draws().record(cb, slot, {}, passThrough_.get());
}

}  // namespace vantage::render
