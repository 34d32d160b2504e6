// Every GPU buffer layout, shared by C++ and GLSL: one definition, checked by static_asserts on
// the C++ side. Only vec4, uvec4, mat4 and 32-bit scalars appear (no vec3: its std430 alignment
// differs from its size); scalars that belong with a vec3 ride in its .w. All buffers are std430.
#ifndef VANTAGE_GPU_TYPES_H
#define VANTAGE_GPU_TYPES_H

#ifdef __cplusplus
#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
namespace vantage::gpu {
using vec2 = glm::vec2;
using vec4 = glm::vec4;
using uvec4 = glm::uvec4;
using mat4 = glm::mat4;
using uint = std::uint32_t;
#define VANTAGE_CHECK_LAYOUT(T, size) static_assert(sizeof(T) == (size), #T " size")
// A layout read as texels of 16 bytes (a uniform texel buffer of four floats or uints): its
// texel count, which the shaders' fetches use, is its size.
#define VANTAGE_CHECK_TEXELS(T, texels) static_assert(sizeof(T) == (texels) * 16, #T " texels")
#define VANTAGE_CHECK_OFFSET(T, m, off) static_assert(offsetof(T, m) == (off), #T "." #m)
#else
#define VANTAGE_CHECK_LAYOUT(T, size)
#define VANTAGE_CHECK_OFFSET(T, m, off)
#define VANTAGE_CHECK_TEXELS(T, texels)
#endif

// Work-group size of skin.comp: 64 keeps lavapipe's per-group task overhead small while
// giving thousands of groups for a crowd (lavapipe queues a task per group and waits for all).
#define VANTAGE_SKIN_GROUP_SIZE 64

// Sentinel for "no texture" / "no morph targets".
#define VANTAGE_NONE 0xFFFFFFFFu

// Textures a character renderer holds, the white one included (one descriptor set per slot each:
// render/character_renderer.cpp).
#define VANTAGE_MAX_TEXTURES 16

// One bind-pose vertex, input of skin.comp.
struct SkinVertex {
  vec4 position;  // xyz, w = 1
  vec4 normal;    // xyz, w = 0
  vec4 weights;   // four skin weights summing to 1
  uvec4 joints;   // x = j0 | j1 << 16, y = j2 | j3 << 16 (palette indices), z = primitive, w = 0
};
VANTAGE_CHECK_LAYOUT(SkinVertex, 64);
VANTAGE_CHECK_OFFSET(SkinVertex, joints, 48);

// One skinned vertex, output of skin.comp, pulled by mesh.vert.
struct SkinnedVertexGpu {
  vec4 position;  // xyz model space, w = 1
  vec4 normal;    // xyz model space (normalised), w = 0
};
VANTAGE_CHECK_LAYOUT(SkinnedVertexGpu, 32);

// Per-primitive morph data for skin.comp: deltas of target k for local vertex v live at
// morphDeltas[firstDelta + k * vertexCount + v]; weights at morphWeights[weightOffset + k].
struct SkinPrimitive {
  uint firstVertex;
  uint vertexCount;
  uint firstDelta;
  uint targetCount;  // 0: no morph targets
  uint weightOffset;
  uint pad0;
  uint pad1;
  uint pad2;
};
VANTAGE_CHECK_LAYOUT(SkinPrimitive, 32);

struct MorphDeltaGpu {
  vec4 position;  // xyz, w = 0
  vec4 normal;    // xyz, w = 0
};
VANTAGE_CHECK_LAYOUT(MorphDeltaGpu, 32);

// The texture is the draw's descriptor set's (render/character_renderer.cpp), not in here.
struct MaterialGpu {
  vec4 baseColor;  // linear RGBA factor
};
VANTAGE_CHECK_LAYOUT(MaterialGpu, 16);

// Per-frame constants of the draw pass (uniform buffer, std140-compatible by construction).
struct FrameUniforms {
  mat4 viewProj;
  vec4 cameraPosition;  // xyz world
  vec4 lightDirection;  // xyz: unit direction the light travels (world), w = 0
  vec4 lightColor;      // rgb linear, w = intensity
  vec4 ambientColor;    // rgb linear
  vec4 skyColor;        // rgb linear: hemisphere ambient from above
};
VANTAGE_CHECK_LAYOUT(FrameUniforms, 144);

struct SkinPush {
  uint vertexCount;
  uint pad0;
  uint pad1;
  uint pad2;
};
VANTAGE_CHECK_LAYOUT(SkinPush, 16);

struct DrawPush {
  mat4 model;     // character placement in the world
  uvec4 material; // x = index into the material buffer
};
VANTAGE_CHECK_LAYOUT(DrawPush, 80);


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

// Far characters drawn as one primitive each (sprites) come in classes by their width on
// screen: class c < CrowdFrameGpu.sprites.x is drawn as a wide line of width c + 1 pixels
// (crowd_impostor_line.vert: lavapipe rasterizes a line as one rectangle, the covered part's
// width by its height rather than a point's square), one draw per class; the class after the
// last is drawn as point sprites (wider than any line, or every sprite without lines). The map
// pass flags the sprites (ImpostorQuadGpu.tile.z); per (archetype, class) crowd_pair.comp counts
// the members (a pair of neighbours drawn as one line counts once) and gives each its rank;
// finalize sets where the class starts in the archetype's impostor draw list (from the end: the
// classes in order); crowd_place.comp puts each member there.
#define VANTAGE_MAX_LINE_CLASSES 48u
#define VANTAGE_SPRITE_CLASSES (VANTAGE_MAX_LINE_CLASSES + 1u)  // per archetype: the lines', the points'
struct FarSpriteClassGpu {
  uint count;  // entries: characters, a pair counting once (crowd_pair.comp)
  uint first;  // draw-list entry of the first (finalize)
};
VANTAGE_CHECK_LAYOUT(FarSpriteClassGpu, 8);

// A sprite as this frame's camera sees it, written by the map pass at the sprite's visible slot:
// what crowd_pair.comp pairs by and what the line sprites' vertex shader draws (the vertex stage
// is one thread on lavapipe; the map pass runs on all). Read as texels, three per slot.
struct FarSpriteGpu {
  vec4 part;   // the tile's covered part on screen: lo.xy, hi.xy (pixels in the viewport, y down)
  vec4 uv;     // that part's uv corners in the atlas: lo.xy, hi.xy (impostorTile)
  vec4 shade;  // xyz the tint (sRGB-encoded as the atlas; impostorTint), w the depth (NDC z)
};
VANTAGE_CHECK_LAYOUT(FarSpriteGpu, 48);
#define VANTAGE_FAR_SPRITE_TEXELS 3
VANTAGE_CHECK_TEXELS(FarSpriteGpu, VANTAGE_FAR_SPRITE_TEXELS);

// Static scenery (the stands, the pitch): per-frame constants (uniform buffer).
struct EnvironmentFrameGpu {
  mat4 viewProj;
  mat4 lightViewProj;    // as CrowdFrameGpu
  vec4 cameraPosition;
  vec4 lightDirection;   // xyz unit direction the light travels
  vec4 lightColor;       // rgb, w intensity
  vec4 ambientColor;
  vec4 skyColor;         // hemisphere ambient from above
  vec4 shadow;           // as CrowdFrameGpu
  vec4 shadowCamera;     // xyz the camera's shadow-map coordinate, depth bias included (relief)
};
VANTAGE_CHECK_LAYOUT(EnvironmentFrameGpu, 240);

// One world-space vertex of the static scenery (vertex pulling). Relief steps
// (Material::reliefRise): position.w the row coordinate, normal.w how fast it grows along the
// normal (rows a metre), color.w rows a metre upward (1 / the risers' height).
struct EnvironmentVertexGpu {
  vec4 position;  // xyz; w relief steps: the row coordinate (0 at the first front edge, 1 a row)
  vec4 normal;    // xyz; w relief steps: rows a metre along the normal's opposite (outward)
  vec4 color;     // rgb linear base colour; w relief steps: rows a metre upward (1 / riser height)
};
VANTAGE_CHECK_LAYOUT(EnvironmentVertexGpu, 48);
#define VANTAGE_ENVIRONMENT_VERTEX_TEXELS 3
VANTAGE_CHECK_TEXELS(EnvironmentVertexGpu, VANTAGE_ENVIRONMENT_VERTEX_TEXELS);

// Far characters as camera-facing impostors: one atlas tile per (pose, yaw bin), rendered at
// start-up from the character itself (render/impostor_atlas.h). An archetype's rows are its key
// poses, then (with wave poses: crowd/far_poses.h) blended poses sampled along its wave path,
// which a wave-mapped far character looks up by its path parameter s in a table of this many
// entries (entry round(s * (steps - 1)): its row).
#define VANTAGE_IMPOSTOR_YAW_BINS 8u
// The atlas holds its tiles at this many sizes side by side, each level half the one before
// (64, 32, 16, 8 texels): an impostor reads the coarsest whose texels are no larger than its
// pixels (vantage/impostor_sprite.glsl, atlasLevel).
#define VANTAGE_IMPOSTOR_LEVELS 4u

#define VANTAGE_FAR_POSE_STEPS 1024u

struct ImpostorArchetypeGpu {
  // x first atlas row (its key poses' rows first), y atlas rows in all, z first entry of its
  // far-pose table, w 1 where that table exists (wave poses sampled), else 0
  uvec4 rows;
};
VANTAGE_CHECK_LAYOUT(ImpostorArchetypeGpu, 16);

// One atlas row = one pose: the frame its tiles show, as tight as the pose allows (a narrow
// quad for arms down, a wide one for arms out): less fill for the same picture.
struct ImpostorRowGpu {
  vec4 frame;  // xyz centre (character space), w width (character units)
  vec4 size;   // x height
};
VANTAGE_CHECK_LAYOUT(ImpostorRowGpu, 32);
#define VANTAGE_IMPOSTOR_ROW_TEXELS 2
VANTAGE_CHECK_TEXELS(ImpostorRowGpu, VANTAGE_IMPOSTOR_ROW_TEXELS);
#ifndef __cplusplus
ImpostorRowGpu fetchImpostorRow(samplerBuffer rows, uint row) {
  const int t = int(row) * VANTAGE_IMPOSTOR_ROW_TEXELS;
  return ImpostorRowGpu(texelFetch(rows, t), texelFetch(rows, t + 1));
}
#endif

// One atlas tile (row * VANTAGE_IMPOSTOR_YAW_BINS + bin): the part of its row's frame that the
// character covers from that side (the texels with any alpha), as fractions of the tile, x from
// the left, y from the top. Quads and point sprites shrink to it: the rest would be cut out.
struct ImpostorTileGpu {
  vec4 rect;  // x0, y0, x1, y1 in [0, 1]; empty (x0 = x1) where the tile shows nothing
};
VANTAGE_CHECK_LAYOUT(ImpostorTileGpu, 16);

// One visible far character's quad, written by the map pass at its visible slot (the vertex shader
// of each pass only turns it towards its camera: on lavapipe the vertex stage is one thread).
struct ImpostorQuadGpu {
  vec4 center;  // xyz world centre of the pose's frame, w heading (the character's +Z around +Y)
  vec4 size;    // x width, y height (world), z the frame's side on this frame's screen (pixels;
                // +inf where it reaches behind the camera)
  uvec4 tile;   // x atlas row (the key pose), y the tint as packed RGBA8, sRGB-encoded like the atlas,
                // z 1: drawn as a sprite (FarSpriteClassGpu), 0: as a quad
};
VANTAGE_CHECK_LAYOUT(ImpostorQuadGpu, 48);
#define VANTAGE_IMPOSTOR_QUAD_TEXELS 3
#define VANTAGE_IMPOSTOR_QUAD_TEXEL_TILE 2
VANTAGE_CHECK_TEXELS(ImpostorQuadGpu, VANTAGE_IMPOSTOR_QUAD_TEXELS);
VANTAGE_CHECK_OFFSET(ImpostorQuadGpu, tile, VANTAGE_IMPOSTOR_QUAD_TEXEL_TILE * 16);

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

#ifdef __cplusplus
}  // namespace vantage::gpu
#endif

#endif  // VANTAGE_GPU_TYPES_H
