#include "gpu/descriptors.h"

#include <cstdio>
#include <cstdlib>
#include <map>

#include "gpu/check.h"

namespace vantage::gpu {

namespace {

// A set written in disagreement with its shaders is a programming error: stop at once, naming it.
[[noreturn]] void refuse(const SetLayoutDesc& layout, std::uint32_t binding, const char* problem) {
  std::fprintf(stderr, "descriptor set '%s', binding %u: %s\n", layout.name, binding, problem);
  std::abort();
}

}  // namespace

PipelineLayout::PipelineLayout(VkDevice device, const SetLayoutDesc& desc, std::uint32_t pushBytes)
    : desc_(desc) {
  if ((pushBytes != 0) != (desc.pushStages != 0))
    refuse(desc, 0, pushBytes ? "push constants given, but no shader of the set reads them"
                              : "its shaders read push constants, but none are given");
  std::vector<VkDescriptorSetLayoutBinding> vk;
  for (const Binding& b : desc.bindings) vk.push_back({b.binding, b.type, 1, b.stages, nullptr});
  VkDescriptorSetLayoutCreateInfo sci{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  sci.bindingCount = static_cast<std::uint32_t>(vk.size());
  sci.pBindings = vk.data();
  VkDescriptorSetLayout setLayout;
  VK_CHECK(vkCreateDescriptorSetLayout(device, &sci, nullptr, &setLayout));
  setLayout_ = UniqueSetLayout(device, setLayout);
  const VkPushConstantRange range{desc.pushStages, 0, pushBytes};
  VkPipelineLayoutCreateInfo ci{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  ci.setLayoutCount = 1;
  ci.pSetLayouts = &setLayout;
  ci.pushConstantRangeCount = pushBytes ? 1 : 0;
  ci.pPushConstantRanges = &range;
  VkPipelineLayout layout;
  VK_CHECK(vkCreatePipelineLayout(device, &ci, nullptr, &layout));
  layout_ = UniquePipelineLayout(device, layout);
}

DescriptorPool::DescriptorPool(VkDevice device,
                               std::span<const std::pair<const SetLayoutDesc*, std::uint32_t>> sets)
    : device_(device) {
  std::map<VkDescriptorType, std::uint32_t> counts;
  std::uint32_t total = 0;
  for (const auto& [layout, n] : sets) {
    total += n;
    if (n != 0)  // a pool size may not be zero
      for (const Binding& b : layout->bindings) counts[b.type] += n;
  }
  std::vector<VkDescriptorPoolSize> sizes;
  for (const auto& [type, count] : counts) sizes.push_back({type, count});
  VkDescriptorPoolCreateInfo ci{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  ci.maxSets = std::max(total, 1u);
  ci.poolSizeCount = static_cast<std::uint32_t>(sizes.size());
  ci.pPoolSizes = sizes.data();
  VkDescriptorPool pool;
  VK_CHECK(vkCreateDescriptorPool(device, &ci, nullptr, &pool));
  pool_ = UniqueDescriptorPool(device, pool);
}

VkDescriptorSet DescriptorPool::allocate(const PipelineLayout& layout) const {
  const VkDescriptorSetLayout setLayout = layout.setLayout();
  VkDescriptorSetAllocateInfo ai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  ai.descriptorPool = pool_.get();
  ai.descriptorSetCount = 1;
  ai.pSetLayouts = &setLayout;
  VkDescriptorSet set;
  VK_CHECK(vkAllocateDescriptorSets(device_, &ai, &set));
  return set;
}

DescriptorWriter& DescriptorWriter::add(std::uint32_t binding, VkDescriptorType type, std::size_t index) {
  bool held = false;
  for (const Binding& b : layout_.bindings) held = held || (b.binding == binding && b.type == type);
  if (!held) refuse(layout_, binding, "the set's shaders hold no binding of this type here");
  for (const Entry& e : entries_)
    if (e.binding == binding) refuse(layout_, binding, "written twice");
  entries_.push_back({binding, type, index});
  return *this;
}

DescriptorWriter& DescriptorWriter::uniform(UniformSlot slot, const Buffer& b) {
  buffers_.push_back({b.handle(), 0, VK_WHOLE_SIZE});
  return add(slot.binding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, buffers_.size() - 1);
}

DescriptorWriter& DescriptorWriter::storage(StorageSlot slot, const Buffer& b) {
  buffers_.push_back({b.handle(), 0, VK_WHOLE_SIZE});
  return add(slot.binding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, buffers_.size() - 1);
}

DescriptorWriter& DescriptorWriter::texels(TexelSlot slot, VkBufferView view) {
  texels_.push_back(view);
  return add(slot.binding, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, texels_.size() - 1);
}

DescriptorWriter& DescriptorWriter::sampled(SamplerSlot slot, VkSampler sampler, VkImageView view,
                                            VkImageLayout layout) {
  images_.push_back({sampler, view, layout});
  return add(slot.binding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, images_.size() - 1);
}

void DescriptorWriter::write(VkDevice device) const {
  // lavapipe reads every descriptor of a bound set: none may stay unwritten.
  for (const Binding& b : layout_.bindings) {
    bool written = false;
    for (const Entry& e : entries_) written = written || e.binding == b.binding;
    if (!written) refuse(layout_, b.binding, "not written");
  }
  std::vector<VkWriteDescriptorSet> writes(entries_.size());
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    const auto [binding, type, index] = entries_[i];
    writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    writes[i].dstSet = set_;
    writes[i].dstBinding = binding;
    writes[i].descriptorCount = 1;
    writes[i].descriptorType = type;
    if (type == VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER) writes[i].pImageInfo = &images_[index];
    else if (type == VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER) writes[i].pTexelBufferView = &texels_[index];
    else writes[i].pBufferInfo = &buffers_[index];
  }
  vkUpdateDescriptorSets(device, std::uint32_t(writes.size()), writes.data(), 0, nullptr);
}

}  // namespace vantage::gpu
