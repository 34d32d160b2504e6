// A far character's place on this frame's screen, from its ImpostorQuadGpu: what the impostors'
// vertex shaders draw and what crowd_pair.comp classes and pairs sprites by. Needs: tileTexels
// (ImpostorTileGpu, 1 texel each), frame (CrowdFrameGpu).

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
