#version 460
// Instanced crowd draw: gl_InstanceIndex (which includes the bucket's firstInstance) picks a
// draw-list entry (instance, palette slot); the vertex is skinned here with that palette.
#extension GL_GOOGLE_include_directive : require
#include "vantage/gpu_types.h"

layout(std140, set = 0, binding = 0) uniform Frame { CrowdFrameGpu frame; };
// Everything as texels (gpu::createTexelView says why): CrowdVertexGpu as 4 (position, normal,
// weights as floats, joints as uints), InstanceGpu as VANTAGE_INSTANCE_TEXELS, a draw-list
// entry as one uvec2, a palette matrix as 4 columns.
layout(set = 0, binding = 1) uniform samplerBuffer vertexTexels;
layout(set = 0, binding = 2) uniform samplerBuffer instanceTexels;
layout(set = 0, binding = 3) uniform usamplerBuffer drawListTexels;
layout(set = 0, binding = 4) uniform samplerBuffer paletteTexels;
layout(set = 0, binding = 5) uniform usamplerBuffer vertexTexelsUint;

// false: the raster-ceiling variant of `vantage bench` (same triangles, no skinning).
layout(constant_id = 0) const bool kSkin = true;

layout(location = 0) out vec3 outWorldPos;
layout(location = 1) out vec3 outNormal;
layout(location = 2) out vec3 outColor;

#include "vantage/lod_colors.glsl"
#include "vantage/texels.glsl"

void main() {
  const uvec2 entry = texelFetch(drawListTexels, gl_InstanceIndex).xy;
  const int t = VANTAGE_CROWD_VERTEX_TEXELS * gl_VertexIndex;
  const CrowdVertexGpu v = CrowdVertexGpu(texelFetch(vertexTexels, t), texelFetch(vertexTexels, t + 1),
                                          texelFetch(vertexTexels, t + 2), texelFetch(vertexTexelsUint, t + 3));
  const uint base = entry.y * frame.counts.z;
  const uint j[4] = uint[4](v.joints.x & 0xFFFFu, v.joints.x >> 16, v.joints.y & 0xFFFFu,
                            v.joints.y >> 16);
  vec3 p = v.position.xyz, n = v.normal.xyz;
  if (kSkin) {
    p = vec3(0.0);
    n = vec3(0.0);
  }
  for (int i = 0; i < 4 && kSkin; ++i) {
    const float w = v.weights[i];
    if (w == 0.0) continue;
    const mat4 m = texelMatrix(paletteTexels, 4 * int(base + j[i]));
    p += w * (m * vec4(v.position.xyz, 1.0)).xyz;
    n += w * (mat3(m) * v.normal.xyz);
  }
  const int instance = int(entry.x) * VANTAGE_INSTANCE_TEXELS;
  const mat4 placement = texelMatrix(instanceTexels, instance + VANTAGE_INSTANCE_TEXEL_PLACEMENT);
  const vec4 world = placement * vec4(p, 1.0);
  outWorldPos = world.xyz;
  outNormal = mat3(placement) * n;
  // The draw list holds options.z entries per bucket (archetype * VANTAGE_MAX_LODS + lod).
  outColor = lodColorOr(unpackUnorm4x8(v.joints.z).rgb *
                            texelFetch(instanceTexels, instance + VANTAGE_INSTANCE_TEXEL_TINT).rgb,
                        (uint(gl_InstanceIndex) / frame.options.z) % VANTAGE_MAX_LODS);
  gl_Position = frame.viewProj * world;
}
