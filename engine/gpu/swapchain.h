// A window surface and its swapchain. Out-of-date and suboptimal results, and a window whose
// size changed, lead to recreate() with the new framebuffer size; a minimised (0x0) window
// pauses presentation instead of creating an invalid swapchain.
#pragma once

#include <cstdint>
#include <vector>

#include <vulkan/vulkan.h>

#include "core/result.h"
#include "gpu/context.h"

struct GLFWwindow;

namespace vantage::gpu {

class Swapchain {
 public:
  static Result<std::unique_ptr<Swapchain>> create(Context& ctx, GLFWwindow* window);
  ~Swapchain();
  Swapchain(const Swapchain&) = delete;
  Swapchain& operator=(const Swapchain&) = delete;

  VkFormat format() const { return format_; }
  VkExtent2D extent() const { return extent_; }
  VkImage image(std::uint32_t i) const { return images_[i]; }
  VkImageView view(std::uint32_t i) const { return views_[i]; }
  std::uint32_t imageCount() const { return static_cast<std::uint32_t>(images_.size()); }
  // Signalled by the frame that renders image i and waited on by its present: one per image, so
  // a semaphore is never re-signalled while an earlier present of another frame still waits.
  VkSemaphore renderFinished(std::uint32_t i) const { return renderFinished_[i]; }
  std::uint32_t recreateCount() const { return recreateCount_; }
  // Whether images can be copied out (screenshots): TRANSFER_SRC is supported by the surface.
  bool readable() const { return (usage_ & VK_IMAGE_USAGE_TRANSFER_SRC_BIT) != 0; }

  // Acquires the next image, signalling `acquired`. Returns false when the swapchain had to be
  // recreated (or the window is minimised): skip this frame; `acquired` was not signalled.
  bool acquire(VkSemaphore acquired, std::uint32_t* imageIndex);
  // Presents after `renderFinished`. Recreates the swapchain when it became out of date,
  // suboptimal, or the window's framebuffer size changed.
  void present(std::uint32_t imageIndex, VkSemaphore renderFinished);

 private:
  Swapchain(Context& ctx, GLFWwindow* window) : ctx_(ctx), window_(window) {}
  bool build();  // false while the framebuffer is 0x0
  void destroyViews();
  bool recreate();

  Context& ctx_;
  GLFWwindow* window_;
  VkSurfaceKHR surface_ = VK_NULL_HANDLE;
  VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  VkColorSpaceKHR colorSpace_ = VK_COLOR_SPACE_SRGB_NONLINEAR_KHR;
  VkExtent2D extent_{};
  std::vector<VkImage> images_;
  std::vector<VkImageView> views_;
  std::vector<VkSemaphore> renderFinished_;
  VkImageUsageFlags usage_ = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
  VkCompositeAlphaFlagBitsKHR compositeAlpha_ = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
  int builtWidth_ = 0, builtHeight_ = 0;  // framebuffer size the swapchain was built for
  std::uint32_t recreateCount_ = 0;
};

}  // namespace vantage::gpu
