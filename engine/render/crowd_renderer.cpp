#include "render/crowd_renderer.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>
#include <map>
#include <utility>

#include "gpu/check.h"
#include "render/impostor_atlas.h"
#include "render/target.h"
#include "vantage_shaders.h"
#include "viewspace/evaluator.h"

namespace vantage::render {

static_assert(kWaveSamples == VANTAGE_WAVE_SAMPLES, "one wave table size on both sides");

using gpu::Buffer;
using gpu::MemoryDomain;

namespace {

constexpr VkBufferUsageFlags kStorage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
constexpr VkBufferUsageFlags kTexels = VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT;
// The level drawn as impostors (with an atlas): CrowdFrameGpu.options.x.
constexpr std::uint32_t kImpostorLevel = 2;

// Compute skinning's output: room for this many skinned vertices (0 with vertex-shader skinning).
std::uint32_t skinnedVertexCapacity(std::uint32_t instances, const CrowdRenderOptions& options) {
  if (options.skinning != CrowdSkinning::kCompute) return 0;
  return options.maxSkinnedVertices ? options.maxSkinnedVertices
                                    : std::clamp<std::uint32_t>(instances * 48u, 65536u, 3000000u);
}

// The draw list's regions of one entry per instance: one per (archetype, LOD) bucket, then one
// per archetype for its point sprites that cast a shadow (gpu_types.h, DrawCommandGpu).
std::uint32_t drawListRegions(std::uint32_t archetypes) { return archetypes * (VANTAGE_MAX_LODS + 1); }

std::uint32_t packColor(const glm::vec4& c) {
  auto u8 = [](float v) { return std::uint32_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
  return u8(c.r) | u8(c.g) << 8 | u8(c.b) << 16 | u8(c.a) << 24;
}

// The bits of a uint in a float slot (shaders read them back with floatBitsToUint).
float uintAsFloatBits(std::uint32_t v) {
  float f;
  std::memcpy(&f, &v, sizeof f);
  return f;
}

// WaveSampleGpu::farPose of the wave path's sample i: its far pose, and whether that pose holds
// up to the next sample (16 cameras along the way all get it; a change of pose narrower than that
// is a near-tie the search would settle either way).
glm::uvec4 waveFarPose(const ViewSpace& vs, const std::vector<ViewCamera>& samples, std::uint32_t i) {
  const std::uint32_t pose = nearestKeyPose(vs, samples[i]);
  bool holds = i + 1 < samples.size();
  for (std::uint32_t k = 1; k <= 16 && holds; ++k)
    holds = nearestKeyPose(vs, waveCamera(samples, (float(i) + float(k) / 16.0f) / float(samples.size() - 1))) == pose;
  return glm::uvec4(pose, holds ? 1u : 0u, 0u, 0u);
}

// Everything the GPU reads about archetypes, flattened into arrays.
struct StaticData {
  std::vector<gpu::CrowdArchetypeGpu> archetypes;
  std::vector<gpu::KeyViewGpu> keyViews;
  std::vector<gpu::StationGpu> stations;
  std::vector<glm::uvec4> hull;
  std::vector<gpu::WaveSampleGpu> waveSamples;
  std::vector<gpu::JointTransformGpu> poses;
  std::vector<std::uint32_t> parents;
  std::vector<gpu::PaletteEntryGpu> entries;
  std::vector<gpu::CrowdVertexGpu> vertices;
  std::vector<std::uint32_t> indices;
  struct Lod {
    std::uint32_t firstVertex = 0, vertexCount = 0, firstIndex = 0, indexCount = 0;
  };
  std::vector<Lod> lods;  // archetype * VANTAGE_MAX_LODS + lod
};

void addViewSpace(const Archetype& a, StaticData& d, gpu::CrowdArchetypeGpu& g) {
  const ViewSpace& vs = *a.viewSpace;
  g.offsets = {std::uint32_t(d.keyViews.size()), std::uint32_t(d.stations.size()),
               std::uint32_t(d.poses.size()), std::uint32_t(d.hull.size())};
  for (const KeyView& k : vs.keyViews())
    d.keyViews.push_back({glm::vec4(k.lookAt, k.time), glm::vec4(k.direction, 0.0f),
                          glm::uvec4(g.offsets.y + k.firstStation, k.stationCount, 0, 0)});
  for (const Station& s : vs.stations()) {
    d.stations.push_back({glm::vec4(s.distance, uintAsFloatBits(s.pose), 0.0f, 0.0f)});
  }
  for (const HullTriangle& t : vs.hull()) d.hull.push_back(glm::uvec4(t.a, t.b, t.c, 0));
  for (const Pose& p : vs.poses())
    for (const Transform& t : p.locals)
      d.poses.push_back({glm::vec4(t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w),
                         glm::vec4(t.translation, 0.0f), glm::vec4(t.scale, 0.0f)});
  const std::uint32_t firstWaveSample = std::uint32_t(d.waveSamples.size());
  assert(a.waveSamples.size() == kWaveSamples);
  for (std::uint32_t i = 0; i < kWaveSamples; ++i) {
    const ViewCamera& c = a.waveSamples[i];
    d.waveSamples.push_back({glm::vec4(c.lookAt, c.time), glm::vec4(c.direction, c.distance),
                             waveFarPose(vs, a.waveSamples, i)});
  }
  g.counts.x = std::uint32_t(vs.keyViews().size());
  g.counts.w = std::uint32_t(vs.hull().size());
  g.offsets2.z = firstWaveSample;
  g.offsets2.w = kWaveSamples;
  g.stencil.x = a.stencil.r;
  g.stencil.y = static_cast<std::uint32_t>(a.stencil.mode);
  g.params = glm::vec4(vs.timeScale(), 0.0f, 0.0f, 0.0f);
  g.defaultLookAt = glm::vec4(vs.defaultLookAt(), 0.0f);
  g.fallbackDirection = glm::vec4(vs.keyViews()[0].direction, 0.0f);
}

gpu::CrowdVertexGpu crowdVertex(const Character& c, const Primitive& prim, std::uint32_t v) {
  const Vertex& in = c.vertices[v];
  gpu::CrowdVertexGpu out;
  out.position = glm::vec4(in.position, 1.0f);
  out.normal = glm::vec4(in.normal, 0.0f);
  out.weights = in.weights;
  out.joints = glm::uvec4(in.joints.x | (std::uint32_t{in.joints.y} << 16),
                          in.joints.z | (std::uint32_t{in.joints.w} << 16),
                          packColor(c.materials[prim.material].baseColorFactor), 0u);
  return out;
}

void addCharacter(const Character& c, StaticData& d, gpu::CrowdArchetypeGpu& g) {
  g.counts.y = std::uint32_t(c.nodes.size());
  g.counts.z = std::uint32_t(c.palette.size());
  g.offsets2.x = std::uint32_t(d.parents.size());
  g.offsets2.y = std::uint32_t(d.entries.size());
  for (const Node& n : c.nodes) d.parents.push_back(n.parent == kNoIndex ? VANTAGE_NONE : n.parent);
  for (const PaletteEntry& e : c.palette) d.entries.push_back({e.inverseBind, glm::uvec4(e.node, 0, 0, 0)});
  // Each level's vertices contiguous, its indices local to them: compute skinning walks a
  // character's level as one range.
  const std::uint32_t lodCount = std::min<std::uint32_t>(c.lodCount, VANTAGE_MAX_LODS);
  g.stencil.z = lodCount;
  for (std::uint32_t lod = 0; lod < VANTAGE_MAX_LODS; ++lod) {
    StaticData::Lod range;
    range.firstVertex = std::uint32_t(d.vertices.size());
    range.firstIndex = std::uint32_t(d.indices.size());
    std::vector<std::uint32_t> local(c.vertices.size(), kNoIndex);
    for (const Primitive& prim : c.primitives) {
      if (prim.lod != lod || lod >= lodCount) continue;
      for (std::uint32_t i = prim.firstIndex; i < prim.firstIndex + prim.indexCount; ++i) {
        const std::uint32_t v = c.indices[i];
        if (local[v] == kNoIndex) {
          local[v] = std::uint32_t(d.vertices.size()) - range.firstVertex;
          d.vertices.push_back(crowdVertex(c, prim, v));
        }
        d.indices.push_back(local[v]);
      }
    }
    range.vertexCount = std::uint32_t(d.vertices.size()) - range.firstVertex;
    range.indexCount = std::uint32_t(d.indices.size()) - range.firstIndex;
    d.lods.push_back(range);
  }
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
  // the draw lists as texels of 8 (texels_).
  for (const auto& [what, texels] : {std::pair{"instance data", n * VANTAGE_INSTANCE_TEXELS},
                                     std::pair{"palettes", n * stride * 4}, std::pair{"draw lists", regions * n},
                                     std::pair{"skinned vertices", 2 * std::uint64_t(skinnedVertexCapacity(std::uint32_t(n), options))}})
    if (texels > ctx.limits().maxTexelBufferElements)
      return Error{std::to_string(crowd.instances.size()) + " characters need " + std::to_string(texels) +
                   " texels of " + what + " in one texel buffer; " + ctx.info().name + " allows " +
                   std::to_string(ctx.limits().maxTexelBufferElements) + ": use fewer characters"};
  if (options.impostors && poses * 64 > ctx.limits().maxImageDimension2D)
    return Error{std::to_string(poses) + " key poses in all: the impostor atlas would exceed " +
                 std::to_string(ctx.limits().maxImageDimension2D) + " pixels"};
  return Ok{};
}

CrowdRenderer::CrowdRenderer(gpu::Context& ctx, const Crowd& crowd, VkFormat colorFormat,
                             VkFormat depthFormat, std::uint32_t framesInFlight,
                             const CrowdRenderOptions& options)
    : ctx_(ctx), crowd_(crowd), options_(options) {
  assert(checkLimits(ctx, crowd, options).ok());
  uploadStatic(crowd);
  createPipelines(colorFormat, depthFormat);
  createDescriptors(framesInFlight);
  if (ctx.limits().timestampComputeAndGraphics) {
    VkQueryPoolCreateInfo qci{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    qci.queryType = VK_QUERY_TYPE_TIMESTAMP;
    qci.queryCount = 5 * framesInFlight;
    VK_CHECK(vkCreateQueryPool(ctx.device(), &qci, nullptr, &timestamps_));
    timestampPeriodNs_ = ctx.limits().timestampPeriod;
  }
  timePasses_.assign(framesInFlight, false);
  timestampsWritten_.assign(framesInFlight, false);
  timestampsOpen_.assign(framesInFlight, false);
}

CrowdRenderer::~CrowdRenderer() {
  vkDestroySampler(ctx_.device(), atlasSampler_, nullptr);
  for (VkBufferView v : {texels_.archetypes, texels_.archetypesUint, texels_.keyViews, texels_.keyViewsUint,
                         texels_.stationsUint, texels_.instances, texels_.instancesUint, texels_.waveSamples,
                         texels_.waveSamplesUint, texels_.impostorRows, texels_.drawList, texels_.quads,
                         texels_.quadsUint, texels_.tiles, texels_.vertices, texels_.verticesUint,
                         texels_.palettes, texels_.slotsUint, texels_.skinned, texels_.statesUint,
                         texels_.visibleUint, texels_.bucketInfoUint, texels_.impostorsUint, texels_.spriteSlots,
                         texels_.farSprites})
    vkDestroyBufferView(ctx_.device(), v, nullptr);
  for (VkBufferView v : naiveTexels_) vkDestroyBufferView(ctx_.device(), v, nullptr);
  if (timestamps_) vkDestroyQueryPool(ctx_.device(), timestamps_, nullptr);
  for (VkPipeline p : {map_, pair_, place_, passThrough_, shadowDraw_, shadowSkinned_, shadowImpostor_,
                       shadowImpostorPoints_, impostorPoints_, impostorLines_})
    vkDestroyPipeline(ctx_.device(), p, nullptr);
  vkDestroyDescriptorPool(ctx_.device(), pool_, nullptr);
  for (gpu::PipelineSet* p : {&cull_, &finalize_, &blend_, &draw_, &skin_, &drawSkinned_, &impostor_})
    p->destroy();
}

void CrowdRenderer::uploadStatic(const Crowd& crowd) {
  StaticData d;
  for (const Archetype& a : crowd.archetypes) {
    gpu::CrowdArchetypeGpu g{};
    addViewSpace(a, d, g);
    addCharacter(*a.character, d, g);
    g.bound = glm::vec4(a.bound.center, a.bound.radius);
    paletteStride_ = std::max(paletteStride_, g.counts.z);
    d.archetypes.push_back(g);
  }
  instanceCount_ = std::uint32_t(crowd.instances.size());
  bucketCount_ = std::uint32_t(crowd.archetypes.size()) * VANTAGE_MAX_LODS;
  const std::uint32_t capacity = std::max(instanceCount_, 1u);
  const bool compute = options_.skinning == CrowdSkinning::kCompute;
  std::vector<gpu::CrowdBucketGpu> bucketInfo;
  for (std::uint32_t b = 0; b < bucketCount_; ++b) {
    const StaticData::Lod& l = d.lods[b];
    // Vertex-shader skinning pulls source vertices (absolute index); the compute path's draw
    // reads each character's skinned copy (index local to the level).
    // The impostor level's firstIndex counts its sprites (points and lines), vertexOffset those
    // casting a shadow (gpu_types.h, DrawCommandGpu).
    const bool impostorLevel = options_.impostors && b % VANTAGE_MAX_LODS == kImpostorLevel;
    bucketTemplate_.push_back({l.indexCount, 0u, impostorLevel ? 0u : l.firstIndex,
                               compute || impostorLevel ? 0 : std::int32_t(l.firstVertex), b * capacity});
    bucketInfo.push_back({glm::uvec4(l.firstVertex, l.vertexCount, 0, 0)});
    lodMeshes_.push_back({l.firstVertex, l.vertexCount, l.firstIndex, l.indexCount});
  }
  bucketInfo_ = gpu::uploadBuffer<gpu::CrowdBucketGpu>(ctx_, bucketInfo, kStorage | kTexels);
  if (options_.impostors) {
    atlas_ = std::make_unique<ImpostorAtlas>(buildImpostorAtlas(ctx_, crowd));
    // Without large points (pointSizeRange [1, 1]) every impostor stays a quad.
    const float largest = ctx_.limits().pointSizeRange[1];
    pointSpritePixels_ = largest > 1.0f ? std::min(options_.pointSpritePixels, largest) : 0.0f;
    // Line class c is c + 1 pixels wide (FarSpriteClassGpu), c + 2 where lines are not strict
    // (crowd_impostor_line.vert); without wide lines only points.
    lineWidthExtra_ = ctx_.limits().strictLines ? 1u : 2u;
    const float widest = ctx_.limits().lineWidthRange[1];
    if (options_.lineSprites && pointSpritePixels_ > 0.0f && widest >= 3.0f)
      lineClasses_ = std::min(VANTAGE_MAX_LINE_CLASSES, std::uint32_t(widest) - 1u);
    impostorInfo_ = gpu::uploadBuffer<gpu::ImpostorArchetypeGpu>(ctx_, atlas_->archetypes, kTexels);
    impostorRows_ = gpu::uploadBuffer<gpu::ImpostorRowGpu>(ctx_, atlas_->rows, kTexels);
    impostorTiles_ = gpu::uploadBuffer<gpu::ImpostorTileGpu>(ctx_, atlas_->tiles, kTexels);
    // Nearest texels of the level for the impostor's size (ImpostorAtlas), never larger than its
    // pixels; a filtered fetch costs lavapipe four (measured: a tenth of a 10,000-character frame).
    VkSamplerCreateInfo sci{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    sci.magFilter = sci.minFilter = VK_FILTER_NEAREST;
    sci.addressModeU = sci.addressModeV = sci.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    VK_CHECK(vkCreateSampler(ctx_.device(), &sci, nullptr, &atlasSampler_));
    std::vector<std::uint32_t> quads;
    quads.reserve(6 * std::size_t(std::max(instanceCount_, 1u)));
    for (std::uint32_t q = 0; q < std::max(instanceCount_, 1u); ++q)
      for (std::uint32_t k : {0u, 1u, 2u, 0u, 2u, 3u}) quads.push_back(4 * q + k);
    quadIndices_ = gpu::uploadBuffer<std::uint32_t>(ctx_, quads, VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
  } else {
    impostorInfo_ = Buffer(ctx_, sizeof(gpu::ImpostorArchetypeGpu), kTexels, MemoryDomain::kDevice);  // bound, unread
    impostorRows_ = Buffer(ctx_, sizeof(gpu::ImpostorRowGpu), kTexels, MemoryDomain::kDevice);  // bound, unread
    impostorTiles_ = Buffer(ctx_, sizeof(gpu::ImpostorTileGpu), kTexels, MemoryDomain::kDevice);  // bound, unread
  }
  skinnedCapacity_ = skinnedVertexCapacity(instanceCount_, options_);
  std::vector<gpu::InstanceGpu> instances;
  instances.reserve(crowd.instances.size());
  for (const Instance& in : crowd.instances) {
    const glm::mat4 placement = placementMatrix(in);
    const BoundingSphere bound = worldBound(crowd.archetypes[in.archetype], in);
    instances.push_back({placement, glm::inverse(placement),
                         glm::vec4(in.scale, in.phase, in.waveWidth, waveAzimuth(crowd, in.position)),
                         glm::uvec4(in.archetype, static_cast<std::uint32_t>(in.mapping), 0, 0),
                         glm::vec4(in.tint, 1.0f), glm::vec4(bound.center, bound.radius)});
  }
  archetypes_ = gpu::uploadBuffer<gpu::CrowdArchetypeGpu>(ctx_, d.archetypes, kStorage | kTexels);
  keyViews_ = gpu::uploadBuffer<gpu::KeyViewGpu>(ctx_, d.keyViews, kTexels);
  stations_ = gpu::uploadBuffer<gpu::StationGpu>(ctx_, d.stations, kTexels);
  hull_ = gpu::uploadBuffer<glm::uvec4>(ctx_, d.hull, kStorage);
  waveSamples_ = gpu::uploadBuffer<gpu::WaveSampleGpu>(ctx_, d.waveSamples, kTexels);
  poses_ = gpu::uploadBuffer<gpu::JointTransformGpu>(ctx_, d.poses, kStorage);
  parents_ = gpu::uploadBuffer<std::uint32_t>(ctx_, d.parents, kStorage);
  entries_ = gpu::uploadBuffer<gpu::PaletteEntryGpu>(ctx_, d.entries, kStorage);
  vertices_ = gpu::uploadBuffer<gpu::CrowdVertexGpu>(ctx_, d.vertices, kStorage | kTexels);
  indices_ = gpu::uploadBuffer<std::uint32_t>(ctx_, d.indices, VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
  instances_ = gpu::uploadBuffer<gpu::InstanceGpu>(ctx_, instances, kStorage | kTexels);

  const std::vector<gpu::InstanceStateGpu> states(capacity, gpu::InstanceStateGpu{});
  states_ = gpu::uploadBuffer<gpu::InstanceStateGpu>(ctx_, states, kStorage | kTexels | VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
  stencils_ = Buffer(ctx_, VkDeviceSize{capacity} * sizeof(gpu::StencilGpu),
                     kStorage | VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryDomain::kDevice);
  impostorQuads_ = Buffer(ctx_, VkDeviceSize{atlas_ ? capacity : 1u} * sizeof(gpu::ImpostorQuadGpu),
                          kStorage | kTexels | VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryDomain::kDevice);
  palettes_ = Buffer(ctx_, VkDeviceSize{capacity} * paletteStride_ * sizeof(glm::mat4),
                     kStorage | kTexels | VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryDomain::kDevice);
  const VkDeviceSize recordBytes = VkDeviceSize{bucketCount_} * sizeof(gpu::DrawCommandGpu);
  buckets_ = Buffer(ctx_, recordBytes,
                    kStorage | VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                    MemoryDomain::kDevice);
  draws_ = Buffer(ctx_, recordBytes,
                  kStorage | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                  MemoryDomain::kDevice);
  impostorDraws_ = Buffer(ctx_, recordBytes,
                          kStorage | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                          MemoryDomain::kDevice);
  spriteSlots_ = Buffer(ctx_, VkDeviceSize{atlas_ ? capacity : 1u} * sizeof(glm::uvec4), kStorage | kTexels,
                        MemoryDomain::kDevice);
  farSprites_ = Buffer(ctx_, VkDeviceSize{atlas_ ? capacity : 1u} * sizeof(gpu::FarSpriteGpu), kStorage | kTexels,
                        MemoryDomain::kDevice);
  sprites_ = Buffer(ctx_, VkDeviceSize{crowd.archetypes.size() * VANTAGE_SPRITE_CLASSES} * sizeof(gpu::FarSpriteClassGpu),
                    kStorage | VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryDomain::kDevice);
  lineDraws_ = Buffer(ctx_, VkDeviceSize{crowd.archetypes.size() * VANTAGE_MAX_LINE_CLASSES} * sizeof(gpu::DrawCommandGpu),
                      kStorage | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                      MemoryDomain::kDevice);
  lineDrawCounts_ = Buffer(ctx_, VkDeviceSize{VANTAGE_MAX_LINE_CLASSES} * sizeof(std::uint32_t),
                           kStorage | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                           MemoryDomain::kDevice);
  pointDraws_ = Buffer(ctx_, recordBytes,
                       kStorage | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                       MemoryDomain::kDevice);
  shadowPointDraws_ = Buffer(ctx_, recordBytes,
                             kStorage | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                             MemoryDomain::kDevice);
  drawList_ = Buffer(ctx_, VkDeviceSize{drawListRegions(std::uint32_t(crowd.archetypes.size()))} * capacity *
                               sizeof(glm::uvec2),
                     kStorage | kTexels, MemoryDomain::kDevice);
  slots_ = Buffer(ctx_, VkDeviceSize{capacity} * sizeof(gpu::CrowdSlotGpu),
                  kStorage | kTexels | VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryDomain::kDevice);
  blendList_ = Buffer(ctx_, VkDeviceSize{capacity} * sizeof(std::uint32_t), kStorage, MemoryDomain::kDevice);
  visibleList_ = Buffer(ctx_, VkDeviceSize{capacity} * sizeof(std::uint32_t), kStorage | kTexels, MemoryDomain::kDevice);
  skinned_ = Buffer(ctx_, std::max<VkDeviceSize>(skinnedCapacity_, 1) * sizeof(gpu::CrowdSkinnedGpu),
                    kStorage | kTexels | VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryDomain::kDevice);
  counters_ = Buffer(ctx_, sizeof(gpu::CrowdCountersGpu),
                     kStorage | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT |
                         VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                     MemoryDomain::kDevice);
  // Culling, the map and blend passes and the vertex shaders read these as texels (four floats or
  // uints each, the draw list's entries two uints; gpu::createTexelView says why).
  const VkDevice dev = ctx_.device();
  constexpr VkFormat kFloats = VK_FORMAT_R32G32B32A32_SFLOAT, kUints = VK_FORMAT_R32G32B32A32_UINT;
  texels_.archetypes = gpu::createTexelView(dev, archetypes_, kFloats);
  texels_.archetypesUint = gpu::createTexelView(dev, archetypes_, kUints);
  texels_.keyViews = gpu::createTexelView(dev, keyViews_, kFloats);
  texels_.keyViewsUint = gpu::createTexelView(dev, keyViews_, kUints);
  texels_.stationsUint = gpu::createTexelView(dev, stations_, kUints);
  texels_.instances = gpu::createTexelView(dev, instances_, kFloats);
  texels_.instancesUint = gpu::createTexelView(dev, instances_, kUints);
  texels_.waveSamples = gpu::createTexelView(dev, waveSamples_, kFloats);
  texels_.waveSamplesUint = gpu::createTexelView(dev, waveSamples_, kUints);
  texels_.impostorRows = gpu::createTexelView(dev, impostorRows_, kFloats);
  texels_.vertices = gpu::createTexelView(dev, vertices_, kFloats);
  texels_.verticesUint = gpu::createTexelView(dev, vertices_, kUints);
  texels_.palettes = gpu::createTexelView(dev, palettes_, kFloats);
  texels_.slotsUint = gpu::createTexelView(dev, slots_, kUints);
  texels_.skinned = gpu::createTexelView(dev, skinned_, kFloats);
  texels_.drawList = gpu::createTexelView(dev, drawList_, VK_FORMAT_R32G32_UINT);
  // What culling and the map pass read of the states, the visible list and the per-bucket and
  // per-archetype tables (their own writes go through the storage buffers).
  texels_.statesUint = gpu::createTexelView(dev, states_, kUints);
  texels_.visibleUint = gpu::createTexelView(dev, visibleList_, VK_FORMAT_R32_UINT);
  texels_.bucketInfoUint = gpu::createTexelView(dev, bucketInfo_, kUints);
  texels_.impostorsUint = gpu::createTexelView(dev, impostorInfo_, kUints);
  texels_.tiles = gpu::createTexelView(dev, impostorTiles_, kFloats);
  texels_.quads = gpu::createTexelView(dev, impostorQuads_, kFloats);
  texels_.quadsUint = gpu::createTexelView(dev, impostorQuads_, kUints);
  texels_.spriteSlots = gpu::createTexelView(dev, spriteSlots_, kUints);
  texels_.farSprites = gpu::createTexelView(dev, farSprites_, kFloats);
}

void CrowdRenderer::createPipelines(VkFormat colorFormat, VkFormat depthFormat) {
  const VkDevice dev = ctx_.device();
  constexpr VkDescriptorType kSsbo = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
  constexpr VkDescriptorType kUbo = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
  constexpr VkDescriptorType kTexelBuffer = VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER;
  constexpr VkShaderStageFlags kCs = VK_SHADER_STAGE_COMPUTE_BIT;
  // Only the skinning mode's own pipelines are created (each costs lavapipe milliseconds of
  // start-up); the other mode's layouts exist, and its sets, unused.
  const bool computeSkinning = options_.skinning == CrowdSkinning::kCompute;
  auto compute = [&](gpu::PipelineSet& p, std::initializer_list<gpu::Binding> bindings,
                     std::uint32_t push, std::span<const std::uint32_t> spirv, bool used = true) {
    p.device = dev;
    p.bindings.assign(bindings.begin(), bindings.end());
    p.setLayout = gpu::createSetLayout(dev, p.bindings);
    p.layout = gpu::createPipelineLayout(dev, p.setLayout, push, kCs);
    if (used) p.pipeline = gpu::createComputePipeline(dev, p.layout, spirv, ctx_.pipelineCache());
  };
  compute(cull_,
          {{0, kUbo, kCs}, {1, kTexelBuffer, kCs}, {2, kTexelBuffer, kCs}, {3, kTexelBuffer, kCs}, {4, kSsbo, kCs},
           {5, kTexelBuffer, kCs}, {6, kTexelBuffer, kCs}, {7, kSsbo, kCs}, {8, kSsbo, kCs}, {9, kSsbo, kCs},
           {10, kSsbo, kCs}, {11, kSsbo, kCs}, {13, kSsbo, kCs}, {15, kTexelBuffer, kCs}, {16, kSsbo, kCs},
           {17, kSsbo, kCs}, {18, kSsbo, kCs},
           {19, kTexelBuffer, kCs}, {20, kTexelBuffer, kCs}, {21, kTexelBuffer, kCs}, {22, kTexelBuffer, kCs},
           {23, kTexelBuffer, kCs}, {24, kTexelBuffer, kCs}, {25, kTexelBuffer, kCs}, {26, kTexelBuffer, kCs},
           {27, kTexelBuffer, kCs}, {28, kSsbo, kCs}, {29, kTexelBuffer, kCs}, {30, kTexelBuffer, kCs},
           {31, kSsbo, kCs}, {32, kTexelBuffer, kCs}, {33, kSsbo, kCs}, {34, kTexelBuffer, kCs}},
          sizeof(gpu::CrowdCullPush), shaders::crowd_cull_comp);
  // The map, pair and place passes read and write what culling's set holds: the same layout and
  // sets.
  map_ = gpu::createComputePipeline(dev, cull_.layout, shaders::crowd_map_comp, ctx_.pipelineCache());
  place_ = gpu::createComputePipeline(dev, cull_.layout, shaders::crowd_place_comp, ctx_.pipelineCache());
  pair_ = gpu::createComputePipeline(dev, cull_.layout, shaders::crowd_pair_comp, ctx_.pipelineCache());
  compute(finalize_, {{0, kUbo, kCs}, {1, kSsbo, kCs}, {2, kSsbo, kCs}, {3, kSsbo, kCs}, {4, kSsbo, kCs},
                      {5, kSsbo, kCs}, {6, kSsbo, kCs}, {7, kSsbo, kCs}, {8, kSsbo, kCs}, {9, kSsbo, kCs}},
          0, shaders::crowd_finalize_comp);
  compute(blend_,
          {{0, kUbo, kCs}, {1, kSsbo, kCs}, {2, kTexelBuffer, kCs}, {3, kTexelBuffer, kCs}, {4, kSsbo, kCs},
           {5, kSsbo, kCs}, {6, kSsbo, kCs}, {7, kSsbo, kCs}, {8, kSsbo, kCs}, {9, kSsbo, kCs},
           {10, kSsbo, kCs}, {11, kSsbo, kCs}, {12, kSsbo, kCs}, {13, kSsbo, kCs}, {14, kSsbo, kCs},
           {22, kTexelBuffer, kCs}},
          0, shaders::crowd_blend_comp);
  compute(skin_,
          {{0, kUbo, kCs}, {1, kSsbo, kCs}, {2, kSsbo, kCs}, {3, kSsbo, kCs}, {4, kSsbo, kCs},
           {5, kSsbo, kCs}, {6, kSsbo, kCs}, {7, kSsbo, kCs}, {8, kSsbo, kCs}},
          0, shaders::crowd_skin_comp, computeSkinning);
  constexpr VkShaderStageFlags kVs = VK_SHADER_STAGE_VERTEX_BIT;
  constexpr VkShaderStageFlags kFs = VK_SHADER_STAGE_FRAGMENT_BIT;
  draw_.device = dev;
  constexpr VkDescriptorType kSampler = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  // Binding 10, the shadow map, exists only with shadow maps (lavapipe reads every image
  // descriptor of a bound set: none may stay unwritten).
  auto withShadowMap = [&](gpu::PipelineSet& p, std::vector<gpu::Binding> bindings) {
    if (shadows()) bindings.push_back({10, kSampler, kFs});
    p.bindings = std::move(bindings);
    p.setLayout = gpu::createSetLayout(dev, p.bindings);
  };
  withShadowMap(draw_, {{0, kUbo, kVs | kFs}, {1, kTexelBuffer, kVs}, {2, kTexelBuffer, kVs},
                        {3, kTexelBuffer, kVs}, {4, kTexelBuffer, kVs}, {5, kTexelBuffer, kVs}});
  draw_.layout = gpu::createPipelineLayout(dev, draw_.setLayout, 0, 0);
  gpu::GraphicsPipelineDesc desc;
  desc.vertex = shaders::crowd_vert;
  desc.fragment = shadows() ? std::span<const std::uint32_t>(shaders::crowd_shadowed_frag)
                            : std::span<const std::uint32_t>(shaders::crowd_frag);
  desc.layout = draw_.layout;
  desc.colorFormat = colorFormat;
  desc.depthFormat = depthFormat;
  desc.cache = ctx_.pipelineCache();
  const FragmentConstants fragment(colorFormat);
  desc.fragmentSpecialization = fragment.info();
  const VkBool32 noSkin = VK_FALSE;
  const VkSpecializationMapEntry entry{0, 0, sizeof noSkin};
  const VkSpecializationInfo spec{1, &entry, sizeof noSkin, &noSkin};
  if (!computeSkinning) {
    draw_.pipeline = gpu::createGraphicsPipeline(dev, desc);
    desc.vertexSpecialization = &spec;
    passThrough_ = gpu::createGraphicsPipeline(dev, desc);
  }

  drawSkinned_.device = dev;
  withShadowMap(drawSkinned_,
                {{0, kUbo, kVs | kFs}, {1, kTexelBuffer, kVs}, {2, kTexelBuffer, kVs}, {3, kTexelBuffer, kVs}});
  drawSkinned_.layout = gpu::createPipelineLayout(dev, drawSkinned_.setLayout, 0, 0);
  desc.vertex = shaders::crowd_skinned_vert;
  desc.vertexSpecialization = nullptr;
  desc.layout = drawSkinned_.layout;
  if (computeSkinning) drawSkinned_.pipeline = gpu::createGraphicsPipeline(dev, desc);

  impostor_.device = dev;
  impostor_.bindings = {{0, kUbo, kVs}, {1, kTexelBuffer, kVs}, {2, kTexelBuffer, kVs}, {3, kSampler, kFs},
                        {4, kTexelBuffer, kVs}, {5, kTexelBuffer, kVs}, {6, kTexelBuffer, kVs}};
  impostor_.setLayout = gpu::createSetLayout(dev, impostor_.bindings);
  impostor_.layout = gpu::createPipelineLayout(dev, impostor_.setLayout, 0, 0);
  desc.vertex = shaders::crowd_impostor_vert;
  desc.fragment = shaders::crowd_impostor_frag;
  desc.layout = impostor_.layout;
  impostor_.pipeline = gpu::createGraphicsPipeline(dev, desc);
  desc.topology = VK_PRIMITIVE_TOPOLOGY_POINT_LIST;
  desc.vertex = shaders::crowd_impostor_point_vert;
  desc.fragment = shaders::crowd_impostor_point_frag;
  impostorPoints_ = gpu::createGraphicsPipeline(dev, desc);
  if (lineClasses_ != 0) {
    desc.topology = VK_PRIMITIVE_TOPOLOGY_LINE_LIST;
    desc.dynamicLineWidth = true;  // one draw per class
    desc.vertex = shaders::crowd_impostor_line_vert;
    desc.fragment = shaders::crowd_impostor_line_frag;
    // Rectangular lines cover what the part covers; elsewhere a segment reaches half a pixel past
    // each end (crowd_impostor_line.vert).
    const float margin = ctx_.limits().strictLines ? 0.0f : 0.5f;
    const VkSpecializationMapEntry marginEntry{0, 0, sizeof margin};
    const VkSpecializationInfo marginSpec{1, &marginEntry, sizeof margin, &margin};
    desc.vertexSpecialization = &marginSpec;
    impostorLines_ = gpu::createGraphicsPipeline(dev, desc);
    desc.vertexSpecialization = nullptr;
  }

  if (!shadows()) return;
  // Into the shadow map: depth only, the meshes without a fragment shader (an empty one makes
  // llvmpipe recompile its shaders every frame: measured, a third of the CPU time).
  gpu::GraphicsPipelineDesc depth;
  depth.depthFormat = kDepthFormat;
  depth.cache = ctx_.pipelineCache();
  depth.vertex = computeSkinning ? shaders::crowd_skinned_vert : shaders::crowd_vert;
  depth.layout = computeSkinning ? drawSkinned_.layout : draw_.layout;
  (computeSkinning ? shadowSkinned_ : shadowDraw_) = gpu::createGraphicsPipeline(dev, depth);
  depth.vertex = shaders::crowd_impostor_vert;
  depth.fragment = shaders::crowd_impostor_depth_frag;
  depth.layout = impostor_.layout;
  shadowImpostor_ = gpu::createGraphicsPipeline(dev, depth);
  depth.topology = VK_PRIMITIVE_TOPOLOGY_POINT_LIST;
  depth.vertex = shaders::crowd_impostor_point_vert;
  depth.fragment = shaders::crowd_impostor_point_depth_frag;
  shadowImpostorPoints_ = gpu::createGraphicsPipeline(dev, depth);
}

void CrowdRenderer::createDescriptors(std::uint32_t framesInFlight) {
  const VkDevice dev = ctx_.device();
  // Per slot: the cull, finalize, blend and skin sets; the draw, skinned-draw and impostor (with an
  // atlas) sets, again seen from the light with shadow maps; the naive baseline's draw set
  // (allocated when first used). The pool holds what their layouts hold (lavapipe would not say
  // if it held less: it does not enforce pool sizes).
  const std::uint32_t views = shadows() ? 2 : 1;
  const std::pair<const gpu::PipelineSet*, std::uint32_t> perSlot[] = {
      {&cull_, 1}, {&finalize_, 1}, {&blend_, 1}, {&skin_, 1},
      {&draw_, views + 1}, {&drawSkinned_, views}, {&impostor_, atlas_ ? views : 0}};
  std::map<VkDescriptorType, std::uint32_t> counts;
  std::uint32_t sets = 0;
  for (const auto& [p, n] : perSlot) {
    sets += n;
    if (n != 0)  // a pool size may not be zero
      for (const gpu::Binding& b : p->bindings) counts[b.type] += b.count * n;
  }
  std::vector<VkDescriptorPoolSize> sizes;
  for (const auto& [type, count] : counts) sizes.push_back({type, count * framesInFlight});
  VkDescriptorPoolCreateInfo pci{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pci.maxSets = sets * framesInFlight;
  pci.poolSizeCount = static_cast<std::uint32_t>(sizes.size());
  pci.pPoolSizes = sizes.data();
  VK_CHECK(vkCreateDescriptorPool(dev, &pci, nullptr, &pool_));
  auto allocate = [&](VkDescriptorSetLayout layout) { return gpu::allocateSet(dev, pool_, layout); };
  // The draw, skinned-draw and impostor sets reading `frame` (the camera's or the light's);
  // `shadowMap`: binding 10, sampled by the colour pass. The shadow pass's sets hold an image
  // there too though their pipelines never read it (lavapipe dereferences every image in a bound
  // set): options_.shadowPassImage, because binding the map being drawn makes llvmpipe recompile
  // its shaders every frame (measured: a fifth to a quarter of the CPU time).
  auto graphicsSets = [&](const Buffer& frame, VkImageView shadowMap, VkDescriptorSet* draw,
                          VkDescriptorSet* drawSkinned, VkDescriptorSet* impostor) {
    *draw = allocate(draw_.setLayout);
    *drawSkinned = allocate(drawSkinned_.setLayout);
    gpu::DescriptorWriter d{*draw};
    d.ubo(frame).texelsAt(1, texels_.vertices).texelsAt(2, texels_.instances).texelsAt(3, texels_.drawList)
        .texelsAt(4, texels_.palettes).texelsAt(5, texels_.verticesUint);
    gpu::DescriptorWriter k{*drawSkinned};
    k.ubo(frame).texelsAt(1, texels_.drawList).texelsAt(2, texels_.slotsUint).texelsAt(3, texels_.skinned);
    if (shadowMap) {
      d.sampledAt(10, options_.shadowSampler, shadowMap, VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL);
      k.sampledAt(10, options_.shadowSampler, shadowMap, VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL);
    }
    d.write(dev);
    k.write(dev);
    *impostor = VK_NULL_HANDLE;
    if (!atlas_) return;
    *impostor = allocate(impostor_.setLayout);
    gpu::DescriptorWriter{*impostor}.ubo(frame).texelsAt(1, texels_.drawList).texelsAt(2, texels_.quads)
        .sampled(atlasSampler_, atlas_->image.view()).texelsAt(4, texels_.tiles).texelsAt(5, texels_.quadsUint)
        .texelsAt(6, texels_.farSprites).write(dev);
  };
  for (std::uint32_t i = 0; i < framesInFlight; ++i) {
    frames_.emplace_back(ctx_, sizeof(gpu::CrowdFrameGpu), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                         MemoryDomain::kUpload);
    countsReadback_.emplace_back(ctx_, sizeof(gpu::CrowdCountersGpu) + bucketCount_ * sizeof(gpu::DrawCommandGpu),
                                 VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryDomain::kReadback);
    Sets s{};
    s.cull = allocate(cull_.setLayout);
    s.finalize = allocate(finalize_.setLayout);
    s.blend = allocate(blend_.setLayout);
    s.skin = allocate(skin_.setLayout);
    const Buffer& frame = frames_.back();
    gpu::DescriptorWriter{s.cull}.ubo(frame).texelsAt(1, texels_.archetypesUint).texelsAt(2, texels_.keyViews)
        .texelsAt(3, texels_.stationsUint).ssbo(hull_)
        .texelsAt(5, texels_.waveSamples).texelsAt(6, texels_.instances).ssbo(states_).ssbo(stencils_)
        .ssbo(buckets_).ssbo(drawList_).ssbo(counters_).ssboAt(13, slots_).texelsAt(15, texels_.impostorRows).ssbo(impostorQuads_).ssbo(blendList_).ssbo(visibleList_)
        .texelsAt(19, texels_.instancesUint).texelsAt(20, texels_.waveSamplesUint)
        .texelsAt(21, texels_.archetypes).texelsAt(22, texels_.keyViewsUint).texelsAt(23, texels_.statesUint)
        .texelsAt(24, texels_.visibleUint).texelsAt(25, texels_.bucketInfoUint).texelsAt(26, texels_.impostorsUint)
        .texelsAt(27, texels_.tiles).ssbo(sprites_).texelsAt(29, texels_.slotsUint)
        .texelsAt(30, texels_.quadsUint)
        .ssbo(spriteSlots_).texelsAt(32, texels_.spriteSlots).ssbo(farSprites_)
        .texelsAt(34, texels_.farSprites).write(dev);
    gpu::DescriptorWriter{s.finalize}.ubo(frame).ssbo(buckets_).ssbo(draws_).ssbo(counters_).ssbo(impostorDraws_)
        .ssbo(pointDraws_).ssbo(shadowPointDraws_).ssbo(sprites_).ssbo(lineDraws_).ssbo(lineDrawCounts_).write(dev);
    gpu::DescriptorWriter{s.blend}.ubo(frame).ssbo(archetypes_).texelsAt(2, texels_.keyViews)
        .texelsAt(3, texels_.stationsUint).ssbo(poses_).ssbo(parents_).ssbo(entries_).ssbo(stencils_)
        .ssbo(counters_).ssbo(instances_).ssbo(palettes_).ssbo(slots_).ssbo(states_).ssbo(hull_)
        .ssbo(blendList_).texelsAt(22, texels_.keyViewsUint).write(dev);
    gpu::DescriptorWriter{s.skin}.ubo(frame).ssbo(vertices_).ssbo(instances_).ssbo(palettes_).ssbo(bucketInfo_)
        .ssbo(slots_).ssbo(counters_).ssbo(skinned_).ssbo(blendList_).write(dev);
    graphicsSets(frame, shadows() ? options_.shadowMaps[i] : VK_NULL_HANDLE, &s.draw, &s.drawSkinned,
                 &s.impostor);
    if (shadows()) {
      shadowFrames_.emplace_back(ctx_, sizeof(gpu::CrowdFrameGpu), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                 MemoryDomain::kUpload);
      assert(options_.shadowPassImage);
      graphicsSets(shadowFrames_.back(), options_.shadowPassImage, &s.shadowDraw, &s.shadowSkinned,
                   &s.shadowImpostor);
    }
    sets_.push_back(s);
  }
}

void CrowdRenderer::update(std::uint32_t slot, const GlobalCamera& camera, VkExtent2D viewport,
                           const CrowdFrameSettings& settings) {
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
  const VkExtent2D atlas = atlas_ ? atlas_->image.extent() : VkExtent2D{1, 1};
  timePasses_[slot] = settings.timePasses;
  f.sprites = glm::uvec4(lineClasses_, options_.pairSprites && lineClasses_ != 0 ? 1u : 0u, atlas.width, atlas.height);
  f.wave = glm::vec4(waveAzimuth(crowd_, camera.lookAt), 0.0f, 0.0f, 0.0f);
  f.lodPixels = glm::vec4(settings.lod.pixels[0], settings.lod.pixels[1], kLodHysteresis, pointSpritePixels_);
  f.counts = glm::uvec4(instanceCount_, bucketCount_, paletteStride_, settings.cull ? 1u : 0u);
  const Lighting& l = settings.lighting;
  f.lightDirection = glm::vec4(glm::normalize(l.direction), 0.0f);
  f.lightColor = glm::vec4(l.color, l.intensity);
  f.ambientColor = glm::vec4(l.ambient, 0.0f);
  f.skyColor = glm::vec4(l.sky, 0.0f);
  const std::uint32_t stencil =
      settings.stencil ? std::clamp(settings.stencil->r, 1u, 255u) | std::uint32_t(settings.stencil->mode) << 8 : 0u;
  f.options = glm::uvec4(atlas_ ? kImpostorLevel : VANTAGE_NONE, stencil, std::max(instanceCount_, 1u),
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
    light.shadow.w = options_.shadowPixels;
    light.cameraPosition = glm::vec4(sh.eye, camera.time);
    std::memcpy(shadowFrames_[slot].mapped(), &light, sizeof light);
  }
  std::memcpy(frames_[slot].mapped(), &f, sizeof f);
}

namespace {

// Timestamps after all earlier work of the command buffer: pass boundaries.
void stamp(VkCommandBuffer cb, VkQueryPool pool, std::uint32_t query) {
  if (pool) vkCmdWriteTimestamp2(cb, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool, query);
}

}  // namespace

void CrowdRenderer::recordCompute(VkCommandBuffer cb, std::uint32_t slot) {
  const Sets& s = sets_[slot];
  // This slot's previous frame has retired: its queries may be reset. Its times are the last
  // frame's only.
  timestampsWritten_[slot] = false;
  timestampsOpen_[slot] = timestamps_ != VK_NULL_HANDLE && timePasses_[slot];
  if (timestampsOpen_[slot]) vkCmdResetQueryPool(cb, timestamps_, 5 * slot, 5);
  const VkQueryPool timed = timestampsOpen_[slot] ? timestamps_ : VK_NULL_HANDLE;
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
  stamp(cb, timed, 5 * slot + 0);
  vkCmdUpdateBuffer(cb, buckets_.handle(), 0, bucketTemplate_.size() * sizeof(gpu::DrawCommandGpu),
                    bucketTemplate_.data());
  gpu::CrowdCountersGpu reset{};
  reset.dispatchMap = glm::uvec4(0, 1, 1, 0);
  vkCmdUpdateBuffer(cb, counters_.handle(), 0, sizeof reset, &reset);
  vkCmdFillBuffer(cb, sprites_.handle(), 0, VK_WHOLE_SIZE, 0u);
  // The resets land before culling and the map pass count into them.
  gpu::memoryBarrier(cb, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                     VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);

  vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, cull_.pipeline);
  vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, cull_.layout, 0, 1, &s.cull, 0, nullptr);
  // Without shadow maps no point sprite is listed as a caster.
  const gpu::CrowdCullPush push{std::max(instanceCount_, 1u), skinnedCapacity_,
                                shadows() ? options_.shadowPixels : INFINITY, 0};
  vkCmdPushConstants(cb, cull_.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof push, &push);
  vkCmdDispatch(cb, (instanceCount_ + VANTAGE_CROWD_GROUP_SIZE - 1) / VANTAGE_CROWD_GROUP_SIZE, 1, 1);
  // The visible list and its count are complete before the map pass is sized by them and reads
  // them (the list as texels), and culling's state writes before the map pass reads the states.
  gpu::memoryBarrier(cb, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                     VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT |
                         VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
  vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, map_);
  vkCmdDispatchIndirect(cb, counters_.handle(), offsetof(gpu::CrowdCountersGpu, dispatchMap));
  stamp(cb, timed, 5 * slot + 1);
  // The map pass's counts and records are complete before finalize compacts them, and its
  // states, slots and quads before the pair pass reads them (as texels).
  gpu::memoryBarrier(cb, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                     VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT |
                         VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
  if (pointSpritePixels_ > 0.0f) {  // the sprites classed (and paired) before finalize lays them out
    vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, pair_);
    vkCmdDispatchIndirect(cb, counters_.handle(), offsetof(gpu::CrowdCountersGpu, dispatchMap));
    gpu::memoryBarrier(cb, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                       VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                       VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
  }

  vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, finalize_.pipeline);
  vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, finalize_.layout, 0, 1, &s.finalize, 0,
                          nullptr);
  vkCmdDispatch(cb, 1, 1, 1);
  stamp(cb, timed, 5 * slot + 2);
  // The blend dispatch size is read as an indirect argument; the blend list, slots and local
  // cameras by the blend shader; where each sprite class starts, and the map pass's slots and
  // quads (as texels), by the place pass.
  gpu::memoryBarrier(cb, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                     VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT |
                         VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
  if (pointSpritePixels_ > 0.0f) {  // the sprites into their classes' entries (beside the blend: no barrier)
    vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, place_);
    vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, cull_.layout, 0, 1, &s.cull, 0, nullptr);
    vkCmdPushConstants(cb, cull_.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof push, &push);
    vkCmdDispatchIndirect(cb, counters_.handle(), offsetof(gpu::CrowdCountersGpu, dispatchMap));
  }

  vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, blend_.pipeline);
  vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, blend_.layout, 0, 1, &s.blend, 0, nullptr);
  vkCmdDispatchIndirect(cb, counters_.handle(), offsetof(gpu::CrowdCountersGpu, dispatchBlend));
  if (options_.skinning == CrowdSkinning::kCompute) {
    // Palettes from the blend feed compute skinning.
    gpu::memoryBarrier(cb, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                       VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
    vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, skin_.pipeline);
    vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, skin_.layout, 0, 1, &s.skin, 0, nullptr);
    vkCmdDispatchIndirect(cb, counters_.handle(), offsetof(gpu::CrowdCountersGpu, dispatchSkin));
  }
  stamp(cb, timed, 5 * slot + 3);
  // Palettes, draw lists and the compacted records feed the draw (the impostors' vertex shaders
  // read the draw list and quads as texels); everything may be copied out.
  gpu::memoryBarrier(cb, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT |
                         VK_PIPELINE_STAGE_2_COPY_BIT,
                     VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_SAMPLED_READ_BIT |
                         VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_2_TRANSFER_READ_BIT);
  // This frame's counts for the host (frameCounts), visible once the slot's fence is waited on.
  const VkBufferCopy counters{0, 0, sizeof(gpu::CrowdCountersGpu)};
  vkCmdCopyBuffer(cb, counters_.handle(), countsReadback_[slot].handle(), 1, &counters);
  const VkBufferCopy records{0, sizeof(gpu::CrowdCountersGpu), bucketCount_ * sizeof(gpu::DrawCommandGpu)};
  vkCmdCopyBuffer(cb, buckets_.handle(), countsReadback_[slot].handle(), 1, &records);
  gpu::memoryBarrier(cb, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
}

void CrowdRenderer::recordRecords(VkCommandBuffer cb, VkPipeline mesh, VkPipelineLayout meshLayout,
                                  VkDescriptorSet meshSet, VkPipeline impostor, VkPipeline points,
                                  VkDescriptorSet impostorSet, CrowdParts parts, bool shadowPass) {
  if (parts.meshes) {
    vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, mesh);
    vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, meshLayout, 0, 1, &meshSet, 0, nullptr);
    vkCmdBindIndexBuffer(cb, indices_.handle(), 0, VK_INDEX_TYPE_UINT32);
    // One record per non-empty (archetype, LOD): lavapipe replays records on the CPU, so few and
    // large ones.
    vkCmdDrawIndexedIndirectCount(cb, draws_.handle(), 0, counters_.handle(),
                                  offsetof(gpu::CrowdCountersGpu, drawCount), bucketCount_,
                                  sizeof(gpu::DrawCommandGpu));
  }
  if (atlas_ && parts.impostors) {  // far characters: one quad each, counted in drawCount.y
    vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, impostor);
    vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, impostor_.layout, 0, 1, &impostorSet,
                            0, nullptr);
    vkCmdBindIndexBuffer(cb, quadIndices_.handle(), 0, VK_INDEX_TYPE_UINT32);
    vkCmdDrawIndexedIndirectCount(cb, impostorDraws_.handle(), 0, counters_.handle(),
                                  offsetof(gpu::CrowdCountersGpu, drawCount) + sizeof(std::uint32_t),
                                  bucketCount_, sizeof(gpu::DrawCommandGpu));
    if (!shadowPass && lineClasses_ != 0) {  // the line sprites, a draw per width class
      vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, impostorLines_);
      const std::uint32_t archetypes = bucketCount_ / VANTAGE_MAX_LODS;
      for (std::uint32_t c = 0; c < lineClasses_; ++c) {
        vkCmdSetLineWidth(cb, float(c + lineWidthExtra_));
        vkCmdDrawIndirectCount(cb, lineDraws_.handle(), VkDeviceSize{c} * archetypes * sizeof(gpu::DrawCommandGpu),
                               lineDrawCounts_.handle(), c * sizeof(std::uint32_t), archetypes,
                               sizeof(gpu::DrawCommandGpu));
      }
    }
    vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, points);
    vkCmdDrawIndirectCount(cb, (shadowPass ? shadowPointDraws_ : pointDraws_).handle(), 0, counters_.handle(),
                           offsetof(gpu::CrowdCountersGpu, drawCount) + (shadowPass ? 3 : 2) * sizeof(std::uint32_t),
                           bucketCount_, sizeof(gpu::DrawCommandGpu));
  }
}

