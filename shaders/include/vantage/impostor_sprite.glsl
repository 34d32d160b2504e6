// A far character's place on this frame's screen, from its ImpostorQuadGpu: what the impostors'
// vertex shaders draw and what the map pass records of each sprite (FarSpriteGpu). Needs:
// tileTexels (ImpostorTileGpu, 1 texel each), frame (CrowdFrameGpu), vantage/lod_colors.glsl,
// vantage/srgb.glsl.

// The quad's horizontal axis, facing `toCamera` (the quad turns about +Y only).
vec3 impostorRight(vec3 toCamera) {
  const vec3 right = cross(vec3(0.0, 1.0, 0.0), toCamera);
  return length(right) > 1e-6 ? normalize(right) : vec3(1.0, 0.0, 0.0);
}

// The atlas tile's yaw bin: the direction the camera is seen in from the character (character
// space faces +Z).
uint impostorYawBin(ImpostorQuadGpu q, vec3 toCamera) {
  // Straight above the character the yaw is undefined: any bin will do, keep it defined.
  const float yaw = abs(toCamera.x) + abs(toCamera.z) > 1e-6 ? atan(toCamera.x, toCamera.z) - q.center.w : 0.0;
  return uint(mod(round(yaw / (6.28318530718 / float(VANTAGE_IMPOSTOR_YAW_BINS))), float(VANTAGE_IMPOSTOR_YAW_BINS)));
}

// The part of the quad's frame the character covers in that tile (x0, y0, x1, y1, y down).
vec4 impostorCoveredRect(ImpostorQuadGpu q, uint bin) {
  return texelFetch(tileTexels, int(q.tile.x * VANTAGE_IMPOSTOR_YAW_BINS + bin));
}

// A point of the quad's frame (x along `right`, y down, both 0..1) in the world.
vec3 impostorPoint(ImpostorQuadGpu q, vec3 right, vec2 f) {
  return q.center.xyz + (f.x - 0.5) * q.size.x * right + vec3(0.0, (0.5 - f.y) * q.size.y, 0.0);
}

// The covered part `rect` on screen: its centre in clip space and its half width and height in
// pixels.
void impostorSprite(ImpostorQuadGpu q, vec4 rect, vec3 right, out vec4 center, out vec2 halfSize) {
  const vec3 middle = impostorPoint(q, right, 0.5 * (rect.xy + rect.zw));
  const vec2 size = (rect.zw - rect.xy) * q.size.xy;  // world
  center = frame.viewProj * vec4(middle, 1.0);
  const vec4 r = frame.viewProj * vec4(middle + 0.5 * size.x * right, 1.0);
  const vec4 t = frame.viewProj * vec4(middle + vec3(0.0, 0.5 * size.y, 0.0), 1.0);
  const vec2 pixels = 0.5 * frame.viewport.xy;  // NDC -> pixels
  const vec2 c = center.xy / center.w;
  halfSize = vec2(length((r.xy / r.w - c) * pixels), length((t.xy / t.w - c) * pixels));
}

// A clip-space point's place in the viewport (pixels, y down).
vec2 impostorViewportPixels(vec4 clip) { return (clip.xy / clip.w + 1.0) * 0.5 * frame.viewport.xy; }

// The atlas's level-0 tiles' side (texels): its levels lie side by side, 2 - 2^(1 - levels)
// level-0 widths in all (render/impostor_atlas.h).
float impostorTileTexels() {
  return float(frame.sprites.z) / (float(VANTAGE_IMPOSTOR_YAW_BINS) * (2.0 - exp2(1.0 - float(VANTAGE_IMPOSTOR_LEVELS))));
}

// The atlas level for a covered part `rect` (of a tile) shown `halfSize` pixels (half width, half
// height) on screen: the coarsest whose texels are still no larger than the pixels, on both axes
// (level floor(log2(texels per pixel))). Level 0 where the size is not finite (a quad reaching
// behind the camera).
uint atlasLevel(vec4 rect, vec2 halfSize, float tileTexels) {
  const vec2 perPixel = (rect.zw - rect.xy) * tileTexels / max(2.0 * halfSize, vec2(1e-3));
  const float p = min(perPixel.x, perPixel.y);
  return p >= 2.0 ? uint(min(floor(log2(p)), float(VANTAGE_IMPOSTOR_LEVELS - 1u))) : 0u;
}

// What shows an impostor quad from a camera: the atlas tile of the yaw bin `bin` (impostorYawBin)
// in the row of its key pose at the level for its size on screen (atlasLevel), cut to the
// part `rect` the character covers (impostorCoveredRect). lo, hi: that part's uv corners, half a
// texel inside the tile, so no sample reaches the neighbouring one.
void impostorTile(ImpostorQuadGpu q, uint bin, vec4 rect, vec2 halfSize, out vec2 lo, out vec2 hi) {
  const vec2 atlasSize = vec2(frame.sprites.zw);
  const float t0 = impostorTileTexels();
  const uint level = atlasLevel(rect, halfSize, t0);
  const float t = t0 * exp2(-float(level));
  const vec2 tileLo = vec2(t0 * float(VANTAGE_IMPOSTOR_YAW_BINS) * (2.0 - exp2(1.0 - float(level))) + float(bin) * t,
                           float(q.tile.x) * t);
  const vec2 inside = vec2(0.5), edge = vec2(t - 0.5);
  lo = (tileLo + clamp(rect.xy * t + inside, inside, edge)) / atlasSize;
  hi = (tileLo + clamp(rect.zw * t - inside, inside, edge)) / atlasSize;
}

// The quad's tint, sRGB-encoded as the atlas; the LOD colour while the viewer shows levels.
vec3 impostorTint(ImpostorQuadGpu q) {
  return mix(unpackUnorm4x8(q.tile.y).rgb, encodeSrgb(lodColor(2u)), bvec3(frame.options.w != 0u));
}

// An impostor on this frame's screen, as a sprite (point or line) or a quad: its tile's uv corners
// (lo.xy, hi.xy), the covered part's centre (clip space) and half size (pixels), its tint; the
// part in the quad's frame and the quad's axis, for a quad's corners.
struct ImpostorOnScreen {
  vec4 tile, clip;
  vec2 halfSize;
  vec3 tint;
  vec4 rect;   // the covered part in the quad's frame (impostorCoveredRect)
  vec3 right;  // the quad's horizontal axis (impostorRight)
};
ImpostorOnScreen impostorOnScreen(ImpostorQuadGpu q) {
  const vec3 toCamera = frame.cameraPosition.xyz - q.center.xyz;
  const uint bin = impostorYawBin(q, toCamera);
  const vec4 rect = impostorCoveredRect(q, bin);
  ImpostorOnScreen s;
  s.rect = rect;
  s.right = impostorRight(toCamera);
  impostorSprite(q, rect, s.right, s.clip, s.halfSize);
  vec2 lo, hi;
  impostorTile(q, bin, rect, s.halfSize, lo, hi);
  s.tile = vec4(lo, hi);
  s.tint = impostorTint(q);
  return s;
}
