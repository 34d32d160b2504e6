#version 460
// Static scenery in world space (the stands and the pitch), pulled by index. Lit per vertex
// (flat, static geometry) and its shadow-map coordinate computed here: the fragment shader only
// looks up the sun's shadow (on lavapipe every varying and every per-pixel operation counts).
#extension GL_GOOGLE_include_directive : require
#include "vantage/gpu_types.h"

layout(std140, set = 0, binding = 0) uniform Frame { EnvironmentFrameGpu frame; };
layout(std430, set = 0, binding = 1) readonly buffer Vertices { EnvironmentVertexGpu vertices[]; };

#include "vantage/shadow.glsl"

layout(location = 0) out vec3 outShadowCoord;
layout(location = 1) out vec3 outAmbient;  // base colour x hemisphere ambient
layout(location = 2) out vec3 outSun;      // base colour x sun (unshadowed); 0 facing away

void main() {
  const EnvironmentVertexGpu v = vertices[gl_VertexIndex];
  // Two-sided: the normal faces the viewer.
  vec3 n = v.normal.xyz;
  if (dot(n, frame.cameraPosition.xyz - v.position.xyz) < 0.0) n = -n;
  const float diffuse = max(dot(n, -frame.lightDirection.xyz), 0.0);
  outShadowCoord = shadowCoord(v.position.xyz, n, frame.lightViewProj, frame.shadow);
  outAmbient = v.color.rgb * mix(frame.ambientColor.rgb, frame.skyColor.rgb, 0.5 + 0.5 * n.y);
  outSun = v.color.rgb * frame.lightColor.rgb * (frame.lightColor.w * diffuse);
  gl_Position = frame.viewProj * vec4(v.position.xyz, 1.0);
}
