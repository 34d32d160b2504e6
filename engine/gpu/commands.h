// Frames in flight: each frame slot owns a command pool, a command buffer, a fence and two
// semaphores. Beginning slot i waits only for the submission that last used slot i (N frames
// ago), never for the frame just submitted, and never idles the device.
#pragma once

#include <cstdint>
#include <vector>

#include <vulkan/vulkan.h>

#include "gpu/context.h"

namespace vantage::gpu {

inline constexpr std::uint32_t kDefaultFramesInFlight = 2;

struct FrameSlot {
  VkCommandPool pool = VK_NULL_HANDLE;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  VkFence done = VK_NULL_HANDLE;             // signalled when this slot's last submission retires
  VkSemaphore imageAcquired = VK_NULL_HANDLE;  // swapchain acquire -> render
  std::uint32_t index = 0;
};

class FrameRing {
 public:
  FrameRing(Context& ctx, std::uint32_t framesInFlight = kDefaultFramesInFlight);
  ~FrameRing();
  FrameRing(const FrameRing&) = delete;
  FrameRing& operator=(const FrameRing&) = delete;

  std::uint32_t size() const { return static_cast<std::uint32_t>(slots_.size()); }

  // Waits for the next slot's previous submission, resets its pool and begins its command buffer.
  // A slot may be abandoned (not submitted) after begin(); it is simply reused later.
  FrameSlot& begin();
  // Ends and submits the slot's command buffer, signalling its fence. Given `renderFinished` (the
  // swapchain image's semaphore, see Swapchain::renderFinished) it also waits on imageAcquired
  // at colour output and signals that semaphore for the present.
  void submit(FrameSlot& slot, VkSemaphore renderFinished = VK_NULL_HANDLE);
  // Waits until every slot's work has retired (for teardown and readback, not per frame).
  void waitAll();

 private:
  Context& ctx_;
  std::vector<FrameSlot> slots_;
  std::uint32_t next_ = 0;
};

}  // namespace vantage::gpu
