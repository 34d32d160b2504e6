// Vulkan result checking that stays in every build type (never an assert that release drops).
#pragma once

#include <vulkan/vulkan.h>

namespace vantage::gpu {

// A Vulkan call failing here is a device loss, memory running out or a programming error, not
// bad input: input is validated before it reaches Vulkan. The handler gets one line ("the GPU
// device was lost (VK_ERROR_DEVICE_LOST: vkQueueSubmit2(...) at commands.cpp:73)") and does not
// return: an application ends cleanly in it (the CLI prints it, removes what it had not finished
// writing and exits 1). Without one, or if it returns, the line goes to stderr and the process
// aborts.
using VulkanFailureHandler = void (*)(const char* message);
void setVulkanFailureHandler(VulkanFailureHandler handler);
[[noreturn]] void vulkanFailure(VkResult result, const char* call, const char* file, int line);

const char* resultName(VkResult result);

}  // namespace vantage::gpu

#define VK_CHECK(call)                                                          \
  do {                                                                          \
    const VkResult vantage_vk_result_ = (call);                                 \
    if (vantage_vk_result_ != VK_SUCCESS)                                       \
      ::vantage::gpu::vulkanFailure(vantage_vk_result_, #call, __FILE__, __LINE__); \
  } while (0)

// A result already in hand (a call whose failure may be injected first), named for the message.
#define VK_CHECK_RESULT(result, name)                                            \
  do {                                                                           \
    const VkResult vantage_vk_result_ = (result);                                \
    if (vantage_vk_result_ != VK_SUCCESS)                                        \
      ::vantage::gpu::vulkanFailure(vantage_vk_result_, name, __FILE__, __LINE__); \
  } while (0)
