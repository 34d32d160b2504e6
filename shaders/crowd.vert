#version 460
// Instanced crowd draw: gl_InstanceIndex (which includes the bucket's firstInstance) picks a
// draw-list entry (instance, palette slot); the vertex is skinned here with that palette.
#extension GL_GOOGLE_include_directive : require
#include "vantage/gpu_types.h"

layout(std140, set = 0, binding = 0) uniform Frame { CrowdFrameGpu frame; };
layout(std430, set = 0, binding = 1) readonly buffer Vertices { CrowdVertexGpu vertices[]; };
layout(std430, set = 0, binding = 2) readonly buffer Instances { InstanceGpu instances[]; };
layout(std430, set = 0, binding = 3) readonly buffer DrawList { uvec2 drawList[]; };
layout(std430, set = 0, binding = 4) readonly buffer Palettes { mat4 palettes[]; };

// false: the raster-ceiling variant of `vantage bench` (same triangles, no skinning).
layout(constant_id = 0) const bool kSkin = true;

layout(location = 0) out vec3 outWorldPos;
layout(location = 1) out vec3 outNormal;
layout(location = 2) out vec3 outColor;

#include "vantage/lod_colors.glsl"


void main() {
  const uvec2 entry = drawList[gl_InstanceIndex];
  const InstanceGpu inst = instances[entry.x];
  const CrowdVertexGpu v = vertices[gl_VertexIndex];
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
    const mat4 m = palettes[base + j[i]];
    p += w * (m * vec4(v.position.xyz, 1.0)).xyz;
    n += w * (mat3(m) * v.normal.xyz);
  }
  const mat4 placement = inst.placement;
  const vec4 world = placement * vec4(p, 1.0);
  outWorldPos = world.xyz;
  outNormal = mat3(placement) * n;
  // The draw list holds options.z entries per bucket (archetype * VANTAGE_MAX_LODS + lod).
  outColor = lodColorOr(unpackUnorm4x8(v.joints.z).rgb * inst.tint.rgb,
                        (uint(gl_InstanceIndex) / frame.options.z) % VANTAGE_MAX_LODS);
  gl_Position = frame.viewProj * world;
}
