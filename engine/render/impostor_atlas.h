// The impostor atlas of a crowd: for every archetype, one 64x64 tile per (key pose, yaw bin),
// rendered at start-up with CharacterRenderer from the character itself (lit as the crowd is),
// transparent around the character. crowd_impostor.vert picks a character's tile from its
// dominant key pose and the direction it is seen from.
#pragma once

#include <cstdint>
#include <vector>

#include "crowd/crowd.h"
#include "gpu/resources.h"
#include "vantage/gpu_types.h"

namespace vantage::render {

struct ImpostorAtlas {
  gpu::Image image;                                 // RGBA8 UNORM holding sRGB-encoded texels
  std::uint32_t tileSize = 64, columns = VANTAGE_IMPOSTOR_YAW_BINS, rowCount = 0;
  std::vector<gpu::ImpostorArchetypeGpu> archetypes;  // per archetype: its first row
  std::vector<gpu::ImpostorRowGpu> rows;              // per row (key pose): the tiles' frame
};

ImpostorAtlas buildImpostorAtlas(gpu::Context& ctx, const Crowd& crowd, std::uint32_t tileSize = 64);

}  // namespace vantage::render
