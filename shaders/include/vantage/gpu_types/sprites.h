// Part of vantage/gpu_types.h (include that): the far level: sprite classes and the impostor
// atlas (render/impostor_atlas.h).
#ifndef VANTAGE_GPU_TYPES_H
#error "include vantage/gpu_types.h"
#endif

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
