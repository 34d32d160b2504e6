#version 460
// A far character's line sprite, or a pair's (crowd_impostor_line.vert): the member whose side
// of the split (halfway between their centres; a character alone is both) the pixel lies on; its
// covered part gets its tile, as crowd_impostor_point.frag; the line's spare width and the tile's
// empty texels are cut out.
#extension GL_GOOGLE_include_directive : require
#include "vantage/gpu_types.h"
#include "vantage/srgb.glsl"

layout(set = 0, binding = 3) uniform sampler2D atlas;

layout(location = 0) flat in vec4 inPartA;  // lo.xy, hi.xy (pixels)
layout(location = 1) flat in vec4 inUvA;    // uv = xy * scale (xy) + offset (zw)
layout(location = 2) flat in vec3 inTintA;
layout(location = 3) flat in vec4 inPartB;
layout(location = 4) flat in vec4 inUvB;
layout(location = 5) flat in vec3 inTintB;
layout(location = 0) out vec4 outColor;

void main() {
  const bool b = gl_FragCoord.x >= 0.25 * (inPartA.x + inPartA.z + inPartB.x + inPartB.z);
  const vec4 part = b ? inPartB : inPartA, uv = b ? inUvB : inUvA;
  if (any(lessThan(gl_FragCoord.xy, part.xy)) || any(greaterThan(gl_FragCoord.xy, part.zw))) discard;
  const vec4 texel = texture(atlas, gl_FragCoord.xy * uv.xy + uv.zw);
  if (texel.a < 0.5) discard;
  outColor = vec4(targetColorFromSrgb(texel.rgb * (b ? inTintB : inTintA)), 1.0);
}