void CrowdRenderer::recordDraw(VkCommandBuffer cb, std::uint32_t slot, bool skinned, CrowdParts parts) {
  const Sets& s = sets_[slot];
  if (options_.skinning == CrowdSkinning::kCompute)  // vertices are skinned already
    recordRecords(cb, drawSkinned_.pipeline, drawSkinned_.layout, s.drawSkinned, impostor_.pipeline,
                  impostorPoints_, s.impostor, parts, false);
  else
    recordRecords(cb, skinned ? draw_.pipeline : passThrough_, draw_.layout, s.draw,
                  impostor_.pipeline, impostorPoints_, s.impostor, parts, false);
  if (timestampsOpen_[slot]) {  // only a frame whose compute reset the queries is timed
    stamp(cb, timestamps_, 5 * slot + 4);
    timestampsOpen_[slot] = false;
    timestampsWritten_[slot] = true;
  }
}

void CrowdRenderer::recordShadow(VkCommandBuffer cb, std::uint32_t slot, CrowdParts parts) {
  assert(shadows());
  const Sets& s = sets_[slot];
  if (options_.skinning == CrowdSkinning::kCompute)
    recordRecords(cb, shadowSkinned_, drawSkinned_.layout, s.shadowSkinned, shadowImpostor_,
                  shadowImpostorPoints_, s.shadowImpostor, parts, true);
  else
    recordRecords(cb, shadowDraw_, draw_.layout, s.shadowDraw, shadowImpostor_, shadowImpostorPoints_,
                  s.shadowImpostor, parts, true);
}

