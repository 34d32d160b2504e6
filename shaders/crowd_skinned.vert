#version 460
// The crowd draw after compute skinning: vertices are already skinned and in world space.
#extension GL_GOOGLE_include_directive : require
#include "vantage/gpu_types.h"

layout(std140, set = 0, binding = 0) uniform Frame { CrowdFrameGpu frame; };
layout(std430, set = 0, binding = 1) readonly buffer DrawList { uvec2 drawList[]; };
layout(std430, set = 0, binding = 2) readonly buffer Slots { CrowdSlotGpu slots[]; };
layout(std430, set = 0, binding = 3) readonly buffer Skinned { CrowdSkinnedGpu skinned[]; };

layout(location = 0) out vec3 outWorldPos;
layout(location = 1) out vec3 outNormal;
layout(location = 2) out vec3 outColor;

#include "vantage/lod_colors.glsl"

void main() {
  // gl_VertexIndex is local to the level (vertexOffset 0): the character's skinned copy.
  const CrowdSlotGpu s = slots[drawList[gl_InstanceIndex].y];
  const CrowdSkinnedGpu v = skinned[s.info.z + uint(gl_VertexIndex)];
  outWorldPos = v.position.xyz;
  outNormal = v.normal.xyz;
  outColor = lodColorOr(unpackUnorm4x8(floatBitsToUint(v.position.w)).rgb, s.info.y % VANTAGE_MAX_LODS);  // y: the bucket
  gl_Position = frame.viewProj * vec4(v.position.xyz, 1.0);
}
