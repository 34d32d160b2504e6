#include "gpu/resources.h"

#include <cstring>
#include <utility>

#include "gpu/check.h"

namespace vantage::gpu {
namespace {

VkDeviceMemory allocate(Context& ctx, const VkMemoryRequirements& req, MemoryDomain domain,
                        bool* coherent) {
  std::uint32_t type = Context::kNoMemoryType;
  *coherent = true;
  switch (domain) {
    case MemoryDomain::kDevice:
      type = ctx.findMemoryType(req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
      if (type == Context::kNoMemoryType) type = ctx.findMemoryType(req.memoryTypeBits, 0);
      break;
    case MemoryDomain::kUpload:
      type = ctx.findMemoryType(req.memoryTypeBits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT |
                                                        VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
      break;
    case MemoryDomain::kDeviceMapped: {  // the main heap's mapped type where the buffer may use it
      const std::uint32_t mapped = ctx.mappedMainMemoryType();
      type = mapped != Context::kNoMemoryType && (req.memoryTypeBits & (1u << mapped))
                 ? mapped
                 : ctx.findMemoryType(req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT |
                                                              VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT |
                                                              VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
      break;
    }
    case MemoryDomain::kReadback:
      type = ctx.findMemoryType(req.memoryTypeBits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT |
                                                        VK_MEMORY_PROPERTY_HOST_CACHED_BIT |
                                                        VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
      if (type == Context::kNoMemoryType) {
        type = ctx.findMemoryType(req.memoryTypeBits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT |
                                                          VK_MEMORY_PROPERTY_HOST_CACHED_BIT);
        *coherent = false;
      }
      if (type == Context::kNoMemoryType) {
        type = ctx.findMemoryType(req.memoryTypeBits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT |
                                                          VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
        *coherent = true;
      }
      break;
  }
  if (type == Context::kNoMemoryType) VK_CHECK(VK_ERROR_OUT_OF_DEVICE_MEMORY);
  VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  ai.allocationSize = req.size;
  ai.memoryTypeIndex = type;
  VkDeviceMemory memory;
  VkResult r = ctx.injectedFault(FaultPoint::kAllocateMemory);
  if (r == VK_SUCCESS) r = vkAllocateMemory(ctx.device(), &ai, nullptr, &memory);
  VK_CHECK_RESULT(r, "vkAllocateMemory");
  return memory;
}

}  // namespace

Buffer::Buffer(Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, MemoryDomain domain)
    : device_(ctx.device()), size_(size) {
  VkBufferCreateInfo bci{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  bci.size = size > 0 ? size : 16;  // zero-sized buffers are invalid; keep a valid handle
  bci.usage = usage;
  bci.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  VkResult r = ctx.injectedFault(FaultPoint::kCreateBuffer);
  if (r == VK_SUCCESS) r = vkCreateBuffer(device_, &bci, nullptr, &buffer_);
  VK_CHECK_RESULT(r, "vkCreateBuffer");
  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(device_, buffer_, &req);
  memory_ = allocate(ctx, req, domain, &coherent_);
  VK_CHECK(vkBindBufferMemory(device_, buffer_, memory_, 0));
  if (domain != MemoryDomain::kDevice)
    VK_CHECK(vkMapMemory(device_, memory_, 0, VK_WHOLE_SIZE, 0, &mapped_));
}

Buffer::~Buffer() { release(); }

Buffer::Buffer(Buffer&& o) noexcept
    : device_(o.device_), buffer_(std::exchange(o.buffer_, VK_NULL_HANDLE)),
      memory_(std::exchange(o.memory_, VK_NULL_HANDLE)), size_(o.size_),
      mapped_(std::exchange(o.mapped_, nullptr)), coherent_(o.coherent_) {}

Buffer& Buffer::operator=(Buffer&& o) noexcept {
  if (this != &o) {
    release();
    device_ = o.device_;
    buffer_ = std::exchange(o.buffer_, VK_NULL_HANDLE);
    memory_ = std::exchange(o.memory_, VK_NULL_HANDLE);
    size_ = o.size_;
    mapped_ = std::exchange(o.mapped_, nullptr);
    coherent_ = o.coherent_;
  }
  return *this;
}

void Buffer::release() {
  if (buffer_) vkDestroyBuffer(device_, buffer_, nullptr);
  if (memory_) vkFreeMemory(device_, memory_, nullptr);  // unmaps implicitly
  buffer_ = VK_NULL_HANDLE;
  memory_ = VK_NULL_HANDLE;
  mapped_ = nullptr;
}

void Buffer::invalidate() const {
  if (coherent_ || !mapped_) return;
  VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
  range.memory = memory_;
  range.size = VK_WHOLE_SIZE;
  VK_CHECK(vkInvalidateMappedMemoryRanges(device_, 1, &range));
}

Image::Image(Context& ctx, VkExtent2D extent, VkFormat format, VkImageUsageFlags usage,
             VkImageAspectFlags aspect)
    : device_(ctx.device()), format_(format), extent_(extent), aspect_(aspect) {
  VkImageCreateInfo ici{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  ici.imageType = VK_IMAGE_TYPE_2D;
  ici.format = format;
  ici.extent = {extent.width, extent.height, 1};
  ici.mipLevels = 1;
  ici.arrayLayers = 1;
  ici.samples = VK_SAMPLE_COUNT_1_BIT;
  ici.tiling = VK_IMAGE_TILING_OPTIMAL;
  ici.usage = usage;
  ici.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  VK_CHECK(vkCreateImage(device_, &ici, nullptr, &image_));
  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(device_, image_, &req);
  bool coherent;
  memory_ = allocate(ctx, req, MemoryDomain::kDevice, &coherent);
  VK_CHECK(vkBindImageMemory(device_, image_, memory_, 0));
  VkImageViewCreateInfo vci{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  vci.image = image_;
  vci.viewType = VK_IMAGE_VIEW_TYPE_2D;
  vci.format = format;
  vci.subresourceRange = {aspect, 0, 1, 0, 1};
  VK_CHECK(vkCreateImageView(device_, &vci, nullptr, &view_));
}

Image::~Image() { release(); }

Image::Image(Image&& o) noexcept
    : device_(o.device_), image_(std::exchange(o.image_, VK_NULL_HANDLE)),
      memory_(std::exchange(o.memory_, VK_NULL_HANDLE)),
      view_(std::exchange(o.view_, VK_NULL_HANDLE)), format_(o.format_), extent_(o.extent_),
      aspect_(o.aspect_) {}

Image& Image::operator=(Image&& o) noexcept {
  if (this != &o) {
    release();
    device_ = o.device_;
    image_ = std::exchange(o.image_, VK_NULL_HANDLE);
    memory_ = std::exchange(o.memory_, VK_NULL_HANDLE);
    view_ = std::exchange(o.view_, VK_NULL_HANDLE);
    format_ = o.format_;
    extent_ = o.extent_;
    aspect_ = o.aspect_;
  }
  return *this;
}

void Image::release() {
  if (view_) vkDestroyImageView(device_, view_, nullptr);
  if (image_) vkDestroyImage(device_, image_, nullptr);
  if (memory_) vkFreeMemory(device_, memory_, nullptr);
  view_ = VK_NULL_HANDLE;
  image_ = VK_NULL_HANDLE;
  memory_ = VK_NULL_HANDLE;
}

UniqueBufferView createTexelView(VkDevice device, const Buffer& buffer, VkFormat format) {
  VkBufferViewCreateInfo ci{VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO};
  ci.buffer = buffer.handle();
  ci.format = format;
  ci.range = VK_WHOLE_SIZE;
  VkBufferView view;
  VK_CHECK(vkCreateBufferView(device, &ci, nullptr, &view));
  return UniqueBufferView(device, view);
}

Buffer uploadBuffer(Context& ctx, std::span<const std::byte> bytes, VkBufferUsageFlags usage) {
  if (ctx.unifiedMemory() && !bytes.empty()) {
    // Written in place: no staging copy, no submission (on lavapipe the copies and their first
    // touch of fresh pages cost ~0.1 s of a 100,000-character start). The host writes reach
    // every command submitted after them (coherent memory: vkQueueSubmit makes them visible).
    Buffer buffer(ctx, bytes.size(), usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryDomain::kDeviceMapped);
    std::memcpy(buffer.mapped(), bytes.data(), bytes.size());
    return buffer;
  }
  Buffer buffer(ctx, bytes.size(), usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryDomain::kDevice);
  if (bytes.empty()) return buffer;
  Buffer staging(ctx, bytes.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryDomain::kUpload);
  std::memcpy(staging.mapped(), bytes.data(), bytes.size());
  ctx.submitAndWait([&](VkCommandBuffer cb) {
    const VkBufferCopy region{0, 0, bytes.size()};
    vkCmdCopyBuffer(cb, staging.handle(), buffer.handle(), 1, &region);
    // A barrier's second scope reaches commands in later submissions too: every later read
    // (vertex pulling, compute, index fetch, indirect) sees the copied bytes.
    memoryBarrier(cb, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_READ_BIT);
  });
  return buffer;
}

Image uploadImageRgba8(Context& ctx, std::uint32_t width, std::uint32_t height,
                       std::span<const std::uint8_t> rgba, VkFormat format) {
  Image image(ctx, {width, height}, format,
              VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
              VK_IMAGE_ASPECT_COLOR_BIT);
  Buffer staging(ctx, rgba.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryDomain::kUpload);
  std::memcpy(staging.mapped(), rgba.data(), rgba.size());
  ctx.submitAndWait([&](VkCommandBuffer cb) {
    // UNDEFINED -> TRANSFER_DST before the copy writes the texels.
    imageBarrier(cb, image.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                 VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, 0,
                 VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {width, height, 1};
    vkCmdCopyBufferToImage(cb, staging.handle(), image.handle(),
                           VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
    // The copy's writes must be visible to fragment-shader sampling in later submissions.
    imageBarrier(cb, image.handle(), VK_IMAGE_ASPECT_COLOR_BIT,
                 VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                 VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                 VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
  });
  return image;
}

void imageBarrier(VkCommandBuffer cb, VkImage image, VkImageAspectFlags aspect,
                  VkImageLayout oldLayout, VkImageLayout newLayout,
                  VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                  VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) {
  VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
  b.srcStageMask = srcStage;
  b.srcAccessMask = srcAccess;
  b.dstStageMask = dstStage;
  b.dstAccessMask = dstAccess;
  b.oldLayout = oldLayout;
  b.newLayout = newLayout;
  b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = image;
  b.subresourceRange = {aspect, 0, 1, 0, 1};
  VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.imageMemoryBarrierCount = 1;
  dep.pImageMemoryBarriers = &b;
  vkCmdPipelineBarrier2(cb, &dep);
}

void memoryBarrier(VkCommandBuffer cb, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                   VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) {
  VkMemoryBarrier2 b{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
  b.srcStageMask = srcStage;
  b.srcAccessMask = srcAccess;
  b.dstStageMask = dstStage;
  b.dstAccessMask = dstAccess;
  VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.memoryBarrierCount = 1;
  dep.pMemoryBarriers = &b;
  vkCmdPipelineBarrier2(cb, &dep);
}

}  // namespace vantage::gpu
