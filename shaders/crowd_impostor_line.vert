#version 460
// Far characters as line sprites (FarSpriteClassGpu): a wide line through the middle of the
// tile's covered part, from half a pixel below it to half a pixel above; the draw's line width
// (its class) is at least a pixel wider than the part. lavapipe rasterizes the line as one
// rectangle, which a point sprite's square exceeds by the part's height less its width. Two
// vertices per draw-list entry; otherwise as crowd_impostor_point.vert.
#extension GL_GOOGLE_include_directive : require
#include "vantage/gpu_types.h"

layout(std140, set = 0, binding = 0) uniform Frame { CrowdFrameGpu frame; };
layout(set = 0, binding = 1) uniform usamplerBuffer drawListTexels;  // uvec2 per entry
layout(set = 0, binding = 2) uniform samplerBuffer quadTexels;
layout(set = 0, binding = 3) uniform sampler2D atlasForSize;  // the atlas; only its size here
layout(set = 0, binding = 4) uniform samplerBuffer tileTexels;
layout(set = 0, binding = 5) uniform usamplerBuffer quadTexelsUint;

layout(location = 0) flat out vec4 outTile;  // the tile's uv corners: lo.xy, hi.xy
layout(location = 1) flat out vec4 outPart;  // the covered part on screen: centre (pixels), 1 / size
layout(location = 2) flat out vec3 outTint;  // sRGB-encoded, as the atlas

#include "vantage/lod_colors.glsl"
#include "vantage/srgb.glsl"
#include "vantage/impostor.glsl"

void main() {
  const ImpostorQuadGpu q = impostorQuad(texelFetch(drawListTexels, gl_VertexIndex >> 1).y);
  const vec3 toCamera = frame.cameraPosition.xyz - q.center.xyz;
  vec4 rect;
  vec2 lo, hi;
  impostorTile(q, toCamera, vec2(textureSize(atlasForSize, 0)), rect, lo, hi);
  vec4 c;
  vec2 halfSize;
  impostorSprite(q, rect, impostorRight(toCamera), c, halfSize);
  const vec2 pixels = 0.5 * frame.viewport.xy;  // NDC -> pixels
  const vec2 ndc = c.xy / c.w;
  outTile = vec4(lo, hi);
  outPart = vec4((ndc + 1.0) * pixels + frame.viewport.zw, vec2(0.5) / max(halfSize, vec2(1e-3)));
  outTint = impostorTint(q);
  const float dy = (halfSize.y + 0.5) / pixels.y * ((gl_VertexIndex & 1) == 0 ? 1.0 : -1.0);
  gl_Position = vec4((ndc + vec2(0.0, dy)) * c.w, c.zw);
}
