#version 460
// Horizon-to-zenith gradient with a soft glow toward the sun; cheap per pixel (no pow, no sqrt:
// on lavapipe the sky is a large share of the screen).
#extension GL_GOOGLE_include_directive : require
#include "vantage/gpu_types.h"

layout(std140, set = 0, binding = 0) uniform Frame { EnvironmentFrameGpu frame; };

layout(location = 0) in vec3 inRay;
layout(location = 0) out vec4 outColor;

void main() {
  const vec3 d = inRay * inversesqrt(dot(inRay, inRay));
  const float up = clamp(d.y, 0.0, 1.0);
  vec3 c = mix(frame.skyHorizon.rgb, frame.skyZenith.rgb, up * (2.0 - up));
  float sun = max(dot(d, -frame.lightDirection.xyz), 0.0);
  sun *= sun;
  sun *= sun;
  outColor = vec4(c + frame.lightColor.rgb * (0.25 * sun * sun), 1.0);
}
