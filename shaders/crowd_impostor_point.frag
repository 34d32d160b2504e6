#version 460
// A far character's point sprite: the quad's part of the square gets its tile, as
// crowd_impostor.frag; the rest of the square and the tile's empty texels are cut out.
#extension GL_GOOGLE_include_directive : require
#include "vantage/gpu_types.h"
#include "vantage/impostor_point.glsl"
#include "vantage/srgb.glsl"

layout(set = 0, binding = 3) uniform sampler2D atlas;

layout(location = 0) flat in vec4 inTile;
layout(location = 1) flat in vec2 inScale;
layout(location = 2) flat in vec3 inTint;
layout(location = 0) out vec4 outColor;

void main() {
  vec2 uv;
  if (!pointSpriteUv(inTile, inScale, uv)) discard;
  const vec4 texel = texture(atlas, uv);
  if (texel.a < 0.5) discard;
  outColor = vec4(targetColorFromSrgb(texel.rgb * inTint), 1.0);
}
