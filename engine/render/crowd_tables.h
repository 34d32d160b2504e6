// The crowd flattened into the tables the GPU passes read (the layouts of vantage/gpu_types.h):
// per archetype its view space (key views, stations, hull, wave-path samples, key poses), its
// skeleton and palette entries, and its meshes per LOD; per instance its placement, mapping and
// bound; per (archetype, LOD) bucket the draw record culling starts each frame from. Plain CPU
// code: tests read it without a device.
#pragma once

#include <cstdint>
#include <vector>

#include "crowd/crowd.h"
#include "vantage/gpu_types.h"

namespace vantage::render {

// The LOD drawn as impostors when the renderer has an atlas (CrowdFrameGpu::options.x).
inline constexpr std::uint32_t kFarLod = 2;

struct CrowdTablesOptions {
  bool farImpostors = true;     // the far LOD is drawn as impostors
  bool computeSkinning = false; // draws read compute skinning's output (indices local to a level)
};

struct CrowdTables {
  std::vector<gpu::CrowdArchetypeGpu> archetypes;
  std::vector<gpu::KeyViewGpu> keyViews;
  std::vector<gpu::StationGpu> stations;
  std::vector<glm::uvec4> hull;
  std::vector<gpu::WaveSampleGpu> waveSamples;
  std::vector<gpu::JointTransformGpu> poses;
  std::vector<std::uint32_t> parents;
  std::vector<gpu::PaletteEntryGpu> entries;
  std::vector<gpu::CrowdVertexGpu> vertices;  // each level's vertices contiguous
  std::vector<std::uint32_t> indices;         // local to their level's vertices
  std::vector<gpu::InstanceGpu> instances;
  // Per bucket (archetype * VANTAGE_MAX_LODS + lod): its mesh, its vertex range for compute
  // skinning, and the draw record culling resets each frame (at the far LOD with impostors its
  // counts of sprites start at zero: gpu_types.h, DrawCommandGpu).
  struct LodMesh {
    std::uint32_t firstVertex = 0, vertexCount = 0, firstIndex = 0, indexCount = 0;
  };
  std::vector<LodMesh> lodMeshes;
  std::vector<gpu::CrowdBucketGpu> bucketInfo;
  std::vector<gpu::DrawCommandGpu> bucketRecords;
  std::uint32_t paletteStride = 1;  // the largest palette: each visible character's share

  std::uint32_t bucketCount() const { return std::uint32_t(lodMeshes.size()); }
};

CrowdTables buildCrowdTables(const Crowd& crowd, const CrowdTablesOptions& options);

// The draw list's regions of one entry per instance: one per (archetype, LOD) bucket, then one
// per archetype for its point sprites that cast a shadow (gpu_types.h, DrawCommandGpu).
inline std::uint32_t drawListRegions(std::uint32_t archetypes) { return archetypes * (VANTAGE_MAX_LODS + 1); }

}  // namespace vantage::render
