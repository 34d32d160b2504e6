#include "render/crowd_renderer.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>
#include <utility>

#include "gpu/check.h"

namespace vantage::render {

namespace {

CrowdTablesOptions tablesOptions(const CrowdRenderOptions& options) {
  return {options.impostors, options.skinning == CrowdSkinning::kCompute};
}

}  // namespace

Status CrowdRenderer::checkLimits(const gpu::Context& ctx, const Crowd& crowd,
                                  const CrowdRenderOptions& options) {
  std::uint64_t stride = 1, poses = 0;
  for (std::size_t a = 0; a < crowd.archetypes.size(); ++a) {
    const Character& c = *crowd.archetypes[a].character;
    if (c.nodes.size() > VANTAGE_MAX_NODES)
      return Error{"archetype " + std::to_string(a) + ": " + std::to_string(c.nodes.size()) +
                   " nodes; the crowd blend pass holds at most " + std::to_string(VANTAGE_MAX_NODES)};
    stride = std::max<std::uint64_t>(stride, c.palette.size());
    poses += crowd.archetypes[a].viewSpace->poses().size();
  }
  const std::uint64_t n = std::max<std::size_t>(crowd.instances.size(), 1);
  const std::uint64_t regions = drawListRegions(std::uint32_t(crowd.archetypes.size()));
  const std::uint64_t range = ctx.limits().maxStorageBufferRange;
  const struct {
    const char* what;
    std::uint64_t bytes;
  } buffers[] = {{"instances", n * sizeof(gpu::InstanceGpu)},
                 {"stencils", n * sizeof(gpu::StencilGpu)},
                 {"palettes", n * stride * sizeof(glm::mat4)},
                 {"draw lists", regions * n * sizeof(glm::uvec2)}};
  for (const auto& b : buffers)
    if (b.bytes > range)
      return Error{std::to_string(crowd.instances.size()) + " characters need " +
                   std::to_string(b.bytes >> 20) + " MB of " + b.what + " in one buffer; " +
                   ctx.info().name + " allows " + std::to_string(range >> 20) +
                   " MB per storage buffer: use fewer characters"};
  // Culling, the map pass and the mesh draws read the instances as texels of 16 bytes, the
  // mesh draws the palettes and compute skinning's output as texels of 16 too, the vertex shaders
  // the draw lists as texels of 8 (CrowdResources::texels).
  for (const auto& [what, texels] : {std::pair{"instance data", n * VANTAGE_INSTANCE_TEXELS},
                                     std::pair{"palettes", n * stride * 4}, std::pair{"draw lists", regions * n},
                                     std::pair{"skinned vertices", 2 * std::uint64_t(skinnedVertexCapacity(std::uint32_t(n), options))}})
    if (texels > ctx.limits().maxTexelBufferElements)
      return Error{std::to_string(crowd.instances.size()) + " characters need " + std::to_string(texels) +
                   " texels of " + what + " in one texel buffer; " + ctx.info().name + " allows " +
                   std::to_string(ctx.limits().maxTexelBufferElements) + ": use fewer characters"};
  // The key poses' rows must fit; the wave poses take what they leave (ImpostorAtlasOptions).
  if (options.impostors && poses * ImpostorAtlasOptions{}.tileSize > ctx.limits().maxImageDimension2D)
    return Error{std::to_string(poses) + " key poses in all: the impostor atlas would exceed " +
                 std::to_string(ctx.limits().maxImageDimension2D) + " pixels"};
  return Ok{};
}

CrowdRenderer::CrowdRenderer(gpu::Context& ctx, const Crowd& crowd, VkFormat colorFormat,
                             VkFormat depthFormat, std::uint32_t framesInFlight,
                             const CrowdRenderOptions& options)
    : ctx_(ctx),
      crowd_(crowd),
      options_(options),
      resources_(ctx, crowd, buildCrowdTables(crowd, tablesOptions(options)), options, framesInFlight),
      compute_(ctx, resources_, options.skinning == CrowdSkinning::kCompute, framesInFlight),
      draw_(ctx, resources_, options, colorFormat, depthFormat, framesInFlight) {
  assert(checkLimits(ctx, crowd, options).ok());
  if (ctx.limits().timestampComputeAndGraphics) {
    VkQueryPoolCreateInfo qci{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    qci.queryType = VK_QUERY_TYPE_TIMESTAMP;
    qci.queryCount = 5 * framesInFlight;
    VkQueryPool pool;
    VK_CHECK(vkCreateQueryPool(ctx.device(), &qci, nullptr, &pool));
    timestamps_ = gpu::UniqueQueryPool(ctx.device(), pool);
    timestampPeriodNs_ = ctx.limits().timestampPeriod;
  }
  timePasses_.assign(framesInFlight, false);
  casterPixels_.assign(framesInFlight, INFINITY);
  timestampsWritten_.assign(framesInFlight, false);
  timestampsOpen_.assign(framesInFlight, false);
}

// The owner retires every frame that used these resources before destroying the renderer.
CrowdRenderer::~CrowdRenderer() = default;

void CrowdRenderer::update(std::uint32_t slot, const GlobalCamera& camera, VkExtent2D viewport,
                           const CrowdFrameSettings& settings) {
  const CrowdResources& r = resources_;
  const float aspect = float(viewport.width) / float(std::max(viewport.height, 1u));
  gpu::CrowdFrameGpu f{};
  f.viewProj = camera.projection(aspect) * camera.view();
  f.cameraPosition = glm::vec4(camera.position, camera.time);
  f.cameraLookAt = glm::vec4(camera.lookAt, std::tan(glm::radians(camera.fovYDegrees) * 0.5f));
  const Frustum frustum = frustumFromViewProj(f.viewProj);
  for (int i = 0; i < 6; ++i) f.frustum[i] = frustum.planes[std::size_t(i)];
  f.waveCenter = glm::vec4(crowd_.waveCenter, 0.0f);
  f.viewport = glm::vec4(float(viewport.width), float(viewport.height), float(settings.viewportOffset.x),
                         float(settings.viewportOffset.y));
  const VkExtent2D atlas = r.atlas ? r.atlas->image.extent() : VkExtent2D{1, 1};
  timePasses_[slot] = settings.timePasses;
  // Without shadow maps no point sprite is listed as a caster.
  casterPixels_[slot] = shadows() ? settings.lighting.shadowPixels : INFINITY;
  f.sprites = glm::uvec4(r.sprites.lineClasses, r.sprites.pairs ? 1u : 0u, atlas.width, atlas.height);
  f.wave = glm::vec4(waveAzimuth(crowd_, camera.lookAt), 0.0f, 0.0f, 0.0f);
  f.lodPixels = glm::vec4(settings.lod.pixels[0], settings.lod.pixels[1], kLodHysteresis, r.sprites.pointPixels);
  f.counts = glm::uvec4(r.instanceCount, r.bucketCount, r.paletteStride, settings.cull ? 1u : 0u);
  const Lighting& l = settings.lighting;
  f.lightDirection = glm::vec4(glm::normalize(l.direction), 0.0f);
  f.lightColor = glm::vec4(l.color, l.intensity);
  f.ambientColor = glm::vec4(l.ambient, 0.0f);
  f.skyColor = glm::vec4(l.sky, 0.0f);
  const std::uint32_t stencil =
      settings.stencil ? std::clamp(settings.stencil->r, 1u, 255u) | std::uint32_t(settings.stencil->mode) << 8 : 0u;
  f.options = glm::uvec4(r.atlas ? kFarLod : VANTAGE_NONE, stencil, std::max(r.instanceCount, 1u),
                         settings.lodColors ? 1u : 0u);
  if (shadows()) {
    const CrowdShadow& sh = settings.shadow;
    f.lightViewProj = sh.viewProj;
    f.shadow = glm::vec4(sh.strength, sh.depthBias, sh.normalOffset, 0.0f);
    // The shadow pass's frame: the same, seen from the light (the vertex shaders read viewProj,
    // and the impostors face cameraPosition).
    gpu::CrowdFrameGpu light = f;
    light.viewProj = sh.viewProj;
    light.viewport = glm::vec4(sh.mapSize, 0.0f, 0.0f);
    light.shadow.w = l.shadowPixels;
    light.cameraPosition = glm::vec4(sh.eye, camera.time);
    std::memcpy(r.shadowFrames[slot].mapped(), &light, sizeof light);
  }
  std::memcpy(r.frames[slot].mapped(), &f, sizeof f);
}

// Timestamps after all earlier work of the command buffer: pass boundaries (timed frames only).
void CrowdRenderer::stamp(VkCommandBuffer cb, std::uint32_t slot, std::uint32_t query) const {
  if (timestampsOpen_[slot])
    vkCmdWriteTimestamp2(cb, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, timestamps_.get(), 5 * slot + query);
}

// The previous frame is done with what this one rewrites; the records, counters and sprite
// classes start from their resets.
void CrowdRenderer::beginFrame(VkCommandBuffer cb, std::uint32_t slot) {
  const CrowdResources& r = resources_;
  // This slot's previous frame has retired: its queries may be reset. Its times are the last
  // frame's only.
  timestampsWritten_[slot] = false;
  timestampsOpen_[slot] = timestamps_ && timePasses_[slot];
  if (timestampsOpen_[slot]) vkCmdResetQueryPool(cb, timestamps_.get(), 5 * slot, 5);
  // The previous frame's passes and draw are done with the records, counters, stencils and
  // palettes before this frame resets and rewrites them (WAR across submissions).
  gpu::memoryBarrier(cb,
                     VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT |
                         VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                     VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT |
                         VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_2_TRANSFER_READ_BIT,
                     VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                     VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT |
                         VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
  // After that barrier: on lavapipe it waits for the previous frame's rasterization, which is
  // not culling's time.
  stamp(cb, slot, 0);
  vkCmdUpdateBuffer(cb, r.buckets.handle(), 0, r.bucketRecords.size() * sizeof(gpu::DrawCommandGpu),
                    r.bucketRecords.data());
  gpu::CrowdCountersGpu reset{};
  reset.dispatchMap = glm::uvec4(0, 1, 1, 0);
  vkCmdUpdateBuffer(cb, r.counters.handle(), 0, sizeof reset, &reset);
  vkCmdFillBuffer(cb, r.spriteClasses.handle(), 0, VK_WHOLE_SIZE, 0u);
  // The resets land before culling and the map pass count into them.
  gpu::memoryBarrier(cb, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                     VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
}

void CrowdRenderer::recordCompute(VkCommandBuffer cb, std::uint32_t slot) {
  const CrowdResources& r = resources_;
  const bool sprites = r.sprites.pointPixels > 0.0f;
  const gpu::CrowdCullPush push{std::max(r.instanceCount, 1u), r.skinnedCapacity, casterPixels_[slot], 0};
  beginFrame(cb, slot);

  compute_.cull(cb, slot, push);
  // The visible list and its count are complete before the map pass is sized by them and reads
  // them (the list as texels), and culling's state writes before the map pass reads the states.
  gpu::memoryBarrier(cb, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                     VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT |
                         VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
  compute_.map(cb, slot, push);
  stamp(cb, slot, 1);
  // The map pass's counts and records are complete before finalize compacts them, and its
  // states, slots and quads before the pair pass reads them (as texels).
  gpu::memoryBarrier(cb, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                     VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT |
                         VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
  if (sprites) {  // the sprites classed (and paired) before finalize lays them out
    compute_.pair(cb, slot, push);
    gpu::memoryBarrier(cb, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                       VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                       VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
  }

  compute_.finalize(cb, slot);
  stamp(cb, slot, 2);
  // The blend dispatch size is read as an indirect argument; the blend list, slots and local
  // cameras by the blend shader; where each sprite class starts, and the map pass's slots and
  // quads (as texels), by the place pass.
  gpu::memoryBarrier(cb, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                     VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT |
                         VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
  if (sprites) compute_.place(cb, slot, push);  // beside the blend: no barrier between them

  compute_.blend(cb, slot);
  if (options_.skinning == CrowdSkinning::kCompute) {
    // Palettes from the blend feed compute skinning.
    gpu::memoryBarrier(cb, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                       VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
    compute_.skin(cb, slot);
  }
  stamp(cb, slot, 3);
  // Palettes, draw lists and the compacted records feed the draw (the impostors' vertex shaders
  // read the draw list and quads as texels); everything may be copied out.
  gpu::memoryBarrier(cb, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT |
                         VK_PIPELINE_STAGE_2_COPY_BIT,
                     VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_SAMPLED_READ_BIT |
                         VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_2_TRANSFER_READ_BIT);

  // This frame's counts for the host (frameCounts), visible once the slot's fence is waited on.
  const VkBuffer counts = r.countsReadback[slot].handle();
  const VkBufferCopy counters{0, 0, sizeof(gpu::CrowdCountersGpu)};
  vkCmdCopyBuffer(cb, r.counters.handle(), counts, 1, &counters);
  const VkBufferCopy records{0, sizeof(gpu::CrowdCountersGpu), r.bucketCount * sizeof(gpu::DrawCommandGpu)};
  vkCmdCopyBuffer(cb, r.buckets.handle(), counts, 1, &records);
  gpu::memoryBarrier(cb, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
}

void CrowdRenderer::recordDraw(VkCommandBuffer cb, std::uint32_t slot, CrowdParts parts) {
  draw_.record(cb, slot, parts);
  if (timestampsOpen_[slot]) {  // only a frame whose compute reset the queries is timed
    stamp(cb, slot, 4);
    timestampsOpen_[slot] = false;
    timestampsWritten_[slot] = true;
  }
}

void CrowdRenderer::recordShadow(VkCommandBuffer cb, std::uint32_t slot, CrowdParts parts) {
  draw_.recordShadow(cb, slot, parts);
}

bool CrowdRenderer::passTimes(std::uint32_t slot, PassTimes* out) const {
  if (!timestamps_ || !timestampsWritten_[slot]) return false;
  std::uint64_t t[5];
  if (vkGetQueryPoolResults(ctx_.device(), timestamps_.get(), 5 * slot, 5, sizeof t, t, sizeof t[0],
                            VK_QUERY_RESULT_64_BIT) != VK_SUCCESS)
    return false;
  // Signed: a timestamp before the one it follows shows as a negative time, not a huge one.
  const auto ms = [&](int i) { return double(std::int64_t(t[i + 1] - t[i])) * timestampPeriodNs_ * 1e-6; };
  out->cull = ms(0);
  out->finalize = ms(1);
  out->blend = ms(2);
  out->draw = ms(3);
  return true;
}

CrowdRenderer::FrameCounts CrowdRenderer::frameCounts(std::uint32_t slot) {
  const CrowdResources& r = resources_;
  r.countsReadback[slot].invalidate();
  const auto* bytes = static_cast<const std::uint8_t*>(r.countsReadback[slot].mapped());
  gpu::CrowdCountersGpu c;
  std::memcpy(&c, bytes, sizeof c);
  FrameCounts out;
  out.visible = c.visible.x;
  out.perBucket.resize(r.bucketCount);
  for (std::uint32_t b = 0; b < r.bucketCount; ++b) {
    gpu::DrawCommandGpu d;
    std::memcpy(&d, bytes + sizeof c + b * sizeof d, sizeof d);
    // The far LOD's records count the characters drawn as sprites in firstIndex.
    const bool far = r.atlas && b % VANTAGE_MAX_LODS == kFarLod;
    out.perBucket[b] = d.instanceCount + (far ? d.firstIndex : 0u);
  }
  return out;
}

}  // namespace vantage::render
