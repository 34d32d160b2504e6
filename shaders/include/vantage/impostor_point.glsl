// A far character's point sprite (crowd_impostor_point.vert): the quad's part of the square gets
// its tile. False for the rest of the square: the fragment shaders cut it away before they fetch
// a texel (lavapipe skips the fetch for a block of pixels wholly cut away).
bool pointSpriteUv(vec4 tile, vec2 scale, out vec2 uv) {
  const vec2 local = (gl_PointCoord - 0.5) * scale + 0.5;  // in the quad: 0..1, v down
  uv = mix(tile.xy, tile.zw, local);
  return all(equal(local, clamp(local, 0.0, 1.0)));
}
