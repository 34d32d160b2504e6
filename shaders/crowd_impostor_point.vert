#version 460
// Far characters a few pixels tall (crowd_map.comp chose them, their square wholly in view): one
// point sprite each instead of a quad's two triangles, around the part of the tile the character
// covers and as wide as its larger side; the fragment shader places that part in the square and
// cuts the rest away. Same atlas tile, covered part and tint as crowd_impostor.vert.
#extension GL_GOOGLE_include_directive : require
#include "vantage/gpu_types.h"

layout(std140, set = 0, binding = 0) uniform Frame { CrowdFrameGpu frame; };
// The draw list, quads and tiles as texels (impostor.glsl): lavapipe loads a storage buffer lane
// by lane, component by component, but fetches texels in vector code.
layout(set = 0, binding = 1) uniform usamplerBuffer drawListTexels;  // uvec2 per entry
layout(set = 0, binding = 2) uniform samplerBuffer quadTexels;
layout(set = 0, binding = 4) uniform samplerBuffer tileTexels;
layout(set = 0, binding = 5) uniform usamplerBuffer quadTexelsUint;

layout(location = 0) flat out vec4 outTile;   // the tile's uv corners: lo.xy, hi.xy
layout(location = 1) flat out vec2 outScale;  // the square's side over the quad's width, height
layout(location = 2) flat out vec3 outTint;   // sRGB-encoded, as the atlas

#include "vantage/lod_colors.glsl"
#include "vantage/srgb.glsl"
#include "vantage/impostor.glsl"

void main() {
  // One vertex per character: firstVertex is where the bucket's points start in the draw list
  // (in the shadow pass, its casters': crowd_map.comp).
  const ImpostorOnScreen s = impostorOnScreen(texelFetch(drawListTexels, gl_VertexIndex).y);
  // The square around the part of the frame the tile covers.
  const float side = 2.0 * max(s.halfSize.x, s.halfSize.y) + 1.0;  // a pixel more: no gaps at the edges
  gl_PointSize = side;
  outScale = vec2(side) / max(2.0 * s.halfSize, vec2(1e-3));
  outTile = s.tile;
  outTint = s.tint;
  gl_Position = s.clip;
}
