// Test helper: one crowd frame (compute passes, then the draw into an offscreen target with a
// pure-blue clear), submitted and waited for, and what it computed read back.
#pragma once

#include <vector>

#include <string>

#include <gtest/gtest.h>

#include "io/scene_json.h"
#include "render/crowd_instruments.h"
#include "render/crowd_renderer.h"
#include "render/target.h"

namespace vantage::test {

inline render::CrowdReadback renderCrowdFrame(
    gpu::Context& ctx, render::CrowdRenderer& renderer, render::OffscreenTarget& target,
    const GlobalCamera& camera, const render::CrowdFrameSettings& settings = {},
    std::vector<std::uint8_t>* pixels = nullptr) {
  renderer.update(0, camera, target.extent(), settings);
  ctx.submitAndWait([&](VkCommandBuffer cb) {
    renderer.recordCompute(cb, 0);
    target.begin(cb, glm::vec4(0.0f, 0.0f, 1.0f, 1.0f));
    renderer.recordDraw(cb, 0);
    target.endAndCopy(cb);
  });
  if (pixels) *pixels = target.pixels();
  return render::readBackCrowd(renderer);
}

// Both skinning modes as test parameters, named for the test list.
inline const auto kSkinningModes =
    ::testing::Values(render::CrowdSkinning::kVertexShader, render::CrowdSkinning::kCompute);
inline std::string skinningName(const ::testing::TestParamInfo<render::CrowdSkinning>& p) {
  return p.param == render::CrowdSkinning::kCompute ? "Compute" : "VertexShader";
}

// A shipped Mexican-wave scene (demos/mexican_wave/FILE) with `characters` characters (fails the
// test if it cannot load).
inline Scene loadWaveScene(std::uint32_t characters, const std::string& file = "scene.json") {
  SceneLoadOptions options;
  options.characters = characters;
  auto scene = loadScene(std::string(VANTAGE_DEMOS_DIR) + "/mexican_wave/" + file, options);
  EXPECT_TRUE(scene.ok()) << (scene.ok() ? "" : scene.error().message);
  return scene.ok() ? std::move(scene).value() : Scene{};
}

}  // namespace vantage::test
