#version 460
// Far characters: a camera-facing quad (rotating about +Y) textured with the atlas tile of the
// character's nearest key pose seen from the nearest of VANTAGE_IMPOSTOR_YAW_BINS directions,
// so a crest of arms-up spectators still reads from the far end of the stadium; the quad spans
// only the part of the tile the character covers. Culling placed the quad (ImpostorQuadGpu);
// here it only turns towards this pass's camera (or the sun).
#extension GL_GOOGLE_include_directive : require
#include "vantage/gpu_types.h"

layout(std140, set = 0, binding = 0) uniform Frame { CrowdFrameGpu frame; };
// The draw list, quads and tiles as texels (impostor.glsl): lavapipe loads a storage buffer lane
// by lane, component by component, but fetches texels in vector code.
layout(set = 0, binding = 1) uniform usamplerBuffer drawListTexels;  // uvec2 per entry
layout(set = 0, binding = 2) uniform samplerBuffer quadTexels;
layout(set = 0, binding = 4) uniform samplerBuffer tileTexels;
layout(set = 0, binding = 5) uniform usamplerBuffer quadTexelsUint;

layout(location = 0) out vec2 outUv;
layout(location = 1) out vec3 outTint;  // sRGB-encoded, as the atlas

#include "vantage/lod_colors.glsl"
#include "vantage/srgb.glsl"
#include "vantage/impostor.glsl"

void main() {
  // Four corners per character (two indexed triangles), the bucket's characters in one instance.
  const uvec2 entry = texelFetch(drawListTexels, gl_VertexIndex / 4).xy;
  const ImpostorQuadGpu q = impostorQuad(entry.y);
  if (impostorLeftOut(q)) {
    gl_Position = kLeftOut;
    return;
  }
  const vec2 corners[4] = vec2[4](vec2(0.0, 1.0), vec2(1.0, 1.0), vec2(1.0, 0.0), vec2(0.0, 0.0));
  const vec2 corner = corners[uint(gl_VertexIndex) % 4u];  // x right, y down
  // The quad spans the part of the frame the tile covers, its texels at the level for its size.
  const ImpostorOnScreen s = impostorOnScreen(q);
  const vec3 world = impostorPoint(q, s.right, mix(s.rect.xy, s.rect.zw, corner));
  outUv = mix(s.tile.xy, s.tile.zw, corner);
  outTint = s.tint;
  gl_Position = frame.viewProj * vec4(world, 1.0);
}
