// The impostor atlas of a crowd: for every archetype, one 64x64 tile per (key pose, yaw bin),
// rendered at start-up with CharacterRenderer from the character itself (lit as the crowd is),
// transparent around the character. crowd_impostor.vert picks a character's tile from its
// dominant key pose and the direction it is seen from, and draws only the tile's covered part.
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
  std::vector<gpu::ImpostorTileGpu> tiles;            // per (row, yaw bin): its covered part
};

// The part of one tileSize² RGBA8 tile (rows `stride` bytes apart) whose texels have any alpha,
// as fractions of the tile (ImpostorTileGpu::rect); an empty rect at the centre if none has.
glm::vec4 coveredTileRect(const std::uint8_t* tile, std::size_t stride, std::uint32_t tileSize);

ImpostorAtlas buildImpostorAtlas(gpu::Context& ctx, const Crowd& crowd, std::uint32_t tileSize = 64);

}  // namespace vantage::render
