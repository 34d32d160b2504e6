// Small helpers that turn embedded SPIR-V into pipelines over a reflected layout
// (gpu/descriptors.h).
#pragma once

#include <cstdint>
#include <span>

#include <vulkan/vulkan.h>

#include "gpu/descriptors.h"
#include "gpu/handle.h"

namespace vantage::gpu {

VkShaderModule createShaderModule(VkDevice device, std::span<const std::uint32_t> spirv);
UniquePipeline createComputePipeline(VkDevice device, const PipelineLayout& layout,
                                     std::span<const std::uint32_t> spirv,
                                     VkPipelineCache cache = VK_NULL_HANDLE);

struct GraphicsPipelineDesc {
  std::span<const std::uint32_t> vertex;
  std::span<const std::uint32_t> fragment;
  const PipelineLayout* layout = nullptr;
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
UniquePipeline createGraphicsPipeline(VkDevice device, const GraphicsPipelineDesc& desc);

}  // namespace vantage::gpu
