// The Vulkan instance, the chosen physical device, the logical device and its one queue.
// Picks lavapipe on machines without a GPU and a conformant GPU elsewhere; `--device` or
// VANTAGE_DEVICE selects one by index or by a substring of its name. Validation (and
// synchronization validation) can be switched on; every message of warning or error severity
// is counted, so tests can demand zero. No global state: several contexts may coexist. A host
// application with its own instance and device hands them in instead (Context::adopt).
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "core/result.h"
#include "gpu/faults.h"

namespace vantage::gpu {

struct ContextOptions {
  // "" = automatic (VANTAGE_DEVICE if set, else the first discrete/integrated GPU, else the
  // first device). Otherwise a device index ("0") or a case-insensitive name substring.
  std::string device;
  bool validation = false;      // enable VK_LAYER_KHRONOS_validation
  bool syncValidation = false;  // also its synchronization validation (implies validation)
  bool presentation = false;    // enable the window-system extensions (GLFW must be initialised)
  // File the pipeline cache is loaded from and saved to ("" = no cache). A file written for
  // another device or driver, or damaged, is ignored (the cache starts empty).
  std::string pipelineCachePath;
  // Test hook: Vulkan failures to inject (gpu/faults.h), e.g. "submit@1". "" = none.
  std::string faults;
  // Also counts every validation message here, those reported while the Context is destroyed
  // included (leaked objects are reported by vkDestroyDevice): a test's fixture reads it after
  // destruction. Must outlive the Context.
  std::atomic<std::uint32_t>* messageCounter = nullptr;
};

// The per-user default for pipelineCachePath: $VANTAGE_PIPELINE_CACHE, else
// $XDG_CACHE_HOME/vantage/pipelines.bin, else ~/.cache/vantage/pipelines.bin ("" if none).
std::string defaultPipelineCachePath();

// What Vantage needs enabled on a VkDevice, for a host application that creates its own and
// hands it to Context::adopt: Vulkan 1.3's dynamic rendering and synchronization2, 1.2's indirect
// count draws, multi-draw indirect with firstInstance, and whatever `physical` offers of the
// optional features (large points: far characters as point sprites). `features` heads the chain
// features -> vulkan12 -> vulkan13, for VkDeviceCreateInfo::pNext (merge in the host's own).
struct DeviceFeatures {
  explicit DeviceFeatures(VkPhysicalDevice physical);
  DeviceFeatures(const DeviceFeatures&) = delete;  // the chain points into this object
  DeviceFeatures& operator=(const DeviceFeatures&) = delete;
  VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  VkPhysicalDeviceVulkan12Features vulkan12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
  VkPhysicalDeviceVulkan13Features vulkan13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
};

// A host application's Vulkan objects, which a Context adopting them uses and never destroys.
struct ExternalDevice {
  VkInstance instance = VK_NULL_HANDLE;  // Vulkan 1.3
  VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  // A queue of a graphics + compute family. Vantage submits to it only inside its own calls
  // (uploads while a renderer is built, Context::submitAndWait, gpu::FrameRing), on the calling
  // thread: the host keeps other threads off the queue meanwhile, as Vulkan requires.
  VkQueue queue = VK_NULL_HANDLE;
  std::uint32_t queueFamily = 0;
  // The chain `device` was created with (VkDeviceCreateInfo::pNext): it must enable what
  // DeviceFeatures requires; without large points far characters stay quads.
  const VkPhysicalDeviceFeatures2* enabledFeatures = nullptr;
  std::string pipelineCachePath;  // as ContextOptions::pipelineCachePath
};

struct DeviceInfo {
  std::string name;
  std::string driverName;
  std::string driverVersion;  // driver info string, e.g. "Mesa 22.3.6 (LLVM 15.0.6)"
  std::uint32_t apiVersion = 0;
  VkPhysicalDeviceType type = VK_PHYSICAL_DEVICE_TYPE_OTHER;
  bool isCpu() const { return type == VK_PHYSICAL_DEVICE_TYPE_CPU; }
};

class Context {
 public:
  static Result<std::unique_ptr<Context>> create(const ContextOptions& options);
  // Wraps a host's device; errors name what it lacks. Validation messages are the host's to
  // count (validationMessageCount stays 0). Destroy the Context before the host's device.
  static Result<std::unique_ptr<Context>> adopt(const ExternalDevice& device);
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  VkInstance instance() const { return instance_; }
  VkPhysicalDevice physicalDevice() const { return physical_; }
  VkDevice device() const { return device_; }
  VkQueue queue() const { return queue_; }
  std::uint32_t queueFamily() const { return queueFamily_; }
  const DeviceInfo& info() const { return info_; }
  const VkPhysicalDeviceLimits& limits() const { return limits_; }
  // Every pipeline is created through this cache (VK_NULL_HANDLE without a cache path).
  VkPipelineCache pipelineCache() const { return pipelineCache_; }

