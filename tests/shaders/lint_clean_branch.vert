#version 460
// Test input for shader_lint_test.cpp: uniform values only in selects, in conditions together with
// per-vertex values, and options as specialization constants. The lint must find nothing.
layout(std140, set = 0, binding = 0) uniform Frame { uvec4 options; vec4 scale; } frame;
layout(std430, set = 0, binding = 1) readonly buffer Data { uint values[]; };
layout(constant_id = 0) const bool kOption = false;
layout(location = 0) out vec3 outColor;

void main() {
  outColor = mix(vec3(0.5), vec3(1.0, 0.0, 0.0), bvec3(frame.options.w != 0u));  // a select
  if (gl_VertexIndex > 2 && frame.scale.x > 1.0) outColor *= 0.5;  // per vertex first (glslang
                                                                   // branches on the left operand)
  if (values[gl_VertexIndex] > frame.options.x) outColor.y = 1.0;                   // buffer data
  for (uint i = 0u; i < values[0]; ++i) outColor.z += 0.1;                           // data-bound loop
  if (kOption) outColor = vec3(0.0);                                                 // specialization
  gl_Position = vec4(outColor, 1.0);
}
