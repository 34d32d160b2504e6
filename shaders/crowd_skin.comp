#version 460
// "Skin once": one work group per character with a mesh (the blend list) skins its level's
// vertices with its palette and places them in world space, so the vertex shader
// (crowd_skinned.vert) only transforms. On lavapipe compute runs on every core while vertex
// shading runs on one; and a group per visible character, most of them impostors with nothing to
// skin, cost more than the skinning (an empty group is not free).
#extension GL_GOOGLE_include_directive : require
#include "vantage/gpu_types.h"

layout(local_size_x = VANTAGE_CROWD_GROUP_SIZE) in;

layout(std140, set = 0, binding = 0) uniform Frame { CrowdFrameGpu frame; };
layout(std430, set = 0, binding = 1) readonly buffer Vertices { CrowdVertexGpu vertices[]; };
layout(std430, set = 0, binding = 2) readonly buffer Instances { InstanceGpu instances[]; };
layout(std430, set = 0, binding = 3) readonly buffer Palettes { mat4 palettes[]; };
layout(std430, set = 0, binding = 4) readonly buffer BucketInfo { CrowdBucketGpu bucketInfo[]; };
layout(std430, set = 0, binding = 5) readonly buffer Slots { CrowdSlotGpu slots[]; };
layout(std430, set = 0, binding = 6) readonly buffer Counters { CrowdCountersGpu counters; };
layout(std430, set = 0, binding = 7) writeonly buffer Skinned { CrowdSkinnedGpu skinned[]; };
layout(std430, set = 0, binding = 8) readonly buffer BlendList { uint blendList[]; };  // visible slots with a mesh

void main() {
  const uint entry = gl_WorkGroupID.y * 65535u + gl_WorkGroupID.x;
  if (entry >= counters.visible.z) return;
  const uint slot = blendList[entry];
  const CrowdSlotGpu s = slots[slot];
  if (s.info.z == VANTAGE_NONE) return;  // no room in the output: not drawn
  const InstanceGpu inst = instances[s.info.x];
  const uint firstVertex = bucketInfo[s.info.y].mesh.x;
  const uint base = slot * frame.counts.z;
  for (uint v = gl_LocalInvocationID.x; v < s.info.w; v += VANTAGE_CROWD_GROUP_SIZE) {
    const CrowdVertexGpu src = vertices[firstVertex + v];
    const uint j[4] = uint[4](src.joints.x & 0xFFFFu, src.joints.x >> 16, src.joints.y & 0xFFFFu,
                              src.joints.y >> 16);
    vec3 p = vec3(0.0), n = vec3(0.0);
    for (int i = 0; i < 4; ++i) {
      const float w = src.weights[i];
      if (w == 0.0) continue;
      const mat4 m = palettes[base + j[i]];
      p += w * (m * vec4(src.position.xyz, 1.0)).xyz;
      n += w * (mat3(m) * src.normal.xyz);
    }
    const vec3 color = unpackUnorm4x8(src.joints.z).rgb * inst.tint.rgb;
    skinned[s.info.z + v].position = vec4((inst.placement * vec4(p, 1.0)).xyz,
                                          uintBitsToFloat(packUnorm4x8(vec4(color, 1.0))));
    skinned[s.info.z + v].normal = vec4(mat3(inst.placement) * n, 0.0);
  }
}
