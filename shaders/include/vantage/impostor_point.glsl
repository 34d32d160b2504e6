// A far character's point sprite (crowd_impostor_point.vert): the quad's part of the square gets
// its tile; `inside` is false for the rest of the square, which the fragment shaders cut away.
vec4 pointSpriteTexel(sampler2D atlas, vec4 tile, vec2 scale, out bool inside) {
  const vec2 local = (gl_PointCoord - 0.5) * scale + 0.5;  // in the quad: 0..1, v down
  inside = all(equal(local, clamp(local, 0.0, 1.0)));
  return texture(atlas, mix(tile.xy, tile.zw, clamp(local, 0.0, 1.0)));
}
