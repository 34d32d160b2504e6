#version 460
// Test input for shader_lint_test.cpp: three branches on uniform values alone, which lavapipe
// (Mesa 22.3) inlines and recompiles at every bind. The lint must find all three.
layout(std140, set = 0, binding = 0) uniform Frame { uvec4 options; vec4 scale; } frame;
layout(push_constant) uniform Push { uint mode; } push;
layout(location = 0) out vec3 outColor;

vec3 shade(uint k) { return vec3(float(k) * 0.25); }

void main() {
  outColor = vec3(0.5);
  if (frame.options.w != 0u) outColor = vec3(1.0, 0.0, 0.0);               // 1: if on a UBO field
  const float s = frame.scale.x * 2.0;                                       // through a local
  outColor *= s > 1.0 ? shade(uint(gl_VertexIndex)) : vec3(1.0);             // 2: branching ternary
  switch (push.mode) {                                                       // 3: switch on a push constant
    case 1u: outColor.x = 0.0; break;
    default: break;
  }
  gl_Position = vec4(outColor, 1.0);
}
