#version 460
// Per visible character (crowd_cull.comp's list; slot = invocation): LOD choice with hysteresis,
// path mapping (global camera -> local camera), compaction into per-(archetype, LOD) draw lists,
// and for far characters the nearest key pose and their impostor quad. Characters with a mesh
// join the blend list: crowd_blend.comp computes their stencils. Mirrors crowd/reference.cpp and
// viewspace/stencil.cpp; tests compare the two.
#extension GL_GOOGLE_include_directive : require
#include "vantage/gpu_types.h"

layout(local_size_x = VANTAGE_CROWD_GROUP_SIZE) in;

layout(std140, set = 0, binding = 0) uniform Frame { CrowdFrameGpu frame; };
layout(std430, set = 0, binding = 4) readonly buffer Hull { uvec4 hull[]; };
layout(std430, set = 0, binding = 7) buffer States { InstanceStateGpu states[]; };
layout(std430, set = 0, binding = 8) writeonly buffer Stencils { StencilGpu stencils[]; };
layout(std430, set = 0, binding = 9) buffer Buckets { DrawCommandGpu buckets[]; };
layout(std430, set = 0, binding = 10) writeonly buffer DrawList { uvec2 drawList[]; };
layout(std430, set = 0, binding = 11) buffer Counters { CrowdCountersGpu counters; };
layout(std430, set = 0, binding = 13) writeonly buffer Slots { CrowdSlotGpu slots[]; };
layout(std430, set = 0, binding = 16) writeonly buffer Quads { ImpostorQuadGpu quads[]; };
layout(std430, set = 0, binding = 17) writeonly buffer BlendList { uint blendList[]; };

layout(push_constant) uniform Push { CrowdCullPush push; };
// The static per-instance, wave-path and atlas-row data as texels (float and uint views of the
// same bytes), not storage buffers: lavapipe loads a storage buffer lane by lane, component by
// component, but fetches texels in vector code (the compute passes of 100,000 characters:
// 16.2-17.0 -> 10.4-10.6 ms). InstanceGpu: VANTAGE_INSTANCE_TEXELS (gpu_types.h says which is
// which); CrowdArchetypeGpu 8, WaveSampleGpu 3, ImpostorRowGpu 2 (their vec4s in order).
layout(set = 0, binding = 1) uniform usamplerBuffer archetypeTexelsUint;
layout(set = 0, binding = 21) uniform samplerBuffer archetypeTexels;
layout(set = 0, binding = 5) uniform samplerBuffer waveTexels;
layout(set = 0, binding = 6) uniform samplerBuffer instanceTexels;
layout(set = 0, binding = 15) uniform samplerBuffer rowTexels;
layout(set = 0, binding = 19) uniform usamplerBuffer instanceTexelsUint;
layout(set = 0, binding = 20) uniform usamplerBuffer waveTexelsUint;
// Read as texels too, though written: the states (InstanceStateGpu, 3 texels; this pass writes
// them as storage, each invocation its own), culling's visible list, and the per-bucket
// (CrowdBucketGpu) and per-archetype (ImpostorArchetypeGpu) tables, one texel each.
layout(set = 0, binding = 23) uniform usamplerBuffer stateTexelsUint;
layout(set = 0, binding = 24) uniform usamplerBuffer visibleTexels;
layout(set = 0, binding = 25) uniform usamplerBuffer bucketInfoTexels;
layout(set = 0, binding = 26) uniform usamplerBuffer impostorTexels;
layout(set = 0, binding = 27) uniform samplerBuffer tileTexels;  // ImpostorTileGpu
// Per archetype with wave poses, its far-pose table (ImpostorArchetypeGpu.rows.z): the row a far
// character shows at each step of its wave path.
layout(set = 0, binding = 35) uniform usamplerBuffer farPoseTexels;
// The sprites as this frame's camera sees them, for crowd_pair.comp and the line sprites.
layout(std430, set = 0, binding = 33) writeonly buffer FarSprites { FarSpriteGpu sprites[]; };
vec4 instanceTexel(uint index, int texel) { return texelFetch(instanceTexels, int(index) * VANTAGE_INSTANCE_TEXELS + texel); }
#include "vantage/texels.glsl"
mat4 instanceMatrix(uint index, int first) {
  return texelMatrix(instanceTexels, int(index) * VANTAGE_INSTANCE_TEXELS + first);
}

