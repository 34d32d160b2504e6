#version 460
// Per visible character, after finalize: a sprite (a far character drawn as one point or line)
// takes its place in its archetype's impostor draw list, at its class's first entry (finalize)
// plus its rank in the class (crowd_pair.comp); a pair's entry names both. Culling's set and layout.
#extension GL_GOOGLE_include_directive : require
#include "vantage/gpu_types.h"

layout(local_size_x = VANTAGE_CROWD_GROUP_SIZE) in;

layout(std140, set = 0, binding = 0) uniform Frame { CrowdFrameGpu frame; };
layout(std430, set = 0, binding = 10) writeonly buffer DrawList { uvec2 drawList[]; };
layout(std430, set = 0, binding = 11) readonly buffer Counters { CrowdCountersGpu counters; };
layout(std430, set = 0, binding = 28) readonly buffer SpriteClasses { FarSpriteClassGpu sprites[]; };
// The slots and quads as texels (lavapipe loads a storage buffer lane by lane): CrowdSlotGpu one
// texel each, ImpostorQuadGpu three (tile the third).
layout(set = 0, binding = 29) uniform usamplerBuffer slotTexels;
layout(set = 0, binding = 30) uniform usamplerBuffer quadTexelsUint;
layout(set = 0, binding = 32) uniform usamplerBuffer spriteSlotTexels;  // crowd_pair.comp's

void main() {
  const uint slot = gl_GlobalInvocationID.x;
  if (slot >= counters.visible.x) return;
  const uvec4 info = texelFetch(slotTexels, int(slot));  // x instance, y bucket
  if (info.y % VANTAGE_MAX_LODS != frame.options.x) return;  // not an impostor: its quad is stale
  if (texelFetch(quadTexelsUint, int(slot) * VANTAGE_IMPOSTOR_QUAD_TEXELS + VANTAGE_IMPOSTOR_QUAD_TEXEL_TILE).z == 0u) return;  // a quad
  const uvec4 sprite = texelFetch(spriteSlotTexels, int(slot));  // 1 + class (0: none), rank, partner
  if (sprite.x == 0u) return;  // drawn with its neighbour
  const uint first = sprites[(info.y / VANTAGE_MAX_LODS) * VANTAGE_SPRITE_CLASSES + sprite.x - 1u].first;
  drawList[first + sprite.y] = uvec2(sprite.z, slot);  // the partner's slot (VANTAGE_NONE: alone), its own
}
