#include "gpu/context.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>

#include <GLFW/glfw3.h>
#if VANTAGE_SANITIZE
#include <dlfcn.h>
#endif

#include "core/file.h"
#include "core/log.h"
#include "gpu/check.h"

namespace vantage::gpu {

const char* resultName(VkResult result) {
  switch (result) {
#define VANTAGE_CASE(x) \
  case x:               \
    return #x;
    VANTAGE_CASE(VK_SUCCESS)
    VANTAGE_CASE(VK_NOT_READY)
    VANTAGE_CASE(VK_TIMEOUT)
    VANTAGE_CASE(VK_INCOMPLETE)
    VANTAGE_CASE(VK_SUBOPTIMAL_KHR)
    VANTAGE_CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
    VANTAGE_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    VANTAGE_CASE(VK_ERROR_INITIALIZATION_FAILED)
    VANTAGE_CASE(VK_ERROR_DEVICE_LOST)
    VANTAGE_CASE(VK_ERROR_MEMORY_MAP_FAILED)
    VANTAGE_CASE(VK_ERROR_LAYER_NOT_PRESENT)
    VANTAGE_CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
    VANTAGE_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
    VANTAGE_CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
    VANTAGE_CASE(VK_ERROR_TOO_MANY_OBJECTS)
    VANTAGE_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
    VANTAGE_CASE(VK_ERROR_SURFACE_LOST_KHR)
    VANTAGE_CASE(VK_ERROR_NATIVE_WINDOW_IN_USE_KHR)
    VANTAGE_CASE(VK_ERROR_OUT_OF_DATE_KHR)
#undef VANTAGE_CASE
    default:
      return "VK_ERROR_(unknown)";
  }
}

namespace {
VulkanFailureHandler g_failureHandler = nullptr;
}  // namespace

void setVulkanFailureHandler(VulkanFailureHandler handler) { g_failureHandler = handler; }

void vulkanFailure(VkResult result, const char* call, const char* file, int line) {
  // What happened first, in words; then the call and where.
  const char* what = "a Vulkan call failed";
  if (result == VK_ERROR_DEVICE_LOST) what = "the GPU device was lost";
  if (result == VK_ERROR_OUT_OF_DEVICE_MEMORY) what = "out of GPU memory";
  if (result == VK_ERROR_OUT_OF_HOST_MEMORY) what = "out of memory";
  const char* base = std::strrchr(file, '/');
  char message[512];
  std::snprintf(message, sizeof message, "%s (%s: %s at %s:%d)", what, resultName(result), call,
                base ? base + 1 : file, line);
  if (g_failureHandler) g_failureHandler(message);
  std::fprintf(stderr, "error: %s\n", message);
  std::abort();
}

namespace {

bool hasLayer(const char* name) {
  std::uint32_t count = 0;
  vkEnumerateInstanceLayerProperties(&count, nullptr);
  std::vector<VkLayerProperties> layers(count);
  vkEnumerateInstanceLayerProperties(&count, layers.data());
  return std::any_of(layers.begin(), layers.end(),
                     [&](const VkLayerProperties& l) { return !std::strcmp(l.layerName, name); });
}

bool hasInstanceExtension(const char* name) {
  std::uint32_t count = 0;
  vkEnumerateInstanceExtensionProperties(nullptr, &count, nullptr);
  std::vector<VkExtensionProperties> exts(count);
  vkEnumerateInstanceExtensionProperties(nullptr, &count, exts.data());
  return std::any_of(exts.begin(), exts.end(), [&](const VkExtensionProperties& e) {
    return !std::strcmp(e.extensionName, name);
  });
}

const char* typeName(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete GPU";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated GPU";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual GPU";
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return "CPU";
    default: return "other";
  }
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

DeviceInfo describe(VkPhysicalDevice physical) {
  VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
  VkPhysicalDeviceProperties2 props{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &driver};
  vkGetPhysicalDeviceProperties2(physical, &props);
  DeviceInfo info;
  info.name = props.properties.deviceName;
  info.driverName = driver.driverName;
  info.driverVersion = driver.driverInfo[0] ? driver.driverInfo : std::to_string(props.properties.driverVersion);
  info.apiVersion = props.properties.apiVersion;
  info.type = props.properties.deviceType;
  return info;
}

// Ranks devices for automatic choice: real GPUs first, then the CPU driver.
int rank(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 0;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 1;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return 3;
    default: return 4;
  }
}

Result<VkPhysicalDevice> choosePhysicalDevice(VkInstance instance, std::string selector) {
  std::uint32_t count = 0;
  vkEnumeratePhysicalDevices(instance, &count, nullptr);
  std::vector<VkPhysicalDevice> devices(count);
  vkEnumeratePhysicalDevices(instance, &count, devices.data());
  if (devices.empty()) return Error{"no Vulkan device found (install mesa-vulkan-drivers)"};
  // Only devices that offer Vulkan 1.3 qualify.
  std::vector<VkPhysicalDevice> usable;
  for (VkPhysicalDevice d : devices)
    if (describe(d).apiVersion >= VK_API_VERSION_1_3) usable.push_back(d);
  if (usable.empty()) return Error{"no Vulkan 1.3 device found"};

  std::string source = "--device " + selector;  // where the selector came from, for messages
  if (selector.empty()) {
    if (const char* env = std::getenv("VANTAGE_DEVICE")) selector = env;
    source = "VANTAGE_DEVICE=" + selector;
  }
  if (selector.empty()) {
    return *std::min_element(usable.begin(), usable.end(), [](auto a, auto b) {
      return rank(describe(a).type) < rank(describe(b).type);
    });
  }
  const bool numeric = std::all_of(selector.begin(), selector.end(), ::isdigit);
  if (numeric) {  // an index as `vantage devices` lists them (all devices)
    const unsigned long index = std::strtoul(selector.c_str(), nullptr, 10);
    if (index >= devices.size())
      return Error{source + ": only " + std::to_string(devices.size()) +
                   " Vulkan device(s) present (see vantage devices)"};
    if (describe(devices[index]).apiVersion < VK_API_VERSION_1_3)
      return Error{source + ": " + describe(devices[index]).name +
                   " does not support Vulkan 1.3"};
    return devices[index];
  }
  for (VkPhysicalDevice d : usable)
    if (lower(describe(d).name).find(lower(selector)) != std::string::npos) return d;
  return Error{source + ": no Vulkan 1.3 device name contains it"};
}

// A device-local, host-visible, coherent memory type on the largest device-local heap (the host
// maps the memory the device works in: Context::unifiedMemory); kNoMemoryType if none.
std::uint32_t findMappedMainMemoryType(const VkPhysicalDeviceMemoryProperties& m) {
  std::uint32_t largest = ~0u;
  for (std::uint32_t h = 0; h < m.memoryHeapCount; ++h)
    if ((m.memoryHeaps[h].flags & VK_MEMORY_HEAP_DEVICE_LOCAL_BIT) &&
        (largest == ~0u || m.memoryHeaps[h].size > m.memoryHeaps[largest].size))
      largest = h;
  constexpr VkMemoryPropertyFlags kMapped =
      VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT | VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
  for (std::uint32_t i = 0; i < m.memoryTypeCount; ++i)
    if ((m.memoryTypes[i].propertyFlags & kMapped) == kMapped && m.memoryTypes[i].heapIndex == largest) return i;
  return Context::kNoMemoryType;
}

// The queue families of `physical` that do both graphics and compute (every conformant device
// has one).
std::vector<std::uint32_t> graphicsComputeFamilies(VkPhysicalDevice physical) {
  std::uint32_t count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(physical, &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(physical, &count, families.data());
  const VkQueueFlags need = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
  std::vector<std::uint32_t> out;
  for (std::uint32_t i = 0; i < count; ++i)
    if ((families[i].queueFlags & need) == need) out.push_back(i);
  return out;
}

// What a physical device offers, in the chain of structs Vantage reads (features -> 1.2 -> 1.3).
struct OfferedFeatures {
  VkPhysicalDeviceVulkan13Features v13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  VkPhysicalDeviceVulkan12Features v12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES, &v13};
  VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &v12};
  explicit OfferedFeatures(VkPhysicalDevice physical) { vkGetPhysicalDeviceFeatures2(physical, &features); }
  OfferedFeatures(const OfferedFeatures&) = delete;  // the chain points into this object
  OfferedFeatures& operator=(const OfferedFeatures&) = delete;
};

