#include "render/crowd_tables.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>

#include "crowd/reference.h"

namespace vantage::render {

static_assert(kWaveSamples == VANTAGE_WAVE_SAMPLES, "one wave table size on both sides");

namespace {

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

void addViewSpace(const Archetype& a, CrowdTables& d, gpu::CrowdArchetypeGpu& g) {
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

void addCharacter(const Character& c, CrowdTables& d, gpu::CrowdArchetypeGpu& g) {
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
    CrowdTables::LodMesh range;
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
    d.lodMeshes.push_back(range);
  }
}

}  // namespace

CrowdTables buildCrowdTables(const Crowd& crowd, const CrowdTablesOptions& options) {
  CrowdTables d;
  for (const Archetype& a : crowd.archetypes) {
    gpu::CrowdArchetypeGpu g{};
    addViewSpace(a, d, g);
    addCharacter(*a.character, d, g);
    g.bound = glm::vec4(a.bound.center, a.bound.radius);
    d.paletteStride = std::max(d.paletteStride, g.counts.z);
    d.archetypes.push_back(g);
  }
  const std::uint32_t capacity = std::max<std::uint32_t>(std::uint32_t(crowd.instances.size()), 1u);
  for (std::uint32_t b = 0; b < d.bucketCount(); ++b) {
    const CrowdTables::LodMesh& l = d.lodMeshes[b];
    // Vertex-shader skinning pulls source vertices (absolute index); the compute path's draw
    // reads each character's skinned copy (index local to the level). The far LOD's record
    // counts its sprites in firstIndex and its shadow casters in vertexOffset (DrawCommandGpu).
    const bool far = options.farImpostors && b % VANTAGE_MAX_LODS == kFarLod;
    d.bucketRecords.push_back({l.indexCount, 0u, far ? 0u : l.firstIndex,
                               options.computeSkinning || far ? 0 : std::int32_t(l.firstVertex), b * capacity});
    d.bucketInfo.push_back({glm::uvec4(l.firstVertex, l.vertexCount, 0, 0)});
  }
  d.instances.reserve(crowd.instances.size());
  for (const Instance& in : crowd.instances) {
    const glm::mat4 placement = placementMatrix(in);
    const BoundingSphere bound = worldBound(crowd.archetypes[in.archetype], in);
    d.instances.push_back({placement, glm::inverse(placement),
                           glm::vec4(in.scale, in.phase, in.waveWidth, waveAzimuth(crowd, in.position)),
                           glm::uvec4(in.archetype, static_cast<std::uint32_t>(in.mapping), 0, 0),
                           glm::vec4(in.tint, 1.0f), glm::vec4(bound.center, bound.radius)});
  }
  return d;
}

}  // namespace vantage::render
