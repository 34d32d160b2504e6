#version 460
// Far characters as line sprites (FarSpriteClassGpu): a wide line through the middle of the
// tile's covered part, from its bottom to its top; the draw's line width (its class) is at least
// the part's width (a pair's: both parts together). lavapipe rasterizes the line as one
// rectangle (strictLines: Vulkan's rectangular lines), which a point sprite's square exceeds by
// the part's height less its width; it holds every pixel centre inside the part and no margin
// (the fragment shader would cut a margin away, and one reaching into the next row or column of
// 4x4 blocks costs their fragment shader calls: docs/perf/journal.md). Where
// lines are not strict (parallelograms whose columns start at a pixel, whose ends may leave out
// a row) the line is a pixel wider (CrowdRenderer) and the segment reaches kMargin (half a
// pixel) past each end. A pair of neighbours (crowd_pair.comp) is one line around both
// parts, the fragment shader choosing the member by x. Two vertices per draw-list entry (x the
// partner's slot or VANTAGE_NONE, y the slot); each member as the map pass recorded it
// (FarSpriteGpu: this stage is one thread on lavapipe, the map pass runs on all).
#extension GL_GOOGLE_include_directive : require
#include "vantage/gpu_types.h"

layout(std140, set = 0, binding = 0) uniform Frame { CrowdFrameGpu frame; };
layout(set = 0, binding = 1) uniform usamplerBuffer drawListTexels;  // uvec2 per entry
layout(set = 0, binding = 6) uniform samplerBuffer spriteTexels;     // FarSpriteGpu: 3 per slot
layout(constant_id = 0) const float kMargin = 0.0;  // pixels past each end (CrowdRenderer)

// Per member, the left one (a) first: the covered part on screen (lo.xy, hi.xy: pixels in the
// framebuffer), the atlas uv as an affine function of the pixel (uv = xy * scale + offset:
// scale.xy, offset.xy), the tint (sRGB-encoded, as the atlas). A character alone is both members.
layout(location = 0) flat out vec4 outPartA;
layout(location = 1) flat out vec4 outUvA;
layout(location = 2) flat out vec3 outTintA;
layout(location = 3) flat out vec4 outPartB;
layout(location = 4) flat out vec4 outUvB;
layout(location = 5) flat out vec3 outTintB;

struct Member {
  vec2 lo, hi;  // the part's corners (pixels, in the framebuffer)
  vec4 uv;      // as the outputs
  vec4 shade;   // tint, depth (FarSpriteGpu)
};

Member member(uint slot) {
  const int t = int(slot) * VANTAGE_FAR_SPRITE_TEXELS;
  const vec4 part = texelFetch(spriteTexels, t), tile = texelFetch(spriteTexels, t + 1);
  Member m;
  m.lo = part.xy + frame.viewport.zw;
  m.hi = part.zw + frame.viewport.zw;
  const vec2 scale = (tile.zw - tile.xy) / max(m.hi - m.lo, vec2(2e-3));  // the part's corners to the tile's
  m.uv = vec4(scale, tile.xy - m.lo * scale);
  m.shade = texelFetch(spriteTexels, t + 2);
  return m;
}

void main() {
  const uvec2 entry = texelFetch(drawListTexels, gl_VertexIndex >> 1).xy;
  const bool pair = entry.x != VANTAGE_NONE;
  Member a = member(entry.y);
  Member b = pair ? member(entry.x) : a;
  if (b.lo.x + b.hi.x < a.lo.x + a.hi.x) {
    const Member t = a;
    a = b;
    b = t;
  }
  outPartA = vec4(a.lo, a.hi);
  outUvA = a.uv;
  outTintA = a.shade.rgb;
  outPartB = vec4(b.lo, b.hi);
  outUvB = b.uv;
  outTintB = b.shade.rgb;
  // The segment through the middle of both parts, from their bottom to their top.
  const vec2 lo = min(a.lo, b.lo), hi = max(a.hi, b.hi);
  const vec2 end = vec2(0.5 * (lo.x + hi.x), (gl_VertexIndex & 1) == 0 ? hi.y + kMargin : lo.y - kMargin);
  const vec2 ndc = (end - frame.viewport.zw) / (0.5 * frame.viewport.xy) - 1.0;
  gl_Position = vec4(ndc, a.shade.w, 1.0);
}