// The struct of type `sType` in a pNext chain, or null.
template <class T>
const T* findInChain(const void* next, VkStructureType sType) {
  for (auto* s = static_cast<const VkBaseInStructure*>(next); s; s = s->pNext)
    if (s->sType == sType) return reinterpret_cast<const T*>(s);
  return nullptr;
}

// Whether `features` (what a device offers, or what it was created with: `what` says which)
// holds everything Vantage needs, and the device's subgroups the ballot the cull pass uses.
Status checkRequirements(VkPhysicalDevice physical, const DeviceInfo& info,
                         const VkPhysicalDeviceFeatures2& features, const char* what) {
  if (info.apiVersion < VK_API_VERSION_1_3) return Error{info.name + ": does not support Vulkan 1.3"};
  const auto* f12 = findInChain<VkPhysicalDeviceVulkan12Features>(
      features.pNext, VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES);
  const auto* f13 = findInChain<VkPhysicalDeviceVulkan13Features>(
      features.pNext, VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES);
  // A host may have enabled the 1.3 features through their own (promoted) structs instead.
  const auto* dynamicRendering = findInChain<VkPhysicalDeviceDynamicRenderingFeatures>(
      features.pNext, VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DYNAMIC_RENDERING_FEATURES);
  const auto* synchronization2 = findInChain<VkPhysicalDeviceSynchronization2Features>(
      features.pNext, VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SYNCHRONIZATION_2_FEATURES);
  const auto* maintenance4 = findInChain<VkPhysicalDeviceMaintenance4Features>(
      features.pNext, VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_4_FEATURES);
  std::string missing;
  auto need = [&](bool has, const char* name) {
    if (!has) missing += std::string(missing.empty() ? "" : ", ") + name;
  };
  need((f13 && f13->dynamicRendering) || (dynamicRendering && dynamicRendering->dynamicRendering),
       "dynamicRendering");
  need((f13 && f13->synchronization2) || (synchronization2 && synchronization2->synchronization2),
       "synchronization2");
  need((f13 && f13->maintenance4) || (maintenance4 && maintenance4->maintenance4), "maintenance4");
  need(f12 && f12->drawIndirectCount, "drawIndirectCount");
  need(features.features.multiDrawIndirect, "multiDrawIndirect");
  need(features.features.drawIndirectFirstInstance, "drawIndirectFirstInstance");
  if (!missing.empty()) return Error{info.name + ": " + what + " " + missing};
  // The cull pass counts its visible instances with one atomic per subgroup (subgroup ballot).
  VkPhysicalDeviceSubgroupProperties subgroup{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES};
  VkPhysicalDeviceProperties2 props2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &subgroup};
  vkGetPhysicalDeviceProperties2(physical, &props2);
  if (!(subgroup.supportedStages & VK_SHADER_STAGE_COMPUTE_BIT) ||
      !(subgroup.supportedOperations & VK_SUBGROUP_FEATURE_BALLOT_BIT))
    return Error{info.name + ": lacks subgroup ballot operations in compute shaders"};
  return Ok{};
}

}  // namespace

