#include "app.h"

#include <cstdio>
#include <cstdlib>
#include <vector>

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include "core/log.h"
#include "core/text.h"
#include "frame_sink.h"
#include "gpu/check.h"
#include "gpu/image_io.h"
#include "render/target.h"

namespace vantage::cli {

// Messages may quote files and arguments: printed escaped (a NUL, a newline or an escape from a
// file cannot cut or forge a line), and bounded.
constexpr std::size_t kMaxMessageBytes = 2000;

int usageError(const std::string& command, const std::string& message) {
  std::fprintf(stderr, "vantage %s: %s (see vantage %s --help)\n", command.c_str(),
               printable(message, kMaxMessageBytes).c_str(), command.c_str());
  return kExitUsage;
}

int inputError(const Error& e) {
  std::fprintf(stderr, "error: %s\n", printable(e.message, kMaxMessageBytes).c_str());
  return kExitBadInput;
}

// With --validation, any validation message fails the command (it is a bug, reported as such).
int validationResult(const gpu::Context& gpu) {
  const std::uint32_t n = gpu.validationMessageCount();
  if (n == 0) return kExitOk;
  std::fprintf(stderr, "error: %u Vulkan validation message(s) (see above)\n", n);
  return kExitBadInput;
}

gpu::ContextOptions contextOptions(const Args& args, bool presentation) {
  gpu::ContextOptions options;
  options.device = args.get("--device").value_or("");
  const char* env = std::getenv("VANTAGE_VALIDATION");
  options.validation = args.has("--validation") || (env && *env && std::string(env) != "0");
  options.presentation = presentation;
  options.pipelineCachePath = gpu::defaultPipelineCachePath();
  if (const char* faults = std::getenv("VANTAGE_FAULTS")) options.faults = faults;
  return options;
}

namespace {
[[noreturn]] void onVulkanFailure(const char* message) {
  std::fprintf(stderr, "\nerror: %s\n", printable(message).c_str());
  FrameSink::abandonOpenMovie();  // PNGs and JSON are written atomically: nothing else is half done
  std::_Exit(kExitBadInput);
}
}  // namespace

render::SceneRenderOptions sceneRenderOptions(const Scene& scene) {
  render::SceneRenderOptions o;
  o.lighting = scene.lighting;
  o.lod = scene.lod;
  o.crowd.farPose = scene.farPose;
  return o;
}

void installVulkanFailureHandler() { gpu::setVulkanFailureHandler(&onVulkanFailure); }

Result<std::unique_ptr<gpu::Context>> makeContext(const Args& args, bool presentation) {
  auto ctx = gpu::Context::create(contextOptions(args, presentation));
  if (ctx) {
    const gpu::DeviceInfo& info = (*ctx)->info();
    VANTAGE_INFO("device: %s (%s, %s)", info.name.c_str(), info.driverName.c_str(),
                 info.driverVersion.c_str());
  }
  return ctx;
}

int windowLoop(gpu::Context& gpu, GLFWwindow* window, gpu::Swapchain& sc, gpu::FrameRing& frames,
               std::uint32_t maxFrames, std::uint32_t resizeAt, const RecordFrame& record,
               const std::string& screenshot, const RecordOverlay& overlay) {
  std::vector<gpu::Image> depth;  // one per frame slot, sized to the swapchain
  gpu::Buffer shot;
  VkExtent2D shotExtent{};
  Stopwatch clock;
  std::uint32_t presented = 0;
  while (!glfwWindowShouldClose(window) && (maxFrames == 0 || presented < maxFrames)) {
    glfwPollEvents();
    if (resizeAt && presented == resizeAt) glfwSetWindowSize(window, 480, 360);
    gpu::FrameSlot& slot = frames.begin();
    std::uint32_t imageIndex = 0;
    if (!sc.acquire(slot.imageAcquired, &imageIndex)) continue;  // recreated or minimised
    if (depth.size() != frames.size() || depth[slot.index].extent().width != sc.extent().width ||
        depth[slot.index].extent().height != sc.extent().height) {
      depth.resize(frames.size());
      depth[slot.index] = gpu::Image(gpu, sc.extent(), render::kDepthFormat,
                                     VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                                     VK_IMAGE_ASPECT_DEPTH_BIT);
    }
    const gpu::Image& d = depth[slot.index];
    record(slot, sc.extent(), static_cast<float>(clock.elapsedMs() * 1e-3), [&](const std::optional<glm::vec4>& clearColor) {
      render::beginRendering(slot.cmd, sc.image(imageIndex), sc.view(imageIndex), sc.format(), d.handle(),
                             d.view(), sc.extent(), clearColor);
    });
    vkCmdEndRendering(slot.cmd);
    if (overlay) overlay(slot.cmd, sc.view(imageIndex), sc.extent(), sc.recreateCount());
    VkImageLayout layout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    VkPipelineStageFlags2 stage = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
    VkAccessFlags2 access = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
    if (!screenshot.empty() && sc.readable() && maxFrames && presented + 1 == maxFrames) {
      shotExtent = sc.extent();
      shot = gpu::Buffer(gpu, VkDeviceSize{shotExtent.width} * shotExtent.height * 4,
                         VK_BUFFER_USAGE_TRANSFER_DST_BIT, gpu::MemoryDomain::kReadback);
      // Colour writes finish before the copy reads the image.
      gpu::imageBarrier(slot.cmd, sc.image(imageIndex), VK_IMAGE_ASPECT_COLOR_BIT, layout,
                        VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, stage, access,
                        VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
      VkBufferImageCopy region{};
      region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
      region.imageExtent = {shotExtent.width, shotExtent.height, 1};
      vkCmdCopyImageToBuffer(slot.cmd, sc.image(imageIndex), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                             shot.handle(), 1, &region);
      // The copy lands before the host reads it after the final fence.
      gpu::memoryBarrier(slot.cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                         VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
      layout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
      stage = VK_PIPELINE_STAGE_2_COPY_BIT;
      access = 0;  // a read: nothing to make available
    }
    // Writes (or the screenshot's read) finish before the presentation engine reads the image.
    gpu::imageBarrier(slot.cmd, sc.image(imageIndex), VK_IMAGE_ASPECT_COLOR_BIT, layout,
                      VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, stage, access, VK_PIPELINE_STAGE_2_NONE, 0);
    frames.submit(slot, sc.renderFinished(imageIndex));
    sc.present(imageIndex, sc.renderFinished(imageIndex));
    ++presented;
  }
  frames.waitAll();
  VANTAGE_INFO("presented %u frames in %.1f ms, %u swapchain recreations", presented,
               clock.elapsedMs(), sc.recreateCount());
  if (!screenshot.empty()) {
    if (!shot.mapped()) return inputError(Error{screenshot + ": no frame could be copied out of this window"});
    shot.invalidate();
    std::vector<std::uint8_t> px(static_cast<const std::uint8_t*>(shot.mapped()),
                                 static_cast<const std::uint8_t*>(shot.mapped()) + shot.size());
    const bool bgra = sc.format() == VK_FORMAT_B8G8R8A8_SRGB || sc.format() == VK_FORMAT_B8G8R8A8_UNORM;
    for (std::size_t i = 0; i < px.size(); i += 4) {
      if (bgra) std::swap(px[i], px[i + 2]);
      px[i + 3] = 255;
    }
    if (auto st = gpu::writePng(screenshot, shotExtent.width, shotExtent.height, px); !st)
      return inputError(st.error());
    VANTAGE_INFO("wrote %s", screenshot.c_str());
  }
  return validationResult(gpu);
}

}  // namespace vantage::cli
