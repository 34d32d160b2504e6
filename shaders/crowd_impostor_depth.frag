#version 460
// Impostors into the shadow map: the tile's alpha cuts the quad to the character's silhouette.
layout(set = 0, binding = 3) uniform sampler2D atlas;

layout(location = 0) in vec2 inUv;
layout(location = 1) in vec3 inTint;  // unused: the vertex shader is shared with the colour pass

void main() {
  if (texture(atlas, inUv).a < 0.5) discard;
}
