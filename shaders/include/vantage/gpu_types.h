// Every GPU buffer layout, shared by C++ and GLSL: one definition, checked by static_asserts on
// the C++ side. Only vec4, uvec4, mat4 and 32-bit scalars appear (no vec3: its std430 alignment
// differs from its size); scalars that belong with a vec3 ride in its .w. All buffers are std430.
#ifndef VANTAGE_GPU_TYPES_H
#define VANTAGE_GPU_TYPES_H

#ifdef __cplusplus
#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
namespace vantage::gpu {
using vec2 = glm::vec2;
using vec4 = glm::vec4;
using uvec4 = glm::uvec4;
using mat4 = glm::mat4;
using uint = std::uint32_t;
#define VANTAGE_CHECK_LAYOUT(T, size) static_assert(sizeof(T) == (size), #T " size")
#define VANTAGE_CHECK_OFFSET(T, m, off) static_assert(offsetof(T, m) == (off), #T "." #m)
#else
#define VANTAGE_CHECK_LAYOUT(T, size)
#define VANTAGE_CHECK_OFFSET(T, m, off)
#endif

// Work-group size of skin.comp: 64 keeps lavapipe's per-group task overhead small while
// giving thousands of groups for a crowd (DESIGN.md section 7).
#define VANTAGE_SKIN_GROUP_SIZE 64

// Sentinel for "no texture" / "no morph targets".
#define VANTAGE_NONE 0xFFFFFFFFu

// Size of the texture array bound to mesh.frag (materials index into it).
#define VANTAGE_MAX_TEXTURES 16

// One bind-pose vertex, input of skin.comp.
struct SkinVertex {
  vec4 position;  // xyz, w = 1
  vec4 normal;    // xyz, w = 0
  vec4 weights;   // four skin weights summing to 1
  uvec4 joints;   // x = j0 | j1 << 16, y = j2 | j3 << 16 (palette indices), z = primitive, w = 0
};
VANTAGE_CHECK_LAYOUT(SkinVertex, 64);
VANTAGE_CHECK_OFFSET(SkinVertex, joints, 48);

// One skinned vertex, output of skin.comp, pulled by mesh.vert.
struct SkinnedVertex {
  vec4 position;  // xyz model space, w = 1
  vec4 normal;    // xyz model space (normalised), w = 0
};
VANTAGE_CHECK_LAYOUT(SkinnedVertex, 32);

// Per-primitive morph data for skin.comp: deltas of target k for local vertex v live at
// morphDeltas[firstDelta + k * vertexCount + v]; weights at morphWeights[weightOffset + k].
struct SkinPrimitive {
  uint firstVertex;
  uint vertexCount;
  uint firstDelta;
  uint targetCount;  // 0: no morph targets
  uint weightOffset;
  uint pad0;
  uint pad1;
  uint pad2;
};
VANTAGE_CHECK_LAYOUT(SkinPrimitive, 32);

struct MorphDeltaGpu {
  vec4 position;  // xyz, w = 0
  vec4 normal;    // xyz, w = 0
};
VANTAGE_CHECK_LAYOUT(MorphDeltaGpu, 32);

struct MaterialGpu {
  vec4 baseColor;  // linear RGBA factor
  uvec4 texture;   // x = index into the texture array or VANTAGE_NONE
};
VANTAGE_CHECK_LAYOUT(MaterialGpu, 32);

// Per-frame constants of the draw pass (uniform buffer, std140-compatible by construction).
struct FrameUniforms {
  mat4 viewProj;
  vec4 cameraPosition;  // xyz world
  vec4 lightDirection;  // xyz: unit direction the light travels (world), w = 0
  vec4 lightColor;      // rgb linear, w = intensity
  vec4 ambientColor;    // rgb linear
  vec4 skyColor;        // rgb linear: hemisphere ambient from above
};
VANTAGE_CHECK_LAYOUT(FrameUniforms, 144);

struct SkinPush {
  uint vertexCount;
  uint pad0;
  uint pad1;
  uint pad2;
};
VANTAGE_CHECK_LAYOUT(SkinPush, 16);

struct DrawPush {
  mat4 model;     // character placement in the world
  uvec4 material; // x = index into the material buffer
};
VANTAGE_CHECK_LAYOUT(DrawPush, 80);

#ifdef __cplusplus
}  // namespace vantage::gpu
#endif

#endif  // VANTAGE_GPU_TYPES_H
