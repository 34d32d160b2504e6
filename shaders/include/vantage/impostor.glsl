// Far characters (impostors): what crowd_impostor.vert (quads) and crowd_impostor_point.vert
// (point sprites) share.

// The quad's horizontal axis, facing `toCamera` (the quad turns about +Y only).
vec3 impostorRight(vec3 toCamera) {
  const vec3 right = cross(vec3(0.0, 1.0, 0.0), toCamera);
  return length(right) > 1e-6 ? normalize(right) : vec3(1.0, 0.0, 0.0);
}

// The atlas tile that shows an impostor quad from a camera: the yaw bin of the direction the
// camera is seen in from the character (character space faces +Z), the row of its key pose.
// Needs: the atlas's size (texels).
void impostorTile(ImpostorQuadGpu q, vec3 toCamera, vec2 atlasSize, out vec2 lo, out vec2 hi) {
  // Straight above the character the yaw is undefined: any bin will do, keep it defined.
  const float yaw = abs(toCamera.x) + abs(toCamera.z) > 1e-6 ? atan(toCamera.x, toCamera.z) - q.center.w : 0.0;
  const uint bin = uint(mod(round(yaw / (6.28318530718 / float(VANTAGE_IMPOSTOR_YAW_BINS))),
                            float(VANTAGE_IMPOSTOR_YAW_BINS)));
  // Half a texel inside the tile, so linear filtering never reaches the neighbouring tile.
  const float rows = atlasSize.y / atlasSize.x * float(VANTAGE_IMPOSTOR_YAW_BINS);
  const vec2 inset = vec2(0.5) / atlasSize;
  const float row = float(q.tile.x);
  lo = vec2(float(bin) / float(VANTAGE_IMPOSTOR_YAW_BINS), row / rows) + inset;
  hi = vec2(float(bin + 1u) / float(VANTAGE_IMPOSTOR_YAW_BINS), (row + 1.0) / rows) - inset;
}

// The quad's tint, sRGB-encoded as the atlas; the LOD colour while the viewer shows levels.
// Needs: frame (CrowdFrameGpu), vantage/lod_colors.glsl, vantage/srgb.glsl.
vec3 impostorTint(ImpostorQuadGpu q) {
  return mix(unpackUnorm4x8(q.tile.y).rgb, encodeSrgb(lodColor(2u)), bvec3(frame.options.w != 0u));
}
