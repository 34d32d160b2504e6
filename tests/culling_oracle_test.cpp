// An independent oracle for culling: Embree casts a dense grid of primary rays through the
// global camera against every character's posed geometry (CPU reference poses, LOD 0, placed in
// the world). Every character a ray hits must be in the GPU's visible set (culling is
// conservative); the test reports how many more the GPU kept (culling efficiency).
#include <cstdio>
#include <set>

#include <gtest/gtest.h>

#include "crowd/embree_mesh.h"
#include "crowd/picking.h"
#include "crowd/reference.h"
#include "crowd_frame.h"
#include "gpu_fixture.h"
#include "io/scene_json.h"
#include "render/crowd_renderer.h"
#include "render/target.h"

namespace vantage {
namespace {

class CullingOracle : public test::GpuTest {};

TEST_F(CullingOracle, EveryCharacterARayHitsIsVisible) {
  const Scene scene = test::loadWaveScene(1500);
  ASSERT_FALSE(scene.crowd.instances.empty());
  const Crowd& crowd = scene.crowd;
  render::CrowdRenderer renderer(*ctx_, crowd, render::kOffscreenColorFormat, render::kDepthFormat, 1);
  const VkExtent2D extent{160, 90};
  render::OffscreenTarget target(*ctx_, extent);
  RTCDevice device = rtcNewDevice(nullptr);
  ASSERT_NE(device, nullptr);
  for (float t : {0.0f, 3.0f, 7.5f, 12.0f}) {
    const GlobalCamera cam = scene.camera(t);
    const auto rb = test::renderCrowdFrame(*ctx_, renderer, target, cam);

    // Every character's CPU-posed triangles; geometry ids follow attachment order = instance index.
    RTCScene world = rtcNewScene(device);
    for (const Instance& in : crowd.instances) {
      const PosedMesh mesh = posedCharacter(crowd, in, cam);
      attachTriangles(device, world, mesh.positions, mesh.indices);
    }
    rtcCommitScene(world);
    std::set<std::uint32_t> hit;
    const int W = 640, H = 360;  // 4x the frame's resolution in each direction
    for (int y = 0; y < H; ++y) {
      for (int x = 0; x < W; ++x) {
        glm::vec3 o, d;
        pixelRay(cam, float(x), float(y), float(W), float(H), &o, &d);  // the frame's aspect
        const RayHit h = castRay(world, o, d, cam.farPlane);  // not beyond the far plane
        if (h.geometry != RTC_INVALID_GEOMETRY_ID) hit.insert(h.geometry);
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
