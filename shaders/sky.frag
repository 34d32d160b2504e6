#version 460
// The sky's colour, from the vertex shader.
layout(location = 0) in vec3 inColor;
layout(location = 0) out vec4 outColor;

void main() { outColor = vec4(inColor, 1.0); }
