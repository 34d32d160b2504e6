#version 460
// Crowd meshes into the shadow map: depth only. (lavapipe wants a fragment stage; the inputs
// match the vertex shaders' outputs, unused.)
layout(location = 0) in vec3 inWorldPos;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec3 inColor;

void main() {}