DeviceFeatures::DeviceFeatures(VkPhysicalDevice physical) {
  const OfferedFeatures have(physical);
  features.pNext = &vulkan12;
  vulkan12.pNext = &vulkan13;
  vulkan13.dynamicRendering = VK_TRUE;
  vulkan13.synchronization2 = VK_TRUE;
  vulkan13.maintenance4 = VK_TRUE;  // required by 1.3; glslang emits LocalSizeId for vulkan1.3
  vulkan12.drawIndirectCount = VK_TRUE;
  vulkan12.scalarBlockLayout = have.v12.scalarBlockLayout;
  VkPhysicalDeviceFeatures& f = features.features;
  f.shaderSampledImageArrayDynamicIndexing = have.features.features.shaderSampledImageArrayDynamicIndexing;
  f.multiDrawIndirect = VK_TRUE;  // one indirect-count draw covers every (archetype, LOD) bucket
  f.drawIndirectFirstInstance = VK_TRUE;  // each bucket starts at its own firstInstance
  f.samplerAnisotropy = have.features.features.samplerAnisotropy;
  f.largePoints = have.features.features.largePoints;  // far characters as point sprites
  f.wideLines = have.features.features.wideLines;  // and narrower ones as line sprites
}

// Sanitizer builds (VANTAGE_SANITIZE): the loader unloads the driver and the layers with the
// instance, and what they keep until exit would then be reported by LeakSanitizer from unknown
// modules, past any suppression. Pinned, they keep their names (tests/sanitize/lsan.supp lists
// them).
namespace {
void pinVulkanLibrariesForLeakChecks() {
#if VANTAGE_SANITIZE
  static const bool pinned = [] {
    for (const char* lib : {"libvulkan_lvp.so", "libVkLayer_khronos_validation.so", "libVkLayer_MESA_device_select.so"})
      (void)dlopen(lib, RTLD_NOW | RTLD_NODELETE);
    return true;
  }();
  (void)pinned;
#endif
}
}  // namespace

