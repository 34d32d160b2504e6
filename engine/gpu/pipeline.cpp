#include "gpu/pipeline.h"

#include <vector>

#include "gpu/check.h"

namespace vantage::gpu {

VkShaderModule createShaderModule(VkDevice device, std::span<const std::uint32_t> spirv) {
  VkShaderModuleCreateInfo ci{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  ci.codeSize = spirv.size_bytes();
  ci.pCode = spirv.data();
  VkShaderModule module;
  VK_CHECK(vkCreateShaderModule(device, &ci, nullptr, &module));
  return module;
}

VkDescriptorSetLayout createSetLayout(VkDevice device, std::span<const Binding> bindings) {
  std::vector<VkDescriptorSetLayoutBinding> vk;
  for (const Binding& b : bindings)
    vk.push_back({b.binding, b.type, b.count, b.stages, nullptr});
  VkDescriptorSetLayoutCreateInfo ci{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  ci.bindingCount = static_cast<std::uint32_t>(vk.size());
  ci.pBindings = vk.data();
  VkDescriptorSetLayout layout;
  VK_CHECK(vkCreateDescriptorSetLayout(device, &ci, nullptr, &layout));
  return layout;
}

VkDescriptorSet allocateSet(VkDevice device, VkDescriptorPool pool, VkDescriptorSetLayout layout) {
  VkDescriptorSetAllocateInfo ai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  ai.descriptorPool = pool;
  ai.descriptorSetCount = 1;
  ai.pSetLayouts = &layout;
  VkDescriptorSet set;
  VK_CHECK(vkAllocateDescriptorSets(device, &ai, &set));
  return set;
}

VkPipelineLayout createPipelineLayout(VkDevice device, VkDescriptorSetLayout set,
                                      std::uint32_t pushBytes, VkShaderStageFlags pushStages) {
  const VkPushConstantRange range{pushStages, 0, pushBytes};
  VkPipelineLayoutCreateInfo ci{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  ci.setLayoutCount = 1;
  ci.pSetLayouts = &set;
  ci.pushConstantRangeCount = pushBytes ? 1 : 0;
  ci.pPushConstantRanges = &range;
  VkPipelineLayout layout;
  VK_CHECK(vkCreatePipelineLayout(device, &ci, nullptr, &layout));
  return layout;
}

VkPipeline createComputePipeline(VkDevice device, VkPipelineLayout layout,
                                 std::span<const std::uint32_t> spirv, VkPipelineCache cache) {
  VkShaderModule module = createShaderModule(device, spirv);
  VkComputePipelineCreateInfo ci{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  ci.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  ci.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  ci.stage.module = module;
  ci.stage.pName = "main";
  ci.layout = layout;
  VkPipeline pipeline;
  VK_CHECK(vkCreateComputePipelines(device, cache, 1, &ci, nullptr, &pipeline));
  vkDestroyShaderModule(device, module, nullptr);
  return pipeline;
}

VkPipeline createGraphicsPipeline(VkDevice device, const GraphicsPipelineDesc& desc) {
  VkShaderModule vs = createShaderModule(device, desc.vertex);
  VkShaderModule fs = desc.fragment.empty() ? VK_NULL_HANDLE : createShaderModule(device, desc.fragment);
  VkPipelineShaderStageCreateInfo stages[2] = {
      {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO},
      {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO}};
  stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
  stages[0].module = vs;
  stages[0].pName = "main";
  stages[0].pSpecializationInfo = desc.vertexSpecialization;
  stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
  stages[1].module = fs;
  stages[1].pName = "main";
  stages[1].pSpecializationInfo = desc.fragmentSpecialization;

  VkPipelineVertexInputStateCreateInfo vertexInput{
      VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  VkPipelineInputAssemblyStateCreateInfo assembly{
      VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  assembly.topology = desc.topology;
  VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  viewport.viewportCount = 1;
  viewport.scissorCount = 1;
  VkPipelineRasterizationStateCreateInfo raster{
      VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  raster.polygonMode = VK_POLYGON_MODE_FILL;
  raster.cullMode = desc.cullMode;
  raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  raster.lineWidth = 1.0f;
  VkPipelineMultisampleStateCreateInfo multisample{
      VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
  VkPipelineDepthStencilStateCreateInfo depth{
      VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  depth.depthTestEnable = VK_TRUE;
  depth.depthWriteEnable = desc.depthWrite ? VK_TRUE : VK_FALSE;
  depth.depthCompareOp = desc.depthCompare;
  VkPipelineColorBlendAttachmentState blendAttachment{};
  blendAttachment.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                                   VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
  VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  const bool color = desc.colorFormat != VK_FORMAT_UNDEFINED;
  blend.attachmentCount = color ? 1 : 0;
  blend.pAttachments = &blendAttachment;
  const VkDynamicState dynamicStates[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR,
                                          VK_DYNAMIC_STATE_LINE_WIDTH};
  VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
  dynamic.dynamicStateCount = desc.dynamicLineWidth ? 3 : 2;
  dynamic.pDynamicStates = dynamicStates;

  VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
  rendering.colorAttachmentCount = color ? 1 : 0;
  rendering.pColorAttachmentFormats = &desc.colorFormat;
  rendering.depthAttachmentFormat = desc.depthFormat;

  VkGraphicsPipelineCreateInfo ci{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO, &rendering};
  ci.stageCount = fs ? 2 : 1;
  ci.pStages = stages;
  ci.pVertexInputState = &vertexInput;
  ci.pInputAssemblyState = &assembly;
  ci.pViewportState = &viewport;
  ci.pRasterizationState = &raster;
  ci.pMultisampleState = &multisample;
  ci.pDepthStencilState = &depth;
  ci.pColorBlendState = &blend;
  ci.pDynamicState = &dynamic;
  ci.layout = desc.layout;
  VkPipeline pipeline;
  VK_CHECK(vkCreateGraphicsPipelines(device, desc.cache, 1, &ci, nullptr, &pipeline));
  vkDestroyShaderModule(device, vs, nullptr);
  if (fs) vkDestroyShaderModule(device, fs, nullptr);
  return pipeline;
}

DescriptorWriter& DescriptorWriter::buffer(const Buffer& b, VkDescriptorType type) {
  buffers.push_back({b.handle(), 0, VK_WHOLE_SIZE});
  bindings.push_back({bindings.empty() ? 0 : bindings.back().binding + 1, type, buffers.size() - 1});
  return *this;
}

DescriptorWriter& DescriptorWriter::ssboAt(std::uint32_t binding, const Buffer& b) {
  buffers.push_back({b.handle(), 0, VK_WHOLE_SIZE});
  bindings.push_back({binding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, buffers.size() - 1});
  return *this;
}

DescriptorWriter& DescriptorWriter::sampled(VkSampler sampler, VkImageView view) {
  return sampledAt(bindings.empty() ? 0 : bindings.back().binding + 1, sampler, view,
                   VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
}

DescriptorWriter& DescriptorWriter::sampledAt(std::uint32_t binding, VkSampler sampler,
                                              VkImageView view, VkImageLayout layout) {
  images.push_back({sampler, view, layout});
  bindings.push_back({binding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, images.size() - 1});
  return *this;
}

DescriptorWriter& DescriptorWriter::texelsAt(std::uint32_t binding, VkBufferView view) {
  texels.push_back(view);
  bindings.push_back({binding, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, texels.size() - 1});
  return *this;
}

void DescriptorWriter::write(VkDevice device) const {
  std::vector<VkWriteDescriptorSet> writes(bindings.size());
  for (std::uint32_t i = 0; i < bindings.size(); ++i) {
    const auto [binding, type, index] = bindings[i];
    writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    writes[i].dstSet = set;
    writes[i].dstBinding = binding;
    writes[i].descriptorCount = 1;
    writes[i].descriptorType = type;
    if (type == VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER) writes[i].pImageInfo = &images[index];
    else if (type == VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER) writes[i].pTexelBufferView = &texels[index];
    else writes[i].pBufferInfo = &buffers[index];
  }
  vkUpdateDescriptorSets(device, std::uint32_t(writes.size()), writes.data(), 0, nullptr);
}

void PipelineSet::destroy() {
  if (!device) return;
  vkDestroyPipeline(device, pipeline, nullptr);
  vkDestroyPipelineLayout(device, layout, nullptr);
  vkDestroyDescriptorSetLayout(device, setLayout, nullptr);
  device = VK_NULL_HANDLE;
}

}  // namespace vantage::gpu
