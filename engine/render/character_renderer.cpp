#include "render/character_renderer.h"

#include <algorithm>
#include <cstring>

#include "core/log.h"
#include "gpu/check.h"
#include "render/target.h"
#include "vantage_shaders.h"

namespace vantage::render {

using gpu::Buffer;
using gpu::MemoryDomain;

gpu::FrameUniforms makeFrameUniforms(const Camera& camera, float aspect, const Lighting& light) {
  gpu::FrameUniforms f{};
  f.viewProj = camera.projection(aspect) * camera.view();
  f.cameraPosition = glm::vec4(camera.position, 1.0f);
  f.lightDirection = glm::vec4(glm::normalize(light.direction), 0.0f);
  f.lightColor = glm::vec4(light.color, light.intensity);
  f.ambientColor = glm::vec4(light.ambient, 0.0f);
  f.skyColor = glm::vec4(light.sky, 0.0f);
  return f;
}

CharacterRenderer::CharacterRenderer(gpu::Context& ctx, const Character& character,
                                     VkFormat colorFormat, VkFormat depthFormat,
                                     std::uint32_t framesInFlight)
    : ctx_(ctx) {
  uploadStatic(character);
  createPipelines(colorFormat, depthFormat);
  createSlots(framesInFlight);
}

CharacterRenderer::~CharacterRenderer() {
  // The owner retires every frame that used these resources before destroying the renderer.
  vkDestroyDescriptorPool(ctx_.device(), pool_, nullptr);
  vkDestroySampler(ctx_.device(), sampler_, nullptr);
  vkDestroyPipeline(ctx_.device(), untextured_, nullptr);
  skin_.destroy();
  draw_.destroy();
}

void CharacterRenderer::uploadStatic(const Character& c) {
  vertexCount_ = static_cast<std::uint32_t>(c.vertices.size());
  paletteCount_ = static_cast<std::uint32_t>(c.palette.size());
  morphWeightCount_ = c.morphWeightCount;

  std::vector<gpu::SkinVertex> verts(c.vertices.size());
  std::vector<glm::vec2> uvs(c.vertices.size());
  std::vector<gpu::SkinPrimitive> prims(c.primitives.size());
  for (std::uint32_t p = 0; p < c.primitives.size(); ++p) {
    const Primitive& src = c.primitives[p];
    gpu::SkinPrimitive& dst = prims[p];
    dst = {};
    dst.firstVertex = src.firstVertex;
    dst.vertexCount = src.vertexCount;
    dst.firstDelta = src.firstDelta;
    if (src.morphSlot != kNoIndex) {
      dst.targetCount = c.morphSlots[src.morphSlot].targetCount;
      dst.weightOffset = c.morphSlots[src.morphSlot].weightOffset;
    }
    for (std::uint32_t v = src.firstVertex; v < src.firstVertex + src.vertexCount; ++v) {
      const Vertex& in = c.vertices[v];
      verts[v].position = glm::vec4(in.position, 1.0f);
      verts[v].normal = glm::vec4(in.normal, 0.0f);
      verts[v].weights = in.weights;
      verts[v].joints = glm::uvec4(in.joints.x | (std::uint32_t{in.joints.y} << 16),
                                   in.joints.z | (std::uint32_t{in.joints.w} << 16), p, 0u);
      uvs[v] = in.uv;
    }
    if (src.lod == 0) draws_.push_back({src.firstIndex, src.indexCount, src.material, 0});
  }
  std::vector<gpu::MorphDeltaGpu> deltas(c.morphDeltas.size());
  for (std::size_t i = 0; i < deltas.size(); ++i)
    deltas[i] = {glm::vec4(c.morphDeltas[i].position, 0.0f),
                 glm::vec4(c.morphDeltas[i].normal, 0.0f)};

  // Textures: 0 is white (untextured draws bind it); images beyond VANTAGE_MAX_TEXTURES fall back to it.
  const std::uint8_t white[4] = {255, 255, 255, 255};
  textures_.push_back(gpu::uploadImageRgba8(ctx_, 1, 1, white));
  for (const Image& img : c.images) {
    if (textures_.size() >= VANTAGE_MAX_TEXTURES) {
      VANTAGE_WARN("%s: more than %d textures; the rest are drawn untextured",
                   c.sourcePath.c_str(), VANTAGE_MAX_TEXTURES - 1);
      break;
    }
    textures_.push_back(gpu::uploadImageRgba8(ctx_, img.width, img.height, img.rgba8));
  }
  // Per material its base colour, and the texture its draws bind (0: white, untextured).
  std::vector<gpu::MaterialGpu> materials(std::max<std::size_t>(c.materials.size(), 1), {glm::vec4(0.8f)});
  std::vector<std::uint32_t> texture(materials.size(), 0);
  for (std::size_t i = 0; i < c.materials.size(); ++i) {
    const Material& m = c.materials[i];
    materials[i].baseColor = m.baseColorFactor;
    if (m.baseColorImage != kNoIndex && m.baseColorImage + 1 < textures_.size()) texture[i] = m.baseColorImage + 1;
  }
  for (Draw& d : draws_) d.texture = texture[d.material];

  constexpr VkBufferUsageFlags kStorage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  vertices_ = gpu::uploadBuffer<gpu::SkinVertex>(ctx_, verts, kStorage);
  uvs_ = gpu::uploadBuffer<glm::vec2>(ctx_, uvs, kStorage);
  indices_ = gpu::uploadBuffer<std::uint32_t>(ctx_, c.indices, VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
  primitives_ = gpu::uploadBuffer<gpu::SkinPrimitive>(ctx_, prims, kStorage);
  deltas_ = gpu::uploadBuffer<gpu::MorphDeltaGpu>(ctx_, deltas, kStorage);
  materials_ = gpu::uploadBuffer<gpu::MaterialGpu>(ctx_, materials, kStorage);

  VkSamplerCreateInfo sci{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  sci.magFilter = VK_FILTER_LINEAR;
  sci.minFilter = VK_FILTER_LINEAR;
  sci.mipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR;
  sci.addressModeU = sci.addressModeV = sci.addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT;
  sci.maxLod = 0.0f;
  VK_CHECK(vkCreateSampler(ctx_.device(), &sci, nullptr, &sampler_));
}

void CharacterRenderer::createPipelines(VkFormat colorFormat, VkFormat depthFormat) {
  const VkDevice dev = ctx_.device();
  constexpr VkDescriptorType kSsbo = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
  constexpr VkShaderStageFlags kCs = VK_SHADER_STAGE_COMPUTE_BIT;
  skin_.device = dev;
  skin_.setLayout = gpu::createSetLayout(
      dev, {{0, kSsbo, kCs}, {1, kSsbo, kCs}, {2, kSsbo, kCs}, {3, kSsbo, kCs}, {4, kSsbo, kCs},
            {5, kSsbo, kCs}});
  skin_.layout = gpu::createPipelineLayout(dev, skin_.setLayout, sizeof(gpu::SkinPush), kCs);
  skin_.pipeline = gpu::createComputePipeline(dev, skin_.layout, shaders::skin_comp, ctx_.pipelineCache());

  constexpr VkShaderStageFlags kVs = VK_SHADER_STAGE_VERTEX_BIT;
  constexpr VkShaderStageFlags kFs = VK_SHADER_STAGE_FRAGMENT_BIT;
  draw_.device = dev;
  draw_.setLayout = gpu::createSetLayout(
      dev, {{0, kSsbo, kVs},
            {1, kSsbo, kVs},
            {2, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, kVs | kFs},
            {3, kSsbo, kFs},
            {4, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kFs}});
  draw_.layout = gpu::createPipelineLayout(dev, draw_.setLayout, sizeof(gpu::DrawPush), kVs | kFs);
  gpu::GraphicsPipelineDesc desc;
  desc.vertex = shaders::mesh_vert;
  desc.fragment = shaders::mesh_frag;
  desc.layout = draw_.layout;
  desc.colorFormat = colorFormat;
  desc.depthFormat = depthFormat;
  desc.cache = ctx_.pipelineCache();
  const FragmentConstants textured(colorFormat), untextured(colorFormat, false);
  desc.fragmentSpecialization = textured.info();
  draw_.pipeline = gpu::createGraphicsPipeline(dev, desc);
  desc.fragmentSpecialization = untextured.info();
  untextured_ = gpu::createGraphicsPipeline(dev, desc);
}

void CharacterRenderer::createSlots(std::uint32_t framesInFlight) {
  const VkDevice dev = ctx_.device();
  // Per slot: the skin set (6 storage buffers) and a draw set per texture (3 storage buffers, the
  // frame's uniforms, the texture).
  const auto textures = static_cast<std::uint32_t>(textures_.size());
  const VkDescriptorPoolSize sizes[] = {
      {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, (6 + 3 * textures) * framesInFlight},
      {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, textures * framesInFlight},
      {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, textures * framesInFlight}};
  VkDescriptorPoolCreateInfo pci{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pci.maxSets = (1 + textures) * framesInFlight;
  pci.poolSizeCount = 3;
  pci.pPoolSizes = sizes;
  VK_CHECK(vkCreateDescriptorPool(dev, &pci, nullptr, &pool_));

  slots_.resize(framesInFlight);
  for (Slot& s : slots_) {
    s.palette = Buffer(ctx_, std::max<VkDeviceSize>(paletteCount_, 1) * sizeof(glm::mat4),
                       VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryDomain::kUpload);
    s.morphWeights = Buffer(ctx_, std::max<VkDeviceSize>(morphWeightCount_, 1) * sizeof(float),
                            VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryDomain::kUpload);
    std::memset(s.morphWeights.mapped(), 0, s.morphWeights.size());
    s.frame = Buffer(ctx_, sizeof(gpu::FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                     MemoryDomain::kUpload);
    s.skinned = Buffer(ctx_, std::max<VkDeviceSize>(vertexCount_, 1) * sizeof(gpu::SkinnedVertex),
                       VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                       MemoryDomain::kDevice);

    s.skinSet = gpu::allocateSet(dev, pool_, skin_.setLayout);
    for (std::uint32_t t = 0; t < textures; ++t) s.drawSets.push_back(gpu::allocateSet(dev, pool_, draw_.setLayout));

    const VkDescriptorBufferInfo skinBuffers[] = {
        {vertices_.handle(), 0, VK_WHOLE_SIZE},   {s.palette.handle(), 0, VK_WHOLE_SIZE},
        {primitives_.handle(), 0, VK_WHOLE_SIZE}, {deltas_.handle(), 0, VK_WHOLE_SIZE},
        {s.morphWeights.handle(), 0, VK_WHOLE_SIZE}, {s.skinned.handle(), 0, VK_WHOLE_SIZE}};
    const VkDescriptorBufferInfo drawBuffers[] = {{s.skinned.handle(), 0, VK_WHOLE_SIZE},
                                                  {uvs_.handle(), 0, VK_WHOLE_SIZE},
                                                  {s.frame.handle(), 0, VK_WHOLE_SIZE},
                                                  {materials_.handle(), 0, VK_WHOLE_SIZE}};
    std::vector<VkDescriptorImageInfo> images;
    for (const gpu::Image& t : textures_) images.push_back({sampler_, t.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL});

    std::vector<VkWriteDescriptorSet> writes;
    for (std::uint32_t b = 0; b < 6; ++b) {
      VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
      w.dstSet = s.skinSet;
      w.dstBinding = b;
      w.descriptorCount = 1;
      w.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
      w.pBufferInfo = &skinBuffers[b];
      writes.push_back(w);
    }
    for (std::uint32_t t = 0; t < textures; ++t) {
      for (std::uint32_t b = 0; b < 4; ++b) {
        VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        w.dstSet = s.drawSets[t];
        w.dstBinding = b;
        w.descriptorCount = 1;
        w.descriptorType =
            b == 2 ? VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER : VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
        w.pBufferInfo = &drawBuffers[b];
        writes.push_back(w);
      }
      VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
      w.dstSet = s.drawSets[t];
      w.dstBinding = 4;
      w.descriptorCount = 1;
      w.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
      w.pImageInfo = &images[t];
      writes.push_back(w);
    }
    vkUpdateDescriptorSets(dev, static_cast<std::uint32_t>(writes.size()), writes.data(), 0,
                           nullptr);
  }
}

void CharacterRenderer::update(std::uint32_t slot, std::span<const glm::mat4> palette,
                               std::span<const float> morphWeights,
                               const gpu::FrameUniforms& frame) {
  assert(slot < slots_.size());
  assert(palette.size() == paletteCount_ && morphWeights.size() == morphWeightCount_);
  Slot& s = slots_[slot];
  std::memcpy(s.palette.mapped(), palette.data(), palette.size_bytes());
  if (!morphWeights.empty())  // an empty span's data() may be null, which memcpy may not take
    std::memcpy(s.morphWeights.mapped(), morphWeights.data(), morphWeights.size_bytes());
  std::memcpy(s.frame.mapped(), &frame, sizeof(frame));
  // Host-coherent memory: the queue submission that follows makes these writes visible.
}

void CharacterRenderer::recordSkin(VkCommandBuffer cb, std::uint32_t slot) {
  Slot& s = slots_[slot];
  if (vertexCount_ == 0) return;
  // This slot's skinned buffer was last read by the draw of the frame N slots ago; FrameRing
  // waited for that frame's fence, so the write below has no hazard with it.
  vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, skin_.pipeline);
  vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, skin_.layout, 0, 1, &s.skinSet, 0,
                          nullptr);
  const gpu::SkinPush push{vertexCount_, 0, 0, 0};
  vkCmdPushConstants(cb, skin_.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
  vkCmdDispatch(cb, (vertexCount_ + VANTAGE_SKIN_GROUP_SIZE - 1) / VANTAGE_SKIN_GROUP_SIZE, 1, 1);
  // Skinned vertices written by compute are read by vertex pulling in the draw, and may be
  // copied out for readback.
  gpu::memoryBarrier(cb, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                     VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_TRANSFER_READ_BIT);
}

void CharacterRenderer::recordDraw(VkCommandBuffer cb, std::uint32_t slot,
                                   const glm::mat4& placement) {
  Slot& s = slots_[slot];
  vkCmdBindIndexBuffer(cb, indices_.handle(), 0, VK_INDEX_TYPE_UINT32);
  VkPipeline bound = VK_NULL_HANDLE;
  VkDescriptorSet boundSet = VK_NULL_HANDLE;
  for (const Draw& d : draws_) {
    if (d.indexCount == 0) continue;
    const VkPipeline pipeline = d.texture != 0 ? draw_.pipeline : untextured_;
    if (pipeline != bound) vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, bound = pipeline);
    if (s.drawSets[d.texture] != boundSet)
      vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, draw_.layout, 0, 1,
                              &(boundSet = s.drawSets[d.texture]), 0, nullptr);
    gpu::DrawPush push{};
    push.model = placement;
    push.material = glm::uvec4(d.material, 0, 0, 0);
    vkCmdPushConstants(cb, draw_.layout, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT,
                       0, sizeof(push), &push);
    vkCmdDrawIndexed(cb, d.indexCount, 1, d.firstIndex, 0, 0);
  }
}

std::vector<gpu::SkinnedVertex> CharacterRenderer::readSkinned(std::uint32_t slot) {
  Slot& s = slots_[slot];
  Buffer readback(ctx_, s.skinned.size(), VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                  MemoryDomain::kReadback);
  ctx_.submitAndWait([&](VkCommandBuffer cb) {
    // Any earlier skin dispatch on this queue finishes writing before the copy reads.
    gpu::memoryBarrier(cb, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                       VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                       VK_ACCESS_2_TRANSFER_READ_BIT);
    const VkBufferCopy region{0, 0, s.skinned.size()};
    vkCmdCopyBuffer(cb, s.skinned.handle(), readback.handle(), 1, &region);
    gpu::memoryBarrier(cb, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                       VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
  });
  readback.invalidate();
  std::vector<gpu::SkinnedVertex> out(vertexCount_);
  std::memcpy(out.data(), readback.mapped(), out.size() * sizeof(gpu::SkinnedVertex));
  return out;
}

}  // namespace vantage::render
