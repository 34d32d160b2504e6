// Part of vantage/gpu_types.h (include that): the crowd pipeline's tables, per-frame buffers
// and records (render/crowd_*.h).
#ifndef VANTAGE_GPU_TYPES_H
#error "include vantage/gpu_types.h"
#endif

// ---------------------------------------------------------------------------------------------
// Crowd pipeline (render/crowd_renderer.h): cull -> map -> finalize -> stencil+blend -> draw.

// Threads per work group of the crowd passes (one thread per instance / visible character).
#define VANTAGE_CROWD_GROUP_SIZE 64
// Stencil width limit (viewspace/stencil.h kMaxStencilKeys).
#define VANTAGE_MAX_STENCIL 8
// Nodes per skeleton the blend pass keeps in registers/private memory.
#define VANTAGE_MAX_NODES 64
// Levels of detail per archetype; draw bucket = archetype * VANTAGE_MAX_LODS + lod.
#define VANTAGE_MAX_LODS 3
// Weighting modes (viewspace/stencil.h WeightingMode).
#define VANTAGE_WEIGHTS_CONTINUOUS 0u
#define VANTAGE_WEIGHTS_BARYCENTRIC 1u
#define VANTAGE_WEIGHTS_INVERSE_DISTANCE 2u
// Mapping kinds (crowd/crowd.h MappingKind).
#define VANTAGE_MAPPING_RIGID 0u
#define VANTAGE_MAPPING_WAVE 1u

struct CrowdArchetypeGpu {
  uvec4 counts;    // x key views, y nodes, z palette entries, w hull triangles
  uvec4 offsets;   // x first key view, y first station, z first pose transform, w first hull
  uvec4 offsets2;  // x first node (parents), y first palette entry, z first wave sample, w samples
  uvec4 stencil;   // x r, y weighting mode, z LOD count, w first vertex colour... (unused)
  vec4 bound;      // xyz centre (character space), w radius
  vec4 params;     // x timeScale
  vec4 defaultLookAt;     // xyz
  vec4 fallbackDirection; // xyz: the first key view's direction
};
VANTAGE_CHECK_LAYOUT(CrowdArchetypeGpu, 128);
// As texels (crowd_map.comp): the four uvec4s, then the four vec4s.
#define VANTAGE_ARCHETYPE_TEXELS 8
#define VANTAGE_ARCHETYPE_TEXEL_BOUND 4
VANTAGE_CHECK_TEXELS(CrowdArchetypeGpu, VANTAGE_ARCHETYPE_TEXELS);
VANTAGE_CHECK_OFFSET(CrowdArchetypeGpu, bound, VANTAGE_ARCHETYPE_TEXEL_BOUND * 16);
#ifndef __cplusplus
// Archetype i from its uint and float views of the same texels.
CrowdArchetypeGpu fetchArchetype(usamplerBuffer uints, samplerBuffer floats, uint i) {
  const int a = int(i) * VANTAGE_ARCHETYPE_TEXELS, f = a + VANTAGE_ARCHETYPE_TEXEL_BOUND;
  return CrowdArchetypeGpu(texelFetch(uints, a), texelFetch(uints, a + 1), texelFetch(uints, a + 2), texelFetch(uints, a + 3),
                           texelFetch(floats, f), texelFetch(floats, f + 1), texelFetch(floats, f + 2), texelFetch(floats, f + 3));
}
#endif

struct KeyViewGpu {
  vec4 lookAtTime;  // xyz look-at, w sampling time
  vec4 direction;   // xyz unit direction
  uvec4 stations;   // x first station (global), y station count
};
VANTAGE_CHECK_LAYOUT(KeyViewGpu, 48);
#define VANTAGE_KEY_VIEW_TEXELS 3
VANTAGE_CHECK_TEXELS(KeyViewGpu, VANTAGE_KEY_VIEW_TEXELS);

struct StationGpu {
  vec4 distancePose;  // x distance, y pose index (as float bits: uintBitsToFloat)
};
VANTAGE_CHECK_LAYOUT(StationGpu, 16);

struct JointTransformGpu {
  vec4 rotation;     // quaternion x, y, z, w
  vec4 translation;  // xyz
  vec4 scale;        // xyz
};
VANTAGE_CHECK_LAYOUT(JointTransformGpu, 48);

struct PaletteEntryGpu {
  mat4 inverseBind;
  uvec4 node;  // x node index (within the archetype)
};
VANTAGE_CHECK_LAYOUT(PaletteEntryGpu, 80);

// The wave mapping's local path, tabulated: VANTAGE_WAVE_SAMPLES cameras at uniform steps of
// the wave parameter s in [0, 1], interpolated linearly (crowd/crowd.h waveCamera, the same
// arithmetic on both sides): two loads per character instead of a spline's eight keys.
#define VANTAGE_WAVE_SAMPLES 256u

