// The view-space stencil on the GPU: viewspace/stencil.cpp, statement for statement (the
// metric, r closest keys with index tie-break, Franke-Little / plain inverse-distance /
// barycentric weights, station brackets). Needs frame (CrowdFrameGpu), keyViewAt() and
// stationAt() (view_space_texels.glsl) and hull[].
#include "vantage/local_camera.glsl"

const float kAtKey = 1e-6;

float keyMetric(CrowdArchetypeGpu arch, uint k, LocalCamera cam) {
  const KeyViewGpu v = keyViewAt(k);
  const vec3 d = (cam.lookAt - v.lookAtTime.xyz) - (cam.direction - v.direction.xyz);
  const float dt = arch.params.x * (cam.time - v.lookAtTime.w);
  return sqrt(dot(d, d) + dt * dt);
}

void bracketStation(uint k, LocalCamera cam, out uint station, out float beta) {
  const KeyViewGpu v = keyViewAt(k);
  const float projected = cam.distance * dot(cam.direction, v.direction.xyz);
  const uint first = v.stations.x, count = v.stations.y;
  station = 0u;
  beta = 0.0;
  if (count == 1u || projected <= stationAt(first).distancePose.x) return;
  if (projected >= stationAt(first + count - 1u).distancePose.x) {
    station = count - 1u;
    return;
  }
  uint l = 0u;
  while (l + 2u < count && projected >= stationAt(first + l + 1u).distancePose.x) ++l;
  station = l;
  const float d0 = stationAt(first + l).distancePose.x, d1 = stationAt(first + l + 1u).distancePose.x;
  beta = (projected - d0) / (d1 - d0);
}

void setEntry(inout StencilGpu s, uint i, uint view, float weight) {
  s.entries[i] = uvec4(view, 0u, floatBitsToUint(weight), floatBitsToUint(0.0));
}

void inverseDistanceWeights(CrowdArchetypeGpu arch, LocalCamera cam, bool continuous,
                            inout StencilGpu s) {
  const uint r = arch.stencil.x, n = arch.counts.x, base = arch.offsets.x;
  uint candView[VANTAGE_MAX_STENCIL + 1];
  float candDelta[VANTAGE_MAX_STENCIL + 1];
  uint count = 0u;
  for (uint i = 0u; i < n; ++i) {
    const float delta = keyMetric(arch, base + i, cam);
    if (count == r + 1u && delta >= candDelta[r]) continue;
    uint pos = count < r + 1u ? count++ : r;
    while (pos > 0u && candDelta[pos - 1u] > delta) {
      candView[pos] = candView[pos - 1u];
      candDelta[pos] = candDelta[pos - 1u];
      --pos;
    }
    candView[pos] = i;
    candDelta[pos] = delta;
  }
  const uint used = min(count, r);
  s.header.x = used;
  if (candDelta[0] < kAtKey) {
    s.header.x = 1u;
    setEntry(s, 0u, candView[0], 1.0);
    return;
  }
  const bool bounded = continuous && count > r;
  const float R = bounded ? candDelta[r] : 0.0;
  float w[VANTAGE_MAX_STENCIL];
  float sum = 0.0;
  for (uint i = 0u; i < used; ++i) {
    const float d = candDelta[i];
    const float x = bounded ? max(R - d, 0.0) / (R * d) : 1.0 / d;
    w[i] = x * x;
    sum += x * x;
  }
  for (uint i = 0u; i < used; ++i)
    setEntry(s, i, candView[i], sum > 1e-30 ? w[i] / sum : 1.0 / float(used));
}

