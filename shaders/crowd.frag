#version 460
// Crowd meshes without shadows (vantage/crowd_shade.glsl).
#extension GL_GOOGLE_include_directive : require
#include "vantage/crowd_shade.glsl"
