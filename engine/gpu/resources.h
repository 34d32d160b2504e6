// Buffers and images with their memory, chosen by intent rather than by memory-type bits.
// Move-only RAII handles; the Context must outlive them. One allocation per resource for now:
// a crowd has few, large resources.
#pragma once

#include <cstdint>
#include <span>

#include <vulkan/vulkan.h>

#include "gpu/context.h"
#include "gpu/handle.h"

namespace vantage::gpu {

enum class MemoryDomain {
  kDevice,    // GPU-local; filled by transfers or shaders
  kUpload,    // host-visible, coherent, persistently mapped: CPU writes, GPU reads
  kReadback,  // host-visible (cached when possible), persistently mapped: GPU writes, CPU reads
  // Device-local, host-visible, coherent, persistently mapped: static data the CPU writes in
  // place (only where Context::unifiedMemory(): uploadBuffer's choice).
  kDeviceMapped,
};

class Buffer {
 public:
  Buffer() = default;
  Buffer(Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, MemoryDomain domain);
  ~Buffer();
  Buffer(Buffer&& other) noexcept;
  Buffer& operator=(Buffer&& other) noexcept;
  Buffer(const Buffer&) = delete;
  Buffer& operator=(const Buffer&) = delete;

  VkBuffer handle() const { return buffer_; }
  VkDeviceSize size() const { return size_; }
  // Host pointer for kUpload/kReadback buffers, nullptr for kDevice.
  void* mapped() const { return mapped_; }
  // For kReadback on non-coherent memory: makes GPU writes visible to the host.
  void invalidate() const;

  template <class T>
  std::span<T> as() const {
    return {static_cast<T*>(mapped_), static_cast<std::size_t>(size_ / sizeof(T))};
  }

 private:
  void release();
  VkDevice device_ = VK_NULL_HANDLE;
  VkBuffer buffer_ = VK_NULL_HANDLE;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  VkDeviceSize size_ = 0;
  void* mapped_ = nullptr;
  bool coherent_ = true;
};

class Image {
 public:
  Image() = default;
  // A 2D image with one mip level and a view of it.
  Image(Context& ctx, VkExtent2D extent, VkFormat format, VkImageUsageFlags usage,
        VkImageAspectFlags aspect);
  ~Image();
  Image(Image&& other) noexcept;
  Image& operator=(Image&& other) noexcept;
  Image(const Image&) = delete;
  Image& operator=(const Image&) = delete;

  VkImage handle() const { return image_; }
  VkImageView view() const { return view_; }
  VkFormat format() const { return format_; }
  VkExtent2D extent() const { return extent_; }
  VkImageAspectFlags aspect() const { return aspect_; }

 private:
  void release();
  VkDevice device_ = VK_NULL_HANDLE;
  VkImage image_ = VK_NULL_HANDLE;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  VkImageView view_ = VK_NULL_HANDLE;
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  VkExtent2D extent_{};
  VkImageAspectFlags aspect_ = 0;
};

// Creates a device buffer with `usage | TRANSFER_DST` holding `bytes`: kDeviceMapped and written
// in place where the context has unified memory, else kDevice, copied through a staging buffer
// (waits). For load-time data only.
Buffer uploadBuffer(Context& ctx, std::span<const std::byte> bytes, VkBufferUsageFlags usage);

template <class T>
Buffer uploadBuffer(Context& ctx, std::span<const T> data, VkBufferUsageFlags usage) {
  return uploadBuffer(ctx, std::as_bytes(data), usage);
}

// A view of all of `buffer` (created with UNIFORM_TEXEL_BUFFER usage) as texels of `format`, for
// a uniform texel buffer descriptor. On lavapipe a shader
// fetches texels in vector code, where it loads a storage buffer lane by lane, component by
// component: read-only data that every invocation reads is cheaper as texels.
UniqueBufferView createTexelView(VkDevice device, const Buffer& buffer, VkFormat format);

// Creates a sampled RGBA8 image from pixels and leaves it in SHADER_READ_ONLY_OPTIMAL. `format`:
// _SRGB (samples decode to linear) or _UNORM (samples as stored).
Image uploadImageRgba8(Context& ctx, std::uint32_t width, std::uint32_t height,
                       std::span<const std::uint8_t> rgba, VkFormat format = VK_FORMAT_R8G8B8A8_SRGB);

// One image layout transition with explicit stages and accesses (synchronization2).
void imageBarrier(VkCommandBuffer cb, VkImage image, VkImageAspectFlags aspect,
                  VkImageLayout oldLayout, VkImageLayout newLayout,
                  VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                  VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess);

// A global memory dependency (synchronization2), for buffer hazards between passes.
void memoryBarrier(VkCommandBuffer cb, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                   VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess);

}  // namespace vantage::gpu
