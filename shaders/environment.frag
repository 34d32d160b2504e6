#version 460
// The stands and the pitch: the vertex shader's lighting, the sun shadowed by the crowd where its
// shadow can reach (kShadowed false: the triangles crowd/shadow_receivers.h finds out of reach).
// Relief steps (kRelief): the triangle is the slope through the steps' front edges, and the ray
// from the camera through this point of it meets, behind it, the tread of its step or the riser
// behind that tread, whichever comes first: that surface's colour, and the shadow at that point.
#extension GL_GOOGLE_include_directive : require
#include "vantage/gpu_types.h"

layout(std140, set = 0, binding = 0) uniform Frame { EnvironmentFrameGpu frame; };
layout(set = 0, binding = 2) uniform sampler2DShadow shadowMap;
layout(constant_id = 2) const bool kShadowed = true;
layout(constant_id = 3) const bool kRelief = false;

#include "vantage/shadow.glsl"
#include "vantage/srgb.glsl"

layout(location = 0) in vec3 inShadowCoord;
layout(location = 1) in vec3 inSunlit;     // sRGB-encoded
layout(location = 2) in vec3 inShadowed;   // sRGB-encoded
layout(location = 3) in vec3 inRay;        // relief (environment.vert)
layout(location = 4) in vec3 inRelief;
layout(location = 5) in vec3 inTreadShift;
layout(location = 6) in vec3 inShadowRay;
layout(location = 7) flat in vec3 inTreadSunlit;
layout(location = 8) flat in vec3 inTreadShadowed;
layout(location = 9) flat in float inRowsPerMetre;
layout(location = 0) out vec4 outColor;

void main() {
  // In rows (u out from the first front edge, y up; the slope is y = u) the point is (u, u), and
  // the ray moves by (du, dy) per unit of t (t = 1: as far again as the camera). Step k's tread
  // is y = k, its riser u = k + 1: the ray meets the tread at t = (k - u) / dy (going down), the
  // riser at t = (k + 1 - u) / du (going out), and shows the first (compared without dividing:
  // du * dy < 0).
  const float u = inRelief.x, du = dot(inRay.xz, inRelief.yz), dy = inRay.y * inRowsPerMetre, k = floor(u);
  const bool tread = dy < 0.0 && (du <= 0.0 || (k - u) * du > (k + 1.0 - u) * dy);
  const float along = tread ? dy : du;
  const float t = along != 0.0 ? clamp((tread ? k - u : k + 1.0 - u) / along, 0.0, 4.0) : 0.0;
  const bool showTread = kRelief && tread;
  // One expression: computed into a variable first and then selected, the same sum gave other
  // shadows on lavapipe (Mesa 22.3.6; thinner lit treads; docs/perf/journal.md).
  const vec3 coord =
      kRelief ? inShadowCoord + (tread ? inTreadShift : vec3(0.0)) + t * inShadowRay : inShadowCoord;
  const vec3 sunlit = showTread ? inTreadSunlit : inSunlit, shadowed = showTread ? inTreadShadowed : inShadowed;
  // Out of every shadow's reach: the sunlit colour, the shadow inputs unread.
  const vec3 color = kShadowed ? mix(shadowed, sunlit, sunVisibility(shadowMap, coord, frame.shadow)) : sunlit;
  outColor = vec4(targetColorFromSrgb(color), 1.0);
}
