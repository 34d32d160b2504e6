// Placement, LOD choice and path mapping for crowd passes (crowd/reference.cpp on the CPU).
// Needs: frame (CrowdFrameGpu), instanceTexel / instanceMatrix and waveTexels (crowd_map.comp).
#include "vantage/local_camera.glsl"

float projectedRadius(vec3 center, float radius) {
  const float d = length(center - frame.cameraPosition.xyz);
  if (d <= radius) return 1e9;
  return radius / (d * frame.cameraLookAt.w) * 0.5 * frame.viewport.y;
}

uint lodLevel(float px, float factor, uint last) {
  for (uint k = 0u; k < last; ++k)
    if (px >= frame.lodPixels[k] * factor) return k;
  return last;
}

uint chooseLod(float px, uint previous, uint lodCount) {
  const uint last = min(lodCount, 3u) - 1u;
  const float h = frame.lodPixels.z;
  uint lod = min(previous, last);
  const uint coarser = lodLevel(px, 1.0 - h, last), finer = lodLevel(px, 1.0 + h, last);
  if (coarser > lod) lod = coarser;
  else if (finer < lod) lod = finer;
  return lod;
}

// crowd/crowd.cpp waveCamera: the two nearest of the archetype's tabulated path samples, the first
// of them `pathSample` (waveSamples[] index).
LocalCamera waveCamera(uint first, float s, out uint pathSample) {
  const float x = clamp(s, 0.0, 1.0) * float(VANTAGE_WAVE_SAMPLES - 1u);
  const uint i = min(uint(x), VANTAGE_WAVE_SAMPLES - 2u);
  const float f = x - float(i);
  pathSample = first + i;
  const int t = int(first + i) * VANTAGE_WAVE_SAMPLE_TEXELS;  // lookAtTime, directionDistance (farPose unused)
  const WaveSampleGpu a = WaveSampleGpu(texelFetch(waveTexels, t), texelFetch(waveTexels, t + 1), uvec4(0u));
  const WaveSampleGpu b = WaveSampleGpu(texelFetch(waveTexels, t + VANTAGE_WAVE_SAMPLE_TEXELS), texelFetch(waveTexels, t + VANTAGE_WAVE_SAMPLE_TEXELS + 1), uvec4(0u));
  return LocalCamera(a.lookAtTime.xyz + f * (b.lookAtTime.xyz - a.lookAtTime.xyz),
                     normalize(a.directionDistance.xyz + f * (b.directionDistance.xyz - a.directionDistance.xyz)),
                     a.directionDistance.w + f * (b.directionDistance.w - a.directionDistance.w),
                     a.lookAtTime.w + f * (b.lookAtTime.w - a.lookAtTime.w));
}

float wrapPi(float a) {
  const float twoPi = 6.28318530718;
  a = mod(a + 3.14159265359, twoPi);  // GLSL mod is already non-negative for twoPi > 0
  return a - 3.14159265359;
}

// Instance `index` of instances[], whose mapping kind is `mapping`. `pathSample`: the wave path
// sample the camera follows (waveCamera); off the wave, the archetype's last (farPose.y 0).
// `pathParam`: the wave parameter s in [0, 1] (0 off the wave).
LocalCamera mapCamera(uint index, uint mapping, CrowdArchetypeGpu arch, out uint pathSample, out float pathParam) {
  pathSample = arch.offsets2.z + VANTAGE_WAVE_SAMPLES - 1u;
  pathParam = 0.0;
  if (mapping == VANTAGE_MAPPING_WAVE) {
    const vec4 shape = instanceTexel(index, VANTAGE_INSTANCE_TEXEL_SHAPE);
    // Azimuths come from the CPU (crowd/reference.cpp waveAzimuth): no atan on the GPU, whose
    // precision Vulkan leaves loose.
    const float phi = wrapPi(shape.w - frame.wave.x + shape.y);
    pathParam = clamp(0.5 - phi / shape.z, 0.0, 1.0);
    return waveCamera(arch.offsets2.z, pathParam, pathSample);
  }
  const vec3 p = (instanceMatrix(index, VANTAGE_INSTANCE_TEXEL_INVERSE) * vec4(frame.cameraPosition.xyz, 1.0)).xyz;
  const vec3 offset = arch.defaultLookAt.xyz - p;
  const float d = length(offset);
  return LocalCamera(arch.defaultLookAt.xyz, d > 1e-6 ? offset / d : arch.fallbackDirection.xyz, d,
                     frame.cameraPosition.w + instanceTexel(index, VANTAGE_INSTANCE_TEXEL_SHAPE).y);
}
