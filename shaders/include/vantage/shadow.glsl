// The sun's shadow map, sampled with a depth comparison (2x2 percentage-closer filtering from the
// sampler's linear filter). `shadow` is CrowdFrameGpu/EnvironmentFrameGpu.shadow: x strength,
// y depth bias, z normal offset. Normal offset plus a small depth bias keep lit surfaces from
// shadowing themselves.

// Where a surface point falls in the shadow map: (u, v, depth - bias). The sun's projection is
// orthographic, so this is affine in the position: a vertex shader may compute it and let the
// rasterizer interpolate it exactly.
vec3 shadowCoord(vec3 worldPos, vec3 normal, mat4 lightViewProj, vec4 shadow) {
  const vec3 ndc = (lightViewProj * vec4(worldPos + normal * shadow.z, 1.0)).xyz;
  return vec3(ndc.xy * 0.5 + 0.5, ndc.z - shadow.y);
}

// How much of the sun the shadow map lets through at coordinate `coord` (1: all, 0: none).
float sunVisibility(sampler2DShadow shadowMap, vec3 coord, vec4 shadow) {
  if (shadow.x == 0.0 || coord.z >= 1.0) return 1.0;
  return texture(shadowMap, coord);
}

// How much sunlight reaches the point (1: all; 1 - strength in full shadow).
float sunLightAt(sampler2DShadow shadowMap, vec3 coord, vec4 shadow) {
  return mix(1.0, sunVisibility(shadowMap, coord, shadow), shadow.x);
}

float sunLight(sampler2DShadow shadowMap, vec3 worldPos, vec3 normal, mat4 lightViewProj, vec4 shadow) {
  return sunLightAt(shadowMap, shadowCoord(worldPos, normal, lightViewProj, shadow), shadow);
}
