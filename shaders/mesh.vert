#version 460
// Pulls skinned vertices written by skin.comp (no vertex input state: the same buffer is a
// storage buffer for compute and for this stage).
#extension GL_GOOGLE_include_directive : require
#include "vantage/gpu_types.h"

layout(std430, set = 0, binding = 0) readonly buffer Skinned { SkinnedVertexGpu skinned[]; };
layout(std430, set = 0, binding = 1) readonly buffer Uvs { vec2 uvs[]; };
layout(std140, set = 0, binding = 2) uniform Frame { FrameUniforms frame; };

layout(push_constant) uniform Push { DrawPush push; };

layout(location = 0) out vec3 outWorldPos;
layout(location = 1) out vec3 outNormal;
layout(location = 2) out vec2 outUv;

void main() {
  const SkinnedVertexGpu v = skinned[gl_VertexIndex];
  const vec4 world = push.model * v.position;
  outWorldPos = world.xyz;
  // Placement is rotation, translation and uniform scale: mat3(model) keeps normals correct.
  outNormal = mat3(push.model) * v.normal.xyz;
  outUv = uvs[gl_VertexIndex];
  gl_Position = frame.viewProj * world;
}
