#version 460
// Per instance: conservative frustum cull of the archetype's bound. A visible instance takes the
// next slot and enters the visible list, which crowd_map.comp (dispatched indirectly, one
// invocation per slot) maps, poses and sorts into draw lists; a culled one keeps its local
// camera and LOD. Mirrors crowd/reference.cpp; tests compare the two.
//
// Two passes, not one: lavapipe runs every statement of a shader for every group of 8
// invocations, whichever branch their lanes take (branches only mask lanes), so work that few
// instances need (mapping and posing the visible quarter of a stadium) is done by a pass over
// just those (measured at 100,000 instances, 26,000 visible: the frame with nothing drawn
// 8.2 -> 6.9 ms).
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_ballot : require
#include "vantage/gpu_types.h"

layout(local_size_x = VANTAGE_CROWD_GROUP_SIZE) in;

layout(std140, set = 0, binding = 0) uniform Frame { CrowdFrameGpu frame; };
layout(std430, set = 0, binding = 7) buffer States { InstanceStateGpu states[]; };
layout(std430, set = 0, binding = 11) buffer Counters { CrowdCountersGpu counters; };
layout(std430, set = 0, binding = 18) writeonly buffer VisibleList { uint visibleList[]; };
// instances[] as texels (gpu_types.h, VANTAGE_INSTANCE_TEXELS): the bound is texel 11.
layout(set = 0, binding = 6) uniform samplerBuffer instanceTexels;
// The states read as texels (InstanceStateGpu: 3 texels, info the third), written as storage.
layout(set = 0, binding = 23) uniform usamplerBuffer stateTexelsUint;

void main() {
  const uint index = gl_GlobalInvocationID.x;
  // Every invocation of a subgroup takes part in the slot count below; those past the end are
  // neither visible nor stored.
  const bool instance = index < frame.counts.x;
  // Fields are read where they are needed, not as whole structs: on lavapipe every loaded float
  // is a gather (and every store dear). The world bound against the six planes (conservative);
  // a culled instance stores nothing unless it just left the view.
  const vec4 bound = texelFetch(instanceTexels, int(min(index, frame.counts.x - 1u)) * VANTAGE_INSTANCE_TEXELS + VANTAGE_INSTANCE_TEXEL_BOUND);
  // Culling off (counts.w 0) folds into the test, not a branch of its own (docs/OVERVIEW.md, shaders/).
  bool visible = instance;
  for (int p = 0; p < 6; ++p)
    if (dot(frame.frustum[p].xyz, bound.xyz) + frame.frustum[p].w < -bound.w && frame.counts.w != 0u) visible = false;
  // One atomic per subgroup with any visible takes their slots, in invocation order: on lavapipe
  // atomics run lane by lane, contended by both cores (gpu_ms.cull at 100,000 instances:
  // 5.1-7.1 -> 4.3-5.9 ms).
  const uvec4 ballot = subgroupBallot(visible);
  const uint count = subgroupBallotBitCount(ballot);
  uint first = 0u;
  if (count != 0u && subgroupElect()) first = atomicAdd(counters.visible.x, count);
  first = subgroupBroadcastFirst(first);
  if (!visible) {
    if (instance && texelFetch(stateTexelsUint, int(index) * VANTAGE_STATE_TEXELS + VANTAGE_STATE_TEXEL_INFO).y != VANTAGE_NONE) states[index].info.y = VANTAGE_NONE;
    return;
  }
  const uint slot = first + subgroupBallotExclusiveBitCount(ballot);
  visibleList[slot] = index;
  // The map pass's group count (its y and z are reset to 1): the slot that opens each group
  // raises it; slots are taken without gaps.
  if (slot % VANTAGE_CROWD_GROUP_SIZE == 0u) atomicMax(counters.dispatchMap.x, slot / VANTAGE_CROWD_GROUP_SIZE + 1u);
}