bool CrowdRenderer::passTimes(std::uint32_t slot, PassTimes* out) const {
  if (!timestamps_ || !timestampsWritten_[slot]) return false;
  std::uint64_t t[5];
  if (vkGetQueryPoolResults(ctx_.device(), timestamps_, 5 * slot, 5, sizeof t, t, sizeof t[0],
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
  countsReadback_[slot].invalidate();
  const auto* bytes = static_cast<const std::uint8_t*>(countsReadback_[slot].mapped());
  gpu::CrowdCountersGpu c;
  std::memcpy(&c, bytes, sizeof c);
  FrameCounts out;
  out.visible = c.visible.x;
  out.perBucket.resize(bucketCount_);
  for (std::uint32_t b = 0; b < bucketCount_; ++b) {
    gpu::DrawCommandGpu d;
    std::memcpy(&d, bytes + sizeof c + b * sizeof d, sizeof d);
    // The impostor level's records count the characters drawn as sprites in firstIndex.
    const bool impostorLevel = atlas_ && b % VANTAGE_MAX_LODS == kImpostorLevel;
    out.perBucket[b] = d.instanceCount + (impostorLevel ? d.firstIndex : 0u);
  }
  return out;
}

std::uint64_t CrowdRenderer::memoryBytes() const {
  std::uint64_t total = 0;
  for (const Buffer* b : {&archetypes_, &keyViews_, &stations_, &hull_, &waveSamples_, &poses_,
                          &parents_, &entries_, &vertices_, &indices_, &instances_, &states_,
                          &stencils_, &palettes_, &buckets_, &draws_, &drawList_, &counters_,
                          &slots_, &blendList_, &visibleList_, &skinned_, &bucketInfo_,
                          &impostorDraws_, &pointDraws_, &shadowPointDraws_, &sprites_, &spriteSlots_, &farSprites_, &lineDraws_,
                          &lineDrawCounts_, &impostorInfo_,
                          &impostorRows_, &impostorTiles_, &impostorQuads_, &quadIndices_})
    total += b->size();
  if (atlas_) total += std::uint64_t(atlas_->image.extent().width) * atlas_->image.extent().height * 4;
  for (const auto* list : {&frames_, &naivePalettes_, &naiveDrawLists_})
    for (const Buffer& b : *list) total += b.size();
  return total;
}

std::uint32_t CrowdRenderer::recordNaive(VkCommandBuffer cb, std::uint32_t slot,
                                         const GlobalCamera& camera, VkExtent2D viewport) {
  if (naivePalettes_.empty()) {  // first use: the baseline's host buffers and draw sets
    const std::uint32_t capacity = std::max(instanceCount_, 1u);
    for (std::size_t i = 0; i < frames_.size(); ++i) {
      naivePalettes_.emplace_back(ctx_, VkDeviceSize{capacity} * paletteStride_ * sizeof(glm::mat4),
                                  kTexels, MemoryDomain::kUpload);
      naiveDrawLists_.emplace_back(ctx_, VkDeviceSize{capacity} * sizeof(glm::uvec2), kTexels,
                                   MemoryDomain::kUpload);
      const VkBufferView palettes =
          gpu::createTexelView(ctx_.device(), naivePalettes_.back(), VK_FORMAT_R32G32B32A32_SFLOAT);
      const VkBufferView drawList = gpu::createTexelView(ctx_.device(), naiveDrawLists_.back(), VK_FORMAT_R32G32_UINT);
      naiveTexels_.insert(naiveTexels_.end(), {palettes, drawList});
      const VkDescriptorSet set = gpu::allocateSet(ctx_.device(), pool_, draw_.setLayout);
      gpu::DescriptorWriter w{set};
      w.ubo(frames_[i]).texelsAt(1, texels_.vertices).texelsAt(2, texels_.instances).texelsAt(3, drawList)
          .texelsAt(4, palettes).texelsAt(5, texels_.verticesUint);
      if (shadows())  // the same fragment shader as the GPU path
        w.sampledAt(10, options_.shadowSampler, options_.shadowMaps[i], VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL);
      w.write(ctx_.device());
      naiveSets_.push_back(set);
    }
  }
  // CPU: cull and evaluate every character with the reference, one palette per visible one.
  const float aspect = float(viewport.width) / float(std::max(viewport.height, 1u));
  const Frustum frustum = frustumFromViewProj(camera.projection(aspect) * camera.view());
  auto* palettes = static_cast<glm::mat4*>(naivePalettes_[slot].mapped());
  auto* list = static_cast<glm::uvec2*>(naiveDrawLists_[slot].mapped());
  std::vector<Evaluation> evals(crowd_.archetypes.size());
  for (std::size_t a = 0; a < evals.size(); ++a) prepareEvaluation(*crowd_.archetypes[a].character, evals[a]);
  vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, draw_.pipeline);
  vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, draw_.layout, 0, 1, &naiveSets_[slot],
                          0, nullptr);
  vkCmdBindIndexBuffer(cb, indices_.handle(), 0, VK_INDEX_TYPE_UINT32);
  std::uint32_t visible = 0;
  for (std::uint32_t i = 0; i < instanceCount_; ++i) {
    const Instance& in = crowd_.instances[i];
    const Archetype& a = crowd_.archetypes[in.archetype];
    const BoundingSphere s = worldBound(a, in);
    if (!sphereIntersectsFrustum(frustum, s.center, s.radius)) continue;
    Evaluation& e = evals[in.archetype];
    evaluate(*a.character, *a.viewSpace, mapCamera(crowd_, in, camera), a.stencil, e);
    std::memcpy(palettes + std::size_t{visible} * paletteStride_, e.palette.data(),
                e.palette.size() * sizeof(glm::mat4));
    list[visible] = glm::uvec2(i, visible);
    const LodMesh& lod0 = lodMeshes_[in.archetype * VANTAGE_MAX_LODS];
    vkCmdDrawIndexed(cb, lod0.indexCount, 1, lod0.firstIndex, std::int32_t(lod0.firstVertex), visible);
    ++visible;
  }
  return visible;
}

