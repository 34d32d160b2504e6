// Draws one rigged character: a skin compute pass ("skin once": morph targets + linear blend
// skinning into a per-frame vertex buffer) followed by lit, depth-tested draws that pull the
// skinned vertices. Owns the character's GPU data; per-frame-in-flight resources (palette,
// morph weights, frame uniforms, skinned vertices) are indexed by the frame slot, so the CPU can
// fill slot i while the GPU still reads slot i-1.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

#include "anim/pose.h"
#include "core/lighting.h"
#include "asset/character.h"
#include "gpu/pipeline.h"
#include "gpu/resources.h"
#include "render/camera.h"
#include "vantage/gpu_types.h"

namespace vantage::render {

gpu::FrameUniforms makeFrameUniforms(const Camera& camera, float aspect, const Lighting& light);

class CharacterRenderer {
 public:
  CharacterRenderer(gpu::Context& ctx, const Character& character, VkFormat colorFormat,
                    VkFormat depthFormat, std::uint32_t framesInFlight);
  ~CharacterRenderer();
  CharacterRenderer(const CharacterRenderer&) = delete;
  CharacterRenderer& operator=(const CharacterRenderer&) = delete;

  std::uint32_t vertexCount() const { return vertexCount_; }

  // Writes slot `slot`'s palette, morph weights and frame constants. The slot's previous
  // submission must have retired (FrameRing::begin guarantees it).
  void update(std::uint32_t slot, std::span<const glm::mat4> palette,
              std::span<const float> morphWeights, const gpu::FrameUniforms& frame);

  // Records the skin dispatch and the barrier that makes its output visible to vertex pulling.
  // Outside dynamic rendering.
  void recordSkin(VkCommandBuffer cb, std::uint32_t slot);
  // Records the draws. Inside dynamic rendering with the formats given at construction.
  void recordDraw(VkCommandBuffer cb, std::uint32_t slot, const glm::mat4& placement);

  // Reads back slot `slot`'s skinned vertices (submits a copy and waits; tests and tools only).
  std::vector<gpu::SkinnedVertexGpu> readSkinned(std::uint32_t slot);

 private:
  struct Slot {
    gpu::Buffer palette;
    gpu::Buffer morphWeights;
    gpu::Buffer frame;
    gpu::Buffer skinned;
    VkDescriptorSet skinSet = VK_NULL_HANDLE;
    // One per texture (textures_), the same but for the sampled image: a draw binds its
    // material's (arrays of samplers indexed by a variable need a feature lavapipe lacks).
    std::vector<VkDescriptorSet> drawSets;
  };
  void uploadStatic(const Character& character);
  void createPipelines(VkFormat colorFormat, VkFormat depthFormat);
  void createSlots(std::uint32_t framesInFlight);

  gpu::Context& ctx_;
  std::uint32_t vertexCount_ = 0;
  std::uint32_t paletteCount_ = 0;
  std::uint32_t morphWeightCount_ = 0;
  struct Draw {
    std::uint32_t firstIndex, indexCount, material;
    std::uint32_t texture;  // into textures_ (0: white, untextured)
  };
  std::vector<Draw> draws_;
  gpu::Buffer vertices_, uvs_, indices_, primitives_, deltas_, materials_;
  std::vector<gpu::Image> textures_;  // [0] is a 1x1 white texture
  gpu::UniqueSampler sampler_;
  gpu::PipelineLayout skinLayout_, drawLayout_;
  gpu::UniquePipeline skin_;
  gpu::UniquePipeline textured_, untextured_;  // drawLayout_'s: textured materials, and the rest
  gpu::DescriptorPool pool_;
  std::vector<Slot> slots_;
};

}  // namespace vantage::render
