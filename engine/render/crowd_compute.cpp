#include "render/crowd_compute.h"

#include <cstddef>

#include "gpu/pipeline.h"
#include "vantage_sets/crowd_blend.h"
#include "vantage_sets/crowd_cull.h"
#include "vantage_sets/crowd_finalize.h"
#include "vantage_sets/crowd_skin.h"
#include "vantage_shaders.h"

namespace vantage::render {

CrowdCompute::CrowdCompute(gpu::Context& ctx, const CrowdResources& r, bool computeSkinning,
                           std::uint32_t framesInFlight)
    : r_(r) {
  const VkDevice dev = ctx.device();
  namespace cull = shaders::crowd_cull;
  namespace finalize = shaders::crowd_finalize;
  namespace blend = shaders::crowd_blend;
  namespace skin = shaders::crowd_skin;
  cullLayout_ = gpu::PipelineLayout(dev, cull::kLayout, sizeof(gpu::CrowdCullPush));
  finalizeLayout_ = gpu::PipelineLayout(dev, finalize::kLayout);
  blendLayout_ = gpu::PipelineLayout(dev, blend::kLayout);
  skinLayout_ = gpu::PipelineLayout(dev, skin::kLayout);
  const VkPipelineCache cache = ctx.pipelineCache();
  cull_ = gpu::createComputePipeline(dev, cullLayout_, shaders::crowd_cull_comp, cache);
  map_ = gpu::createComputePipeline(dev, cullLayout_, shaders::crowd_map_comp, cache);
  place_ = gpu::createComputePipeline(dev, cullLayout_, shaders::crowd_place_comp, cache);
  pair_ = gpu::createComputePipeline(dev, cullLayout_, shaders::crowd_pair_comp, cache);
  finalize_ = gpu::createComputePipeline(dev, finalizeLayout_, shaders::crowd_finalize_comp, cache);
  blend_ = gpu::createComputePipeline(dev, blendLayout_, shaders::crowd_blend_comp, cache);
  // Only the skinning mode's own pipelines are created (each costs lavapipe milliseconds of
  // start-up); the other mode's set exists, unused.
  if (computeSkinning) skin_ = gpu::createComputePipeline(dev, skinLayout_, shaders::crowd_skin_comp, cache);

  const std::pair<const gpu::SetLayoutDesc*, std::uint32_t> counts[] = {
      {&cull::kLayout, framesInFlight}, {&finalize::kLayout, framesInFlight},
      {&blend::kLayout, framesInFlight}, {&skin::kLayout, framesInFlight}};
  pool_ = gpu::DescriptorPool(dev, counts);
  const CrowdResources::Texels& t = r.texels;
  for (std::uint32_t i = 0; i < framesInFlight; ++i) {
    const gpu::Buffer& frame = r.frames[i];
    Sets s{pool_.allocate(cullLayout_), pool_.allocate(finalizeLayout_), pool_.allocate(blendLayout_),
           pool_.allocate(skinLayout_)};
    gpu::DescriptorWriter(s.cull, cull::kLayout)
        .uniform(cull::Frame, frame)
        // Static tables, as texels.
        .texels(cull::archetypeTexels, t.archetypes.get()).texels(cull::archetypeTexelsUint, t.archetypesUint.get())
        .texels(cull::keyViewTexels, t.keyViews.get()).texels(cull::keyViewTexelsUint, t.keyViewsUint.get())
        .texels(cull::stationTexels, t.stationsUint.get()).storage(cull::Hull, r.hull)
        .texels(cull::waveTexels, t.waveSamples.get()).texels(cull::waveTexelsUint, t.waveSamplesUint.get())
        .texels(cull::instanceTexels, t.instances.get()).texels(cull::instanceTexelsUint, t.instancesUint.get())
        .texels(cull::bucketInfoTexels, t.bucketInfoUint.get())
        .texels(cull::rowTexels, t.impostorRows.get()).texels(cull::impostorTexels, t.impostorsUint.get())
        .texels(cull::tileTexels, t.tiles.get()).texels(cull::farPoseTexels, t.farPoseRows.get())
        // Per-instance state, kept across frames: written as storage, read as texels too.
        .storage(cull::States, r.states).texels(cull::stateTexelsUint, t.statesUint.get())
        // Culling's output.
        .storage(cull::VisibleList, r.visibleList).texels(cull::visibleTexels, t.visibleUint.get())
        .storage(cull::Counters, r.counters)
        // The map pass's output.
        .storage(cull::Stencils, r.stencils).storage(cull::Buckets, r.buckets).storage(cull::DrawList, r.drawList)
        .storage(cull::Slots, r.slots).texels(cull::slotTexels, t.slotsUint.get())
        .storage(cull::Quads, r.impostorQuads).texels(cull::quadTexelsUint, t.quadsUint.get())
        .storage(cull::BlendList, r.blendList)
        .storage(cull::FarSprites, r.farSprites).texels(cull::spriteTexels, t.farSprites.get())
        // The pair pass's output, for the place pass.
        .storage(cull::SpriteClasses, r.spriteClasses)
        .storage(cull::SpriteSlots, r.spriteSlots).texels(cull::spriteSlotTexels, t.spriteSlots.get())
        .write(dev);
    gpu::DescriptorWriter(s.finalize, finalize::kLayout)
        .uniform(finalize::Frame, frame).storage(finalize::Buckets, r.buckets).storage(finalize::Counters, r.counters)
        .storage(finalize::SpriteClasses, r.spriteClasses)
        .storage(finalize::Draws, r.draws).storage(finalize::ImpostorDraws, r.impostorDraws)
        .storage(finalize::PointDraws, r.pointDraws).storage(finalize::ShadowPointDraws, r.shadowPointDraws)
        .storage(finalize::LineDraws, r.lineDraws).storage(finalize::LineDrawCounts, r.lineDrawCounts)
        .write(dev);
    gpu::DescriptorWriter(s.blend, blend::kLayout)
        .uniform(blend::Frame, frame).storage(blend::Archetypes, r.archetypes)
        .texels(blend::keyViewTexels, t.keyViews.get()).texels(blend::keyViewTexelsUint, t.keyViewsUint.get())
        .texels(blend::stationTexels, t.stationsUint.get()).storage(blend::Hull, r.hull)
        .storage(blend::Poses, r.poses).storage(blend::Parents, r.parents).storage(blend::Entries, r.entries)
        .storage(blend::Instances, r.instances).storage(blend::States, r.states)
        .storage(blend::Counters, r.counters).storage(blend::Slots, r.slots).storage(blend::BlendList, r.blendList)
        .storage(blend::Stencils, r.stencils).storage(blend::Palettes, r.palettes)
        .write(dev);
    gpu::DescriptorWriter(s.skin, skin::kLayout)
        .uniform(skin::Frame, frame).storage(skin::Vertices, r.vertices).storage(skin::Instances, r.instances)
        .storage(skin::Palettes, r.palettes).storage(skin::BucketInfo, r.bucketInfo).storage(skin::Slots, r.slots)
        .storage(skin::Counters, r.counters).storage(skin::BlendList, r.blendList).storage(skin::Skinned, r.skinned)
        .write(dev);
    sets_.push_back(s);
  }
}

void CrowdCompute::bind(VkCommandBuffer cb, const gpu::PipelineLayout& layout, const gpu::UniquePipeline& pipeline,
                        VkDescriptorSet set, const gpu::CrowdCullPush* push) const {
  vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.get());
  vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, layout.get(), 0, 1, &set, 0, nullptr);
  if (push) vkCmdPushConstants(cb, layout.get(), layout.pushStages(), 0, sizeof *push, push);
}

