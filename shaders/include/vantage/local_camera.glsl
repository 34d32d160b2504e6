// A character's local camera (viewspace/stencil.h ViewCamera): what the path mapping gives
// (crowd_map.glsl), what InstanceStateGpu keeps, what the stencil reads (stencil.glsl).
#ifndef VANTAGE_LOCAL_CAMERA_GLSL
#define VANTAGE_LOCAL_CAMERA_GLSL

struct LocalCamera {
  vec3 lookAt;
  vec3 direction;
  float distance;
  float time;
};

#endif