#include "vantage/crowd_map.glsl"
#include "vantage/srgb.glsl"
#include "vantage/view_space_texels.glsl"
#include "vantage/stencil.glsl"
#include "vantage/lod_colors.glsl"
#include "vantage/impostor_sprite.glsl"

// A far character's frame on screen: the side of its square in pixels (twice the height its top
// half spans, a pixel spare; +inf where the frame's centre or top lies behind the camera), which
// the shadow pass compares with its smallest caster (ImpostorQuadGpu.size.z); and whether it is
// drawn as one sprite (a point or a line: FarSpriteClassGpu): at most lodPixels.w tall with its
// square wholly in view, as a point outside the view is dropped whole (one crossing the view's
// edge stays a quad). The sprite's square, around the tile's covered part (any tile), lies within
// the frame's square of side width + height, itself within the margin below (the frame's larger
// side on each side of the centre).
float impostorPixels(ImpostorQuadGpu q, out bool sprite) {
  const vec4 c = frame.viewProj * vec4(q.center.xyz, 1.0);
  const float extent = max(q.size.x, q.size.y);  // the frame square's side (world): the sprite's at most
  const vec4 t = frame.viewProj * vec4(q.center.xyz + vec3(0.0, 0.5 * extent, 0.0), 1.0);
  const float side = 2.0 * abs(t.y / t.w - c.y / c.w) + 4.0 / frame.viewport.y;  // NDC (y), a pixel spare
  const vec2 margin = vec2(side * frame.viewport.y / frame.viewport.x, side);     // the whole side
  const bool inFront = c.w > 0.0 && t.w > 0.0;
  const float pixels = inFront ? side * 0.5 * frame.viewport.y : uintBitsToFloat(0x7f800000u);
  sprite = inFront && pixels <= frame.lodPixels.w && all(lessThan(abs(c.xy / c.w) + margin, vec2(1.0)));
  return pixels;
}