Result<std::vector<std::string>> listDevices() {
  pinVulkanLibrariesForLeakChecks();
  ContextOptions none;
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.apiVersion = VK_API_VERSION_1_3;
  VkInstanceCreateInfo ici{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  ici.pApplicationInfo = &app;
  VkInstance instance = VK_NULL_HANDLE;
  if (vkCreateInstance(&ici, nullptr, &instance) != VK_SUCCESS)
    return Error{"cannot create a Vulkan instance"};
  std::uint32_t count = 0;
  vkEnumeratePhysicalDevices(instance, &count, nullptr);
  std::vector<VkPhysicalDevice> devices(count);
  vkEnumeratePhysicalDevices(instance, &count, devices.data());
  std::vector<std::string> out;
  for (std::uint32_t i = 0; i < count; ++i) {
    const DeviceInfo info = describe(devices[i]);
    out.push_back(std::to_string(i) + ": " + info.name + " (" + typeName(info.type) + ", " +
                  info.driverVersion + ")");
  }
  vkDestroyInstance(instance, nullptr);
  return out;
}

VKAPI_ATTR VkBool32 VKAPI_CALL Context::onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                  VkDebugUtilsMessageTypeFlagsEXT /*types*/,
                                                  const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                  void* user) {
  auto* self = static_cast<Context*>(user);
  if (severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) {
    static std::mutex mutex;
    std::lock_guard<std::mutex> lock(mutex);
    self->validationMessages_.fetch_add(1);
    if (self->messageCounter_) self->messageCounter_->fetch_add(1);
    self->lastMessage_ = data->pMessage ? data->pMessage : "(no message)";
    std::fprintf(stderr, "vulkan validation %s: %s\n",
                 severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT ? "error" : "warning",
                 self->lastMessage_.c_str());
  }
  return VK_FALSE;
}

std::string Context::lastValidationMessage() const { return lastMessage_; }

