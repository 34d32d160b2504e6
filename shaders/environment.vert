#version 460
// Static scenery in world space (the stands and the pitch), pulled by index. Lit per vertex
// (flat, static geometry) and its shadow-map coordinate computed here: the fragment shader only
// looks up the sun's shadow (on lavapipe every varying and every per-pixel operation counts).
// Relief steps (kRelief, the stands' slopes): the riser's lighting per vertex, the tread's (flat),
// and what the fragment shader needs to find which of the two a pixel shows.
#extension GL_GOOGLE_include_directive : require
#include "vantage/gpu_types.h"

layout(std140, set = 0, binding = 0) uniform Frame { EnvironmentFrameGpu frame; };
// EnvironmentVertexGpu as texels (position, normal, colour): gpu::createTexelView says why.
layout(set = 0, binding = 1) uniform samplerBuffer vertexTexels;
layout(constant_id = 3) const bool kRelief = false;

#include "vantage/shadow.glsl"
#include "vantage/srgb.glsl"

layout(location = 0) out vec3 outShadowCoord;  // relief: a riser's at this point
// The vertex's colour in full sun and in full shadow, sRGB-encoded: the fragment shader blends
// the two by the shadow map's visibility (exact where it is 0 or 1, the blend of the encoded
// colours across a soft edge) and writes the result without encoding it per pixel.
layout(location = 1) out vec3 outSunlit;       // relief: the riser's
layout(location = 2) out vec3 outShadowed;
// Relief: the ray from the camera to this point; the row coordinate and its gradient (x, z, rows
// a metre); the tread's shadow-map coordinate less the riser's; how the coordinate moves along
// the ray (per ray length); the tread's lighting (one material, one normal); rows a metre upward.
layout(location = 3) out vec3 outRay;
layout(location = 4) out vec3 outRelief;
layout(location = 5) out vec3 outTreadShift;
layout(location = 6) out vec3 outShadowRay;
layout(location = 7) flat out vec3 outTreadSunlit;
layout(location = 8) flat out vec3 outTreadShadowed;
layout(location = 9) flat out float outRowsPerMetre;

// A base colour lit from normal `n`: sunlit, and in full shadow.
void light(vec3 color, vec3 n, out vec3 sunlit, out vec3 shadowed) {
  const float diffuse = max(dot(n, -frame.lightDirection.xyz), 0.0);
  const vec3 ambient = color * mix(frame.ambientColor.rgb, frame.skyColor.rgb, 0.5 + 0.5 * n.y);
  const vec3 sun = color * frame.lightColor.rgb * (frame.lightColor.w * diffuse);
  sunlit = encodeSrgb(ambient + sun);
  shadowed = encodeSrgb(ambient + sun * (1.0 - frame.shadow.x));
}

void main() {
  const int t = VANTAGE_ENVIRONMENT_VERTEX_TEXELS * gl_VertexIndex;
  const EnvironmentVertexGpu v =
      EnvironmentVertexGpu(texelFetch(vertexTexels, t), texelFetch(vertexTexels, t + 1), texelFetch(vertexTexels, t + 2));
  const vec3 p = v.position.xyz, toPoint = p - frame.cameraPosition.xyz;
  // Two-sided: the normal faces the viewer (relief steps are one-sided).
  const vec3 n = !kRelief && dot(v.normal.xyz, -toPoint) < 0.0 ? -v.normal.xyz : v.normal.xyz;
  outShadowCoord = shadowCoord(p, n, frame.lightViewProj, frame.shadow);
  light(v.color.rgb, n, outSunlit, outShadowed);
  vec3 treadSunlit, treadShadowed;
  light(v.color.rgb, vec3(0.0, 1.0, 0.0), treadSunlit, treadShadowed);
  outTreadSunlit = kRelief ? treadSunlit : vec3(0.0);
  outTreadShadowed = kRelief ? treadShadowed : vec3(0.0);
  outRay = kRelief ? toPoint : vec3(0.0);
  // The row coordinate grows along the oval's outward normal (-n: a riser faces the pitch).
  outRelief = kRelief ? vec3(v.position.w, -n.xz * v.normal.w) : vec3(0.0);
  outRowsPerMetre = kRelief ? v.color.w : 0.0;
  const vec3 treadCoord = shadowCoord(p, vec3(0.0, 1.0, 0.0), frame.lightViewProj, frame.shadow);
  outTreadShift = kRelief ? treadCoord - outShadowCoord : vec3(0.0);
  outShadowRay = kRelief ? shadowCoord(p, vec3(0.0), frame.lightViewProj, frame.shadow) - frame.shadowCamera.xyz
                         : vec3(0.0);
  gl_Position = frame.viewProj * vec4(p, 1.0);
}
