#version 460
// One small group after the map pass: compacts the non-empty draw buckets to the front of the
// indirect buffer (so vkCmdDrawIndexedIndirectCount replays only records that draw something),
// places each archetype's sprite classes at the end of its impostor list and writes their records
// (FarSpriteClassGpu: a line record per class, a point record for the points; the shadow pass's
// point records for the casters) and the blend pass's indirect dispatch size (one invocation per
// blend-list entry).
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
layout(std430, set = 0, binding = 7) buffer SpriteClasses { FarSpriteClassGpu sprites[]; };
// Per line class c: up to one record per archetype at lineDraws[c * archetypes ...], the class's
// draw count in lineDrawCounts[c] (an indirect-count draw: after one, lavapipe 22.3 applies its
// count buffer to later plain indirect draws of the command buffer).
layout(std430, set = 0, binding = 8) writeonly buffer LineDraws { DrawCommandGpu lineDraws[]; };
layout(std430, set = 0, binding = 9) buffer LineDrawCounts { uint lineDrawCounts[]; };

// Archetype a's sprite classes, in order, at the end of its impostor bucket b's draw-list entries
// (the quads fill them from the start); the classes count entries (a pair is one).
void placeSprites(uint a, uint b) {
  const uint lines = frame.sprites.x, archetypes = frame.counts.y / VANTAGE_MAX_LODS;
  uint total = 0u;
  for (uint c = 0u; c <= lines; ++c) total += sprites[a * VANTAGE_SPRITE_CLASSES + c].count;
  uint first = buckets[b].firstInstance + frame.options.z - total;
  for (uint c = 0u; c <= lines; ++c) {
    const uint count = sprites[a * VANTAGE_SPRITE_CLASSES + c].count;
    sprites[a * VANTAGE_SPRITE_CLASSES + c].first = first;
    if (c < lines && count != 0u)
      lineDraws[c * archetypes + lineDrawCounts[c]++] = DrawCommandGpu(2u * count, 1u, 2u * first, 0, 0u);
    first += count;
  }
}

void main() {
  uint n = 0u, m = 0u, p = 0u, s = 0u;
  for (uint c = 0u; c < frame.sprites.x; ++c) lineDrawCounts[c] = 0u;
  for (uint b = 0u; b < frame.counts.y; ++b) {
    if (b % VANTAGE_MAX_LODS == frame.options.x) {
      placeSprites(b / VANTAGE_MAX_LODS, b);
      const FarSpriteClassGpu points = sprites[(b / VANTAGE_MAX_LODS) * VANTAGE_SPRITE_CLASSES + frame.sprites.x];
      if (points.count != 0u) pointDraws[p++] = DrawCommandGpu(points.count, 1u, points.first, 0, 0u);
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