Result<std::unique_ptr<Context>> Context::create(const ContextOptions& options) {
  pinVulkanLibrariesForLeakChecks();
  std::unique_ptr<Context> ctx(new Context());
  VANTAGE_TRY(faults, FaultPlan::parse(options.faults));
  ctx->faults_ = *faults;
  ctx->messageCounter_ = options.messageCounter;
  const bool validation = options.validation || options.syncValidation;

  std::vector<const char*> layers;
  std::vector<const char*> extensions;
  if (validation) {
    if (!hasLayer("VK_LAYER_KHRONOS_validation"))
      return Error{"validation requested but VK_LAYER_KHRONOS_validation is not installed "
                   "(install vulkan-validationlayers)"};
    layers.push_back("VK_LAYER_KHRONOS_validation");
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  }
  if (options.presentation) {
    std::uint32_t n = 0;
    const char** glfwExts = glfwGetRequiredInstanceExtensions(&n);
    if (!glfwExts) return Error{"the window system offers no Vulkan surface support"};
    extensions.insert(extensions.end(), glfwExts, glfwExts + n);
  }
  VkInstanceCreateFlags flags = 0;
  if (hasInstanceExtension(VK_KHR_PORTABILITY_ENUMERATION_EXTENSION_NAME)) {
    extensions.push_back(VK_KHR_PORTABILITY_ENUMERATION_EXTENSION_NAME);
    flags |= VK_INSTANCE_CREATE_ENUMERATE_PORTABILITY_BIT_KHR;
  }

  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "Vantage";
  app.pEngineName = "Vantage";
  app.apiVersion = VK_API_VERSION_1_3;

  VkDebugUtilsMessengerCreateInfoEXT messengerInfo{
      VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  messengerInfo.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                                  VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  messengerInfo.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                              VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                              VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  messengerInfo.pfnUserCallback = &Context::onMessage;
  messengerInfo.pUserData = ctx.get();

  const VkValidationFeatureEnableEXT syncFeature =
      VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT;
  VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
  features.enabledValidationFeatureCount = 1;
  features.pEnabledValidationFeatures = &syncFeature;
  if (options.syncValidation) messengerInfo.pNext = &features;

  VkInstanceCreateInfo ici{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  ici.pNext = validation ? &messengerInfo : nullptr;  // also covers instance creation itself
  ici.flags = flags;
  ici.pApplicationInfo = &app;
  ici.enabledLayerCount = static_cast<std::uint32_t>(layers.size());
  ici.ppEnabledLayerNames = layers.data();
  ici.enabledExtensionCount = static_cast<std::uint32_t>(extensions.size());
  ici.ppEnabledExtensionNames = extensions.data();
  if (VkResult r = vkCreateInstance(&ici, nullptr, &ctx->instance_); r != VK_SUCCESS)
    return Error{r == VK_ERROR_INCOMPATIBLE_DRIVER
                     ? "no Vulkan 1.3 driver found (VK_ERROR_INCOMPATIBLE_DRIVER; install mesa-vulkan-drivers)"
                     : std::string("cannot create a Vulkan 1.3 instance: ") + resultName(r)};

  if (validation) {
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(ctx->instance_, "vkCreateDebugUtilsMessengerEXT"));
    messengerInfo.pNext = nullptr;
    VK_CHECK(create(ctx->instance_, &messengerInfo, nullptr, &ctx->messenger_));
  }

  Result<VkPhysicalDevice> physical = choosePhysicalDevice(ctx->instance_, options.device);
  if (!physical) return physical.error();
  ctx->physical_ = *physical;
  ctx->describePhysicalDevice();

  const std::vector<std::uint32_t> families = graphicsComputeFamilies(ctx->physical_);
  if (families.empty()) return Error{ctx->info_.name + ": no graphics+compute queue"};
  ctx->queueFamily_ = families.front();

  VANTAGE_RETURN_IF_ERROR(
      checkRequirements(ctx->physical_, ctx->info_, OfferedFeatures(ctx->physical_).features, "lacks"));
  const DeviceFeatures use(ctx->physical_);

  const float priority = 1.0f;
  VkDeviceQueueCreateInfo qci{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  qci.queueFamilyIndex = ctx->queueFamily_;
  qci.queueCount = 1;
  qci.pQueuePriorities = &priority;
  std::vector<const char*> deviceExtensions;
  if (options.presentation) deviceExtensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
  VkDeviceCreateInfo dci{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &use.features};
  dci.queueCreateInfoCount = 1;
  dci.pQueueCreateInfos = &qci;
  dci.enabledExtensionCount = static_cast<std::uint32_t>(deviceExtensions.size());
  dci.ppEnabledExtensionNames = deviceExtensions.data();
  if (VkResult r = vkCreateDevice(ctx->physical_, &dci, nullptr, &ctx->device_); r != VK_SUCCESS)
    return Error{ctx->info_.name + ": cannot create device: " + resultName(r)};
  vkGetDeviceQueue(ctx->device_, ctx->queueFamily_, 0, &ctx->queue_);
  ctx->createDeviceObjects(options.pipelineCachePath);
  return ctx;
}

Result<std::unique_ptr<Context>> Context::adopt(const ExternalDevice& d) {
  if (!d.instance || !d.physicalDevice || !d.device || !d.queue || !d.enabledFeatures)
    return Error{"adopting a device: the instance, physical device, device, queue and enabled "
                 "features are all required"};
  std::unique_ptr<Context> ctx(new Context());
  ctx->ownsDevice_ = false;
  ctx->instance_ = d.instance;
  ctx->physical_ = d.physicalDevice;
  ctx->device_ = d.device;
  ctx->queue_ = d.queue;
  ctx->queueFamily_ = d.queueFamily;
  ctx->describePhysicalDevice();
  const std::vector<std::uint32_t> families = graphicsComputeFamilies(ctx->physical_);
  if (std::find(families.begin(), families.end(), d.queueFamily) == families.end())
    return Error{ctx->info_.name + ": queue family " + std::to_string(d.queueFamily) +
                 " does not do both graphics and compute"};
  VANTAGE_RETURN_IF_ERROR(checkRequirements(ctx->physical_, ctx->info_, *d.enabledFeatures,
                                            "was not created with"));
  // Far characters stay quads unless the host enabled large points, and no line sprites
  // without wide lines.
  if (!d.enabledFeatures->features.largePoints) ctx->limits_.pointSizeRange[1] = 1.0f;
  if (!d.enabledFeatures->features.wideLines) ctx->limits_.lineWidthRange[1] = 1.0f;
  ctx->createDeviceObjects(d.pipelineCachePath);
  return ctx;
}

void Context::describePhysicalDevice() {
  info_ = describe(physical_);
  VkPhysicalDeviceProperties props;
  vkGetPhysicalDeviceProperties(physical_, &props);
  limits_ = props.limits;
  vkGetPhysicalDeviceMemoryProperties(physical_, &memory_);
  mappedMainMemoryType_ = findMappedMainMemoryType(memory_);
}

void Context::createDeviceObjects(const std::string& pipelineCachePath) {
  VkCommandPoolCreateInfo pci{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pci.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pci.queueFamilyIndex = queueFamily_;
  VK_CHECK(vkCreateCommandPool(device_, &pci, nullptr, &oneShotPool_));
  VkFenceCreateInfo fci{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VK_CHECK(vkCreateFence(device_, &fci, nullptr, &oneShotFence_));
  if (!pipelineCachePath.empty()) loadPipelineCache(pipelineCachePath);
}

std::string defaultPipelineCachePath() {
  if (const char* env = std::getenv("VANTAGE_PIPELINE_CACHE")) return env;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg)
    return std::string(xdg) + "/vantage/pipelines.bin";
  if (const char* home = std::getenv("HOME"); home && *home)
    return std::string(home) + "/.cache/vantage/pipelines.bin";
  return "";
}

void Context::loadPipelineCache(const std::string& path) {
  pipelineCachePath_ = path;
  std::vector<std::uint8_t> data;
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec) && std::filesystem::file_size(path, ec) < (256u << 20)) {
    std::ifstream in(path, std::ios::binary);
    data.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  // Use the data only if its header names this very device and driver (VkPipelineCacheHeader-
  // VersionOne); drivers check too, but a damaged file must never reach one.
  VkPhysicalDeviceProperties props;
  vkGetPhysicalDeviceProperties(physical_, &props);
  struct Header {
    std::uint32_t size, version, vendor, device;
    std::uint8_t uuid[VK_UUID_SIZE];
  } h{};
  bool valid = data.size() >= sizeof h;
  if (valid) {
    std::memcpy(&h, data.data(), sizeof h);
    valid = h.size >= sizeof h && h.size <= data.size() &&
            h.version == VK_PIPELINE_CACHE_HEADER_VERSION_ONE && h.vendor == props.vendorID &&
            h.device == props.deviceID && !std::memcmp(h.uuid, props.pipelineCacheUUID, VK_UUID_SIZE);
  }
  VkPipelineCacheCreateInfo ci{VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO};
  ci.initialDataSize = valid ? data.size() : 0;
  ci.pInitialData = valid ? data.data() : nullptr;
  VK_CHECK(vkCreatePipelineCache(device_, &ci, nullptr, &pipelineCache_));
  VANTAGE_DEBUG("pipeline cache %s: %s", path.c_str(), valid ? "loaded" : "starting empty");
}

void Context::savePipelineCache() const {
  if (!pipelineCache_ || pipelineCachePath_.empty()) return;
  std::size_t size = 0;
  if (vkGetPipelineCacheData(device_, pipelineCache_, &size, nullptr) != VK_SUCCESS) return;
  std::vector<std::uint8_t> data(size);
  if (vkGetPipelineCacheData(device_, pipelineCache_, &size, data.data()) != VK_SUCCESS) return;
  // Written beside the target and renamed: a crash or a full disk never leaves half a cache.
  if (makeParentFolder(pipelineCachePath_) && !writeFileAtomically(pipelineCachePath_, data))
    VANTAGE_WARN("%s: pipeline cache not saved (start-up will compile the shaders again)",
                 pipelineCachePath_.c_str());
}

Context::~Context() {
  if (device_) {
    // Teardown only. An adopted device may be running the host's work: Vantage's one-shot
    // submissions were waited for, and its pipelines' cache is not in use by the device.
    if (ownsDevice_) vkDeviceWaitIdle(device_);
    savePipelineCache();
    if (pipelineCache_) vkDestroyPipelineCache(device_, pipelineCache_, nullptr);
    if (oneShotFence_) vkDestroyFence(device_, oneShotFence_, nullptr);
    if (oneShotPool_) vkDestroyCommandPool(device_, oneShotPool_, nullptr);
    if (ownsDevice_) vkDestroyDevice(device_, nullptr);
  }
  if (!ownsDevice_) return;
  if (messenger_) {
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
    destroy(instance_, messenger_, nullptr);
  }
  if (instance_) vkDestroyInstance(instance_, nullptr);
}

std::uint32_t Context::findMemoryType(std::uint32_t typeBits,
                                      VkMemoryPropertyFlags required) const {
  for (std::uint32_t i = 0; i < memory_.memoryTypeCount; ++i)
    if ((typeBits & (1u << i)) && (memory_.memoryTypes[i].propertyFlags & required) == required)
      return i;
  return kNoMemoryType;
}

VkCommandBuffer Context::beginOneShot() {
  VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  ai.commandPool = oneShotPool_;
  ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  ai.commandBufferCount = 1;
  VkCommandBuffer cb;
  VK_CHECK(vkAllocateCommandBuffers(device_, &ai, &cb));
  VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(cb, &bi));
  return cb;
}

void Context::endOneShot(VkCommandBuffer cb) {
  VK_CHECK(vkEndCommandBuffer(cb));
  VkCommandBufferSubmitInfo cbi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  cbi.commandBuffer = cb;
  VkSubmitInfo2 si{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  si.commandBufferInfoCount = 1;
  si.pCommandBufferInfos = &cbi;
  VkResult r = faults_.next(FaultPoint::kSubmit);
  if (r == VK_SUCCESS) r = vkQueueSubmit2(queue_, 1, &si, oneShotFence_);
  VK_CHECK_RESULT(r, "vkQueueSubmit2");
  VK_CHECK(vkWaitForFences(device_, 1, &oneShotFence_, VK_TRUE, UINT64_MAX));
  VK_CHECK(vkResetFences(device_, 1, &oneShotFence_));
  vkFreeCommandBuffers(device_, oneShotPool_, 1, &cb);
}

}  // namespace vantage::gpu
