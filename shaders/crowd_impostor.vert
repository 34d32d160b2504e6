#version 460
// Far characters: a camera-facing quad (rotating about +Y) textured with the atlas tile of the
// character's dominant key pose seen from the nearest of VANTAGE_IMPOSTOR_YAW_BINS directions,
// so a crest of arms-up spectators still reads from the far end of the stadium.
#extension GL_GOOGLE_include_directive : require
#include "vantage/gpu_types.h"

layout(std140, set = 0, binding = 0) uniform Frame { CrowdFrameGpu frame; };
layout(std430, set = 0, binding = 1) readonly buffer Instances { InstanceGpu instances[]; };
layout(std430, set = 0, binding = 2) readonly buffer DrawList { uvec2 drawList[]; };
layout(std430, set = 0, binding = 3) readonly buffer Stencils { StencilGpu stencils[]; };
layout(std430, set = 0, binding = 7) readonly buffer Impostors { ImpostorArchetypeGpu impostors[]; };
layout(std430, set = 0, binding = 9) readonly buffer Rows { ImpostorRowGpu rows[]; };
layout(set = 0, binding = 8) uniform sampler2D atlasForSize;  // the atlas; only its size here

layout(location = 0) out vec2 outUv;
layout(location = 1) out vec3 outTint;  // sRGB-encoded, as the atlas

#include "vantage/lod_colors.glsl"
#include "vantage/srgb.glsl"

void main() {
  // Four corners per character (two indexed triangles), the bucket's characters in one instance.
  const uvec2 entry = drawList[uint(gl_VertexIndex) / 4u];
  const InstanceGpu inst = instances[entry.x];
  const uint archetype = inst.info.x;
  const ImpostorArchetypeGpu imp = impostors[archetype];

  // The key pose, chosen once per character by culling (stencil.glsl nearestKeyPose).
  const uint row = imp.rows.x + stencils[entry.y].header.z;
  const ImpostorRowGpu tile = rows[row];
  // The yaw bin: where the camera is, seen from the character (character faces +Z).
  const vec3 eye = (inst.inverse * vec4(frame.cameraPosition.xyz, 1.0)).xyz - tile.frame.xyz;
  // Straight above the character the yaw is undefined: any bin will do, keep it defined.
  const float yaw = abs(eye.x) + abs(eye.z) > 1e-6 ? atan(eye.x, eye.z) : 0.0;
  const uint bin = uint(mod(round(yaw / (6.28318530718 / float(VANTAGE_IMPOSTOR_YAW_BINS))),
                            float(VANTAGE_IMPOSTOR_YAW_BINS)));

  const vec2 corners[4] = vec2[4](vec2(-0.5, -0.5), vec2(0.5, -0.5), vec2(0.5, 0.5), vec2(-0.5, 0.5));
  const vec2 c = corners[uint(gl_VertexIndex) % 4u];
  const vec3 center = (inst.placement * vec4(tile.frame.xyz, 1.0)).xyz;
  const vec3 toCamera = frame.cameraPosition.xyz - center;
  vec3 right = cross(vec3(0.0, 1.0, 0.0), toCamera);
  right = length(right) > 1e-6 ? normalize(right) : vec3(1.0, 0.0, 0.0);
  const vec3 world = center + (c.x * tile.frame.w * right + c.y * tile.size.x * vec3(0.0, 1.0, 0.0)) *
                                 inst.shape.x;
  // Half a texel inside the tile, so linear filtering never reaches the neighbouring tile.
  const vec2 inset = vec2(0.5) / vec2(textureSize(atlasForSize, 0));
  const vec2 lo = vec2(float(bin) / float(VANTAGE_IMPOSTOR_YAW_BINS), float(row) / float(imp.rows.y)) + inset;
  const vec2 hi = vec2(float(bin + 1u) / float(VANTAGE_IMPOSTOR_YAW_BINS), float(row + 1u) / float(imp.rows.y)) - inset;
  outUv = mix(lo, hi, vec2(c.x + 0.5, 0.5 - c.y));
  outTint = encodeSrgb(frame.options.w != 0u ? lodColor(2u) : inst.tint.rgb);
  gl_Position = frame.viewProj * vec4(world, 1.0);
}
