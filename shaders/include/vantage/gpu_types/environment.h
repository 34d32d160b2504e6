// Part of vantage/gpu_types.h (include that): the static scenery (render/environment_renderer.h).
#ifndef VANTAGE_GPU_TYPES_H
#error "include vantage/gpu_types.h"
#endif

// Static scenery (the stands, the pitch): per-frame constants (uniform buffer).
struct EnvironmentFrameGpu {
  mat4 viewProj;
  mat4 lightViewProj;    // as CrowdFrameGpu
  vec4 cameraPosition;
  vec4 lightDirection;   // xyz unit direction the light travels
  vec4 lightColor;       // rgb, w intensity
  vec4 ambientColor;
  vec4 skyColor;         // hemisphere ambient from above
  vec4 shadow;           // as CrowdFrameGpu
  vec4 shadowCamera;     // xyz the camera's shadow-map coordinate, depth bias included (relief)
};
VANTAGE_CHECK_LAYOUT(EnvironmentFrameGpu, 240);

// One world-space vertex of the static scenery (vertex pulling). Relief steps
// (Material::reliefRise): position.w the row coordinate, normal.w how fast it grows along the
// normal (rows a metre), color.w rows a metre upward (1 / the risers' height).
struct EnvironmentVertexGpu {
  vec4 position;  // xyz; w relief steps: the row coordinate (0 at the first front edge, 1 a row)
  vec4 normal;    // xyz; w relief steps: rows a metre along the normal's opposite (outward)
  vec4 color;     // rgb linear base colour; w relief steps: rows a metre upward (1 / riser height)
};
VANTAGE_CHECK_LAYOUT(EnvironmentVertexGpu, 48);
#define VANTAGE_ENVIRONMENT_VERTEX_TEXELS 3
VANTAGE_CHECK_TEXELS(EnvironmentVertexGpu, VANTAGE_ENVIRONMENT_VERTEX_TEXELS);
