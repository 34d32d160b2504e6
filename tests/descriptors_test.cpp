// Descriptor sets written through their reflected slots (gpu/descriptors.h): a write that
// disagrees with the shaders stops the program, naming the set and the binding. No device: the
// checks come before any Vulkan call.
#include <gtest/gtest.h>

#include "gpu/descriptors.h"
#include "vantage_sets/copy.h"

namespace vantage {
namespace {

namespace copy = shaders::copy;

TEST(ReflectedSet, HoldsWhatItsShadersDeclare) {
  ASSERT_EQ(std::size(copy::kBindings), 2u);
  EXPECT_EQ(copy::Src.binding, 0u);
  EXPECT_EQ(copy::Dst.binding, 1u);
  EXPECT_EQ(copy::kBindings[1].type, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER);
  EXPECT_EQ(copy::kBindings[1].stages, VkShaderStageFlags{VK_SHADER_STAGE_COMPUTE_BIT});
  EXPECT_EQ(copy::kLayout.pushStages, VkShaderStageFlags{VK_SHADER_STAGE_COMPUTE_BIT});  // copy.comp's count
}

TEST(ReflectedSetDeathTest, AWriteThatDisagreesWithTheShadersStops) {
  const gpu::Buffer none;
  auto writer = [] { return gpu::DescriptorWriter(VK_NULL_HANDLE, copy::kLayout); };
  EXPECT_DEATH(writer().storage(gpu::StorageSlot{7}, none),
               "descriptor set 'copy', binding 7: the set's shaders hold no binding of this type here");
  EXPECT_DEATH(writer().uniform(gpu::UniformSlot{copy::Src.binding}, none),
               "descriptor set 'copy', binding 0: the set's shaders hold no binding of this type here");
  EXPECT_DEATH(writer().storage(copy::Src, none).storage(copy::Src, none), "binding 0: written twice");
  EXPECT_DEATH(writer().storage(copy::Src, none).write(VK_NULL_HANDLE), "descriptor set 'copy', binding 1: not written");
}

}  // namespace
}  // namespace vantage
