#version 460
// The sky: a grid of VANTAGE_SKY_COLUMNS x VANTAGE_SKY_ROWS quads over the whole screen at the
// far plane, drawn after the scene with depth test LESS_OR_EQUAL and no depth writes, so only
// uncovered pixels shade it. The gradient (horizon to zenith, a glow toward the sun) is
// evaluated per vertex: the fragment shader only writes the interpolated colour.
#extension GL_GOOGLE_include_directive : require
#include "vantage/gpu_types.h"

layout(std140, set = 0, binding = 0) uniform Frame { EnvironmentFrameGpu frame; };

layout(location = 0) out vec3 outColor;

void main() {
  const uint quad = uint(gl_VertexIndex) / 6u, corner = uint(gl_VertexIndex) % 6u;
  const uvec2 offsets[6] = uvec2[6](uvec2(0, 0), uvec2(1, 0), uvec2(1, 1), uvec2(0, 0), uvec2(1, 1), uvec2(0, 1));
  const uvec2 cell = uvec2(quad % VANTAGE_SKY_COLUMNS, quad / VANTAGE_SKY_COLUMNS) + offsets[corner];
  const vec2 ndc = vec2(cell) / vec2(VANTAGE_SKY_COLUMNS, VANTAGE_SKY_ROWS) * 2.0 - 1.0;
  const vec4 far = frame.inverseViewProj * vec4(ndc, 1.0, 1.0);
  const vec3 d = normalize(far.xyz / far.w - frame.cameraPosition.xyz);
  const float up = clamp(d.y, 0.0, 1.0);
  const vec3 sky = mix(frame.skyHorizon.rgb, frame.skyZenith.rgb, up * (2.0 - up));
  const float sun = pow(max(dot(d, -frame.lightDirection.xyz), 0.0), 8.0);
  outColor = sky + frame.lightColor.rgb * (0.25 * sun);
  gl_Position = vec4(ndc, 1.0, 1.0);
}
