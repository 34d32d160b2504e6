#version 460
// One small group after the map pass: compacts the non-empty draw buckets to the front of the
// indirect buffer (so vkCmdDrawIndexedIndirectCount replays only records that draw something),
// writes the point sprites' records (the colour pass's, and the shadow pass's for the casters)
// and the blend pass's indirect dispatch size (one invocation per blend-list entry).
#extension GL_GOOGLE_include_directive : require
#include "vantage/gpu_types.h"

layout(local_size_x = 1) in;

layout(std140, set = 0, binding = 0) uniform Frame { CrowdFrameGpu frame; };
layout(std430, set = 0, binding = 1) readonly buffer Buckets { DrawCommandGpu buckets[]; };
layout(std430, set = 0, binding = 2) writeonly buffer Draws { DrawCommandGpu draws[]; };
layout(std430, set = 0, binding = 3) buffer Counters { CrowdCountersGpu counters; };
layout(std430, set = 0, binding = 4) writeonly buffer ImpostorDraws { DrawCommandGpu impostorDraws[]; };
layout(std430, set = 0, binding = 5) writeonly buffer PointDraws { DrawCommandGpu pointDraws[]; };
layout(std430, set = 0, binding = 6) writeonly buffer ShadowPointDraws { DrawCommandGpu shadowPointDraws[]; };

void main() {
  uint n = 0u, m = 0u, p = 0u, s = 0u;
  for (uint b = 0u; b < frame.counts.y; ++b) {
    if (b % VANTAGE_MAX_LODS == frame.options.x && buckets[b].firstIndex != 0u) {
      const uint points = buckets[b].firstIndex;
      pointDraws[p++] = DrawCommandGpu(points, 1u, buckets[b].firstInstance + frame.options.z - points, 0, 0u);
      // The shadow casters among them: the archetype's caster region (after the buckets').
      const uint casters = uint(buckets[b].vertexOffset);
      if (casters != 0u)
        shadowPointDraws[s++] = DrawCommandGpu(casters, 1u, (frame.counts.y + b / VANTAGE_MAX_LODS) * frame.options.z, 0, 0u);
    }
    if (buckets[b].instanceCount == 0u) continue;
    if (b % VANTAGE_MAX_LODS == frame.options.x) {
      // One non-instanced draw of a quad (4 vertices, 6 indices) per character: lavapipe pays
      // per instance, so the far crowd is a single instance, and indexed corners are shaded once.
      // vertexOffset / 4 is the bucket's first draw-list entry.
      const uint count = buckets[b].instanceCount;
      impostorDraws[m++] = DrawCommandGpu(6u * count, 1u, 0u, int(4u * buckets[b].firstInstance), 0u);
    } else {
      draws[n++] = buckets[b];
    }
  }
  counters.drawCount = uvec4(n, m, p, s);
  const uint groups = (counters.visible.z + VANTAGE_CROWD_GROUP_SIZE - 1u) / VANTAGE_CROWD_GROUP_SIZE;
  counters.dispatchBlend = uvec4(groups, 1u, 1u, 0u);
  // One group per character with a mesh, spread over y past the 65,535 groups a dimension
  // guarantees.
  const uint v = counters.visible.z;
  counters.dispatchSkin = uvec4(min(v, 65535u), (v + 65534u) / 65535u, 1u, 0u);
}
