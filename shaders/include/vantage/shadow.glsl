// The sun's shadow map, sampled with a depth comparison (2x2 percentage-closer filtering from the
// sampler's linear filter). `frame` is a CrowdFrameGpu or EnvironmentFrameGpu (same fields).
// Normal offset plus a small depth bias keep lit surfaces from shadowing themselves.
float sunLight(sampler2DShadow shadowMap, vec3 worldPos, vec3 normal, mat4 lightViewProj, vec4 shadow) {
  if (shadow.x == 0.0) return 1.0;
  const vec4 clip = lightViewProj * vec4(worldPos + normal * shadow.z, 1.0);
  const vec3 ndc = clip.xyz / clip.w;
  const vec2 uv = ndc.xy * 0.5 + 0.5;
  if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0))) || ndc.z >= 1.0) return 1.0;
  const float lit = texture(shadowMap, vec3(uv, ndc.z - shadow.y));
  return mix(1.0, lit, shadow.x);
}
