#version 460
// Directional light with hemisphere ambient, base colour from material factor and texture.
// Two-sided: the normal faces the viewer, so mirrored or open meshes never look inside-out.
#extension GL_GOOGLE_include_directive : require
#include "vantage/gpu_types.h"
#include "vantage/srgb.glsl"

layout(std140, set = 0, binding = 2) uniform Frame { FrameUniforms frame; };
layout(std430, set = 0, binding = 3) readonly buffer Materials { MaterialGpu materials[]; };
// The draw's material's texture: one per descriptor set (render/character_renderer.cpp).
layout(set = 0, binding = 4) uniform sampler2D baseColorTexture;

layout(push_constant) uniform Push { DrawPush push; };
// Untextured materials get their own pipeline (with the white texture bound): on lavapipe even a
// skipped texture fetch costs.
layout(constant_id = 1) const bool kTextured = true;

layout(location = 0) in vec3 inWorldPos;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;
layout(location = 0) out vec4 outColor;

void main() {
  const MaterialGpu material = materials[push.material.x];
  vec4 base = material.baseColor;
  if (kTextured) base *= texture(baseColorTexture, inUv);

  vec3 n = normalize(inNormal);
  const vec3 toCamera = normalize(frame.cameraPosition.xyz - inWorldPos);
  if (dot(n, toCamera) < 0.0) n = -n;
  const vec3 toLight = -frame.lightDirection.xyz;
  const float diffuse = max(dot(n, toLight), 0.0);
  const float up = 0.5 + 0.5 * n.y;
  const vec3 ambient = mix(frame.ambientColor.rgb, frame.skyColor.rgb, up);
  const vec3 lit = base.rgb * (ambient + frame.lightColor.rgb * frame.lightColor.w * diffuse);
  outColor = vec4(targetColor(lit), 1.0);
}
