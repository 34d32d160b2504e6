// Placement, LOD choice and path mapping for crowd passes (crowd/reference.cpp on the CPU).
// Needs: frame (CrowdFrameGpu), pathKeys[].

struct LocalCamera {
  vec3 lookAt;
  vec3 direction;
  float distance;
  float time;
};

float projectedRadius(vec3 center, float radius) {
  const float d = length(center - frame.cameraPosition.xyz);
  if (d <= radius) return 1e9;
  return radius / (d * frame.cameraLookAt.w) * 0.5 * frame.waveCenter.w;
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

// CameraPath::evaluate: cubic Hermite with Catmull-Rom tangents, direction renormalised.
struct PathState {
  vec3 lookAt;
  vec3 direction;
  float distance;
  float sampleTime;
};

PathState pathKey(uint k) {
  const PathKeyGpu p = pathKeys[k];
  return PathState(p.lookAtTime.xyz, p.directionDistance.xyz, p.directionDistance.w, p.sampleTime.x);
}

PathState pathTangent(uint first, uint n, uint k) {
  const uint lo = k > 0u ? k - 1u : k, hi = k + 1u < n ? k + 1u : k;
  const PathState a = pathKey(first + lo), b = pathKey(first + hi);
  const float inv = 1.0 / (pathKeys[first + hi].lookAtTime.w - pathKeys[first + lo].lookAtTime.w);
  return PathState((b.lookAt - a.lookAt) * inv, vec3(0.0),  // the direction is slerped
                   (b.distance - a.distance) * inv, (b.sampleTime - a.sampleTime) * inv);
}

// viewspace/camera_path.cpp turnDirection (axis and angle precomputed on the CPU).
vec3 turnDirection(vec3 a, vec4 turn, float e) {
  return normalize(a * cos(e * turn.w) + cross(turn.xyz, a) * sin(e * turn.w));
}

LocalCamera evaluatePath(uint first, uint n, float t) {
  uint i = 0u;
  const PathState f = pathKey(first), l = pathKey(first + n - 1u);
  if (!(t > pathKeys[first].lookAtTime.w)) return LocalCamera(f.lookAt, f.direction, f.distance, f.sampleTime);
  if (t >= pathKeys[first + n - 1u].lookAtTime.w)
    return LocalCamera(l.lookAt, l.direction, l.distance, l.sampleTime);
  while (i + 2u < n && pathKeys[first + i + 1u].lookAtTime.w <= t) ++i;
  const float t0 = pathKeys[first + i].lookAtTime.w, t1 = pathKeys[first + i + 1u].lookAtTime.w;
  const float h = t1 - t0, s = (t - t0) / h, s2 = s * s, s3 = s2 * s;
  const float h00 = 2.0 * s3 - 3.0 * s2 + 1.0, h10 = s3 - 2.0 * s2 + s, h01 = -2.0 * s3 + 3.0 * s2,
              h11 = s3 - s2;
  const PathState a = pathKey(first + i), b = pathKey(first + i + 1u);
  const PathState ta = pathTangent(first, n, i), tb = pathTangent(first, n, i + 1u);
  // Same association order as the CPU: ((a h00 + ta h10 h) + b h01) + tb h11 h.
  const vec3 lookAt = ((h00 * a.lookAt + (h10 * h) * ta.lookAt) + h01 * b.lookAt) + (h11 * h) * tb.lookAt;
  const float dist = ((h00 * a.distance + (h10 * h) * ta.distance) + h01 * b.distance) +
                     (h11 * h) * tb.distance;
  const float st = ((h00 * a.sampleTime + (h10 * h) * ta.sampleTime) + h01 * b.sampleTime) +
                   (h11 * h) * tb.sampleTime;
  return LocalCamera(lookAt, turnDirection(a.direction, pathKeys[first + i].turn, h01),
                     max(dist, 0.0), st);
}

float wrapPi(float a) {
  const float twoPi = 6.28318530718;
  a = mod(a + 3.14159265359, twoPi);  // GLSL mod is already non-negative for twoPi > 0
  return a - 3.14159265359;
}

LocalCamera mapCamera(InstanceGpu inst, CrowdArchetypeGpu arch) {
  if (inst.info.y == VANTAGE_MAPPING_WAVE) {
    // Azimuths come from the CPU (crowd/reference.cpp waveAzimuth): no atan on the GPU, whose
    // precision Vulkan leaves loose.
    const float phi = wrapPi(inst.shape.w - frame.wave.x + inst.shape.y);
    const float s = clamp(0.5 - phi / inst.shape.z, 0.0, 1.0);
    const float t = arch.params.y + s * (arch.params.z - arch.params.y);
    return evaluatePath(arch.offsets2.z, arch.offsets2.w, t);
  }
  const vec3 p = (inst.inverse * vec4(frame.cameraPosition.xyz, 1.0)).xyz;
  const vec3 offset = arch.defaultLookAt.xyz - p;
  const float d = length(offset);
  return LocalCamera(arch.defaultLookAt.xyz, d > 1e-6 ? offset / d : arch.fallbackDirection.xyz, d,
                     frame.cameraPosition.w + inst.shape.y);
}
