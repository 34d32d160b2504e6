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
VkDescriptorSetLayout createSetLayout(VkDevice device, std::span<const Binding> bindings);
inline VkDescriptorSetLayout createSetLayout(VkDevice device, std::initializer_list<Binding> bindings) {
  return createSetLayout(device, std::span<const Binding>(bindings.begin(), bindings.size()));
}
// One descriptor set of `layout` from `pool`.
VkDescriptorSet allocateSet(VkDevice device, VkDescriptorPool pool, VkDescriptorSetLayout layout);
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
  VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkCullModeFlags cullMode = VK_CULL_MODE_NONE;
  bool depthWrite = true;
  bool dynamicLineWidth = false;  // line lists: vkCmdSetLineWidth sets each draw's width
  VkCompareOp depthCompare = VK_COMPARE_OP_LESS;
  const VkSpecializationInfo* vertexSpecialization = nullptr;
  const VkSpecializationInfo* fragmentSpecialization = nullptr;
  VkPipelineCache cache = VK_NULL_HANDLE;
};
// Triangle lists, dynamic viewport/scissor, depth test (LESS with writes unless told), dynamic
// rendering. colorFormat UNDEFINED: depth only (no colour attachment); an empty `fragment` too
// gives a vertex-only pipeline (shadow maps).
VkPipeline createGraphicsPipeline(VkDevice device, const GraphicsPipelineDesc& desc);

// Writes a descriptor set's bindings 0, 1, 2, ... in the order they are added (whole buffers);
// sampledAt writes a given binding, and the next one added follows it.
struct DescriptorWriter {
  VkDescriptorSet set;
  std::vector<VkDescriptorBufferInfo> buffers;
  std::vector<VkDescriptorImageInfo> images;
  std::vector<VkBufferView> texels;
  struct Entry {
    std::uint32_t binding;
    VkDescriptorType type;
    std::size_t index;  // in buffers or images
  };
  std::vector<Entry> bindings;

  DescriptorWriter& ubo(const Buffer& b) { return buffer(b, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER); }
  DescriptorWriter& ssbo(const Buffer& b) { return buffer(b, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER); }
  DescriptorWriter& buffer(const Buffer& b, VkDescriptorType type);
  DescriptorWriter& ssboAt(std::uint32_t binding, const Buffer& b);  // the next ones follow it
  DescriptorWriter& sampled(VkSampler sampler, VkImageView view);  // shader-read-only layout
  DescriptorWriter& sampledAt(std::uint32_t binding, VkSampler sampler, VkImageView view,
                              VkImageLayout layout);
  // A uniform texel buffer (a formatted view of a buffer) at `binding`.
  DescriptorWriter& texelsAt(std::uint32_t binding, VkBufferView view);
  void write(VkDevice device) const;
};

// A descriptor set layout, pipeline layout and pipeline destroyed together.
struct PipelineSet {
  VkDevice device = VK_NULL_HANDLE;
  VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
  std::vector<Binding> bindings;  // what setLayout holds: descriptor pools are sized from them
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkPipeline pipeline = VK_NULL_HANDLE;
  void destroy();
};

}  // namespace vantage::gpu
