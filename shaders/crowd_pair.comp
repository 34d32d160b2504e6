#version 460
// Per visible character, after the map pass: the far characters it made sprites are classed by
// their width on screen (FarSpriteClassGpu) and counted, for finalize to lay the classes out.
// Neighbours 2k and 2k + 1 (seats side by side in the stadium's layout) that are both sprites,
// side by side on screen, become one line sprite as wide as both (fewer 4x4 blocks than two:
// docs/perf/journal.md, 2026-12-18): the even one's entry draws the pair, the odd one has none.
// Culling's set and layout.
#extension GL_GOOGLE_include_directive : require
#include "vantage/gpu_types.h"

layout(local_size_x = VANTAGE_CROWD_GROUP_SIZE) in;

layout(std140, set = 0, binding = 0) uniform Frame { CrowdFrameGpu frame; };
layout(std430, set = 0, binding = 11) readonly buffer Counters { CrowdCountersGpu counters; };
layout(std430, set = 0, binding = 28) buffer SpriteClasses { FarSpriteClassGpu sprites[]; };
layout(std430, set = 0, binding = 31) writeonly buffer SpriteSlots { uvec4 spriteSlots[]; };
// As texels (lavapipe loads a storage buffer lane by lane): states (3 each, info the third),
// the visible list, slots (CrowdSlotGpu), quads (ImpostorQuadGpu: 3 each), sprites (FarSpriteGpu: 3 each).
layout(set = 0, binding = 23) uniform usamplerBuffer stateTexelsUint;
layout(set = 0, binding = 24) uniform usamplerBuffer visibleTexels;
layout(set = 0, binding = 29) uniform usamplerBuffer slotTexels;
layout(set = 0, binding = 30) uniform usamplerBuffer quadTexelsUint;
layout(set = 0, binding = 34) uniform samplerBuffer spriteTexels;  // the map pass's FarSpriteGpu, 3 each

// Instance i's slot this frame if it is a sprite (the map pass flagged it), else VANTAGE_NONE.
uint spriteSlot(uint i) {
  if (i >= frame.counts.x) return VANTAGE_NONE;
  const uint s = texelFetch(stateTexelsUint, int(i) * VANTAGE_STATE_TEXELS + VANTAGE_STATE_TEXEL_INFO).y;
  if (s >= counters.visible.x || texelFetch(visibleTexels, int(s)).x != i) return VANTAGE_NONE;  // culled
  const bool impostor = texelFetch(slotTexels, int(s)).y % VANTAGE_MAX_LODS == frame.options.x;
  return impostor && texelFetch(quadTexelsUint, int(s) * VANTAGE_IMPOSTOR_QUAD_TEXELS + VANTAGE_IMPOSTOR_QUAD_TEXEL_TILE).z != 0u ? s : VANTAGE_NONE;
}

// The tile's covered part of slot s's sprite on screen (pixels): lo, hi corners (the map pass).
void spritePart(uint s, out vec2 lo, out vec2 hi) {
  const vec4 part = texelFetch(spriteTexels, int(s) * VANTAGE_FAR_SPRITE_TEXELS);
  lo = part.xy;
  hi = part.zw;
}

// Whether instances 2k and 2k + 1 (slots a, b) make a pair: pairs on (CrowdFrameGpu.sprites.y),
// both sprites, side by side (together at most 1.3 times as wide as the two summed, their centres
// at least half the narrower apart, at most 1.3 times as tall as the taller), within the widest
// line class; the same answer from either slot.
// Where the two overlap on screen the split between them (crowd_impostor_line.frag) cuts what
// reaches across it: a hand or an arm of a far character. `self`: this invocation's slot (a or
// b); `width`: its line's, the pair's or its own.
bool pairs(uint a, uint b, uint self, out float width) {
  const bool both = a != VANTAGE_NONE && b != VANTAGE_NONE && frame.sprites.y != 0u;
  // The same parts in the same order from either slot: a, then b.
  vec2 loA, hiA, loB, hiB;
  spritePart(both ? a : self, loA, hiA);
  spritePart(both ? b : self, loB, hiB);
  const vec2 sizeA = hiA - loA, sizeB = hiB - loB, size = max(hiA, hiB) - min(loA, loB);
  width = self == b ? sizeB.x : sizeA.x;
  // Side by side: their centres at least half the narrower apart (not one behind the other).
  const float apart = abs((loA.x + hiA.x) - (loB.x + hiB.x)) * 0.5;
  const bool paired = both && size.x <= 1.3 * (sizeA.x + sizeB.x) && apart >= 0.5 * min(sizeA.x, sizeB.x) &&
                      size.y <= 1.3 * max(sizeA.y, sizeB.y) && size.x < float(frame.sprites.x);
  if (paired) width = size.x;
  return paired;
}

void main() {
  const uint slot = gl_GlobalInvocationID.x;
  if (slot >= counters.visible.x) return;
  const uint index = texelFetch(slotTexels, int(slot)).x;
  if (spriteSlot(index) != slot) return;  // not a sprite
  const uint even = index & ~1u;
  const uint a = spriteSlot(even), b = spriteSlot(even + 1u);
  float width;
  const bool paired = pairs(a, b, slot, width);
  if (paired && index != even) {  // drawn by its neighbour's entry
    spriteSlots[slot] = uvec4(0u, 0u, VANTAGE_NONE, 0u);
    return;
  }
  // Class c: narrower than c + 1 pixels (NaN: a point).
  const uint c = width < float(frame.sprites.x) ? uint(width) : frame.sprites.x;
  const uint archetype = texelFetch(slotTexels, int(slot)).y / VANTAGE_MAX_LODS;
  const uint rank = atomicAdd(sprites[archetype * VANTAGE_SPRITE_CLASSES + c].count, 1u);
  spriteSlots[slot] = uvec4(c + 1u, rank, paired ? b : VANTAGE_NONE, 0u);
}
