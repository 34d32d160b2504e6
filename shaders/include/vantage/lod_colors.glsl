// The viewer's LOD colouring (CrowdFrameGpu.options.w): full mesh green, simplified mesh
// yellow, impostor red.
vec3 lodColor(uint lod) {
  return lod == 0u ? vec3(0.1, 0.8, 0.1) : lod == 1u ? vec3(0.9, 0.8, 0.1) : vec3(0.9, 0.1, 0.1);
}

// `color`, or the LOD colour while the viewer shows levels. Needs: frame (CrowdFrameGpu).
// A select, never a branch: shaders must not branch on uniform values alone (docs/OVERVIEW.md, shaders/).
vec3 lodColorOr(vec3 color, uint lod) {
  return mix(color, lodColor(lod), bvec3(frame.options.w != 0u));
}
