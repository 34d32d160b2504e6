#version 460
// Far characters as line sprites (FarSpriteClassGpu): a wide line through the middle of the
// tile's covered part, from half a pixel below it to half a pixel above; the draw's line width
// (its class) is at least a pixel wider than the part (a pair's: than both parts together). lavapipe rasterizes the line as one
// rectangle, which a point sprite's square exceeds by the part's height less its width. A pair
// of neighbours (crowd_pair.comp) is one line around both parts, the fragment shader choosing
// the member by x. Two vertices per draw-list entry (x the partner's slot or VANTAGE_NONE, y the
// slot); otherwise as crowd_impostor_point.vert.
#extension GL_GOOGLE_include_directive : require
#include "vantage/gpu_types.h"

layout(std140, set = 0, binding = 0) uniform Frame { CrowdFrameGpu frame; };
layout(set = 0, binding = 1) uniform usamplerBuffer drawListTexels;  // uvec2 per entry
layout(set = 0, binding = 2) uniform samplerBuffer quadTexels;
layout(set = 0, binding = 3) uniform sampler2D atlasForSize;  // the atlas; only its size here
layout(set = 0, binding = 4) uniform samplerBuffer tileTexels;
layout(set = 0, binding = 5) uniform usamplerBuffer quadTexelsUint;

// Per member, the left one (a) first: the tile's uv corners (lo.xy, hi.xy), the covered part on
// screen (centre in pixels, 1 / size), the tint (sRGB-encoded, as the atlas); where b starts.
layout(location = 0) flat out vec4 outTileA;
layout(location = 1) flat out vec4 outPartA;
layout(location = 2) flat out vec3 outTintA;
layout(location = 3) flat out vec4 outTileB;
layout(location = 4) flat out vec4 outPartB;
layout(location = 5) flat out vec3 outTintB;
layout(location = 6) flat out float outSplit;  // pixels (x): b from there on

#include "vantage/lod_colors.glsl"
#include "vantage/srgb.glsl"
#include "vantage/impostor.glsl"

struct Member {
  vec4 tile, part;  // as the outputs
  vec3 tint;
  vec2 lo, hi;      // the part's corners (pixels)
  vec4 clip;        // its centre (clip space)
};

Member member(uint slot) {
  const ImpostorOnScreen s = impostorOnScreen(slot, vec2(textureSize(atlasForSize, 0)));
  const vec2 center = impostorViewportPixels(s.clip) + frame.viewport.zw;  // in the framebuffer
  Member m;
  m.tile = s.tile;
  m.part = vec4(center, vec2(0.5) / max(s.halfSize, vec2(1e-3)));
  m.tint = s.tint;
  m.lo = center - s.halfSize;
  m.hi = center + s.halfSize;
  m.clip = s.clip;
  return m;
}

void main() {
  const uvec2 entry = texelFetch(drawListTexels, gl_VertexIndex >> 1).xy;
  const bool pair = entry.x != VANTAGE_NONE;
  Member a = member(entry.y);
  Member b = pair ? member(entry.x) : a;
  if (b.part.x < a.part.x) {
    const Member t = a;
    a = b;
    b = t;
  }
  outTileA = a.tile;
  outPartA = a.part;
  outTintA = a.tint;
  outTileB = b.tile;
  outPartB = b.part;
  outTintB = b.tint;
  outSplit = pair ? 0.5 * (a.part.x + b.part.x) : 1e30;
  // The segment through the middle of both parts, from half a pixel below to half a pixel above.
  const vec2 lo = min(a.lo, b.lo), hi = max(a.hi, b.hi);
  const vec2 end = vec2(0.5 * (lo.x + hi.x), (gl_VertexIndex & 1) == 0 ? hi.y + 0.5 : lo.y - 0.5);
  const vec2 ndc = (end - frame.viewport.zw) / (0.5 * frame.viewport.xy) - 1.0;
  gl_Position = vec4(ndc * a.clip.w, a.clip.zw);
}
