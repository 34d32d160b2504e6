// Shared by the `vantage` commands: error reporting, the GPU context from the common flags, and
// the window loop of `vantage view`.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

#include "cli.h"
#include "core/result.h"
#include "gpu/commands.h"
#include "gpu/context.h"
#include "gpu/swapchain.h"
#include "io/scene_json.h"
#include "render/scene_renderer.h"

struct GLFWwindow;

namespace vantage::cli {

inline const glm::vec4 kBackground{0.42f, 0.50f, 0.60f, 1.0f};  // linear; a soft blue-grey

// "vantage COMMAND: message (see vantage --help)" on stderr; returns kExitUsage.
int usageError(const std::string& command, const std::string& message);
// "error: message" on stderr; returns kExitBadInput.
int inputError(const Error& e);
// With --validation, any validation message fails the command (it is a bug, reported as such).
int validationResult(const gpu::Context& gpu);
// The context options of every GPU command: --device, --validation (or VANTAGE_VALIDATION),
// the pipeline cache, and the test hook VANTAGE_FAULTS (gpu/faults.h).
gpu::ContextOptions contextOptions(const Args& args, bool presentation);
// The context for those options; prints the device.
Result<std::unique_ptr<gpu::Context>> makeContext(const Args& args, bool presentation);
// What a scene gives its renderer: its lighting, LOD thresholds and far pose.
render::SceneRenderOptions sceneRenderOptions(const Scene& scene);
// A failing Vulkan call (a lost device, memory run out) ends the command cleanly: one error
// line, an unfinished MP4 removed, exit 1.
void installVulkanFailureHandler();

// What a window frame draws. `record` gets the frame slot, the swapchain extent, the time since
// start and `begin`, which begins rendering into the acquired image, its colour cleared to the
// colour given (none: the draws paint every pixel): passes outside rendering (compute) go before
// calling it, draws after.
using BeginRendering = std::function<void(const std::optional<glm::vec4>& clearColor)>;
using RecordFrame = std::function<void(gpu::FrameSlot&, VkExtent2D, float, const BeginRendering& begin)>;
// Recorded after rendering ends, onto the image (COLOR_ATTACHMENT_OPTIMAL): a UI on top.
// `generation` changes when the swapchain is recreated.
using RecordOverlay = std::function<void(VkCommandBuffer, VkImageView, VkExtent2D, std::uint32_t generation)>;

// The window loop: frames in flight, swapchain recreation on resize, no device idling. With
// `screenshot` set and a frame limit, the last frame (overlay included) is copied out and
// written as PNG. `resizeAt`: a test hook that shrinks the window at that frame.
int windowLoop(gpu::Context& gpu, GLFWwindow* window, gpu::Swapchain& sc, gpu::FrameRing& frames,
               std::uint32_t maxFrames, std::uint32_t resizeAt, const RecordFrame& record,
               const std::string& screenshot, const RecordOverlay& overlay = {});

}  // namespace vantage::cli
