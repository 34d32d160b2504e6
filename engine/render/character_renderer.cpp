#include "render/character_renderer.h"

#include <algorithm>
#include <cstring>

#include "core/log.h"
#include "gpu/check.h"
#include "render/target.h"
#include "vantage_sets/character_draw.h"
#include "vantage_sets/character_skin.h"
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

// The owner retires every frame that used these resources before destroying the renderer.
CharacterRenderer::~CharacterRenderer() = default;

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
  VkSampler sampler;
  VK_CHECK(vkCreateSampler(ctx_.device(), &sci, nullptr, &sampler));
  sampler_ = gpu::UniqueSampler(ctx_.device(), sampler);
}

void CharacterRenderer::createPipelines(VkFormat colorFormat, VkFormat depthFormat) {
  const VkDevice dev = ctx_.device();
  skinLayout_ = gpu::PipelineLayout(dev, shaders::character_skin::kLayout, sizeof(gpu::SkinPush));
  skin_ = gpu::createComputePipeline(dev, skinLayout_, shaders::skin_comp, ctx_.pipelineCache());
  drawLayout_ = gpu::PipelineLayout(dev, shaders::character_draw::kLayout, sizeof(gpu::DrawPush));
  gpu::GraphicsPipelineDesc desc;
  desc.vertex = shaders::mesh_vert;
  desc.fragment = shaders::mesh_frag;
  desc.layout = &drawLayout_;
  desc.colorFormat = colorFormat;
  desc.depthFormat = depthFormat;
  desc.cache = ctx_.pipelineCache();
  const FragmentConstants textured(colorFormat), untextured(colorFormat, false);
  desc.fragmentSpecialization = textured.info();
  textured_ = gpu::createGraphicsPipeline(dev, desc);
  desc.fragmentSpecialization = untextured.info();
  untextured_ = gpu::createGraphicsPipeline(dev, desc);
}

void CharacterRenderer::createSlots(std::uint32_t framesInFlight) {
  const VkDevice dev = ctx_.device();
  // Per slot: the skin set and a draw set per texture.
  const auto textures = static_cast<std::uint32_t>(textures_.size());
  const std::pair<const gpu::SetLayoutDesc*, std::uint32_t> sets[] = {
      {&skinLayout_.desc(), framesInFlight}, {&drawLayout_.desc(), textures * framesInFlight}};
  pool_ = gpu::DescriptorPool(dev, sets);

  slots_.resize(framesInFlight);
  for (Slot& s : slots_) {
    s.palette = Buffer(ctx_, std::max<VkDeviceSize>(paletteCount_, 1) * sizeof(glm::mat4),
                       VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryDomain::kUpload);
    s.morphWeights = Buffer(ctx_, std::max<VkDeviceSize>(morphWeightCount_, 1) * sizeof(float),
                            VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryDomain::kUpload);
    std::memset(s.morphWeights.mapped(), 0, s.morphWeights.size());
    s.frame = Buffer(ctx_, sizeof(gpu::FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                     MemoryDomain::kUpload);
    s.skinned = Buffer(ctx_, std::max<VkDeviceSize>(vertexCount_, 1) * sizeof(gpu::SkinnedVertexGpu),
                       VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                       MemoryDomain::kDevice);

    s.skinSet = pool_.allocate(skinLayout_);
    namespace skin = shaders::character_skin;
    gpu::DescriptorWriter(s.skinSet, skin::kLayout)
        .storage(skin::InVertices, vertices_).storage(skin::Palette, s.palette)
        .storage(skin::Primitives, primitives_).storage(skin::Deltas, deltas_)
        .storage(skin::Weights, s.morphWeights).storage(skin::OutVertices, s.skinned)
        .write(dev);
    namespace draw = shaders::character_draw;
    for (const gpu::Image& t : textures_) {
      s.drawSets.push_back(pool_.allocate(drawLayout_));
      gpu::DescriptorWriter(s.drawSets.back(), draw::kLayout)
          .storage(draw::Skinned, s.skinned).storage(draw::Uvs, uvs_).uniform(draw::Frame, s.frame)
          .storage(draw::Materials, materials_).sampled(draw::baseColorTexture, sampler_.get(), t.view())
          .write(dev);
    }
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
  vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, skin_.get());
  vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, skinLayout_.get(), 0, 1, &s.skinSet, 0,
                          nullptr);
  const gpu::SkinPush push{vertexCount_, 0, 0, 0};
  vkCmdPushConstants(cb, skinLayout_.get(), skinLayout_.pushStages(), 0, sizeof(push), &push);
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
    const VkPipeline pipeline = (d.texture != 0 ? textured_ : untextured_).get();
    if (pipeline != bound) vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, bound = pipeline);
    if (s.drawSets[d.texture] != boundSet)
      vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, drawLayout_.get(), 0, 1,
                              &(boundSet = s.drawSets[d.texture]), 0, nullptr);
    gpu::DrawPush push{};
    push.model = placement;
    push.material = glm::uvec4(d.material, 0, 0, 0);
    vkCmdPushConstants(cb, drawLayout_.get(), drawLayout_.pushStages(), 0, sizeof(push), &push);
    vkCmdDrawIndexed(cb, d.indexCount, 1, d.firstIndex, 0, 0);
  }
}

std::vector<gpu::SkinnedVertexGpu> CharacterRenderer::readSkinned(std::uint32_t slot) {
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
  std::vector<gpu::SkinnedVertexGpu> out(vertexCount_);
  std::memcpy(out.data(), readback.mapped(), out.size() * sizeof(gpu::SkinnedVertexGpu));
  return out;
}

}  // namespace vantage::render
