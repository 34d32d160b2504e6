// Test hook: Vulkan failures injected where they can happen for real (an allocation, a buffer,
// a submission), so that tests can check what a user then sees. Nothing is injected unless a
// plan names it (ContextOptions::faults; the CLI reads it from VANTAGE_FAULTS).
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include <vulkan/vulkan.h>

#include "core/result.h"

namespace vantage::gpu {

enum class FaultPoint : std::uint32_t {
  kAllocateMemory,  // vkAllocateMemory -> VK_ERROR_OUT_OF_DEVICE_MEMORY
  kCreateBuffer,    // vkCreateBuffer -> VK_ERROR_OUT_OF_DEVICE_MEMORY
  kSubmit,          // a one-shot vkQueueSubmit2 (uploads, readbacks) -> VK_ERROR_DEVICE_LOST
  kFrameSubmit,     // a frame's vkQueueSubmit2 (FrameRing) -> VK_ERROR_DEVICE_LOST
  kCount
};

class FaultPlan {
 public:
  // "allocate-memory@3,frame-submit@2": the 3rd memory allocation and the 2nd frame's
  // submission fail (calls counted from 1 on one Context); "allocate-memory@frame": the first
  // allocation once a frame has begun. "" = none. Points: allocate-memory, create-buffer,
  // submit, frame-submit.
  static Result<FaultPlan> parse(const std::string& text);

  // Counts a call at `point`: the result it is to fail with, or VK_SUCCESS.
  VkResult next(FaultPoint point);
  // A frame began (FrameRing::begin): "@frame" faults are armed.
  void frameBegun() { framesBegun_ = true; }

 private:
  static constexpr std::size_t kPoints = std::size_t(FaultPoint::kCount);
  std::array<std::uint64_t, kPoints> failAt_{};  // 0 = never
  std::array<bool, kPoints> atFirstFrame_{};     // "@frame"
  std::array<std::uint64_t, kPoints> calls_{};
  bool framesBegun_ = false;
};

}  // namespace vantage::gpu
