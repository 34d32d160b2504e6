#version 460
// Skin once: morph targets, then linear blend skinning with the 4x4 palette. The exact math of
// the CPU reference (engine/anim/pose.cpp skinVertices); tests compare the two.
#extension GL_GOOGLE_include_directive : require
#include "vantage/gpu_types.h"

layout(local_size_x = VANTAGE_SKIN_GROUP_SIZE) in;

layout(std430, set = 0, binding = 0) readonly buffer InVertices { SkinVertex inVertices[]; };
layout(std430, set = 0, binding = 1) readonly buffer Palette { mat4 palette[]; };
layout(std430, set = 0, binding = 2) readonly buffer Primitives { SkinPrimitive primitives[]; };
layout(std430, set = 0, binding = 3) readonly buffer Deltas { MorphDeltaGpu morphDeltas[]; };
layout(std430, set = 0, binding = 4) readonly buffer Weights { float morphWeights[]; };
layout(std430, set = 0, binding = 5) writeonly buffer OutVertices { SkinnedVertexGpu outVertices[]; };

layout(push_constant) uniform Push { SkinPush push; };

void main() {
  const uint index = gl_GlobalInvocationID.x;
  if (index >= push.vertexCount) return;  // the last group is partial
  const SkinVertex v = inVertices[index];

  vec3 p = v.position.xyz;
  vec3 n = v.normal.xyz;
  const SkinPrimitive prim = primitives[v.joints.z];
  const uint local = index - prim.firstVertex;
  for (uint k = 0; k < prim.targetCount; ++k) {
    const float w = morphWeights[prim.weightOffset + k];
    const MorphDeltaGpu d = morphDeltas[prim.firstDelta + k * prim.vertexCount + local];
    p += w * d.position.xyz;
    n += w * d.normal.xyz;
  }

  const uint j[4] = uint[4](v.joints.x & 0xFFFFu, v.joints.x >> 16, v.joints.y & 0xFFFFu,
                            v.joints.y >> 16);
  vec3 sp = vec3(0.0);
  vec3 sn = vec3(0.0);
  for (int i = 0; i < 4; ++i) {
    const float w = v.weights[i];
    if (w == 0.0) continue;
    const mat4 m = palette[j[i]];
    sp += w * (m * vec4(p, 1.0)).xyz;
    sn += w * (mat3(m) * n);
  }
  const float len = length(sn);
  // Zero-length skinned normal: the morphed input normal, normalised (zero stays zero), as on the CPU.
  const float nlen = length(n);
  sn = len > 0.0 ? sn / len : (nlen > 0.0 ? n / nlen : vec3(0.0));
  outVertices[index].position = vec4(sp, 1.0);
  outVertices[index].normal = vec4(sn, 0.0);
}
