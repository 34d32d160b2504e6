#include "gpu/commands.h"

#include "gpu/check.h"

namespace vantage::gpu {

FrameRing::FrameRing(Context& ctx, std::uint32_t framesInFlight) : ctx_(ctx) {
  slots_.resize(framesInFlight);
  for (std::uint32_t i = 0; i < framesInFlight; ++i) {
    FrameSlot& s = slots_[i];
    s.index = i;
    VkCommandPoolCreateInfo pci{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pci.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
    pci.queueFamilyIndex = ctx.queueFamily();
    VK_CHECK(vkCreateCommandPool(ctx.device(), &pci, nullptr, &s.pool));
    VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    ai.commandPool = s.pool;
    ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    ai.commandBufferCount = 1;
    VK_CHECK(vkAllocateCommandBuffers(ctx.device(), &ai, &s.cmd));
    VkFenceCreateInfo fci{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    fci.flags = VK_FENCE_CREATE_SIGNALED_BIT;  // the first begin() must not block
    VK_CHECK(vkCreateFence(ctx.device(), &fci, nullptr, &s.done));
    VkSemaphoreCreateInfo sci{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    VK_CHECK(vkCreateSemaphore(ctx.device(), &sci, nullptr, &s.imageAcquired));
  }
}

FrameRing::~FrameRing() {
  // Fences cover the submissions but not a present still waiting on their semaphores: idle the
  // queue (teardown only).
  VK_CHECK(vkQueueWaitIdle(ctx_.queue()));
  for (FrameSlot& s : slots_) {
    vkDestroySemaphore(ctx_.device(), s.imageAcquired, nullptr);
    vkDestroyFence(ctx_.device(), s.done, nullptr);
    vkDestroyCommandPool(ctx_.device(), s.pool, nullptr);
  }
}

FrameSlot& FrameRing::begin() {
  FrameSlot& s = slots_[next_];
  next_ = (next_ + 1) % size();
  ctx_.frameBegun();
  VK_CHECK(vkWaitForFences(ctx_.device(), 1, &s.done, VK_TRUE, UINT64_MAX));
  // The fence is reset only in submit(): a frame abandoned after begin() (e.g. the swapchain
  // was out of date) leaves it signalled, so the slot's next begin() does not block forever.
  VK_CHECK(vkResetCommandPool(ctx_.device(), s.pool, 0));
  VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(s.cmd, &bi));
  return s;
}

void FrameRing::submit(FrameSlot& s, VkSemaphore renderFinished) {
  const bool present = renderFinished != VK_NULL_HANDLE;
  VK_CHECK(vkEndCommandBuffer(s.cmd));
  VkCommandBufferSubmitInfo cbi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  cbi.commandBuffer = s.cmd;
  // Colour writes wait for the acquired image; everything before (compute) may run early.
  VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  wait.semaphore = s.imageAcquired;
  wait.stageMask = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
  VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  signal.semaphore = renderFinished;
  signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  VkSubmitInfo2 si{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  si.waitSemaphoreInfoCount = present ? 1 : 0;
  si.pWaitSemaphoreInfos = &wait;
  si.commandBufferInfoCount = 1;
  si.pCommandBufferInfos = &cbi;
  si.signalSemaphoreInfoCount = present ? 1 : 0;
  si.pSignalSemaphoreInfos = &signal;
  VK_CHECK(vkResetFences(ctx_.device(), 1, &s.done));
  VkResult r = ctx_.injectedFault(FaultPoint::kFrameSubmit);
  if (r == VK_SUCCESS) r = vkQueueSubmit2(ctx_.queue(), 1, &si, s.done);
  VK_CHECK_RESULT(r, "vkQueueSubmit2");
}

void FrameRing::waitAll() {
  for (FrameSlot& s : slots_)
    VK_CHECK(vkWaitForFences(ctx_.device(), 1, &s.done, VK_TRUE, UINT64_MAX));
}

}  // namespace vantage::gpu
