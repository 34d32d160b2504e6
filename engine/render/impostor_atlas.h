// The impostor atlas of a crowd: for every archetype, one 64x64 tile per (key pose, yaw bin),
// rendered at start-up with CharacterRenderer from the character itself (lit as the crowd is),
// transparent around the character. crowd_impostor.vert picks a character's tile from its
// dominant key pose and the direction it is seen from, and draws only the tile's covered part.
//
// The image holds the tiles at VANTAGE_IMPOSTOR_LEVELS sizes side by side (levels, not mipmaps:
// the sampler reads one level with nearest texels and no level selection): level l's tiles are
// tileSize / 2^l texels, its block of columns x rowCount tiles starts 2 - 2^(1 - l) level-0
// widths from the left (0, 1, 1.5, 1.75). A far character a few pixels tall reads the level
// nearest its size (vantage/impostor.glsl): each texel an average of the level-0 texels it
// covers, so it neither sparkles as the camera moves nor scatters its reads over a large tile.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "crowd/crowd.h"
#include "crowd/far_poses.h"
#include "gpu/resources.h"
#include "vantage/gpu_types.h"

namespace vantage::render {

struct ImpostorAtlasOptions {
  std::uint32_t tileSize = 64;  // a multiple of 2^(VANTAGE_IMPOSTOR_LEVELS - 1)
  // Rows of blended poses along the wave path of every archetype a wave-mapped instance uses
  // (crowd/far_poses.h), within `bound` of every pose the path gives: a far character then shows
  // its own pose. Without, the far level shows the nearest key pose.
  bool wavePoses = true;
  // 0.1 rad moves a hand about a pixel on the far level's largest characters (40 px tall).
  FarPoseBound bound{0.1f, 0.03f};
  std::uint32_t maxWavePoses = 80;  // per archetype
  // The image's height in tiles at most (the device's maxImageDimension2D / tileSize): where the
  // wave poses the bound asks for do not fit, each archetype gets an even share of what does
  // (spread evenly along the path; farPoseWorst says what was met).
  std::uint32_t maxRows = 16384 / 64;
};

struct ImpostorAtlas {
  gpu::Image image;                                 // RGBA8 UNORM holding sRGB-encoded texels, all levels
  std::uint32_t tileSize = 64, columns = VANTAGE_IMPOSTOR_YAW_BINS, rowCount = 0;
  std::vector<gpu::ImpostorArchetypeGpu> archetypes;  // per archetype: its first row, its table
  std::vector<gpu::ImpostorRowGpu> rows;              // per row: the tiles' frame
  std::vector<Pose> poses;                            // per row: the pose its tiles show
  std::vector<gpu::ImpostorTileGpu> tiles;            // per (row, yaw bin): its covered part
  // Per archetype with wave poses, VANTAGE_FAR_POSE_STEPS entries (ImpostorArchetypeGpu::rows.z):
  // the row (from the archetype's first) a far character at each step of its wave path shows.
  std::vector<std::uint32_t> farPoseRows;
  std::vector<PoseDistance> farPoseWorst;  // per archetype: what its wave poses met (0 without)
};

// The part of one tileSize² RGBA8 tile (rows `stride` bytes apart) whose texels have any alpha,
// as fractions of the tile (ImpostorTileGpu::rect); an empty rect at the centre if none has.
glm::vec4 coveredTileRect(const std::uint8_t* tile, std::size_t stride, std::uint32_t tileSize);

// One level down: width / 2 x height / 2 texels (both even), each the mean of a 2x2 block with
// its colour weighted by alpha (a transparent texel lends the block no colour); a block without
// alpha is transparent black. `rgba` is width x height RGBA8, rows packed.
std::vector<std::uint8_t> halveRgba8(std::span<const std::uint8_t> rgba, std::uint32_t width,
                                     std::uint32_t height);

ImpostorAtlas buildImpostorAtlas(gpu::Context& ctx, const Crowd& crowd, const ImpostorAtlasOptions& options = {});

}  // namespace vantage::render
