// Small helpers that turn embedded SPIR-V and binding lists into Vulkan objects. Callers own the
// returned handles and destroy them (see PipelineSet for the common bundle).
#pragma once

#include <cstdint>
#include <initializer_list>
#include <span>
#include <utility>
#include <vector>

#include <vulkan/vulkan.h>

#include "gpu/resources.h"

namespace vantage::gpu {

struct Binding {
  std::uint32_t binding;
  VkDescriptorType type;
  VkShaderStageFlags stages;
  std::uint32_t count = 1;
};

VkShaderModule createShaderModule(VkDevice device, std::span<const std::uint32_t> spirv);
VkDescriptorSetLayout createSetLayout(VkDevice device, std::initializer_list<Binding> bindings);
VkPipelineLayout createPipelineLayout(VkDevice device, VkDescriptorSetLayout set,
                                      std::uint32_t pushBytes, VkShaderStageFlags pushStages);
VkPipeline createComputePipeline(VkDevice device, VkPipelineLayout layout,
                                 std::span<const std::uint32_t> spirv,
                                 VkPipelineCache cache = VK_NULL_HANDLE);

struct GraphicsPipelineDesc {
  std::span<const std::uint32_t> vertex;
  std::span<const std::uint32_t> fragment;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkFormat colorFormat = VK_FORMAT_UNDEFINED;
  VkFormat depthFormat = VK_FORMAT_UNDEFINED;
  VkCullModeFlags cullMode = VK_CULL_MODE_NONE;
  const VkSpecializationInfo* vertexSpecialization = nullptr;
  VkPipelineCache cache = VK_NULL_HANDLE;
};
// Triangle lists, dynamic viewport/scissor, depth test LESS with writes, dynamic rendering.
VkPipeline createGraphicsPipeline(VkDevice device, const GraphicsPipelineDesc& desc);

// Writes a descriptor set's bindings 0, 1, 2, ... in the order they are added (whole buffers).
struct DescriptorWriter {
  VkDescriptorSet set;
  std::vector<VkDescriptorBufferInfo> buffers;
  std::vector<VkDescriptorImageInfo> images;
  std::vector<std::pair<VkDescriptorType, std::size_t>> bindings;  // type, index in its vector

  DescriptorWriter& ubo(const Buffer& b) { return buffer(b, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER); }
  DescriptorWriter& ssbo(const Buffer& b) { return buffer(b, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER); }
  DescriptorWriter& buffer(const Buffer& b, VkDescriptorType type);
  DescriptorWriter& sampled(VkSampler sampler, VkImageView view);  // shader-read-only layout
  void write(VkDevice device) const;
};

// A descriptor set layout, pipeline layout and pipeline destroyed together.
struct PipelineSet {
  VkDevice device = VK_NULL_HANDLE;
  VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkPipeline pipeline = VK_NULL_HANDLE;
  void destroy();
};

}  // namespace vantage::gpu
