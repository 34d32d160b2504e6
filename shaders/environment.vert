#version 460
// Static scenery in world space (the stands and the pitch), pulled by index. Lit per vertex
// (flat, static geometry) and its shadow-map coordinate computed here: the fragment shader only
// looks up the sun's shadow (on lavapipe every varying and every per-pixel operation counts).
#extension GL_GOOGLE_include_directive : require
#include "vantage/gpu_types.h"

layout(std140, set = 0, binding = 0) uniform Frame { EnvironmentFrameGpu frame; };
// EnvironmentVertexGpu as texels (position, normal, colour): gpu::createTexelView says why.
layout(set = 0, binding = 1) uniform samplerBuffer vertexTexels;

#include "vantage/shadow.glsl"
#include "vantage/srgb.glsl"

layout(location = 0) out vec3 outShadowCoord;
// The vertex's colour in full sun and in full shadow, sRGB-encoded: the fragment shader blends
// the two by the shadow map's visibility (exact where it is 0 or 1, the blend of the encoded
// colours across a soft edge) and writes the result without encoding it per pixel.
layout(location = 1) out vec3 outSunlit;
layout(location = 2) out vec3 outShadowed;

void main() {
  const int t = 3 * gl_VertexIndex;
  const EnvironmentVertexGpu v =
      EnvironmentVertexGpu(texelFetch(vertexTexels, t), texelFetch(vertexTexels, t + 1), texelFetch(vertexTexels, t + 2));
  // Two-sided: the normal faces the viewer.
  vec3 n = v.normal.xyz;
  if (dot(n, frame.cameraPosition.xyz - v.position.xyz) < 0.0) n = -n;
  const float diffuse = max(dot(n, -frame.lightDirection.xyz), 0.0);
  outShadowCoord = shadowCoord(v.position.xyz, n, frame.lightViewProj, frame.shadow);
  const vec3 ambient = v.color.rgb * mix(frame.ambientColor.rgb, frame.skyColor.rgb, 0.5 + 0.5 * n.y);
  const vec3 sun = v.color.rgb * frame.lightColor.rgb * (frame.lightColor.w * diffuse);
  outSunlit = encodeSrgb(ambient + sun);
  outShadowed = encodeSrgb(ambient + sun * (1.0 - frame.shadow.x));
  gl_Position = frame.viewProj * vec4(v.position.xyz, 1.0);
}
