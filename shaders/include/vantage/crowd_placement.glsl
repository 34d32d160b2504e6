// g_r: an instance's placement (crowd/crowd.cpp placementMatrix).
mat4 placementMatrix(InstanceGpu inst) {
  const float c = cos(inst.positionYaw.w), s = sin(inst.positionYaw.w), k = inst.shape.x;
  // Rotation about +Y by yaw, then uniform scale, then translation (column-major).
  return mat4(vec4(c * k, 0.0, -s * k, 0.0), vec4(0.0, k, 0.0, 0.0), vec4(s * k, 0.0, c * k, 0.0),
              vec4(inst.positionYaw.xyz, 1.0));
}

