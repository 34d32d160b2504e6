// Must compile: the companion of wrong_slot_type.cpp, with the slot of the right type.
#include "gpu/descriptors.h"

void writeTexelsIntoATexelSlot(vantage::gpu::DescriptorWriter& w, VkBufferView view) {
  constexpr vantage::gpu::TexelSlot kInstances{1};
  w.texels(kInstances, view);
}
