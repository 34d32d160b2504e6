#version 460
// Impostor texel times tint, both sRGB-encoded (the atlas is stored and filtered encoded: the
// product is the encoded product to within rounding); the tile's empty texels are cut out
// (alpha test keeps depth right).
#extension GL_GOOGLE_include_directive : require
#include "vantage/gpu_types.h"
#include "vantage/srgb.glsl"

layout(set = 0, binding = 3) uniform sampler2D atlas;

layout(location = 0) in vec2 inUv;
layout(location = 1) in vec3 inTint;
layout(location = 0) out vec4 outColor;

void main() {
  const vec4 texel = texture(atlas, inUv);
  if (texel.a < 0.5) discard;
  outColor = vec4(targetColorFromSrgb(texel.rgb * inTint), 1.0);
}
