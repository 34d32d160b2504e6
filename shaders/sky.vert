#version 460
// The sky: one triangle over the whole screen at the far plane, drawn after the scene with
// depth test LESS_OR_EQUAL and no depth writes, so only uncovered pixels shade it.
#extension GL_GOOGLE_include_directive : require
#include "vantage/gpu_types.h"

layout(std140, set = 0, binding = 0) uniform Frame { EnvironmentFrameGpu frame; };

layout(location = 0) out vec3 outRay;

void main() {
  const vec2 ndc = vec2(float((gl_VertexIndex << 1) & 2), float(gl_VertexIndex & 2)) * 2.0 - 1.0;
  const vec4 far = frame.inverseViewProj * vec4(ndc, 1.0, 1.0);
  outRay = far.xyz / far.w - frame.cameraPosition.xyz;
  gl_Position = vec4(ndc, 1.0, 1.0);
}
