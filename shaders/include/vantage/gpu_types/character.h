// Part of vantage/gpu_types.h (include that): one character skinned in compute and drawn
// (render/character_renderer.h).
#ifndef VANTAGE_GPU_TYPES_H
#error "include vantage/gpu_types.h"
#endif

// Work-group size of skin.comp: 64 keeps lavapipe's per-group task overhead small while
// giving thousands of groups for a crowd (lavapipe queues a task per group and waits for all).
#define VANTAGE_SKIN_GROUP_SIZE 64

// Sentinel for "no texture" / "no morph targets".
#define VANTAGE_NONE 0xFFFFFFFFu

// Textures a character renderer holds, the white one included (one descriptor set per slot each:
// render/character_renderer.cpp).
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
struct SkinnedVertexGpu {
  vec4 position;  // xyz model space, w = 1
  vec4 normal;    // xyz model space (normalised), w = 0
};
VANTAGE_CHECK_LAYOUT(SkinnedVertexGpu, 32);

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

// The texture is the draw's descriptor set's (render/character_renderer.cpp), not in here.
struct MaterialGpu {
  vec4 baseColor;  // linear RGBA factor
};
VANTAGE_CHECK_LAYOUT(MaterialGpu, 16);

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
