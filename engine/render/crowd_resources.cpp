#include "render/crowd_resources.h"

#include <algorithm>

#include "gpu/check.h"

namespace vantage::render {

using gpu::MemoryDomain;

namespace {

constexpr VkBufferUsageFlags kStorage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
constexpr VkBufferUsageFlags kTexels = VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT;
constexpr VkBufferUsageFlags kIndirect = VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT;
constexpr VkBufferUsageFlags kCopySrc = VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
constexpr VkBufferUsageFlags kCopyDst = VK_BUFFER_USAGE_TRANSFER_DST_BIT;

FarSpriteLimits farSpriteLimits(const gpu::Context& ctx, const CrowdRenderOptions& options) {
  FarSpriteLimits s;
  // Without large points (pointSizeRange [1, 1]) every impostor stays a quad.
  const float largest = ctx.limits().pointSizeRange[1];
  s.pointPixels = largest > 1.0f ? std::min(options.pointSpritePixels, largest) : 0.0f;
  // Line class c is c + 1 pixels wide (FarSpriteClassGpu), c + 2 where lines are not strict
  // (crowd_impostor_line.vert); without wide lines only points.
  s.lineWidthExtra = ctx.limits().strictLines ? 1u : 2u;
  const float widest = ctx.limits().lineWidthRange[1];
  if (options.lineSprites && s.pointPixels > 0.0f && widest >= 3.0f)
    s.lineClasses = std::min(VANTAGE_MAX_LINE_CLASSES, std::uint32_t(widest) - 1u);
  s.pairs = options.pairSprites && s.lineClasses != 0;
  return s;
}

}  // namespace

std::uint32_t skinnedVertexCapacity(std::uint32_t instances, const CrowdRenderOptions& options) {
  if (options.skinning != CrowdSkinning::kCompute) return 0;
  return options.maxSkinnedVertices ? options.maxSkinnedVertices
                                    : std::clamp<std::uint32_t>(instances * 48u, 65536u, 3000000u);
}

gpu::Buffer CrowdResources::buffer(VkDeviceSize bytes, VkBufferUsageFlags usage, MemoryDomain domain) {
  gpu::Buffer b(ctx_, bytes, usage, domain);
  bytes_ += b.size();
  return b;
}

template <class T>
gpu::Buffer CrowdResources::upload(const std::vector<T>& data, VkBufferUsageFlags usage) {
  gpu::Buffer b = gpu::uploadBuffer<T>(ctx_, data, usage);
  bytes_ += b.size();
  return b;
}

CrowdResources::CrowdResources(gpu::Context& ctx, const Crowd& crowd, const CrowdTables& t,
                               const CrowdRenderOptions& options, std::uint32_t framesInFlight)
    : ctx_(ctx) {
  instanceCount = std::uint32_t(crowd.instances.size());
  bucketCount = t.bucketCount();
  paletteStride = t.paletteStride;
  lodMeshes = t.lodMeshes;
  bucketRecords = t.bucketRecords;
  skinnedCapacity = skinnedVertexCapacity(instanceCount, options);
  const std::uint32_t capacity = std::max(instanceCount, 1u);

  archetypes = upload(t.archetypes, kStorage | kTexels);
  keyViews = upload(t.keyViews, kTexels);
  stations = upload(t.stations, kTexels);
  hull = upload(t.hull, kStorage);
  waveSamples = upload(t.waveSamples, kTexels);
  poses = upload(t.poses, kStorage);
  parents = upload(t.parents, kStorage);
  entries = upload(t.entries, kStorage);
  vertices = upload(t.vertices, kStorage | kTexels);
  indices = upload(t.indices, VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
  instances = upload(t.instances, kStorage | kTexels);
  bucketInfo = upload(t.bucketInfo, kStorage | kTexels);

  if (options.impostors) {
    ImpostorAtlasOptions atlasOptions;
    atlasOptions.wavePoses = options.farPose == FarPose::kWavePoses;
    atlasOptions.maxRows = ctx.limits().maxImageDimension2D / atlasOptions.tileSize;
    atlas = std::make_unique<ImpostorAtlas>(buildImpostorAtlas(ctx, crowd, atlasOptions));
    bytes_ += std::uint64_t(atlas->image.extent().width) * atlas->image.extent().height * 4;
    sprites = farSpriteLimits(ctx, options);
    impostorInfo = upload(atlas->archetypes, kTexels);
    impostorRows = upload(atlas->rows, kTexels);
    impostorTiles = upload(atlas->tiles, kTexels);
    farPoseRows = upload(atlas->farPoseRows.empty() ? std::vector<std::uint32_t>{0} : atlas->farPoseRows, kTexels);
    // Nearest texels of the level for the impostor's size (ImpostorAtlas), never larger than its
    // pixels; a filtered fetch costs lavapipe four (measured: a tenth of a 10,000-character frame).
    VkSamplerCreateInfo sci{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    sci.magFilter = sci.minFilter = VK_FILTER_NEAREST;
    sci.addressModeU = sci.addressModeV = sci.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    VkSampler sampler;
    VK_CHECK(vkCreateSampler(ctx.device(), &sci, nullptr, &sampler));
    atlasSampler = gpu::UniqueSampler(ctx.device(), sampler);
    std::vector<std::uint32_t> quads;
    quads.reserve(6 * std::size_t(capacity));
    for (std::uint32_t q = 0; q < capacity; ++q)
      for (std::uint32_t k : {0u, 1u, 2u, 0u, 2u, 3u}) quads.push_back(4 * q + k);
    quadIndices = upload(quads, VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
  } else {
    impostorInfo = buffer(sizeof(gpu::ImpostorArchetypeGpu), kTexels, MemoryDomain::kDevice);
    impostorRows = buffer(sizeof(gpu::ImpostorRowGpu), kTexels, MemoryDomain::kDevice);
    impostorTiles = buffer(sizeof(gpu::ImpostorTileGpu), kTexels, MemoryDomain::kDevice);
    farPoseRows = buffer(sizeof(std::uint32_t), kTexels, MemoryDomain::kDevice);
  }
  const std::uint32_t farCapacity = atlas ? capacity : 1u;

  states = upload(std::vector<gpu::InstanceStateGpu>(capacity, gpu::InstanceStateGpu{}),
                  kStorage | kTexels | kCopySrc);
  stencils = buffer(VkDeviceSize{capacity} * sizeof(gpu::StencilGpu), kStorage | kCopySrc, MemoryDomain::kDevice);
  impostorQuads = buffer(VkDeviceSize{farCapacity} * sizeof(gpu::ImpostorQuadGpu), kStorage | kTexels | kCopySrc,
                         MemoryDomain::kDevice);
  palettes = buffer(VkDeviceSize{capacity} * paletteStride * sizeof(glm::mat4), kStorage | kTexels | kCopySrc,
                    MemoryDomain::kDevice);
  const VkDeviceSize recordBytes = VkDeviceSize{bucketCount} * sizeof(gpu::DrawCommandGpu);
  buckets = buffer(recordBytes, kStorage | kCopyDst | kCopySrc, MemoryDomain::kDevice);
  draws = buffer(recordBytes, kStorage | kIndirect | kCopySrc, MemoryDomain::kDevice);
  impostorDraws = buffer(recordBytes, kStorage | kIndirect | kCopySrc, MemoryDomain::kDevice);
  pointDraws = buffer(recordBytes, kStorage | kIndirect | kCopySrc, MemoryDomain::kDevice);
  shadowPointDraws = buffer(recordBytes, kStorage | kIndirect | kCopySrc, MemoryDomain::kDevice);
  spriteSlots = buffer(VkDeviceSize{farCapacity} * sizeof(glm::uvec4), kStorage | kTexels, MemoryDomain::kDevice);
  farSprites = buffer(VkDeviceSize{farCapacity} * sizeof(gpu::FarSpriteGpu), kStorage | kTexels, MemoryDomain::kDevice);
  const VkDeviceSize archetypeCount = crowd.archetypes.size();
  spriteClasses = buffer(archetypeCount * VANTAGE_SPRITE_CLASSES * sizeof(gpu::FarSpriteClassGpu), kStorage | kCopyDst,
                         MemoryDomain::kDevice);
  lineDraws = buffer(archetypeCount * VANTAGE_MAX_LINE_CLASSES * sizeof(gpu::DrawCommandGpu),
                     kStorage | kIndirect | kCopySrc, MemoryDomain::kDevice);
  lineDrawCounts = buffer(VkDeviceSize{VANTAGE_MAX_LINE_CLASSES} * sizeof(std::uint32_t), kStorage | kIndirect | kCopySrc,
                          MemoryDomain::kDevice);
  drawList = buffer(VkDeviceSize{drawListRegions(std::uint32_t(archetypeCount))} * capacity * sizeof(glm::uvec2),
                    kStorage | kTexels, MemoryDomain::kDevice);
  slots = buffer(VkDeviceSize{capacity} * sizeof(gpu::CrowdSlotGpu), kStorage | kTexels | kCopySrc, MemoryDomain::kDevice);
  blendList = buffer(VkDeviceSize{capacity} * sizeof(std::uint32_t), kStorage, MemoryDomain::kDevice);
  visibleList = buffer(VkDeviceSize{capacity} * sizeof(std::uint32_t), kStorage | kTexels, MemoryDomain::kDevice);
  skinned = buffer(std::max<VkDeviceSize>(skinnedCapacity, 1) * sizeof(gpu::CrowdSkinnedGpu), kStorage | kTexels | kCopySrc,
                   MemoryDomain::kDevice);
  counters = buffer(sizeof(gpu::CrowdCountersGpu), kStorage | kIndirect | kCopyDst | kCopySrc, MemoryDomain::kDevice);

  for (std::uint32_t i = 0; i < framesInFlight; ++i) {
    frames.push_back(buffer(sizeof(gpu::CrowdFrameGpu), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, MemoryDomain::kUpload));
    if (!options.shadowMaps.empty())
      shadowFrames.push_back(buffer(sizeof(gpu::CrowdFrameGpu), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, MemoryDomain::kUpload));
    countsReadback.push_back(buffer(sizeof(gpu::CrowdCountersGpu) + bucketCount * sizeof(gpu::DrawCommandGpu),
                                    kCopyDst, MemoryDomain::kReadback));
  }

  const VkDevice dev = ctx.device();
  constexpr VkFormat kFloats = VK_FORMAT_R32G32B32A32_SFLOAT, kUints = VK_FORMAT_R32G32B32A32_UINT;
  texels.archetypes = gpu::createTexelView(dev, archetypes, kFloats);
  texels.archetypesUint = gpu::createTexelView(dev, archetypes, kUints);
  texels.keyViews = gpu::createTexelView(dev, keyViews, kFloats);
  texels.keyViewsUint = gpu::createTexelView(dev, keyViews, kUints);
  texels.stationsUint = gpu::createTexelView(dev, stations, kUints);
  texels.instances = gpu::createTexelView(dev, instances, kFloats);
  texels.instancesUint = gpu::createTexelView(dev, instances, kUints);
  texels.waveSamples = gpu::createTexelView(dev, waveSamples, kFloats);
  texels.waveSamplesUint = gpu::createTexelView(dev, waveSamples, kUints);
  texels.impostorRows = gpu::createTexelView(dev, impostorRows, kFloats);
  texels.vertices = gpu::createTexelView(dev, vertices, kFloats);
  texels.verticesUint = gpu::createTexelView(dev, vertices, kUints);
  texels.palettes = gpu::createTexelView(dev, palettes, kFloats);
  texels.slotsUint = gpu::createTexelView(dev, slots, kUints);
  texels.skinned = gpu::createTexelView(dev, skinned, kFloats);
  texels.drawList = gpu::createTexelView(dev, drawList, VK_FORMAT_R32G32_UINT);  // two uints an entry
  // What culling and the map pass read of the states, the visible list and the per-bucket and
  // per-archetype tables (their own writes go through the storage buffers).
  texels.statesUint = gpu::createTexelView(dev, states, kUints);
  texels.visibleUint = gpu::createTexelView(dev, visibleList, VK_FORMAT_R32_UINT);
  texels.bucketInfoUint = gpu::createTexelView(dev, bucketInfo, kUints);
  texels.impostorsUint = gpu::createTexelView(dev, impostorInfo, kUints);
  texels.tiles = gpu::createTexelView(dev, impostorTiles, kFloats);
  texels.quads = gpu::createTexelView(dev, impostorQuads, kFloats);
  texels.quadsUint = gpu::createTexelView(dev, impostorQuads, kUints);
  texels.spriteSlots = gpu::createTexelView(dev, spriteSlots, kUints);
  texels.farSprites = gpu::createTexelView(dev, farSprites, kFloats);
  texels.farPoseRows = gpu::createTexelView(dev, farPoseRows, VK_FORMAT_R32_UINT);
}

}  // namespace vantage::render