void CrowdCompute::dispatchIndirect(VkCommandBuffer cb, VkDeviceSize counterOffset) const {
  vkCmdDispatchIndirect(cb, r_.counters.handle(), counterOffset);
}

void CrowdCompute::cull(VkCommandBuffer cb, std::uint32_t slot, const gpu::CrowdCullPush& push) const {
  bind(cb, cullLayout_, cull_, sets_[slot].cull, &push);
  vkCmdDispatch(cb, (r_.instanceCount + VANTAGE_CROWD_GROUP_SIZE - 1) / VANTAGE_CROWD_GROUP_SIZE, 1, 1);
}

void CrowdCompute::map(VkCommandBuffer cb, std::uint32_t slot, const gpu::CrowdCullPush& push) const {
  bind(cb, cullLayout_, map_, sets_[slot].cull, &push);
  dispatchIndirect(cb, offsetof(gpu::CrowdCountersGpu, dispatchMap));
}

void CrowdCompute::pair(VkCommandBuffer cb, std::uint32_t slot, const gpu::CrowdCullPush& push) const {
  bind(cb, cullLayout_, pair_, sets_[slot].cull, &push);
  dispatchIndirect(cb, offsetof(gpu::CrowdCountersGpu, dispatchMap));
}

void CrowdCompute::finalize(VkCommandBuffer cb, std::uint32_t slot) const {
  bind(cb, finalizeLayout_, finalize_, sets_[slot].finalize);
  vkCmdDispatch(cb, 1, 1, 1);
}

void CrowdCompute::place(VkCommandBuffer cb, std::uint32_t slot, const gpu::CrowdCullPush& push) const {
  bind(cb, cullLayout_, place_, sets_[slot].cull, &push);
  dispatchIndirect(cb, offsetof(gpu::CrowdCountersGpu, dispatchMap));
}

void CrowdCompute::blend(VkCommandBuffer cb, std::uint32_t slot) const {
  bind(cb, blendLayout_, blend_, sets_[slot].blend);
  dispatchIndirect(cb, offsetof(gpu::CrowdCountersGpu, dispatchBlend));
}

void CrowdCompute::skin(VkCommandBuffer cb, std::uint32_t slot) const {
  bind(cb, skinLayout_, skin_, sets_[slot].skin);
  dispatchIndirect(cb, offsetof(gpu::CrowdCountersGpu, dispatchSkin));
}

}  // namespace vantage::render
