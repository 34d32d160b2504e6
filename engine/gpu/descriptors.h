// Descriptor sets as the shaders declare them. Each set's layout is reflected from the SPIR-V at
// build time (cmake/ReflectShaderSet.cmake generates `vantage_sets/NAME.h`: a typed slot per
// binding, named as the shaders name it, and the set's SetLayoutDesc). The C++ side builds its
// layouts from those descriptions and writes a set only through the slots, so a binding number
// or type that disagrees with the shaders cannot be written: a slot of the wrong type does not
// compile, and DescriptorWriter::write refuses (aborts with the set's name) a slot the layout does
// not hold, a binding written twice, or one left unwritten.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <vulkan/vulkan.h>

#include "gpu/handle.h"
#include "gpu/resources.h"

namespace vantage::gpu {

struct Binding {
  std::uint32_t binding;
  VkDescriptorType type;
  VkShaderStageFlags stages;
};

// One binding of a reflected set, of one descriptor type.
template <VkDescriptorType Type>
struct Slot {
  std::uint32_t binding;
};
using UniformSlot = Slot<VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER>;
using StorageSlot = Slot<VK_DESCRIPTOR_TYPE_STORAGE_BUFFER>;
using TexelSlot = Slot<VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER>;  // a formatted view of a buffer
using SamplerSlot = Slot<VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER>;

// A descriptor set layout as reflected: its bindings, and the stages that read push constants.
struct SetLayoutDesc {
  const char* name;
  std::span<const Binding> bindings;
  VkShaderStageFlags pushStages;
};

// A set layout and a pipeline layout of that one set (pushBytes of push constants for the
// stages the shaders read them in: required exactly when they do).
class PipelineLayout {
 public:
  PipelineLayout() = default;
  PipelineLayout(VkDevice device, const SetLayoutDesc& desc, std::uint32_t pushBytes = 0);
  const SetLayoutDesc& desc() const { return desc_; }
  VkDescriptorSetLayout setLayout() const { return setLayout_.get(); }
  VkPipelineLayout get() const { return layout_.get(); }
  VkShaderStageFlags pushStages() const { return desc_.pushStages; }

 private:
  SetLayoutDesc desc_{};
  UniqueSetLayout setLayout_;
  UniquePipelineLayout layout_;
};

// A descriptor pool holding exactly what the sets it is sized for hold (lavapipe would not say
// if it held less: it does not enforce pool sizes).
class DescriptorPool {
 public:
  DescriptorPool() = default;
  // `sets`: each layout with the number of its sets the pool will hold.
  DescriptorPool(VkDevice device, std::span<const std::pair<const SetLayoutDesc*, std::uint32_t>> sets);
  VkDescriptorSet allocate(const PipelineLayout& layout) const;
  VkDescriptorPool get() const { return pool_.get(); }

 private:
  VkDevice device_ = VK_NULL_HANDLE;
  UniqueDescriptorPool pool_;
};

// Writes every binding of one set, each through its slot (whole buffers).
class DescriptorWriter {
 public:
  DescriptorWriter(VkDescriptorSet set, const SetLayoutDesc& layout) : set_(set), layout_(layout) {}
  DescriptorWriter& uniform(UniformSlot slot, const Buffer& b);
  DescriptorWriter& storage(StorageSlot slot, const Buffer& b);
  DescriptorWriter& texels(TexelSlot slot, VkBufferView view);
  DescriptorWriter& sampled(SamplerSlot slot, VkSampler sampler, VkImageView view,
                            VkImageLayout layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
  void write(VkDevice device) const;

 private:
  struct Entry {
    std::uint32_t binding;
    VkDescriptorType type;
    std::size_t index;  // in buffers_, images_ or texels_
  };
  DescriptorWriter& add(std::uint32_t binding, VkDescriptorType type, std::size_t index);
  VkDescriptorSet set_;
  SetLayoutDesc layout_;
  std::vector<VkDescriptorBufferInfo> buffers_;
  std::vector<VkDescriptorImageInfo> images_;
  std::vector<VkBufferView> texels_;
  std::vector<Entry> entries_;
};

}  // namespace vantage::gpu
