#version 460
// Test input for shader_lint_test.cpp: a writeonly buffer read back through a function argument,
// which glslang and spirv-val let through (the SPIR-V loads a NonReadable block: undefined on
// real GPUs, silently fine on lavapipe). The lint must find the read.
layout(local_size_x = 1) in;
struct Item {
  vec4 value;
};
layout(std430, set = 0, binding = 0) writeonly buffer Out { Item items[]; };
layout(std430, set = 0, binding = 1) buffer Result { float result[]; };

float firstComponent(Item item) { return item.value.x; }

void main() {
  items[0].value = vec4(1.0);
  result[0] = firstComponent(items[0]);
}