struct WaveSampleGpu {
  vec4 lookAtTime;         // xyz look-at, w sampling time
  vec4 directionDistance;  // xyz unit direction, w distance
  // The far pose (viewspace/stencil.h nearestKeyPose) from this sample to the next: x the pose,
  // y 1 where every camera between the two gets it (an impostor there searches no key views),
  // 0 where the pose changes between them or no sample follows.
  uvec4 farPose;
};
VANTAGE_CHECK_LAYOUT(WaveSampleGpu, 48);
#define VANTAGE_WAVE_SAMPLE_TEXELS 3
#define VANTAGE_WAVE_SAMPLE_TEXEL_FAR_POSE 2
VANTAGE_CHECK_TEXELS(WaveSampleGpu, VANTAGE_WAVE_SAMPLE_TEXELS);
VANTAGE_CHECK_OFFSET(WaveSampleGpu, farPose, VANTAGE_WAVE_SAMPLE_TEXEL_FAR_POSE * 16);

// Placement and its inverse are computed once on the CPU (crowd/crowd.cpp placementMatrix):
// no trigonometry per vertex, and the rigid mapping uses bit-identical matrices on both sides.
struct InstanceGpu {
  mat4 placement;    // g_r: character space -> world
  mat4 inverse;      // world -> character space
  vec4 shape;        // x scale, y phase, z wave width, w azimuth around the wave centre
  uvec4 info;        // x archetype, y mapping kind
  vec4 tint;         // rgb
  vec4 bound;        // world space, conservative over every pose (crowd/reference.h worldBound):
                     // xyz centre, w radius; culling reads only this for characters it drops
};
VANTAGE_CHECK_LAYOUT(InstanceGpu, 192);
// Culling and the map pass fetch an instance as texels of 16 bytes (crowd_map.comp).
#define VANTAGE_INSTANCE_TEXELS 12
#define VANTAGE_INSTANCE_TEXEL_PLACEMENT 0  // four: a mat4
#define VANTAGE_INSTANCE_TEXEL_INVERSE 4    // four
#define VANTAGE_INSTANCE_TEXEL_SHAPE 8
#define VANTAGE_INSTANCE_TEXEL_INFO 9
#define VANTAGE_INSTANCE_TEXEL_TINT 10
#define VANTAGE_INSTANCE_TEXEL_BOUND 11
VANTAGE_CHECK_TEXELS(InstanceGpu, VANTAGE_INSTANCE_TEXELS);
VANTAGE_CHECK_OFFSET(InstanceGpu, placement, VANTAGE_INSTANCE_TEXEL_PLACEMENT * 16);
VANTAGE_CHECK_OFFSET(InstanceGpu, inverse, VANTAGE_INSTANCE_TEXEL_INVERSE * 16);
VANTAGE_CHECK_OFFSET(InstanceGpu, shape, VANTAGE_INSTANCE_TEXEL_SHAPE * 16);
VANTAGE_CHECK_OFFSET(InstanceGpu, info, VANTAGE_INSTANCE_TEXEL_INFO * 16);
VANTAGE_CHECK_OFFSET(InstanceGpu, tint, VANTAGE_INSTANCE_TEXEL_TINT * 16);
VANTAGE_CHECK_OFFSET(InstanceGpu, bound, VANTAGE_INSTANCE_TEXEL_BOUND * 16);

// Persistent per instance across frames: a culled character keeps its local camera.
struct InstanceStateGpu {
  vec4 lookAtTime;         // local camera: xyz look-at, w sampling time
  vec4 directionDistance;  // xyz unit direction, w distance
  uvec4 info;              // x LOD (previous frame, for hysteresis), y visible slot or VANTAGE_NONE,
                           // z 1 once the local camera has been set
};
VANTAGE_CHECK_LAYOUT(InstanceStateGpu, 48);
#define VANTAGE_STATE_TEXELS 3
#define VANTAGE_STATE_TEXEL_INFO 2
VANTAGE_CHECK_TEXELS(InstanceStateGpu, VANTAGE_STATE_TEXELS);
VANTAGE_CHECK_OFFSET(InstanceStateGpu, info, VANTAGE_STATE_TEXEL_INFO * 16);

// One visible character's stencil: entries are (view, station, weight bits, beta bits).
struct StencilGpu {
  uvec4 header;  // x entry count (0 for impostors: header only), y instance index,
                 // z the key pose an impostor shows (stencil.glsl nearestKeyPose)
  uvec4 entries[VANTAGE_MAX_STENCIL];
};
VANTAGE_CHECK_LAYOUT(StencilGpu, 144);

// VkDrawIndexedIndirectCommand, as the GPU writes it. In the per-bucket records of the impostor
// level, instanceCount counts the characters drawn as quads (the map pass: they fill the
// bucket's draw-list entries from the start), firstIndex those drawn as sprites (the map pass;
// their entries, FarSpriteClassGpu, fill the bucket's entries from the end), and vertexOffset the
// sprites that cast a shadow (CrowdCullPush.shadowPixels), listed again in the archetype's caster
// region of the draw list (after the buckets' regions, one per archetype). The point and line
// records finalize writes are VkDrawIndirectCommands in the first four fields.
struct DrawCommandGpu {
  uint indexCount;
  uint instanceCount;
  uint firstIndex;
  int vertexOffset;
  uint firstInstance;
};
VANTAGE_CHECK_LAYOUT(DrawCommandGpu, 20);

