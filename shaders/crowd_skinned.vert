#version 460
// The crowd draw after compute skinning: vertices are already skinned and in world space.
#extension GL_GOOGLE_include_directive : require
#include "vantage/gpu_types.h"

layout(std140, set = 0, binding = 0) uniform Frame { CrowdFrameGpu frame; };
// As texels (gpu::createTexelView says why): a draw-list entry as one uvec2, a CrowdSlotGpu as
// one uvec4, a CrowdSkinnedGpu as 2 (position, normal).
layout(set = 0, binding = 1) uniform usamplerBuffer drawListTexels;
layout(set = 0, binding = 2) uniform usamplerBuffer slotTexels;
layout(set = 0, binding = 3) uniform samplerBuffer skinnedTexels;

layout(location = 0) out vec3 outWorldPos;
layout(location = 1) out vec3 outNormal;
layout(location = 2) out vec3 outColor;

#include "vantage/lod_colors.glsl"

void main() {
  // gl_VertexIndex is local to the level (vertexOffset 0): the character's skinned copy.
  const CrowdSlotGpu s = CrowdSlotGpu(texelFetch(slotTexels, int(texelFetch(drawListTexels, gl_InstanceIndex).y)));
  const int t = VANTAGE_CROWD_SKINNED_TEXELS * int(s.info.z + uint(gl_VertexIndex));
  const CrowdSkinnedGpu v = CrowdSkinnedGpu(texelFetch(skinnedTexels, t), texelFetch(skinnedTexels, t + 1));
  outWorldPos = v.position.xyz;
  outNormal = v.normal.xyz;
  outColor = lodColorOr(unpackUnorm4x8(floatBitsToUint(v.position.w)).rgb, s.info.y % VANTAGE_MAX_LODS);  // y: the bucket
  gl_Position = frame.viewProj * vec4(v.position.xyz, 1.0);
}
