// A far character's point sprite (crowd_impostor_point.vert): the quad's part of the square gets
// its tile. False for the rest of the square, which the fragment shaders cut away (on lavapipe a
// discard only masks lanes: the fetch after it still runs for the block; docs/PERFORMANCE.md).
bool pointSpriteUv(vec4 tile, vec2 scale, out vec2 uv) {
  const vec2 local = (gl_PointCoord - 0.5) * scale + 0.5;  // in the quad: 0..1, v down
  uv = mix(tile.xy, tile.zw, local);
  return all(equal(local, clamp(local, 0.0, 1.0)));
}