void barycentricWeights(CrowdArchetypeGpu arch, LocalCamera cam, inout StencilGpu s) {
  // Ray from the look-at point toward the camera side against the hull (double precision on the
  // CPU; float here: weights agree to ~1e-6 except within rounding of shared edges).
  const vec3 dir = -cam.direction;
  const uint base = arch.offsets.x;
  float best = -1e30;
  vec3 bary = vec3(1.0, 0.0, 0.0);
  uvec3 tri = hull[arch.offsets.w].xyz;
  for (uint t = 0u; t < arch.counts.w; ++t) {
    const uvec3 h = hull[arch.offsets.w + t].xyz;
    const vec3 a = -keyViewAt(base + h.x).direction.xyz;
    const vec3 e1 = -keyViewAt(base + h.y).direction.xyz - a;
    const vec3 e2 = -keyViewAt(base + h.z).direction.xyz - a;
    const vec3 p = cross(dir, e2);
    const float det = dot(e1, p);
    if (det >= -1e-15) continue;
    const vec3 o = -a;
    const float b1 = dot(o, p) / det;
    const float b2 = dot(dir, cross(o, e1)) / det;
    const float score = min(min(1.0 - b1 - b2, b1), b2);
    if (score > best) {
      best = score;
      bary = vec3(1.0 - b1 - b2, b1, b2);
      tri = h;
    }
  }
  vec3 w = vec3(bary.x < 1e-7 ? 0.0 : bary.x, bary.y < 1e-7 ? 0.0 : bary.y,
                bary.z < 1e-7 ? 0.0 : bary.z);
  const float sum = w.x + w.y + w.z;
  uint n = 0u;
  for (int i = 0; i < 3; ++i)
    if (w[i] != 0.0) setEntry(s, n++, tri[i], w[i] / sum);
  s.header.x = n;
}

// The archetype's r and weighting mode, or the viewer's for every archetype (frame.options.y).
// Selects, not branches on the uniform alone (docs/OVERVIEW.md, shaders/).
void applyViewerStencil(inout CrowdArchetypeGpu arch) {
  const bool viewer = frame.options.y != 0u;
  const uint mode = frame.options.y >> 8;
  const bool hull = any(bvec2(mode != VANTAGE_WEIGHTS_BARYCENTRIC, arch.counts.w > 0u));  // barycentric needs one
  arch.stencil.x = mix(arch.stencil.x, clamp(frame.options.y & 0xFFu, 1u, uint(VANTAGE_MAX_STENCIL)), viewer);
  arch.stencil.y = mix(arch.stencil.y, mode, viewer && hull);
}

void computeStencil(CrowdArchetypeGpu arch, LocalCamera cam, out StencilGpu s) {
  s.header = uvec4(0u);
  for (int i = 0; i < VANTAGE_MAX_STENCIL; ++i) s.entries[i] = uvec4(0u);
  if (arch.stencil.y == VANTAGE_WEIGHTS_BARYCENTRIC)
    barycentricWeights(arch, cam, s);
  else
    inverseDistanceWeights(arch, cam, arch.stencil.y == VANTAGE_WEIGHTS_CONTINUOUS, s);
  for (uint i = 0u; i < s.header.x; ++i) {
    uint station;
    float beta;
    bracketStation(arch.offsets.x + s.entries[i].x, cam, station, beta);
    s.entries[i].y = station;
    s.entries[i].w = floatBitsToUint(beta);
  }
}

// The one key pose an impostor shows: the nearest key view's (the metric; lowest index on ties)
// heavier bracketing station. No weights: a far character needs no blend.
// viewspace/stencil.h nearestKeyPose: the nearest key view's station nearer the camera. Searches
// the first `keys` key views (arch.counts.x: all; 0 where the caller knows the pose already: a
// loop no lane of a group enters costs lavapipe nothing, a branch around it would not help).
uint nearestKeyPose(CrowdArchetypeGpu arch, LocalCamera cam, uint keys) {
  uint best = 0u;
  float bestDelta = 3.4e38;
  for (uint i = 0u; i < keys; ++i) {
    const float delta = keyMetric(arch, arch.offsets.x + i, cam);
    if (delta < bestDelta) bestDelta = delta, best = i;
  }
  uint station;
  float beta;
  bracketStation(arch.offsets.x + best, cam, station, beta);
  const KeyViewGpu k = keyViewAt(arch.offsets.x + best);
  if (beta > 0.5 && station + 1u < k.stations.y) ++station;
  return floatBitsToUint(stationAt(k.stations.x + station).distancePose.y);
}
