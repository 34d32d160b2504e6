// Must not compile: a texel view written through a storage buffer's slot
// (tests/CMakeLists.txt, reflect.wrong_slot_type_does_not_compile).
#include "gpu/descriptors.h"

void writeTexelsIntoAStorageSlot(vantage::gpu::DescriptorWriter& w, VkBufferView view) {
  constexpr vantage::gpu::StorageSlot kCounters{3};
  w.texels(kCounters, view);
}