  // Memory type index with all `required` property bits among `typeBits`; kNoMemoryType if none.
  static constexpr std::uint32_t kNoMemoryType = ~0u;
  std::uint32_t findMemoryType(std::uint32_t typeBits, VkMemoryPropertyFlags required) const;
  // Whether the host can map the device's main memory: a device-local, host-visible, coherent
  // memory type on the largest device-local heap (unified memory: CPU drivers such as lavapipe,
  // integrated GPUs, discrete GPUs with resizable BAR). Static data is then written in place.
  bool unifiedMemory() const { return mappedMainMemoryType_ != kNoMemoryType; }
  // That memory type (kNoMemoryType without unified memory): a discrete GPU's small BAR heap,
  // though device-local and host-visible too, is never the one chosen.
  std::uint32_t mappedMainMemoryType() const { return mappedMainMemoryType_; }

  // Validation messages of warning or error severity seen so far (0 when validation is off).
  std::uint32_t validationMessageCount() const { return validationMessages_.load(); }
  // The last such message, for test failure output.
  std::string lastValidationMessage() const;

  // Test hook (ContextOptions::faults): the failure a call at `point` is to report, or
  // VK_SUCCESS. Every allocation, buffer creation and submission asks first.
  VkResult injectedFault(FaultPoint point) { return faults_.next(point); }
  void frameBegun() { faults_.frameBegun(); }

  // Records and submits one command buffer and waits for it. For uploads, readbacks and tools;
  // never used inside a frame loop.
  template <class F>
  void submitAndWait(F&& record) {
    VkCommandBuffer cb = beginOneShot();
    record(cb);
    endOneShot(cb);
  }

 private:
  Context() = default;
  // The physical device's name, limits and memory, once physical_ is set.
  void describePhysicalDevice();
  // Vantage's own objects on device_: the one-shot pool and fence, the pipeline cache.
  void createDeviceObjects(const std::string& pipelineCachePath);
  VkCommandBuffer beginOneShot();
  void endOneShot(VkCommandBuffer cb);
  static VKAPI_ATTR VkBool32 VKAPI_CALL onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                  VkDebugUtilsMessageTypeFlagsEXT types,
                                                  const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                  void* user);

  bool ownsDevice_ = true;  // false when adopted: the instance and device are the host's
  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  std::uint32_t queueFamily_ = 0;
  DeviceInfo info_;
  VkPhysicalDeviceLimits limits_{};
  VkPhysicalDeviceMemoryProperties memory_{};
  std::uint32_t mappedMainMemoryType_ = kNoMemoryType;
  void loadPipelineCache(const std::string& path);
  void savePipelineCache() const;

  VkPipelineCache pipelineCache_ = VK_NULL_HANDLE;
  std::string pipelineCachePath_;
  VkCommandPool oneShotPool_ = VK_NULL_HANDLE;
  VkFence oneShotFence_ = VK_NULL_HANDLE;
  std::atomic<std::uint32_t> validationMessages_{0};
  std::string lastMessage_;
  FaultPlan faults_;
  std::atomic<std::uint32_t>* messageCounter_ = nullptr;  // ContextOptions::messageCounter
};

// Lists the physical devices this machine's Vulkan loader sees ("INDEX: NAME (TYPE)").
Result<std::vector<std::string>> listDevices();

}  // namespace vantage::gpu
