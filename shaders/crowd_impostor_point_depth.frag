#version 460
// Point-sprite impostors into the shadow map: the quad's part of the square, cut to the tile's
// silhouette (crowd_impostor_point.frag without the colour).
#extension GL_GOOGLE_include_directive : require
layout(set = 0, binding = 3) uniform sampler2D atlas;
#include "vantage/impostor_point.glsl"

layout(location = 0) flat in vec4 inTile;
layout(location = 1) flat in vec2 inScale;
layout(location = 2) flat in vec3 inTint;  // unused: the vertex shader is shared with the colour pass

void main() {
  vec2 uv;
  if (!pointSpriteUv(inTile, inScale, uv) || texture(atlas, uv).a < 0.5) discard;
}
