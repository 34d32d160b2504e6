// Far characters (impostors): what crowd_impostor.vert (quads), crowd_impostor_point.vert (point
// sprites) and crowd_impostor_line.vert (line sprites) share. Needs: quadTexels, quadTexelsUint
// (ImpostorQuadGpu as 3 texels: center, size as floats, tile as uints), tileTexels
// (ImpostorTileGpu, 1 texel each), frame (CrowdFrameGpu).
#include "vantage/impostor_sprite.glsl"

ImpostorQuadGpu impostorQuad(uint slot) {
  const int t = int(slot) * 3;
  return ImpostorQuadGpu(texelFetch(quadTexels, t), texelFetch(quadTexels, t + 1), texelFetch(quadTexelsUint, t + 2));
}

// The shadow pass leaves out impostor quads smaller on screen than frame.shadow.w (the colour
// pass's is 0): their vertices go to kLeftOut, outside the clip volume, where the clipper drops
// them. (Its point sprites are the casters' list: lavapipe clips a draw with any vertex outside
// the volume through its slow path, and the point sprites are many; the quads few.)
const vec4 kLeftOut = vec4(2.0, 2.0, 2.0, 1.0);
bool impostorLeftOut(ImpostorQuadGpu q) { return q.size.z < frame.shadow.w; }

// The atlas's level-0 tiles' side (texels): its levels lie side by side, 2 - 2^(1 - levels)
// level-0 widths in all (render/impostor_atlas.h).
float impostorTileTexels(vec2 atlasSize) {
  return atlasSize.x / (float(VANTAGE_IMPOSTOR_YAW_BINS) * (2.0 - exp2(1.0 - float(VANTAGE_IMPOSTOR_LEVELS))));
}

// The atlas level for a covered part `rect` (of a tile) shown `halfSize` pixels (half width, half
// height) on screen: the smallest whose texels are still no larger than the pixels, on both axes.
// Level 0 where the size is not finite or positive (a quad reaching behind the camera).
uint impostorLevel(vec4 rect, vec2 halfSize, float tileTexels) {
  const vec2 perPixel = (rect.zw - rect.xy) * tileTexels / max(2.0 * halfSize, vec2(1e-3));
  const float p = min(perPixel.x, perPixel.y);
  return p >= 2.0 ? uint(min(floor(log2(p)), float(VANTAGE_IMPOSTOR_LEVELS - 1u))) : 0u;
}

// What shows an impostor quad from a camera: the atlas tile of the yaw bin `bin` (impostorYawBin)
// in the row of its key pose at the level for its size on screen (impostorLevel), cut to the
// part `rect` the character covers (impostorCoveredRect). lo, hi: that part's uv corners, half a
// texel inside the tile, so no sample reaches the neighbouring one. Needs: the atlas's size (texels).
void impostorTile(ImpostorQuadGpu q, uint bin, vec4 rect, vec2 halfSize, vec2 atlasSize, out vec2 lo, out vec2 hi) {
  const float t0 = impostorTileTexels(atlasSize);
  const uint level = impostorLevel(rect, halfSize, t0);
  const float t = t0 * exp2(-float(level));
  const vec2 tileLo = vec2(t0 * float(VANTAGE_IMPOSTOR_YAW_BINS) * (2.0 - exp2(1.0 - float(level))) + float(bin) * t,
                           float(q.tile.x) * t);
  const vec2 inside = vec2(0.5), edge = vec2(t - 0.5);
  lo = (tileLo + clamp(rect.xy * t + inside, inside, edge)) / atlasSize;
  hi = (tileLo + clamp(rect.zw * t - inside, inside, edge)) / atlasSize;
}

// The quad's tint, sRGB-encoded as the atlas; the LOD colour while the viewer shows levels.
// Needs: frame (CrowdFrameGpu), vantage/lod_colors.glsl, vantage/srgb.glsl.
vec3 impostorTint(ImpostorQuadGpu q) {
  return mix(unpackUnorm4x8(q.tile.y).rgb, encodeSrgb(lodColor(2u)), bvec3(frame.options.w != 0u));
}

// The sprite (point or line) of the impostor in `slot` on this frame's screen: its tile's uv
// corners (lo.xy, hi.xy), the covered part's centre (clip space) and half size (pixels), its tint.
// Needs what impostorTile and impostorTint need.
struct ImpostorOnScreen {
  vec4 tile, clip;
  vec2 halfSize;
  vec3 tint;
};
ImpostorOnScreen impostorOnScreen(uint slot, vec2 atlasSize) {
  const ImpostorQuadGpu q = impostorQuad(slot);
  const vec3 toCamera = frame.cameraPosition.xyz - q.center.xyz;
  const uint bin = impostorYawBin(q, toCamera);
  const vec4 rect = impostorCoveredRect(q, bin);
  ImpostorOnScreen s;
  impostorSprite(q, rect, impostorRight(toCamera), s.clip, s.halfSize);
  vec2 lo, hi;
  impostorTile(q, bin, rect, s.halfSize, atlasSize, lo, hi);
  s.tile = vec4(lo, hi);
  s.tint = impostorTint(q);
  return s;
}
