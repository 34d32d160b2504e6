// Every buffer, texel view and image of the GPU crowd pipeline, created once from the crowd's
// tables (render/crowd_tables.h). Static tables first, then what the passes write each frame (the
// GPU-written buffers are single: each frame's first barrier orders them against the previous
// frame's reads), then per frame in flight the frame constants and the counts copied back.
// Every buffer is made by the constructor through one helper, which counts its bytes: bytes()
// cannot miss one.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "crowd/crowd.h"
#include "gpu/handle.h"
#include "gpu/resources.h"
#include "render/crowd_options.h"
#include "render/crowd_tables.h"
#include "render/impostor_atlas.h"

namespace vantage::render {

// How the far level's sprites are drawn on this device (CrowdRenderOptions as its limits allow).
struct FarSpriteLimits {
  float pointPixels = 0.0f;       // impostors at most this tall are sprites (0: quads only)
  std::uint32_t lineClasses = 0;  // line-sprite width classes (FarSpriteClassGpu; 0: points only)
  std::uint32_t lineWidthExtra = 1;  // class c's lines are c + this wide
  bool pairs = false;             // neighbours drawn as one line (crowd_pair.comp)
};

// Compute skinning's output: room for this many skinned vertices (0 with vertex-shader skinning).
std::uint32_t skinnedVertexCapacity(std::uint32_t instances, const CrowdRenderOptions& options);

struct CrowdResources {
  CrowdResources(gpu::Context& ctx, const Crowd& crowd, const CrowdTables& tables,
                 const CrowdRenderOptions& options, std::uint32_t framesInFlight);

  // Bytes of device memory of every buffer and the atlas.
  std::uint64_t bytes() const { return bytes_; }

  std::uint32_t instanceCount = 0, bucketCount = 0, paletteStride = 1;
  std::uint32_t skinnedCapacity = 0;  // compute skinning's output, in vertices (0: not used)
  std::vector<CrowdTables::LodMesh> lodMeshes;  // per bucket
  std::vector<gpu::DrawCommandGpu> bucketRecords;  // per bucket: each frame starts from these

  // Static.
  gpu::Buffer archetypes, keyViews, stations, hull, waveSamples, poses, parents, entries, vertices,
      indices, instances, bucketInfo;
  // The far level (impostors; one-element placeholders without an atlas: bound, never read).
  std::unique_ptr<ImpostorAtlas> atlas;
  gpu::UniqueSampler atlasSampler;
  FarSpriteLimits sprites;
  gpu::Buffer impostorInfo, impostorRows, impostorTiles, farPoseRows;
  gpu::Buffer quadIndices;  // 4q + {0, 1, 2, 0, 2, 3} for every instance q
  // Written by the GPU each frame.
  gpu::Buffer states, stencils, palettes, buckets, draws, drawList, counters, slots, blendList,
      visibleList, skinned, impostorDraws, pointDraws, shadowPointDraws, spriteClasses, spriteSlots,
      farSprites, lineDraws, lineDrawCounts, impostorQuads;
  // Per frame in flight: the frame constants, the same seen from the light (with shadow maps),
  // and this frame's counters and bucket records copied back for the host.
  std::vector<gpu::Buffer> frames, shadowFrames, countsReadback;

  // Buffers read as texels of four floats or uints (gpu::createTexelView says why): by culling
  // and the map pass, the blend pass, the mesh draws (crowd.vert; crowd_skinned.vert after
  // compute skinning) and the impostors' vertex shaders.
  struct Texels {
    gpu::UniqueBufferView archetypes, archetypesUint, keyViews, keyViewsUint, stationsUint;
    gpu::UniqueBufferView instances, instancesUint, waveSamples, waveSamplesUint, impostorRows;
    gpu::UniqueBufferView drawList, quads, quadsUint, tiles;
    gpu::UniqueBufferView vertices, verticesUint, palettes;
    gpu::UniqueBufferView slotsUint, skinned;
    gpu::UniqueBufferView statesUint, visibleUint, bucketInfoUint, impostorsUint;
    gpu::UniqueBufferView spriteSlots, farSprites, farPoseRows;
  } texels;

 private:
  gpu::Buffer buffer(VkDeviceSize bytes, VkBufferUsageFlags usage, gpu::MemoryDomain domain);
  template <class T>
  gpu::Buffer upload(const std::vector<T>& data, VkBufferUsageFlags usage);
  gpu::Context& ctx_;
  std::uint64_t bytes_ = 0;
};

}  // namespace vantage::render
