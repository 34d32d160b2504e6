#version 460
// Point-sprite impostors into the shadow map: the quad's part of the square, cut to the tile's
// silhouette (crowd_impostor_point.frag without the colour).
layout(set = 0, binding = 3) uniform sampler2D atlas;

layout(location = 0) flat in vec4 inTile;
layout(location = 1) flat in vec2 inScale;
layout(location = 2) flat in vec3 inTint;  // unused: the vertex shader is shared with the colour pass

void main() {
  const vec2 local = (gl_PointCoord - 0.5) * inScale + 0.5;
  const float alpha = texture(atlas, mix(inTile.xy, inTile.zw, clamp(local, 0.0, 1.0))).a;
  if (alpha < 0.5 || any(notEqual(local, clamp(local, 0.0, 1.0)))) discard;
}
