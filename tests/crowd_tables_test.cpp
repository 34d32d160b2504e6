// The crowd flattened into the GPU's tables (render/crowd_tables.h), read without a device.
#include <cstdint>

#include <gtest/gtest.h>

#include "crowd_frame.h"
#include "render/crowd_tables.h"

namespace vantage {
namespace {

TEST(CrowdTables, EachArchetypeFindsItsOwnRowsOfTheSharedTables) {
  const Scene scene = test::loadWaveScene(300);
  const Crowd& crowd = scene.crowd;
  const render::CrowdTables t = render::buildCrowdTables(crowd, {});
  ASSERT_EQ(t.archetypes.size(), crowd.archetypes.size());
  std::uint32_t keyViews = 0, poses = 0, parents = 0, entries = 0;
  for (std::size_t a = 0; a < crowd.archetypes.size(); ++a) {
    const Archetype& arch = crowd.archetypes[a];
    const gpu::CrowdArchetypeGpu& g = t.archetypes[a];
    EXPECT_EQ(g.offsets.x, keyViews) << a;
    EXPECT_EQ(g.offsets.z, poses) << a;
    EXPECT_EQ(g.offsets2.x, parents) << a;
    EXPECT_EQ(g.offsets2.y, entries) << a;
    EXPECT_EQ(g.offsets2.z, a * kWaveSamples) << a;
    EXPECT_EQ(g.counts.x, arch.viewSpace->keyViews().size());
    EXPECT_EQ(g.counts.y, arch.character->nodes.size());
    EXPECT_EQ(g.counts.z, arch.character->palette.size());
    keyViews += g.counts.x;
    poses += std::uint32_t(arch.viewSpace->poses().size() * arch.character->nodes.size());
    parents += g.counts.y;
    entries += g.counts.z;
    EXPECT_LE(g.counts.z, t.paletteStride);
  }
  EXPECT_EQ(t.keyViews.size(), keyViews);
  EXPECT_EQ(t.poses.size(), poses);
  EXPECT_EQ(t.waveSamples.size(), crowd.archetypes.size() * kWaveSamples);
  ASSERT_EQ(t.instances.size(), crowd.instances.size());
  for (std::size_t i = 0; i < crowd.instances.size(); ++i)
    EXPECT_EQ(t.instances[i].info.x, crowd.instances[i].archetype) << i;
}

TEST(CrowdTables, EachLevelIsOneVertexRangeWithIndicesLocalToIt) {
  const Scene scene = test::loadWaveScene(100);
  const render::CrowdTables t = render::buildCrowdTables(scene.crowd, {});
  ASSERT_EQ(t.bucketCount(), scene.crowd.archetypes.size() * VANTAGE_MAX_LODS);
  std::uint32_t nextVertex = 0, nextIndex = 0;
  for (const render::CrowdTables::LodMesh& l : t.lodMeshes) {
    EXPECT_EQ(l.firstVertex, nextVertex);
    EXPECT_EQ(l.firstIndex, nextIndex);
    for (std::uint32_t i = l.firstIndex; i < l.firstIndex + l.indexCount; ++i) ASSERT_LT(t.indices[i], l.vertexCount);
    nextVertex += l.vertexCount;
    nextIndex += l.indexCount;
  }
  EXPECT_EQ(nextVertex, t.vertices.size());
  EXPECT_EQ(nextIndex, t.indices.size());
  EXPECT_GT(t.lodMeshes[0].indexCount, t.lodMeshes[1].indexCount);  // a coarser level 1
}

// Each frame starts from these records: a mesh level's indices (absolute vertices for the vertex
// shader's skinning, local for compute skinning's output), the far level's sprite counts at zero,
// each bucket's draw-list region.
TEST(CrowdTables, BucketRecordsDependOnSkinningAndTheFarLevel) {
  const Scene scene = test::loadWaveScene(100);
  const std::uint32_t capacity = std::uint32_t(scene.crowd.instances.size());
  for (const bool compute : {false, true})
    for (const bool impostors : {false, true}) {
      const render::CrowdTables t = render::buildCrowdTables(scene.crowd, {impostors, compute});
      for (std::uint32_t b = 0; b < t.bucketCount(); ++b) {
        const gpu::DrawCommandGpu& r = t.bucketRecords[b];
        const render::CrowdTables::LodMesh& l = t.lodMeshes[b];
        const bool far = impostors && b % VANTAGE_MAX_LODS == render::kFarLod;
        SCOPED_TRACE(testing::Message() << "bucket " << b << (compute ? " compute" : " vertex")
                                        << (impostors ? " impostors" : ""));
        EXPECT_EQ(r.indexCount, l.indexCount);
        EXPECT_EQ(r.instanceCount, 0u);
        EXPECT_EQ(r.firstIndex, far ? 0u : l.firstIndex);
        EXPECT_EQ(r.vertexOffset, compute || far ? 0 : std::int32_t(l.firstVertex));
        EXPECT_EQ(r.firstInstance, b * capacity);
        EXPECT_EQ(t.bucketInfo[b].mesh.x, l.firstVertex);
        EXPECT_EQ(t.bucketInfo[b].mesh.y, l.vertexCount);
      }
    }
}

}  // namespace
}  // namespace vantage
