#version 460
// Per character of the blend list (the visible ones with a mesh): its view-space stencil from the
// local camera the map pass wrote (viewspace/stencil.cpp), the blend of its key poses
// (viewspace/blend.cpp), then the hierarchy (one forward loop, parents first) and the skin
// palette (model * inverseBind).
#extension GL_GOOGLE_include_directive : require
#include "vantage/gpu_types.h"

layout(local_size_x = VANTAGE_CROWD_GROUP_SIZE) in;

layout(std140, set = 0, binding = 0) uniform Frame { CrowdFrameGpu frame; };
layout(std430, set = 0, binding = 1) readonly buffer Archetypes { CrowdArchetypeGpu archetypes[]; };
layout(std430, set = 0, binding = 4) readonly buffer Poses { JointTransformGpu poses[]; };
layout(std430, set = 0, binding = 5) readonly buffer Parents { uint parents[]; };
layout(std430, set = 0, binding = 6) readonly buffer Entries { PaletteEntryGpu paletteEntries[]; };
layout(std430, set = 0, binding = 7) writeonly buffer Stencils { StencilGpu stencils[]; };
layout(std430, set = 0, binding = 8) readonly buffer Counters { CrowdCountersGpu counters; };
layout(std430, set = 0, binding = 9) readonly buffer Instances { InstanceGpu instances[]; };
layout(std430, set = 0, binding = 10) writeonly buffer Palettes { mat4 palettes[]; };
layout(std430, set = 0, binding = 11) readonly buffer Slots { CrowdSlotGpu slots[]; };
layout(std430, set = 0, binding = 12) readonly buffer States { InstanceStateGpu states[]; };
layout(std430, set = 0, binding = 13) readonly buffer Hull { uvec4 hull[]; };
layout(std430, set = 0, binding = 14) readonly buffer BlendList { uint blendList[]; };

#include "vantage/view_space_texels.glsl"
#include "vantage/stencil.glsl"

mat4 toMatrix(vec4 q, vec3 t, vec3 s) {
  const float x = q.x, y = q.y, z = q.z, w = q.w;
  // Same expansion as glm::mat4_cast.
  mat3 r = mat3(vec3(1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y + w * z), 2.0 * (x * z - w * y)),
                vec3(2.0 * (x * y - w * z), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z + w * x)),
                vec3(2.0 * (x * z + w * y), 2.0 * (y * z - w * x), 1.0 - 2.0 * (x * x + y * y)));
  return mat4(vec4(r[0] * s.x, 0.0), vec4(r[1] * s.y, 0.0), vec4(r[2] * s.z, 0.0), vec4(t, 1.0));
}

void main() {
  if (gl_GlobalInvocationID.x >= counters.visible.z) return;
  const uint slot = blendList[gl_GlobalInvocationID.x];
  const uint index = slots[slot].info.x;
  CrowdArchetypeGpu arch = archetypes[instances[index].info.x];
  applyViewerStencil(arch);
  const InstanceStateGpu state = states[index];
  StencilGpu s;
  computeStencil(arch, LocalCamera(state.lookAtTime.xyz, state.directionDistance.xyz,
                                   state.directionDistance.w, state.lookAtTime.w), s);
  s.header.y = index;
  stencils[slot] = s;
  const uint nodes = arch.counts.y;

  // Up to two poses per entry (the bracketing stations), as in viewspace/blend.cpp.
  uint termPose[2 * VANTAGE_MAX_STENCIL];
  float termWeight[2 * VANTAGE_MAX_STENCIL];
  uint n = 0u;
  for (uint i = 0u; i < s.header.x; ++i) {
    const float weight = uintBitsToFloat(s.entries[i].z), beta = uintBitsToFloat(s.entries[i].w);
    if (weight <= 0.0) continue;
    const KeyViewGpu k = keyViewAt(arch.offsets.x + s.entries[i].x);
    const uint st = k.stations.x + s.entries[i].y;
    if (beta < 1.0) {
      termPose[n] = floatBitsToUint(stationAt(st).distancePose.y);
      termWeight[n++] = weight * (1.0 - beta);
    }
    if (beta > 0.0 && s.entries[i].y + 1u < k.stations.y) {
      termPose[n] = floatBitsToUint(stationAt(st + 1u).distancePose.y);
      termWeight[n++] = weight * beta;
    }
  }

  mat4 model[VANTAGE_MAX_NODES];
  for (uint j = 0u; j < nodes; ++j) {
    const uint base = arch.offsets.z + j;
    const vec4 q0 = poses[base + termPose[0] * nodes].rotation;
    vec4 q = vec4(0.0);
    vec3 t = vec3(0.0), sc = vec3(0.0);
    if (n == 1u) {
      const JointTransformGpu x = poses[base + termPose[0] * nodes];
      q = x.rotation;
      t = x.translation.xyz;
      sc = x.scale.xyz;
    } else {
      for (uint i = 0u; i < n; ++i) {
        const JointTransformGpu x = poses[base + termPose[i] * nodes];
        q += termWeight[i] * x.rotation;  // key poses share one hemisphere per joint
        t += termWeight[i] * x.translation.xyz;
        sc += termWeight[i] * x.scale.xyz;
      }
      const float len = length(q);
      q = len > 1e-12 ? q / len : q0;
    }
    const mat4 local = toMatrix(q, t, sc);
    const uint parent = parents[arch.offsets2.x + j];
    model[j] = parent == VANTAGE_NONE ? local : model[parent] * local;
  }
  const uint stride = frame.counts.z;
  for (uint e = 0u; e < arch.counts.z; ++e) {
    const PaletteEntryGpu entry = paletteEntries[arch.offsets2.y + e];
    palettes[slot * stride + e] = model[entry.node.x] * entry.inverseBind;
  }
}
