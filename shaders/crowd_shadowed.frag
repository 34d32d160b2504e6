#version 460
// Crowd meshes in the sun's shadow (vantage/crowd_shade.glsl).
#extension GL_GOOGLE_include_directive : require
#define VANTAGE_CROWD_SHADOWS
#include "vantage/crowd_shade.glsl"
