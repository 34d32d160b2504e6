#include "render/impostor_atlas.h"

#include <algorithm>
#include <cmath>

#include "anim/pose.h"
#include "render/character_renderer.h"
#include "render/target.h"

namespace vantage::render {
namespace {

// A square frame around every key pose: centre and edge in character space.
glm::vec4 tileFrame(const Archetype& a) {
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  const Character& c = *a.character;
  std::vector<glm::mat4> model(c.nodes.size()), palette(c.palette.size());
  std::vector<SkinnedVertex> verts(c.vertices.size());
  for (const Pose& p : a.viewSpace->poses()) {
    computeModelMatrices(c, p, model);
    computeSkinPalette(c, model, palette);
    skinVertices(c, p, palette, verts);
    for (const Primitive& prim : c.primitives) {
      if (prim.lod != 0) continue;
      for (std::uint32_t v = prim.firstVertex; v < prim.firstVertex + prim.vertexCount; ++v) {
        lo = glm::min(lo, verts[v].position);
        hi = glm::max(hi, verts[v].position);
      }
    }
  }
  if (!(lo.x <= hi.x)) return glm::vec4(0.0f, 1.0f, 0.0f, 2.0f);
  const glm::vec3 center = 0.5f * (lo + hi);
  // The tile turns with the yaw: its width must hold the widest horizontal extent.
  const float horizontal = glm::length(glm::vec2(hi.x - lo.x, hi.z - lo.z));
  return glm::vec4(center, 1.08f * std::max(horizontal, hi.y - lo.y));
}

}  // namespace

ImpostorAtlas buildImpostorAtlas(gpu::Context& ctx, const Crowd& crowd, std::uint32_t tileSize) {
  ImpostorAtlas atlas;
  atlas.tileSize = tileSize;
  for (const Archetype& a : crowd.archetypes) {
    atlas.archetypes.push_back({tileFrame(a), glm::uvec4(atlas.rows, 0, 0, 0)});
    atlas.rows += std::uint32_t(a.viewSpace->poses().size());
  }
  for (auto& t : atlas.archetypes) t.rows.y = std::max(atlas.rows, 1u);
  const std::uint32_t width = tileSize * atlas.columns, height = tileSize * std::max(atlas.rows, 1u);
  std::vector<std::uint8_t> pixels(std::size_t{width} * height * 4, 0);

  OffscreenTarget target(ctx, {tileSize, tileSize});
  Lighting light;
  for (std::size_t ai = 0; ai < crowd.archetypes.size(); ++ai) {
    const Archetype& a = crowd.archetypes[ai];
    const Character& c = *a.character;
    const glm::vec4 frame = atlas.archetypes[ai].centerSize;
    CharacterRenderer renderer(ctx, c, target.colorFormat(), kDepthFormat, 1);
    std::vector<glm::mat4> model(c.nodes.size()), palette(c.palette.size());
    for (std::size_t p = 0; p < a.viewSpace->poses().size(); ++p) {
      const Pose& pose = a.viewSpace->poses()[p];
      computeModelMatrices(c, pose, model);
      computeSkinPalette(c, model, palette);
      for (std::uint32_t bin = 0; bin < atlas.columns; ++bin) {
        // A long lens from the bin's direction (the character faces +Z): nearly orthographic,
        // so the tile matches a camera-facing quad of the frame's size.
        const float yaw = 6.2831853f * float(bin) / float(atlas.columns);
        Camera cam;
        cam.fovYDegrees = 6.0f;
        const float distance = 0.5f * frame.w / std::tan(glm::radians(cam.fovYDegrees) * 0.5f);
        cam.target = glm::vec3(frame);
        cam.position = cam.target + distance * glm::vec3(std::sin(yaw), 0.0f, std::cos(yaw));
        cam.nearPlane = distance - frame.w;
        cam.farPlane = distance + frame.w;
        renderer.update(0, palette, pose.morphWeights, makeFrameUniforms(cam, 1.0f, light));
        ctx.submitAndWait([&](VkCommandBuffer cb) {
          renderer.recordSkin(cb, 0);
          target.begin(cb, glm::vec4(0.0f));
          renderer.recordDraw(cb, 0, glm::mat4(1.0f));
          target.endAndCopy(cb);
        });
        const std::vector<std::uint8_t> tile = target.pixels();
        const std::size_t row = atlas.archetypes[ai].rows.x + p;
        for (std::uint32_t y = 0; y < tileSize; ++y)
          std::copy_n(tile.begin() + std::size_t{y} * tileSize * 4, tileSize * 4,
                      pixels.begin() + ((row * tileSize + y) * width + std::size_t{bin} * tileSize) * 4);
      }
    }
  }
  atlas.image = gpu::uploadImageRgba8(ctx, width, height, pixels);
  return atlas;
}

}  // namespace vantage::render
