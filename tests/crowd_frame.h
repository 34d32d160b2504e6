// Test helper: one crowd frame (compute passes, then the draw into an offscreen target with a
// pure-blue clear), submitted and waited for, and what it computed read back.
#pragma once

#include <vector>

#include "render/crowd_renderer.h"
#include "render/target.h"

namespace vantage::test {

inline render::CrowdRenderer::Readback renderCrowdFrame(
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
  return renderer.readBack();
}

}  // namespace vantage::test