CrowdRenderer::Readback CrowdRenderer::readBack() {
  Readback r;
  auto copy = [&](const Buffer& src, VkDeviceSize bytes, void* dst) {
    Buffer staging(ctx_, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryDomain::kReadback);
    ctx_.submitAndWait([&](VkCommandBuffer cb) {
      const VkBufferCopy region{0, 0, bytes};
      vkCmdCopyBuffer(cb, src.handle(), staging.handle(), 1, &region);
      gpu::memoryBarrier(cb, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                         VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
    });
    staging.invalidate();
    std::memcpy(dst, staging.mapped(), bytes);
  };
  copy(counters_, sizeof r.counters, &r.counters);
  const std::uint32_t visible = std::min(r.counters.visible.x, instanceCount_);
  r.states.resize(instanceCount_);
  if (instanceCount_) copy(states_, r.states.size() * sizeof(gpu::InstanceStateGpu), r.states.data());
  r.stencils.resize(visible);
  r.palettes.resize(std::size_t{visible} * paletteStride_);
  if (visible) {
    copy(stencils_, r.stencils.size() * sizeof(gpu::StencilGpu), r.stencils.data());
    copy(palettes_, r.palettes.size() * sizeof(glm::mat4), r.palettes.data());
  }
  r.slots.resize(visible);
  if (visible) copy(slots_, r.slots.size() * sizeof(gpu::CrowdSlotGpu), r.slots.data());
  if (atlas_ && visible) {
    r.impostorQuads.resize(visible);
    copy(impostorQuads_, r.impostorQuads.size() * sizeof(gpu::ImpostorQuadGpu), r.impostorQuads.data());
  }
  r.skinned.resize(std::min(r.counters.visible.y, skinnedCapacity_));
  if (!r.skinned.empty())
    copy(skinned_, r.skinned.size() * sizeof(gpu::CrowdSkinnedGpu), r.skinned.data());
  r.draws.resize(std::min(r.counters.drawCount.x, bucketCount_));
  if (!r.draws.empty()) copy(draws_, r.draws.size() * sizeof(gpu::DrawCommandGpu), r.draws.data());
  r.impostorDraws.resize(std::min(r.counters.drawCount.y, bucketCount_));
  if (!r.impostorDraws.empty())
    copy(impostorDraws_, r.impostorDraws.size() * sizeof(gpu::DrawCommandGpu), r.impostorDraws.data());
  r.pointDraws.resize(std::min(r.counters.drawCount.z, bucketCount_));
  if (!r.pointDraws.empty())
    copy(pointDraws_, r.pointDraws.size() * sizeof(gpu::DrawCommandGpu), r.pointDraws.data());
  r.shadowPointDraws.resize(std::min(r.counters.drawCount.w, bucketCount_));
  if (!r.shadowPointDraws.empty())
    copy(shadowPointDraws_, r.shadowPointDraws.size() * sizeof(gpu::DrawCommandGpu), r.shadowPointDraws.data());
  if (lineClasses_ != 0) {
    const std::uint32_t archetypes = bucketCount_ / VANTAGE_MAX_LODS;
    std::vector<gpu::DrawCommandGpu> records(std::size_t{lineClasses_} * archetypes);
    std::vector<std::uint32_t> counts(lineClasses_);
    copy(lineDraws_, records.size() * sizeof(gpu::DrawCommandGpu), records.data());
    copy(lineDrawCounts_, counts.size() * sizeof(std::uint32_t), counts.data());
    for (std::uint32_t c = 0; c < lineClasses_; ++c)
      for (std::uint32_t k = 0; k < std::min(counts[c], archetypes); ++k) r.lineDraws.push_back(records[c * archetypes + k]);
  }
  return r;
}

}  // namespace vantage::render
