#include "render/impostor_atlas.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "anim/pose.h"
#include "render/character_renderer.h"
#include "render/target.h"

namespace vantage::render {
namespace {

// The frame around one key pose (character space): centre, width, height. The quad turns with
// the camera about +Y, so its width holds the pose's largest horizontal extent from any side
// (the radius of its footprint around the centre, twice).
gpu::ImpostorRowGpu tileFrame(const Character& c, const Pose& p) {
  std::vector<glm::mat4> model(c.nodes.size()), palette(c.palette.size());
  std::vector<SkinnedVertex> verts(c.vertices.size());
  computeModelMatrices(c, p, model);
  computeSkinPalette(c, model, palette);
  skinVertices(c, p, palette, verts);
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  for (const Primitive& prim : c.primitives)
    if (prim.lod == 0)
      for (std::uint32_t v = prim.firstVertex; v < prim.firstVertex + prim.vertexCount; ++v) {
        lo = glm::min(lo, verts[v].position);
        hi = glm::max(hi, verts[v].position);
      }
  if (!(lo.x <= hi.x)) return {glm::vec4(0.0f, 1.0f, 0.0f, 1.0f), glm::vec4(2.0f, 0, 0, 0)};
  const glm::vec3 center = 0.5f * (lo + hi);
  float radius = 0.0f;
  for (const Primitive& prim : c.primitives)
    if (prim.lod == 0)
      for (std::uint32_t v = prim.firstVertex; v < prim.firstVertex + prim.vertexCount; ++v)
        radius = std::max(radius, glm::length(glm::vec2(verts[v].position.x - center.x,
                                                        verts[v].position.z - center.z)));
  return {glm::vec4(center, 2.0f * radius * 1.04f), glm::vec4((hi.y - lo.y) * 1.04f, 0, 0, 0)};
}

}  // namespace

glm::vec4 coveredTileRect(const std::uint8_t* tile, std::size_t stride, std::uint32_t tileSize) {
  std::uint32_t x0 = tileSize, y0 = tileSize, x1 = 0, y1 = 0;  // texels [x0, x1) x [y0, y1)
  for (std::uint32_t y = 0; y < tileSize; ++y)
    for (std::uint32_t x = 0; x < tileSize; ++x)
      if (tile[y * stride + x * 4 + 3] != 0) {
        x0 = std::min(x0, x), x1 = std::max(x1, x + 1);
        y0 = std::min(y0, y), y1 = std::max(y1, y + 1);
      }
  if (x1 == 0) return glm::vec4(0.5f);
  return glm::vec4(float(x0), float(y0), float(x1), float(y1)) / float(tileSize);
}

std::vector<std::uint8_t> halveRgba8(std::span<const std::uint8_t> rgba, std::uint32_t width,
                                     std::uint32_t height) {
  assert(width % 2 == 0 && height % 2 == 0 && rgba.size() == std::size_t{width} * height * 4);
  const std::uint32_t w = width / 2, h = height / 2;
  std::vector<std::uint8_t> out(std::size_t{w} * h * 4);
  for (std::uint32_t y = 0; y < h; ++y)
    for (std::uint32_t x = 0; x < w; ++x) {
      std::uint32_t alpha = 0, color[3] = {0, 0, 0};
      for (std::uint32_t k = 0; k < 4; ++k) {
        const std::uint8_t* t = &rgba[((std::size_t{2 * y + k / 2}) * width + 2 * x + k % 2) * 4];
        alpha += t[3];
        for (int c = 0; c < 3; ++c) color[c] += std::uint32_t{t[c]} * t[3];
      }
      std::uint8_t* o = &out[(std::size_t{y} * w + x) * 4];
      for (int c = 0; c < 3; ++c) o[c] = alpha ? std::uint8_t((color[c] + alpha / 2) / alpha) : 0;
      o[3] = std::uint8_t((alpha + 2) / 4);
    }
  return out;
}

namespace {

bool usesWave(const Crowd& crowd, std::size_t archetype) {
  for (const Instance& in : crowd.instances)
    if (in.archetype == archetype && in.mapping == MappingKind::kWave) return true;
  return false;
}

}  // namespace

ImpostorAtlas buildImpostorAtlas(gpu::Context& ctx, const Crowd& crowd, const ImpostorAtlasOptions& options) {
  const std::uint32_t tileSize = options.tileSize;
  assert(tileSize % (1u << (VANTAGE_IMPOSTOR_LEVELS - 1)) == 0);
  ImpostorAtlas atlas;
  atlas.tileSize = tileSize;
  // What the wave poses may take: the rows the key poses leave, shared evenly.
  std::uint32_t keyRows = 0, waveArchetypes = 0;
  for (std::size_t ai = 0; ai < crowd.archetypes.size(); ++ai) {
    keyRows += std::uint32_t(crowd.archetypes[ai].viewSpace->poses().size());
    waveArchetypes += options.wavePoses && usesWave(crowd, ai) ? 1 : 0;
  }
  const std::uint32_t waveShare =
      waveArchetypes ? std::min(options.maxWavePoses, (options.maxRows - std::min(keyRows, options.maxRows)) / waveArchetypes) : 0;
  for (std::size_t ai = 0; ai < crowd.archetypes.size(); ++ai) {
    const Archetype& a = crowd.archetypes[ai];
    gpu::ImpostorArchetypeGpu info{glm::uvec4(atlas.rowCount, 0, 0, 0)};
    atlas.poses.insert(atlas.poses.end(), a.viewSpace->poses().begin(), a.viewSpace->poses().end());
    PoseDistance worst;
    if (options.wavePoses && usesWave(crowd, ai) && waveShare > 0) {
      const WavePoseSamples samples = sampleWavePoses(a, options.bound, waveShare);
      const auto keyPoses = std::uint32_t(a.viewSpace->poses().size());
      info.rows.z = std::uint32_t(atlas.farPoseRows.size());
      info.rows.w = 1;
      for (const std::uint32_t k : samples.forStep) atlas.farPoseRows.push_back(keyPoses + k);
      atlas.poses.insert(atlas.poses.end(), samples.poses.begin(), samples.poses.end());
      worst = samples.worst;
    }
    atlas.farPoseWorst.push_back(worst);
    atlas.archetypes.push_back(info);
    for (std::size_t p = info.rows.x; p < atlas.poses.size(); ++p) atlas.rows.push_back(tileFrame(*a.character, atlas.poses[p]));
    atlas.rowCount = std::uint32_t(atlas.poses.size());
  }
  for (auto& t : atlas.archetypes) t.rows.y = std::max(atlas.rowCount, 1u);
  const std::uint32_t width = tileSize * atlas.columns, height = tileSize * std::max(atlas.rowCount, 1u);
  std::vector<std::uint8_t> pixels(std::size_t{width} * height * 4, 0);

  // One tile per submission: a row's tiles in one submission took lavapipe longer, drawn side by
  // side in one pass or in a pass each (the wave scene's rows: 3.9-4.5 s and 2.2 s, against 1.7 s
  // one tile at a time: docs/PERFORMANCE.md).
  OffscreenTarget target(ctx, {tileSize, tileSize});
  Lighting light;
  for (std::size_t ai = 0; ai < crowd.archetypes.size(); ++ai) {
    const Archetype& a = crowd.archetypes[ai];
    const Character& c = *a.character;
    CharacterRenderer renderer(ctx, c, target.colorFormat(), kDepthFormat, 1);
    std::vector<glm::mat4> model(c.nodes.size()), palette(c.palette.size());
    const std::size_t end = ai + 1 < crowd.archetypes.size() ? atlas.archetypes[ai + 1].rows.x : atlas.rowCount;
    for (std::size_t row = atlas.archetypes[ai].rows.x; row < end; ++row) {
      const Pose& pose = atlas.poses[row];
      const gpu::ImpostorRowGpu& frame = atlas.rows[row];
      const float w = frame.frame.w, h = frame.size.x;
      computeModelMatrices(c, pose, model);
      computeSkinPalette(c, model, palette);
      for (std::uint32_t bin = 0; bin < atlas.columns; ++bin) {
        // A long lens from the bin's direction (the character faces +Z): nearly orthographic,
        // so the tile matches a camera-facing quad of the frame's size.
        const float yaw = 6.2831853f * float(bin) / float(atlas.columns);
        Camera cam;
        cam.fovYDegrees = 6.0f;
        const float distance = 0.5f * h / std::tan(glm::radians(cam.fovYDegrees) * 0.5f);
        cam.lookAt = glm::vec3(frame.frame);
        cam.position = cam.lookAt + distance * glm::vec3(std::sin(yaw), 0.0f, std::cos(yaw));
        cam.nearPlane = distance - std::max(w, h);
        cam.farPlane = distance + std::max(w, h);
        // The square tile holds the w x h frame: the projection's aspect stretches it.
        renderer.update(0, palette, pose.morphWeights, makeFrameUniforms(cam, w / h, light));
        ctx.submitAndWait([&](VkCommandBuffer cb) {
          // The pose's skinned vertices serve all its yaw bins (the last submission finished).
          if (bin == 0) renderer.recordSkin(cb, 0);
          target.begin(cb, glm::vec4(0.0f));
          renderer.recordDraw(cb, 0, glm::mat4(1.0f));
          target.endAndCopy(cb);
        });
        const std::vector<std::uint8_t> tile = target.pixels();
        for (std::uint32_t y = 0; y < tileSize; ++y)
          std::copy_n(tile.begin() + std::size_t{y} * tileSize * 4, tileSize * 4,
                      pixels.begin() + ((row * tileSize + y) * width + std::size_t{bin} * tileSize) * 4);
      }
    }
  }
  for (std::uint32_t row = 0; row < atlas.rowCount; ++row)
    for (std::uint32_t bin = 0; bin < atlas.columns; ++bin)
      atlas.tiles.push_back({coveredTileRect(&pixels[(std::size_t{row} * tileSize * width + bin * tileSize) * 4],
                                             std::size_t{width} * 4, tileSize)});
  if (atlas.tiles.empty()) atlas.tiles.push_back({glm::vec4(0.5f)});  // no key poses: a buffer all the same
  // The levels side by side: level l (width >> l, height >> l) from x = 2 * width * (1 - 2^-l).
  const std::uint32_t packedWidth = 2 * width - (width >> (VANTAGE_IMPOSTOR_LEVELS - 1));
  std::vector<std::uint8_t> packed(std::size_t{packedWidth} * height * 4, 0);
  std::vector<std::uint8_t> level = std::move(pixels);
  for (std::uint32_t l = 0, x0 = 0; l < VANTAGE_IMPOSTOR_LEVELS; x0 += width >> l, ++l) {
    if (l > 0) level = halveRgba8(level, width >> (l - 1), height >> (l - 1));
    for (std::uint32_t y = 0; y < (height >> l); ++y)
      std::copy_n(level.begin() + std::size_t{y} * (width >> l) * 4, (width >> l) * 4,
                  packed.begin() + (std::size_t{y} * packedWidth + x0) * 4);
  }
  // Sampled as stored: the impostor shader tints and writes encoded colour (vantage/srgb.glsl).
  atlas.image = gpu::uploadImageRgba8(ctx, packedWidth, height, packed, VK_FORMAT_R8G8B8A8_UNORM);
  return atlas;
}

}  // namespace vantage::render
