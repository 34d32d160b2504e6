// Vulkan result checking that stays in every build type (never an assert that release drops).
#pragma once

#include <vulkan/vulkan.h>

namespace vantage::gpu {

// Prints "file:line: CALL failed: VK_ERROR_..." to stderr and aborts. A Vulkan call failing
// here is a device loss or a programming error, not bad input: input is validated before it
// reaches Vulkan.
[[noreturn]] void vulkanFailure(VkResult result, const char* call, const char* file, int line);

const char* resultName(VkResult result);

}  // namespace vantage::gpu

#define VK_CHECK(call)                                                          \
  do {                                                                          \
    const VkResult vantage_vk_result_ = (call);                                 \
    if (vantage_vk_result_ != VK_SUCCESS)                                       \
      ::vantage::gpu::vulkanFailure(vantage_vk_result_, #call, __FILE__, __LINE__); \
  } while (0)