// Counters reset every frame.
struct CrowdCountersGpu {
  uvec4 visible;         // x visible characters (= slots used), y skinned vertices used,
                         // z characters with a mesh (the blend list's length)
  uvec4 dispatchBlend;   // VkDispatchIndirectCommand for the blend pass (x, y, z), w unused
  uvec4 drawCount;       // x non-empty mesh records, y impostor quad records, z impostor point
                         // records, w the shadow pass's point records (draw counts)
  uvec4 dispatchSkin;    // VkDispatchIndirectCommand for compute skinning: one group per blend-list entry
  uvec4 dispatchMap;     // VkDispatchIndirectCommand for the map pass (reset to (0, 1, 1))
};
VANTAGE_CHECK_LAYOUT(CrowdCountersGpu, 80);

struct CrowdFrameGpu {
  mat4 viewProj;
  vec4 cameraPosition;  // xyz, w runtime t
  vec4 cameraLookAt;    // xyz, w tan(fovY / 2)
  vec4 frustum[6];      // planes, inside: dot(xyz, p) + w >= 0
  vec4 waveCenter;      // xyz
  vec4 wave;            // x azimuth of the look-at around the wave centre
  vec4 lodPixels;       // x, y thresholds of levels 0 and 1, z hysteresis fraction, w the
                        // tallest impostor drawn as a point sprite (pixels; 0: none)
  uvec4 counts;         // x instances, y draw buckets, z palette stride (max entries), w cull on
  vec4 lightDirection;  // as FrameUniforms
  vec4 lightColor;
  vec4 ambientColor;
  vec4 skyColor;
  uvec4 options;        // x the level drawn as impostors (VANTAGE_NONE: none), y stencil override
                        // (0: none; r | weighting mode << 8), z draw-list entries per bucket,
                        // w 1: colour by LOD
  mat4 lightViewProj;   // world -> the sun's shadow map (uv = ndc.xy / 2 + 1/2, depth = ndc.z)
  vec4 shadow;          // x strength (0: no shadows), y depth bias, z normal offset (world units),
                        // w (the shadow pass's frame) the smallest impostor quad that casts a
                        // shadow (ImpostorQuadGpu.size.z; 0 in the colour pass's)
  vec4 viewport;        // x, y this pass's viewport size, z, w its offset in the framebuffer (pixels)
  uvec4 sprites;        // x the line classes in use (FarSpriteClassGpu; 0: every sprite a point),
                        // y 1: neighbours paired (crowd_pair.comp), z, w the impostor atlas's size
                        // (texels)
};
VANTAGE_CHECK_LAYOUT(CrowdFrameGpu, 448);


// One bind-pose vertex of an archetype LOD mesh (vertex pulling).
struct CrowdVertexGpu {
  vec4 position;  // xyz
  vec4 normal;    // xyz
  vec4 weights;
  uvec4 joints;   // x = j0 | j1 << 16, y = j2 | j3 << 16 (palette indices), z = RGBA8 base colour
};
VANTAGE_CHECK_LAYOUT(CrowdVertexGpu, 64);
#define VANTAGE_CROWD_VERTEX_TEXELS 4
VANTAGE_CHECK_TEXELS(CrowdVertexGpu, VANTAGE_CROWD_VERTEX_TEXELS);

// Per draw bucket (archetype, LOD): where its mesh's vertices lie. Each level's vertices are
// contiguous and its indices local to them, so compute skinning can walk a character's level.
struct CrowdBucketGpu {
  uvec4 mesh;  // x first vertex, y vertex count
};
VANTAGE_CHECK_LAYOUT(CrowdBucketGpu, 16);

// Per visible character (palette slot), written by the map pass: what compute skinning does.
struct CrowdSlotGpu {
  uvec4 info;  // x instance, y bucket, z first skinned vertex (VANTAGE_NONE: no room), w count
};
VANTAGE_CHECK_LAYOUT(CrowdSlotGpu, 16);

// A vertex skinned and placed in world space by crowd_skin.comp ("skin once").
struct CrowdSkinnedGpu {
  vec4 position;  // xyz world, w = uintBitsToFloat(packed RGBA8 colour, tint applied)
  vec4 normal;    // xyz world
};
VANTAGE_CHECK_LAYOUT(CrowdSkinnedGpu, 32);
#define VANTAGE_CROWD_SKINNED_TEXELS 2
VANTAGE_CHECK_TEXELS(CrowdSkinnedGpu, VANTAGE_CROWD_SKINNED_TEXELS);

struct CrowdCullPush {
  uint bucketCapacity;  // draw-list entries reserved per bucket (= instance count)
  uint skinnedCapacity; // vertices in the compute-skinning output (0: vertex-shader skinning)
  float shadowPixels;   // the smallest sprite that casts a shadow (ImpostorQuadGpu.size.z)
  uint pad;
};
VANTAGE_CHECK_LAYOUT(CrowdCullPush, 16);
