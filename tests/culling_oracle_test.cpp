// An independent oracle for culling: Embree casts a dense grid of primary rays through the
// global camera against every character's posed geometry (CPU reference poses, LOD 0, placed in
// the world). Every character a ray hits must be in the GPU's visible set (culling is
// conservative); the test reports how many more the GPU kept (culling efficiency).
#include <cstdio>
#include <set>

#include <embree3/rtcore.h>
#include <gtest/gtest.h>

#include "crowd/reference.h"
#include "crowd_frame.h"
#include "gpu_fixture.h"
#include "io/scene_json.h"
#include "render/crowd_renderer.h"
#include "render/target.h"
#include "viewspace/evaluator.h"

namespace vantage {
namespace {

class CullingOracle : public test::GpuTest {};

// The world-space triangles of one character posed for `camera` by the CPU reference.
void addCharacter(RTCDevice device, RTCScene scene, const Crowd& crowd, const Instance& in,
                  const GlobalCamera& camera) {
  const Archetype& a = crowd.archetypes[in.archetype];
  const Character& c = *a.character;
  Evaluation eval;
  prepareEvaluation(c, eval);
  evaluate(c, *a.viewSpace, mapCamera(crowd, in, camera), a.stencil, eval);
  std::vector<SkinnedVertex> skinned(c.vertices.size());
  skinVertices(c, eval.pose, eval.palette, skinned);
  const glm::mat4 place = placementMatrix(in);
  std::vector<std::uint32_t> tris;
  for (const Primitive& p : c.primitives)
    if (p.lod == 0) tris.insert(tris.end(), c.indices.begin() + p.firstIndex, c.indices.begin() + p.firstIndex + p.indexCount);
  RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                        3 * sizeof(float), skinned.size()));
  for (std::size_t i = 0; i < skinned.size(); ++i) {
    const glm::vec3 w(place * glm::vec4(skinned[i].position, 1.0f));
    v[3 * i] = w.x, v[3 * i + 1] = w.y, v[3 * i + 2] = w.z;
  }
  auto* idx = static_cast<std::uint32_t*>(rtcSetNewGeometryBuffer(
      g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(std::uint32_t), tris.size() / 3));
  std::copy(tris.begin(), tris.end(), idx);
  rtcCommitGeometry(g);
  rtcAttachGeometry(scene, g);  // ids follow attachment order = instance index
  rtcReleaseGeometry(g);
}

TEST_F(CullingOracle, EveryCharacterARayHitsIsVisible) {
  const Scene loaded = test::loadWaveScene(1500);
  const Scene* scene = &loaded;
  ASSERT_FALSE(scene->crowd.instances.empty());
  const Crowd& crowd = scene->crowd;
  render::CrowdRenderer renderer(*ctx_, crowd, render::kOffscreenColorFormat, render::kDepthFormat, 1);
  const VkExtent2D extent{160, 90};
  render::OffscreenTarget target(*ctx_, extent);
  RTCDevice device = rtcNewDevice(nullptr);
  ASSERT_NE(device, nullptr);
  for (float t : {0.0f, 3.0f, 7.5f, 12.0f}) {
    const GlobalCamera cam = scene->camera(t);
    const auto rb = test::renderCrowdFrame(*ctx_, renderer, target, cam);

    RTCScene world = rtcNewScene(device);
    for (const Instance& in : crowd.instances) addCharacter(device, world, crowd, in, cam);
    rtcCommitScene(world);
    const glm::mat4 inv = glm::inverse(cam.projection(float(extent.width) / extent.height) * cam.view());
    std::set<std::uint32_t> hit;
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    const int W = 640, H = 360;  // 4x the frame's resolution in each direction
    for (int y = 0; y < H; ++y) {
      for (int x = 0; x < W; ++x) {
        const glm::vec2 ndc((x + 0.5f) / W * 2.0f - 1.0f, (y + 0.5f) / H * 2.0f - 1.0f);
        const glm::vec4 nearP = inv * glm::vec4(ndc, 0.0f, 1.0f), farP = inv * glm::vec4(ndc, 1.0f, 1.0f);
        const glm::vec3 o = glm::vec3(nearP) / nearP.w, d = glm::normalize(glm::vec3(farP) / farP.w - o);
        RTCRayHit rh{};
        rh.ray.org_x = o.x, rh.ray.org_y = o.y, rh.ray.org_z = o.z;
        rh.ray.dir_x = d.x, rh.ray.dir_y = d.y, rh.ray.dir_z = d.z;
        rh.ray.tnear = 0.0f;
        rh.ray.tfar = glm::length(glm::vec3(farP) / farP.w - o);
        rh.ray.mask = 0xFFFFFFFFu;
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(world, &context, &rh);
        if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID) hit.insert(rh.hit.geomID);
      }
    }
    rtcReleaseScene(world);
    std::uint32_t missed = 0;
    for (std::uint32_t i : hit) missed += rb.states[i].info.y == VANTAGE_NONE;
    EXPECT_EQ(missed, 0u) << "t=" << t << ": characters on screen that the GPU culled";
    EXPECT_GT(hit.size(), 50u);
    std::printf("t=%.1f: %zu characters hit by rays, %u kept by the GPU (%.0f %% extra)\n", t, hit.size(),
                rb.counters.visible.x, 100.0 * (double(rb.counters.visible.x) / std::max<std::size_t>(hit.size(), 1) - 1.0));
  }
  rtcReleaseDevice(device);
}

}  // namespace
}  // namespace vantage