void main() {
  const uint slot = gl_GlobalInvocationID.x;
  if (slot >= counters.visible.x) return;
  const uint index = texelFetch(visibleTexels, int(slot)).x;
  const vec4 bound = instanceTexel(index, VANTAGE_INSTANCE_TEXEL_BOUND);
  const uvec4 info = texelFetch(instanceTexelsUint, int(index) * VANTAGE_INSTANCE_TEXELS + 9);
  const mat4 placement = instanceMatrix(index, VANTAGE_INSTANCE_TEXEL_PLACEMENT);

  const CrowdArchetypeGpu arch = fetchArchetype(archetypeTexelsUint, archetypeTexels, info.x);
  const uvec4 state = texelFetch(stateTexelsUint, int(index) * VANTAGE_STATE_TEXELS + VANTAGE_STATE_TEXEL_INFO);

  const uint lod = chooseLod(projectedRadius(bound.xyz, bound.w), state.z != 0u ? state.x : 0u, arch.stencil.z);
  uint pathSample;
  float pathParam;
  LocalCamera cam = mapCamera(index, info.y, arch, pathSample, pathParam);
  states[index].lookAtTime = vec4(cam.lookAt, cam.time);
  states[index].directionDistance = vec4(cam.direction, cam.distance);
  states[index].info = uvec4(lod, slot, 1u, 0u);

  const bool impostor = lod == frame.options.x;
  bool sprite = false;  // an impostor drawn as a sprite (a point or a line)
  float pixels = 0.0;  // an impostor's frame on screen (ImpostorQuadGpu.size.z)
  if (impostor) {  // a far character shows one atlas row: no weights, no blend (header only)
    // On the wave, with wave poses, the row of its own blended pose (the table's entry for its
    // path parameter); else its nearest key pose, which along the wave's path usually holds from
    // sample to sample (tabulated with them). Either way known: no key view is searched.
    const uvec4 rows = texelFetch(impostorTexels, int(info.x));
    const bool wavePose = info.y == VANTAGE_MAPPING_WAVE && rows.w != 0u;
    const uint step = uint(pathParam * float(VANTAGE_FAR_POSE_STEPS - 1u) + 0.5);
    const uint tabled = texelFetch(farPoseTexels, int(rows.z + step)).x;
    const uvec2 known = texelFetch(waveTexelsUint, int(pathSample) * VANTAGE_WAVE_SAMPLE_TEXELS + VANTAGE_WAVE_SAMPLE_TEXEL_FAR_POSE).xy;
    const uint searched = nearestKeyPose(arch, cam, wavePose || known.y != 0u ? 0u : arch.counts.x);
    const uint pose = wavePose ? tabled : known.y != 0u ? known.x : searched;
    stencils[slot].header = uvec4(0u, index, pose, 0u);
    // Its quad: the pose's frame placed in the world (placements turn about +Y and scale).
    const uint row = rows.x + pose;
    const ImpostorRowGpu tile = fetchImpostorRow(rowTexels, row);
    const float scale = instanceTexel(index, VANTAGE_INSTANCE_TEXEL_SHAPE).x;
    ImpostorQuadGpu q;
    q.center = vec4((placement * vec4(tile.frame.xyz, 1.0)).xyz, atan(placement[2].x, placement[2].z));
    q.size = vec4(tile.frame.w * scale, tile.size.x * scale, 0.0, 0.0);
    q.tile = uvec4(row, packUnorm4x8(vec4(encodeSrgb(instanceTexel(index, VANTAGE_INSTANCE_TEXEL_TINT).rgb), 1.0)), 0u, 0u);
    pixels = impostorPixels(q, sprite);
    q.size.z = pixels;
    q.tile.z = sprite ? 1u : 0u;  // crowd_pair.comp classes the sprites
    quads[slot] = q;
    if (sprite) {  // as the sprites' vertex shaders place it (impostorOnScreen)
      const ImpostorOnScreen s = impostorOnScreen(q);
      const vec2 c = impostorViewportPixels(s.clip);
      sprites[slot] = FarSpriteGpu(vec4(c - s.halfSize, c + s.halfSize), s.tile, vec4(s.tint, s.clip.z / s.clip.w));
    }
  } else {
    blendList[atomicAdd(counters.visible.z, 1u)] = slot;
  }

  const uint bucket = info.x * VANTAGE_MAX_LODS + lod;
  // Compute skinning: room for this character's vertices (none left: it is not drawn).
  uint first = VANTAGE_NONE;
  const uint count = texelFetch(bucketInfoTexels, int(bucket)).y;  // mesh.y
  if (push.skinnedCapacity != 0u && !impostor) {
    first = atomicAdd(counters.visible.y, count);
    if (first > push.skinnedCapacity || count > push.skinnedCapacity - first) first = VANTAGE_NONE;  // full
  }
  slots[slot].info = uvec4(index, bucket, first, count);
  if (push.skinnedCapacity != 0u && !impostor && first == VANTAGE_NONE) return;
  if (sprite) {  // listed by crowd_place.comp, once classed and placed; counted (characters) here
    atomicAdd(buckets[bucket].firstIndex, 1u);
    // Those large enough to cast a shadow again, in the archetype's caster region, for the
    // shadow pass (the others' shadows fall a pixel or two beside them: CrowdRenderOptions).
    if (pixels >= push.shadowPixels) {
      const uint c = uint(atomicAdd(buckets[bucket].vertexOffset, 1));
      drawList[(frame.counts.y + info.x) * push.bucketCapacity + c] = uvec2(index, slot);
    }
    return;
  }
  const uint k = atomicAdd(buckets[bucket].instanceCount, 1u);
  drawList[bucket * push.bucketCapacity + k] = uvec2(index, slot);
}
