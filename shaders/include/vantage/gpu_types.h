// Every GPU buffer layout, shared by C++ and GLSL: one definition, checked by static_asserts on
// the C++ side. Only vec4, uvec4, mat4 and 32-bit scalars appear (no vec3: its std430 alignment
// differs from its size); scalars that belong with a vec3 ride in its .w. All buffers are std430.
#ifndef VANTAGE_GPU_TYPES_H
#define VANTAGE_GPU_TYPES_H

#ifdef __cplusplus
#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
namespace vantage::gpu {
using vec2 = glm::vec2;
using vec4 = glm::vec4;
using uvec4 = glm::uvec4;
using mat4 = glm::mat4;
using uint = std::uint32_t;
#define VANTAGE_CHECK_LAYOUT(T, size) static_assert(sizeof(T) == (size), #T " size")
// A layout read as texels of 16 bytes (a uniform texel buffer of four floats or uints): its
// texel count, which the shaders' fetches use, is its size.
#define VANTAGE_CHECK_TEXELS(T, texels) static_assert(sizeof(T) == (texels) * 16, #T " texels")
#define VANTAGE_CHECK_OFFSET(T, m, off) static_assert(offsetof(T, m) == (off), #T "." #m)
#else
#define VANTAGE_CHECK_LAYOUT(T, size)
#define VANTAGE_CHECK_OFFSET(T, m, off)
#define VANTAGE_CHECK_TEXELS(T, texels)
#endif

// The layouts, by the renderer that consumes them. Each part sits inside the C++ namespace
// opened above and uses the macros defined above, so it is included only from here.
#include "vantage/gpu_types/character.h"
#include "vantage/gpu_types/crowd.h"
#include "vantage/gpu_types/sprites.h"
#include "vantage/gpu_types/environment.h"

#ifdef __cplusplus
}  // namespace vantage::gpu
#endif

#endif  // VANTAGE_GPU_TYPES_H
