#include "render/ceilings.h"

#include <algorithm>
#include <chrono>

#include "gpu/pipeline.h"
#include "gpu/resources.h"
#include "vantage_sets/copy.h"
#include "vantage_shaders.h"

namespace vantage::render {

double measureCopyBandwidthGBps(gpu::Context& ctx, std::uint64_t bytes, int repeats) {
  const VkDevice dev = ctx.device();
  // Within one storage binding and one dimension of work groups (256 x 16 bytes each).
  const std::uint64_t limit = std::min<std::uint64_t>(ctx.limits().maxStorageBufferRange,
                                                      std::uint64_t{65535} * 256 * 16);
  bytes = std::max<std::uint64_t>(std::min(bytes, limit) / 16 * 16, 16);
  gpu::Buffer src(ctx, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                  gpu::MemoryDomain::kDevice);
  gpu::Buffer dst(ctx, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, gpu::MemoryDomain::kDevice);
  namespace set = shaders::copy;
  const gpu::PipelineLayout layout(dev, set::kLayout, sizeof(std::uint32_t));
  const gpu::UniquePipeline pipeline = gpu::createComputePipeline(dev, layout, shaders::copy_comp, ctx.pipelineCache());
  const std::pair<const gpu::SetLayoutDesc*, std::uint32_t> sets[] = {{&set::kLayout, 1}};
  const gpu::DescriptorPool pool(dev, sets);
  const VkDescriptorSet descriptors = pool.allocate(layout);
  gpu::DescriptorWriter(descriptors, set::kLayout).storage(set::Src, src).storage(set::Dst, dst).write(dev);
  ctx.submitAndWait([&](VkCommandBuffer cb) {
    vkCmdFillBuffer(cb, src.handle(), 0, VK_WHOLE_SIZE, 0x5A5A5A5Au);
    // The fill lands before the copies read it (and before later submissions).
    gpu::memoryBarrier(cb, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                       VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
  });
  // Wall-clock timing of whole submissions, minus an empty submission's cost: timestamps are not
  // trustworthy on every driver (lavapipe's do not bracket compute work).
  auto timeSubmit = [&](bool copy) {
    const auto start = std::chrono::steady_clock::now();
    ctx.submitAndWait([&](VkCommandBuffer cb) {
      if (!copy) return;
      const std::uint32_t count = std::uint32_t(bytes / 16);
      vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.get());
      vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, layout.get(), 0, 1, &descriptors, 0, nullptr);
      vkCmdPushConstants(cb, layout.get(), layout.pushStages(), 0, sizeof count, &count);
      vkCmdDispatch(cb, (count + 255) / 256, 1, 1);
      // This copy finishes before the next one overwrites dst (WAW across submissions).
      gpu::memoryBarrier(cb, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                         VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    });
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  double empty = 1e9, best = 1e9;
  for (int r = 0; r < repeats; ++r) {
    empty = std::min(empty, timeSubmit(false));
    best = std::min(best, timeSubmit(true));
  }
  const double seconds = std::max(best - empty, 1e-9);
  return 2.0 * double(bytes) / seconds * 1e-9;
}

}  // namespace vantage::render
