#include "gpu/swapchain.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <algorithm>

#include "gpu/check.h"

namespace vantage::gpu {

Result<std::unique_ptr<Swapchain>> Swapchain::create(Context& ctx, GLFWwindow* window) {
  std::unique_ptr<Swapchain> sc(new Swapchain(ctx, window));
  if (glfwCreateWindowSurface(ctx.instance(), window, nullptr, &sc->surface_) != VK_SUCCESS)
    return Error{"cannot create a Vulkan surface for the window"};
  VkBool32 supported = VK_FALSE;
  vkGetPhysicalDeviceSurfaceSupportKHR(ctx.physicalDevice(), ctx.queueFamily(), sc->surface_,
                                       &supported);
  if (!supported) return Error{ctx.info().name + ": its queue cannot present to this window"};

  std::uint32_t count = 0;
  vkGetPhysicalDeviceSurfaceFormatsKHR(ctx.physicalDevice(), sc->surface_, &count, nullptr);
  std::vector<VkSurfaceFormatKHR> formats(count);
  vkGetPhysicalDeviceSurfaceFormatsKHR(ctx.physicalDevice(), sc->surface_, &count, formats.data());
  if (formats.empty()) return Error{"the window surface offers no formats"};
  // Prefer an 8-bit UNORM format shown as sRGB: Vantage's shaders write encoded colour there, as
  // in the offscreen path (render/target.h); an _SRGB format next (the target encodes).
  auto rank = [](const VkSurfaceFormatKHR& f) {
    if (f.colorSpace != VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) return 0;
    if (f.format == VK_FORMAT_B8G8R8A8_UNORM || f.format == VK_FORMAT_R8G8B8A8_UNORM) return 2;
    if (f.format == VK_FORMAT_B8G8R8A8_SRGB || f.format == VK_FORMAT_R8G8B8A8_SRGB) return 1;
    return 0;
  };
  VkSurfaceFormatKHR chosen = formats[0];
  for (const VkSurfaceFormatKHR& f : formats)
    if (rank(f) > rank(chosen)) chosen = f;
  sc->format_ = chosen.format;
  sc->colorSpace_ = chosen.colorSpace;
  VkSurfaceCapabilitiesKHR caps;
  VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(ctx.physicalDevice(), sc->surface_, &caps));
  if (!(caps.supportedUsageFlags & VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT))
    return Error{"the window surface cannot be rendered to"};
  sc->usage_ = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT |
               (caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT);  // screenshots
  for (VkCompositeAlphaFlagBitsKHR a :
       {VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR, VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR,
        VK_COMPOSITE_ALPHA_PRE_MULTIPLIED_BIT_KHR, VK_COMPOSITE_ALPHA_POST_MULTIPLIED_BIT_KHR})
    if (caps.supportedCompositeAlpha & a) {
      sc->compositeAlpha_ = a;
      break;
    }
  sc->build();
  return sc;
}

Swapchain::~Swapchain() {
  VK_CHECK(vkQueueWaitIdle(ctx_.queue()));  // teardown: presents may still wait on semaphores
  destroyViews();
  if (swapchain_) vkDestroySwapchainKHR(ctx_.device(), swapchain_, nullptr);
  if (surface_) vkDestroySurfaceKHR(ctx_.instance(), surface_, nullptr);
}

void Swapchain::destroyViews() {
  for (VkImageView v : views_) vkDestroyImageView(ctx_.device(), v, nullptr);
  for (VkSemaphore sem : renderFinished_) vkDestroySemaphore(ctx_.device(), sem, nullptr);
  views_.clear();
  renderFinished_.clear();
}

