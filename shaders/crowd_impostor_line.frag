#version 460
// A far character's line sprite (crowd_impostor_line.vert): the covered part gets its tile, as
// crowd_impostor_point.frag; the line's spare width and the tile's empty texels are cut out.
#extension GL_GOOGLE_include_directive : require
#include "vantage/gpu_types.h"
#include "vantage/srgb.glsl"

layout(set = 0, binding = 3) uniform sampler2D atlas;

layout(location = 0) flat in vec4 inTile;
layout(location = 1) flat in vec4 inPart;
layout(location = 2) flat in vec3 inTint;
layout(location = 0) out vec4 outColor;

void main() {
  const vec2 local = (gl_FragCoord.xy - inPart.xy) * inPart.zw + 0.5;  // in the part: 0..1, v down
  if (any(notEqual(local, clamp(local, 0.0, 1.0)))) discard;
  const vec4 texel = texture(atlas, mix(inTile.xy, inTile.zw, local));
  if (texel.a < 0.5) discard;
  outColor = vec4(targetColorFromSrgb(texel.rgb * inTint), 1.0);
}
