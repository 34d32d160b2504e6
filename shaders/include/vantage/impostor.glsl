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

// What shows an impostor quad from a camera: the atlas tile of the yaw bin the camera is seen in
// from the character (character space faces +Z), in the row of its key pose, cut to the part the
// character covers (ImpostorTileGpu). `rect`: that part in the quad's frame (x0, y0, x1, y1, y
// down); lo, hi: its uv corners. Needs: the atlas's size (texels).
void impostorTile(ImpostorQuadGpu q, vec3 toCamera, vec2 atlasSize, out vec4 rect, out vec2 lo, out vec2 hi) {
  const uint bin = impostorYawBin(q, toCamera);
  rect = impostorCoveredRect(q, bin);
  const float rows = atlasSize.y / atlasSize.x * float(VANTAGE_IMPOSTOR_YAW_BINS);
  const vec2 tileLo = vec2(float(bin), float(q.tile.x)) / vec2(float(VANTAGE_IMPOSTOR_YAW_BINS), rows);
  const vec2 tileSize = vec2(1.0) / vec2(float(VANTAGE_IMPOSTOR_YAW_BINS), rows);
  // Half a texel inside the covered part, so no sample reaches the neighbouring tile.
  const vec2 inset = vec2(0.5) / atlasSize;
  lo = tileLo + rect.xy * tileSize + inset;
  hi = tileLo + rect.zw * tileSize - inset;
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
  vec4 rect;
  vec2 lo, hi;
  impostorTile(q, toCamera, atlasSize, rect, lo, hi);
  ImpostorOnScreen s;
  impostorSprite(q, rect, impostorRight(toCamera), s.clip, s.halfSize);
  s.tile = vec4(lo, hi);
  s.tint = impostorTint(q);
  return s;
}
