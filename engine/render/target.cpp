#include "render/target.h"

#include <cstring>

#include <glm/gtc/color_space.hpp>

namespace vantage::render {

bool shadersEncodeSrgb(VkFormat colorFormat) {
  switch (colorFormat) {
    case VK_FORMAT_R8G8B8A8_UNORM:
    case VK_FORMAT_B8G8R8A8_UNORM:
    case VK_FORMAT_A8B8G8R8_UNORM_PACK32:
    case VK_FORMAT_A2B10G10R10_UNORM_PACK32:
    case VK_FORMAT_A2R10G10B10_UNORM_PACK32:
      return true;
    default:
      return false;
  }
}

glm::vec4 targetColor(VkFormat colorFormat, const glm::vec4& linear) {
  if (!shadersEncodeSrgb(colorFormat)) return linear;
  return glm::vec4(glm::convertLinearToSRGB(glm::clamp(glm::vec3(linear), 0.0f, 1.0f)), linear.a);
}

FragmentConstants::FragmentConstants(VkFormat colorFormat, bool withTextures, bool withShadows, bool withRelief)
    : encodeSrgb(shadersEncodeSrgb(colorFormat) ? VK_TRUE : VK_FALSE),
      textured(withTextures ? VK_TRUE : VK_FALSE),
      shadowed(withShadows ? VK_TRUE : VK_FALSE),
      relief(withRelief ? VK_TRUE : VK_FALSE) {}

void beginRendering(VkCommandBuffer cb, VkImage color, VkImageView colorView, VkFormat colorFormat,
                    VkImage depth, VkImageView depthView, VkExtent2D extent,
                    const std::optional<glm::vec4>& clearColor) {
  // Previous users of the colour image (an earlier frame's copy or present) finish before the
  // clear writes it; the layout change from UNDEFINED discards old contents.
  gpu::imageBarrier(cb, color, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                    VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                    VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                    0, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                    VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT);
  // Depth: the previous frame's depth tests finish before this frame's clear.
  gpu::imageBarrier(cb, depth, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                    VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                    VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT |
                        VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                        VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);

  VkRenderingAttachmentInfo colorAttachment{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  colorAttachment.imageView = colorView;
  colorAttachment.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  colorAttachment.loadOp = clearColor ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  colorAttachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  if (clearColor) {
    const glm::vec4 clear = targetColor(colorFormat, *clearColor);
    colorAttachment.clearValue.color = {{clear.r, clear.g, clear.b, clear.a}};
  }
  VkRenderingAttachmentInfo depthAttachment{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  depthAttachment.imageView = depthView;
  depthAttachment.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  depthAttachment.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  depthAttachment.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  depthAttachment.clearValue.depthStencil = {1.0f, 0};
  VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
  ri.renderArea = {{0, 0}, extent};
  ri.layerCount = 1;
  ri.colorAttachmentCount = 1;
  ri.pColorAttachments = &colorAttachment;
  ri.pDepthAttachment = &depthAttachment;
  vkCmdBeginRendering(cb, &ri);

  const VkViewport viewport{0.0f, 0.0f, static_cast<float>(extent.width),
                            static_cast<float>(extent.height), 0.0f, 1.0f};
  const VkRect2D scissor{{0, 0}, extent};
  vkCmdSetViewport(cb, 0, 1, &viewport);
  vkCmdSetScissor(cb, 0, 1, &scissor);
}

OffscreenTarget::OffscreenTarget(gpu::Context& ctx, VkExtent2D extent, VkFormat colorFormat)
    : color_(ctx, extent, colorFormat,
             VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
             VK_IMAGE_ASPECT_COLOR_BIT),
      depth_(ctx, extent, kDepthFormat, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
             VK_IMAGE_ASPECT_DEPTH_BIT),
      readback_(ctx, VkDeviceSize{extent.width} * extent.height * 4,
                VK_BUFFER_USAGE_TRANSFER_DST_BIT, gpu::MemoryDomain::kReadback) {}

void OffscreenTarget::begin(VkCommandBuffer cb, const std::optional<glm::vec4>& clearColor) {
  beginRendering(cb, color_.handle(), color_.view(), color_.format(), depth_.handle(), depth_.view(),
                 extent(), clearColor);
}

void OffscreenTarget::endAndCopy(VkCommandBuffer cb) {
  vkCmdEndRendering(cb);
  // Colour writes complete before the copy reads the image.
  gpu::imageBarrier(cb, color_.handle(), VK_IMAGE_ASPECT_COLOR_BIT,
                    VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                    VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                    VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                    VK_ACCESS_2_TRANSFER_READ_BIT);
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {extent().width, extent().height, 1};
  vkCmdCopyImageToBuffer(cb, color_.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                         readback_.handle(), 1, &region);
  // The copy's writes become visible to the host once the submission's fence is waited on.
  gpu::memoryBarrier(cb, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
}

std::vector<std::uint8_t> OffscreenTarget::pixels() {
  readback_.invalidate();
  std::vector<std::uint8_t> out(readback_.size());
  std::memcpy(out.data(), readback_.mapped(), out.size());
  return out;
}

}  // namespace vantage::render
