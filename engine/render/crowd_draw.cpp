#include "render/crowd_draw.h"

#include <cassert>
#include <cstddef>

#include "render/target.h"
#include "vantage_sets/crowd_draw.h"
#include "vantage_sets/crowd_draw_shadowed.h"
#include "vantage_sets/crowd_draw_skinned.h"
#include "vantage_sets/crowd_draw_skinned_shadowed.h"
#include "vantage_sets/crowd_impostor.h"
#include "vantage_shaders.h"

namespace vantage::render {

namespace {

namespace draw = shaders::crowd_draw;
namespace skinned = shaders::crowd_draw_skinned;
namespace impostor = shaders::crowd_impostor;
// The shadowed sets are the same with the shadow map added (lavapipe reads every image
// descriptor of a bound set: without shadow maps there is none to write, so none in the set).
// Their other bindings are written through the unshadowed sets' slots, which the writer checks.

const gpu::SetLayoutDesc& meshSetLayout(bool computeSkinning, bool shadows) {
  if (computeSkinning) return shadows ? shaders::crowd_draw_skinned_shadowed::kLayout : skinned::kLayout;
  return shadows ? shaders::crowd_draw_shadowed::kLayout : draw::kLayout;
}

}  // namespace

CrowdDraw::CrowdDraw(gpu::Context& ctx, const CrowdResources& r, const CrowdRenderOptions& options,
                     VkFormat colorFormat, VkFormat depthFormat, std::uint32_t framesInFlight)
    : ctx_(ctx),
      r_(r),
      shadowSampler_(options.shadowSampler),
      colorFormat_(colorFormat),
      depthFormat_(depthFormat),
      computeSkinning_(options.skinning == CrowdSkinning::kCompute),
      shadows_(!options.shadowMaps.empty()) {
  const VkDevice dev = ctx.device();
  meshLayout_ = gpu::PipelineLayout(dev, meshSetLayout(computeSkinning_, shadows_));
  impostorLayout_ = gpu::PipelineLayout(dev, impostor::kLayout);
  mesh_ = createMeshPipeline(true);

  gpu::GraphicsPipelineDesc desc;
  desc.colorFormat = colorFormat;
  desc.depthFormat = depthFormat;
  desc.cache = ctx.pipelineCache();
  const FragmentConstants fragment(colorFormat);
  desc.fragmentSpecialization = fragment.info();
  desc.layout = &impostorLayout_;
  desc.vertex = shaders::crowd_impostor_vert;
  desc.fragment = shaders::crowd_impostor_frag;
  impostor_ = gpu::createGraphicsPipeline(dev, desc);
  desc.topology = VK_PRIMITIVE_TOPOLOGY_POINT_LIST;
  desc.vertex = shaders::crowd_impostor_point_vert;
  desc.fragment = shaders::crowd_impostor_point_frag;
  impostorPoints_ = gpu::createGraphicsPipeline(dev, desc);
  if (r.sprites.lineClasses != 0) {
    desc.topology = VK_PRIMITIVE_TOPOLOGY_LINE_LIST;
    desc.dynamicLineWidth = true;  // one draw per class
    desc.vertex = shaders::crowd_impostor_line_vert;
    desc.fragment = shaders::crowd_impostor_line_frag;
    // Rectangular lines cover what the part covers; elsewhere a segment reaches half a pixel past
    // each end (crowd_impostor_line.vert).
    const float margin = ctx.limits().strictLines ? 0.0f : 0.5f;
    const VkSpecializationMapEntry marginEntry{0, 0, sizeof margin};
    const VkSpecializationInfo marginSpec{1, &marginEntry, sizeof margin, &margin};
    desc.vertexSpecialization = &marginSpec;
    impostorLines_ = gpu::createGraphicsPipeline(dev, desc);
  }

  if (shadows_) {
    // Into the shadow map: depth only, the meshes without a fragment shader (an empty one makes
    // llvmpipe recompile its shaders every frame: measured, a third of the CPU time).
    gpu::GraphicsPipelineDesc depth;
    depth.depthFormat = kDepthFormat;
    depth.cache = ctx.pipelineCache();
    depth.vertex = computeSkinning_ ? shaders::crowd_skinned_vert : shaders::crowd_vert;
    depth.layout = &meshLayout_;
    shadowMesh_ = gpu::createGraphicsPipeline(dev, depth);
    depth.vertex = shaders::crowd_impostor_vert;
    depth.fragment = shaders::crowd_impostor_depth_frag;
    depth.layout = &impostorLayout_;
    shadowImpostor_ = gpu::createGraphicsPipeline(dev, depth);
    depth.topology = VK_PRIMITIVE_TOPOLOGY_POINT_LIST;
    depth.vertex = shaders::crowd_impostor_point_vert;
    depth.fragment = shaders::crowd_impostor_point_depth_frag;
    shadowImpostorPoints_ = gpu::createGraphicsPipeline(dev, depth);
  }

  // Per frame: the mesh and impostor (with an atlas) sets, again seen from the light with shadow
  // maps; the naive baseline's mesh sets come from their own pool.
  const std::uint32_t views = shadows_ ? 2 : 1;
  const std::pair<const gpu::SetLayoutDesc*, std::uint32_t> counts[] = {
      {&meshLayout_.desc(), views * framesInFlight}, {&impostor::kLayout, r.atlas ? views * framesInFlight : 0}};
  pool_ = gpu::DescriptorPool(dev, counts);
  for (std::uint32_t i = 0; i < framesInFlight; ++i) {
    Sets s{};
    writeSets(dev, r.frames[i], shadows_ ? options.shadowMaps[i] : VK_NULL_HANDLE, s, &Sets::mesh, &Sets::impostor);
    // The shadow pass's sets hold an image at the shadow map's binding too though their pipelines
    // never read it (lavapipe dereferences every image in a bound set): options.shadowPassImage,
    // because binding the map being drawn makes llvmpipe recompile its shaders every frame
    // (measured: a fifth to a quarter of the CPU time).
    if (shadows_) {
      assert(options.shadowPassImage);
      writeSets(dev, r.shadowFrames[i], options.shadowPassImage, s, &Sets::shadowMesh, &Sets::shadowImpostor);
    }
    sets_.push_back(s);
  }
}

gpu::UniquePipeline CrowdDraw::createMeshPipeline(bool skinned) const {
  assert(skinned || !computeSkinning_);
  gpu::GraphicsPipelineDesc desc;
  desc.vertex = computeSkinning_ ? shaders::crowd_skinned_vert : shaders::crowd_vert;
  desc.fragment = shadows_ ? std::span<const std::uint32_t>(shaders::crowd_shadowed_frag)
                           : std::span<const std::uint32_t>(shaders::crowd_frag);
  desc.layout = &meshLayout_;
  desc.colorFormat = colorFormat_;
  desc.depthFormat = depthFormat_;
  desc.cache = ctx_.pipelineCache();
  const FragmentConstants fragment(colorFormat_);
  desc.fragmentSpecialization = fragment.info();
  const VkBool32 skin = skinned ? VK_TRUE : VK_FALSE;  // crowd.vert's constant 0
  const VkSpecializationMapEntry entry{0, 0, sizeof skin};
  const VkSpecializationInfo spec{1, &entry, sizeof skin, &skin};
  if (!skinned) desc.vertexSpecialization = &spec;
  return gpu::createGraphicsPipeline(ctx_.device(), desc);
}

// The mesh and impostor sets reading `frame` (the camera's or the light's); `shadowMap` at the
// shadow map's binding (with shadow maps).
void CrowdDraw::writeSets(VkDevice dev, const gpu::Buffer& frame, VkImageView shadowMap, Sets& s,
                          VkDescriptorSet Sets::*mesh, VkDescriptorSet Sets::*impostorSet) const {
  const CrowdResources::Texels& t = r_.texels;
  s.*mesh = pool_.allocate(meshLayout_);
  gpu::DescriptorWriter m(s.*mesh, meshLayout_.desc());
  if (computeSkinning_)
    m.uniform(skinned::Frame, frame).texels(skinned::drawListTexels, t.drawList.get())
        .texels(skinned::slotTexels, t.slotsUint.get()).texels(skinned::skinnedTexels, t.skinned.get());
  else
    m.uniform(draw::Frame, frame).texels(draw::vertexTexels, t.vertices.get())
        .texels(draw::vertexTexelsUint, t.verticesUint.get()).texels(draw::instanceTexels, t.instances.get())
        .texels(draw::drawListTexels, t.drawList.get()).texels(draw::paletteTexels, t.palettes.get());
  if (shadows_)
    m.sampled(shaders::crowd_draw_shadowed::shadowMap, shadowSampler_, shadowMap,
              VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL);
  m.write(dev);
  if (!r_.atlas) return;
  s.*impostorSet = pool_.allocate(impostorLayout_);
  gpu::DescriptorWriter(s.*impostorSet, impostor::kLayout)
      .uniform(impostor::Frame, frame).texels(impostor::drawListTexels, t.drawList.get())
      .texels(impostor::quadTexels, t.quads.get()).texels(impostor::quadTexelsUint, t.quadsUint.get())
      .texels(impostor::tileTexels, t.tiles.get()).texels(impostor::spriteTexels, t.farSprites.get())
      .sampled(impostor::atlas, r_.atlasSampler.get(), r_.atlas->image.view())
      .write(dev);
}

void CrowdDraw::record(VkCommandBuffer cb, std::uint32_t slot, CrowdParts parts, VkPipeline mesh) const {
  const Pipelines p{mesh ? mesh : mesh_.get(), impostor_.get(), impostorPoints_.get(), impostorLines_.get(), &meshLayout_};
  recordRecords(cb, p, sets_[slot].mesh, sets_[slot].impostor, parts, false);
}

void CrowdDraw::recordShadow(VkCommandBuffer cb, std::uint32_t slot, CrowdParts parts) const {
  assert(shadows_);
  const Pipelines p{shadowMesh_.get(), shadowImpostor_.get(), shadowImpostorPoints_.get(), VK_NULL_HANDLE,
                    &meshLayout_};
  recordRecords(cb, p, sets_[slot].shadowMesh, sets_[slot].shadowImpostor, parts, true);
}

// The shadow pass's point records are the casters' (shadowPointDraws), and it draws no lines
// (the casters among the line sprites are listed as points).
void CrowdDraw::recordRecords(VkCommandBuffer cb, const Pipelines& p, VkDescriptorSet meshSet,
                              VkDescriptorSet impostorSet, CrowdParts parts, bool shadowPass) const {
  const VkBuffer counters = r_.counters.handle();
  constexpr VkDeviceSize kDrawCount = offsetof(gpu::CrowdCountersGpu, drawCount);
  const std::uint32_t buckets = r_.bucketCount;
  if (parts.meshes) {
    vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, p.mesh);
    vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, p.meshLayout->get(), 0, 1, &meshSet, 0, nullptr);
    vkCmdBindIndexBuffer(cb, r_.indices.handle(), 0, VK_INDEX_TYPE_UINT32);
    // One record per non-empty (archetype, LOD): lavapipe replays records on the CPU, so few and
    // large ones.
    vkCmdDrawIndexedIndirectCount(cb, r_.draws.handle(), 0, counters, kDrawCount, buckets,
                                  sizeof(gpu::DrawCommandGpu));
  }
  if (!r_.atlas || !parts.impostors) return;
  // Far characters: one quad each (those crossing the view's edge), counted in drawCount.y.
  vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, p.impostor);
  vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, impostorLayout_.get(), 0, 1, &impostorSet, 0, nullptr);
  vkCmdBindIndexBuffer(cb, r_.quadIndices.handle(), 0, VK_INDEX_TYPE_UINT32);
  vkCmdDrawIndexedIndirectCount(cb, r_.impostorDraws.handle(), 0, counters, kDrawCount + sizeof(std::uint32_t),
                                buckets, sizeof(gpu::DrawCommandGpu));
  if (!shadowPass && r_.sprites.lineClasses != 0) {  // the line sprites, a draw per width class
    vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, p.lines);
    const std::uint32_t archetypes = buckets / VANTAGE_MAX_LODS;
    for (std::uint32_t c = 0; c < r_.sprites.lineClasses; ++c) {
      vkCmdSetLineWidth(cb, float(c + r_.sprites.lineWidthExtra));
      vkCmdDrawIndirectCount(cb, r_.lineDraws.handle(), VkDeviceSize{c} * archetypes * sizeof(gpu::DrawCommandGpu),
                             r_.lineDrawCounts.handle(), c * sizeof(std::uint32_t), archetypes,
                             sizeof(gpu::DrawCommandGpu));
    }
  }
  vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, p.points);
  vkCmdDrawIndirectCount(cb, (shadowPass ? r_.shadowPointDraws : r_.pointDraws).handle(), 0, counters,
                         kDrawCount + (shadowPass ? 3 : 2) * sizeof(std::uint32_t), buckets,
                         sizeof(gpu::DrawCommandGpu));
}

}  // namespace vantage::render
