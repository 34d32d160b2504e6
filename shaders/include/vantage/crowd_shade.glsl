// Crowd shading: directional light with hemisphere ambient, vertex base colour times tint (lit
// in linear colour, written as vantage/srgb.glsl says). Two-sided, as mesh.frag. With
// VANTAGE_CROWD_SHADOWS defined (crowd_shadowed.frag) the sun is shadowed by the shadow map at
// binding 10.
#extension GL_GOOGLE_include_directive : require
#include "vantage/gpu_types.h"
#include "vantage/srgb.glsl"

layout(std140, set = 0, binding = 0) uniform Frame { CrowdFrameGpu frame; };
#ifdef VANTAGE_CROWD_SHADOWS
layout(set = 0, binding = 10) uniform sampler2DShadow shadowMap;
#include "vantage/shadow.glsl"
#endif

layout(location = 0) in vec3 inWorldPos;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec3 inColor;
layout(location = 0) out vec4 outColor;

void main() {
  vec3 n = normalize(inNormal);
  if (dot(n, frame.cameraPosition.xyz - inWorldPos) < 0.0) n = -n;
  float diffuse = max(dot(n, -frame.lightDirection.xyz), 0.0);
#ifdef VANTAGE_CROWD_SHADOWS
  if (diffuse > 0.0) diffuse *= sunLight(shadowMap, inWorldPos, n, frame.lightViewProj, frame.shadow);
#endif
  const vec3 ambient = mix(frame.ambientColor.rgb, frame.skyColor.rgb, 0.5 + 0.5 * n.y);
  outColor = vec4(targetColor(inColor * (ambient + frame.lightColor.rgb * frame.lightColor.w * diffuse)), 1.0);
}