bool Swapchain::build() {
  VkSurfaceCapabilitiesKHR caps;
  VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(ctx_.physicalDevice(), surface_, &caps));
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  builtWidth_ = w;
  builtHeight_ = h;
  if (caps.currentExtent.width != 0xFFFFFFFFu) {
    extent_ = caps.currentExtent;
  } else {
    extent_.width = std::clamp<std::uint32_t>(static_cast<std::uint32_t>(w),
                                              caps.minImageExtent.width, caps.maxImageExtent.width);
    extent_.height = std::clamp<std::uint32_t>(
        static_cast<std::uint32_t>(h), caps.minImageExtent.height, caps.maxImageExtent.height);
  }
  if (extent_.width == 0 || extent_.height == 0) return false;

  std::uint32_t imageCount = std::max(caps.minImageCount + 1, 2u);
  if (caps.maxImageCount) imageCount = std::min(imageCount, caps.maxImageCount);
  VkSwapchainCreateInfoKHR ci{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
  ci.surface = surface_;
  ci.minImageCount = imageCount;
  ci.imageFormat = format_;
  ci.imageColorSpace = colorSpace_;
  ci.imageExtent = extent_;
  ci.imageArrayLayers = 1;
  ci.imageUsage = usage_;
  ci.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  ci.preTransform = caps.currentTransform;
  ci.compositeAlpha = compositeAlpha_;
  ci.presentMode = VK_PRESENT_MODE_FIFO_KHR;  // always available
  ci.clipped = VK_TRUE;
  ci.oldSwapchain = swapchain_;
  VkSwapchainKHR created;
  VK_CHECK(vkCreateSwapchainKHR(ctx_.device(), &ci, nullptr, &created));
  destroyViews();
  if (swapchain_) vkDestroySwapchainKHR(ctx_.device(), swapchain_, nullptr);
  swapchain_ = created;

  std::uint32_t count = 0;
  vkGetSwapchainImagesKHR(ctx_.device(), swapchain_, &count, nullptr);
  images_.resize(count);
  vkGetSwapchainImagesKHR(ctx_.device(), swapchain_, &count, images_.data());
  for (VkImage image : images_) {
    VkImageViewCreateInfo vci{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    vci.image = image;
    vci.viewType = VK_IMAGE_VIEW_TYPE_2D;
    vci.format = format_;
    vci.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    VkImageView view;
    VK_CHECK(vkCreateImageView(ctx_.device(), &vci, nullptr, &view));
    views_.push_back(view);
    VkSemaphoreCreateInfo sci{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    VkSemaphore sem;
    VK_CHECK(vkCreateSemaphore(ctx_.device(), &sci, nullptr, &sem));
    renderFinished_.push_back(sem);
  }
  return true;
}

bool Swapchain::recreate() {
  // The old swapchain's images may still be in use by frames in flight: wait for the queue.
  // This happens on resize only, never in the steady frame loop.
  VK_CHECK(vkQueueWaitIdle(ctx_.queue()));
  ++recreateCount_;
  return build();
}

bool Swapchain::acquire(VkSemaphore acquired, std::uint32_t* imageIndex) {
  if (views_.empty() && !recreate()) {  // minimised: wait for the window to come back
    glfwWaitEventsTimeout(0.1);
    return false;
  }
  const VkResult r = vkAcquireNextImageKHR(ctx_.device(), swapchain_, UINT64_MAX, acquired,
                                           VK_NULL_HANDLE, imageIndex);
  if (r == VK_ERROR_OUT_OF_DATE_KHR) {
    recreate();
    return false;
  }
  if (r != VK_SUBOPTIMAL_KHR) VK_CHECK(r);  // suboptimal: present this one, recreate after
  return true;
}

void Swapchain::present(std::uint32_t imageIndex, VkSemaphore renderFinished) {
  VkPresentInfoKHR pi{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
  pi.waitSemaphoreCount = 1;
  pi.pWaitSemaphores = &renderFinished;
  pi.swapchainCount = 1;
  pi.pSwapchains = &swapchain_;
  pi.pImageIndices = &imageIndex;
  const VkResult r = vkQueuePresentKHR(ctx_.queue(), &pi);
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  // Compared with the size the swapchain was built for (its extent may legitimately differ).
  const bool resized = w != builtWidth_ || h != builtHeight_;
  if (r == VK_ERROR_OUT_OF_DATE_KHR || r == VK_SUBOPTIMAL_KHR || resized) {
    recreate();
    return;
  }
  VK_CHECK(r);
}

}  // namespace vantage::gpu
