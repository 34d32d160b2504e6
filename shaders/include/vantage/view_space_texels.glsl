// A view space's key views and stations as texels (crowd_map.comp, crowd_blend.comp), read by
// stencil.glsl through keyViewAt() and stationAt(): lavapipe loads a storage buffer lane by lane,
// component by component, but fetches texels in vector code. KeyViewGpu is 3 texels (two vec4s,
// then the uvec4), StationGpu 1 (read through the uint view: the pose is float bits).
layout(set = 0, binding = 2) uniform samplerBuffer keyViewTexels;
layout(set = 0, binding = 3) uniform usamplerBuffer stationTexels;
layout(set = 0, binding = 22) uniform usamplerBuffer keyViewTexelsUint;

KeyViewGpu keyViewAt(uint k) {
  const int t = int(k) * VANTAGE_KEY_VIEW_TEXELS;
  return KeyViewGpu(texelFetch(keyViewTexels, t), texelFetch(keyViewTexels, t + 1), texelFetch(keyViewTexelsUint, t + 2));
}

StationGpu stationAt(uint s) { return StationGpu(uintBitsToFloat(texelFetch(stationTexels, int(s)))); }
