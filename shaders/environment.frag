#version 460
// The stands and the pitch: the vertex shader's lighting, the sun shadowed by the crowd where its
// shadow can reach (kShadowed false: the triangles crowd/shadow_receivers.h finds out of reach).
#extension GL_GOOGLE_include_directive : require
#include "vantage/gpu_types.h"

layout(std140, set = 0, binding = 0) uniform Frame { EnvironmentFrameGpu frame; };
layout(set = 0, binding = 2) uniform sampler2DShadow shadowMap;
layout(constant_id = 2) const bool kShadowed = true;

#include "vantage/shadow.glsl"
#include "vantage/srgb.glsl"

layout(location = 0) in vec3 inShadowCoord;
layout(location = 1) in vec3 inSunlit;     // sRGB-encoded
layout(location = 2) in vec3 inShadowed;   // sRGB-encoded
layout(location = 0) out vec4 outColor;

void main() {
  // Out of every shadow's reach: the sunlit colour, the shadow inputs unread.
  const vec3 color = kShadowed ? mix(inShadowed, inSunlit, sunVisibility(shadowMap, inShadowCoord, frame.shadow))
                               : inSunlit;
  outColor = vec4(targetColorFromSrgb(color), 1.0);
}
