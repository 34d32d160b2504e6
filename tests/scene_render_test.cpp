// A crowd scene's frame (render/scene_renderer.h): the sun's shadow falls where the light
// projects the character onto the scenery and nowhere else; one-sided scenery is culled from
// behind; a UNORM target (the shaders encode sRGB) shows the frame an _SRGB target does; scenery
// out of view is skipped and the frame is the same; the shadow map, redrawn every other frame,
// holds the casters of the frame that drew it; the sky paints every pixel, so the target needs no
// clear; frames in flight through the shadow pass, crowd, scenery and sky have no hazards
// (synchronization validation).
#include <cmath>

#include <gtest/gtest.h>

#include "crowd/stadium.h"
#include "crowd_frame.h"
#include "gpu/commands.h"
#include "gpu_fixture.h"
#include "io/viewspace_json.h"
#include "render/crowd_instruments.h"
#include "render/scene_renderer.h"
#include "render/target.h"

namespace vantage {
namespace {

constexpr VkExtent2D kSize{192, 144};

// One frame of `renderer` into an offscreen target, read back.
std::vector<std::uint8_t> renderScene(gpu::Context& ctx, render::SceneRenderer& renderer,
                                      const GlobalCamera& camera,
                                      VkFormat format = render::kOffscreenColorFormat,
                                      const render::SceneFrameSettings& settings = {}) {
  render::OffscreenTarget target(ctx, kSize, format);
  renderer.update(0, camera, kSize, settings);
  ctx.submitAndWait([&](VkCommandBuffer cb) {
    renderer.recordBeforeRendering(cb, 0);
    target.begin(cb, glm::vec4(0.0f, 0.0f, 1.0f, 1.0f));
    renderer.recordDraw(cb, 0);
    target.endAndCopy(cb);
  });
  return target.pixels();
}

// Mean luminance (0..255) of the 3x3 pixels around the world point `p`.
float luminanceAt(const std::vector<std::uint8_t>& px, const GlobalCamera& cam, const glm::vec3& p) {
  const glm::vec4 clip = cam.projection(float(kSize.width) / float(kSize.height)) * cam.view() * glm::vec4(p, 1.0f);
  const glm::vec2 ndc = glm::vec2(clip) / clip.w;
  const int x = int((ndc.x * 0.5f + 0.5f) * float(kSize.width)), y = int((ndc.y * 0.5f + 0.5f) * float(kSize.height));
  EXPECT_TRUE(x >= 1 && y >= 1 && x + 1 < int(kSize.width) && y + 1 < int(kSize.height)) << x << "," << y;
  float sum = 0.0f;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const std::size_t i = 4 * (std::size_t(y + dy) * kSize.width + std::size_t(x + dx));
      sum += 0.2126f * px[i] + 0.7152f * px[i + 1] + 0.0722f * px[i + 2];
    }
  return sum / 9.0f;
}

// One standing humanoid (sphere_1a's) at the origin: empty, with a test failure, if it does not load.
Crowd oneCharacter() {
  auto loaded = loadViewSpace(std::string(VANTAGE_DEMOS_DIR) + "/viewspaces/sphere_1a.json");
  if (!loaded.ok()) return ADD_FAILURE() << loaded.error().message, Crowd{};
  auto archetype = makeArchetype(loaded->character, std::make_shared<const ViewSpace>(loaded->viewSpace),
                                 loaded->stencil);
  if (!archetype.ok()) return ADD_FAILURE() << archetype.error().message, Crowd{};
  Crowd crowd;
  crowd.archetypes.push_back(*archetype);
  crowd.instances.push_back(Instance{});
  return crowd;
}

// The procedural pitch with two rows of stands.
Character twoRowStadium() {
  StadiumOptions so;
  so.rows = 2;
  return buildStadium(so);
}

class SceneRender : public test::GpuTest {};

// The wave scene from the pitch, close to one stand's first rows: meshes, impostors, stands,
// pitch, shadows and sky in view, most of the stadium behind or beside the camera.
struct StandView {
  Scene scene;
  render::SceneRenderOptions options;
  GlobalCamera camera;
  explicit StandView(std::uint32_t characters = 2000) : scene(test::loadWaveScene(characters)), camera(scene.camera(0.0f)) {
    options.lighting = scene.lighting;
    options.lighting.shadowMapSize = 512;
    camera.position = {0.0f, 2.0f, -18.0f};
    camera.lookAt = {0.0f, 4.0f, -30.0f};
  }
};

// One standing humanoid in the middle of the procedural pitch, seen from above, the sun low from
// +x; `shadow` is where the sun projects its chest (1.2 m up: the humanoid is 1.75 m tall) onto
// the pitch (y = 0), clear of the body seen from above (arms reach 0.9 m).
struct CharacterInTheSun {
  Crowd crowd = oneCharacter();
  Character stadium = twoRowStadium();
  GlobalCamera cam;
  render::SceneRenderOptions options;
  glm::vec3 shadow{0.0f};
  CharacterInTheSun() {
    cam.position = {0.0f, 9.0f, 2.5f};
    cam.lookAt = {0.0f, 0.0f, 0.0f};
    options.lighting.direction = glm::normalize(glm::vec3(-1.5f, -1.0f, 0.0f));
    options.lighting.shadowStrength = 1.0f;
    const glm::vec3 chest(0.0f, 1.2f, 0.0f), d = options.lighting.direction;
    shadow = chest + d * (chest.y / -d.y);
  }
};

TEST_F(SceneRender, ShadowFallsWhereTheSunProjectsTheCharacter) {
  const CharacterInTheSun v;
  ASSERT_EQ(v.crowd.instances.size(), 1u);
  render::SceneRenderOptions unshadowed = v.options;
  unshadowed.lighting.shadows = false;
  render::SceneRenderer withShadows(*ctx_, v.crowd, &v.stadium, render::kOffscreenColorFormat,
                                    render::kDepthFormat, 1, v.options);
  render::SceneRenderer without(*ctx_, v.crowd, &v.stadium, render::kOffscreenColorFormat,
                                render::kDepthFormat, 1, unshadowed);
  const auto a = renderScene(*ctx_, withShadows, v.cam);
  const auto b = renderScene(*ctx_, without, v.cam);

  // Where the sun projects the chest: shadowed; the point as far on the sunny side: not.
  const glm::vec3 sunny = glm::vec3(-v.shadow.x, 0.0f, -v.shadow.z);
  ASSERT_GT(glm::length(glm::vec2(v.shadow.x, v.shadow.z)), 1.2f);
  EXPECT_LT(luminanceAt(a, v.cam, v.shadow), 0.8f * luminanceAt(b, v.cam, v.shadow));
  EXPECT_NEAR(luminanceAt(a, v.cam, sunny), luminanceAt(b, v.cam, sunny), 2.0f);
  // Far from the character the two frames agree too: no self-shadowing of the pitch.
  EXPECT_NEAR(luminanceAt(a, v.cam, {1.0f, 0.0f, 1.5f}), luminanceAt(b, v.cam, {1.0f, 0.0f, 1.5f}), 2.0f);
}

// An impostor casts its shadow while its frame on screen is at least CrowdRenderOptions::
// shadowPixels, and none when smaller, drawn as a point sprite (the shadow pass draws the map
// pass's list of casters) or as a quad (the shadow pass's vertex shader leaves it out). The
// humanoid of the test above as an impostor (LOD thresholds out of reach), its frame about 30
// pixels on this screen.
TEST_F(SceneRender, ImpostorsSmallerThanShadowPixelsCastNoShadow) {
  CharacterInTheSun v;
  ASSERT_EQ(v.crowd.instances.size(), 1u);
  v.options.lod.pixels[0] = v.options.lod.pixels[1] = 1e9f;  // every character an impostor
  for (const bool point : {true, false}) {
    SCOPED_TRACE(point ? "point sprite" : "quad");
    float framePixels = 0.0f;  // the impostor's frame on screen (ImpostorQuadGpu.size.z)
    auto render = [&](float shadowPixels, bool shadows) {
      render::SceneRenderOptions o = v.options;
      o.lighting.shadowPixels = shadowPixels;  // the crowd reads it with the frame's lighting
      if (!point) o.crowd.pointSpritePixels = 0.0f;
      o.lighting.shadows = shadows;
      render::SceneRenderer renderer(*ctx_, v.crowd, &v.stadium, render::kOffscreenColorFormat,
                                     render::kDepthFormat, 1, o);
      auto px = renderScene(*ctx_, renderer, v.cam);
      const auto rb = render::readBackCrowd(renderer.crowd());
      EXPECT_EQ(rb.slots[0].info.y % VANTAGE_MAX_LODS, 2u);
      EXPECT_EQ(rb.counters.drawCount.z + rb.lineDraws.size(), point ? 1u : 0u);  // sprite records
      // The shadow pass's point records: the character's, if it is a point sprite that casts
      // (without shadows none).
      const bool casts = shadows && point && rb.impostorQuads[0].size.z >= shadowPixels;
      EXPECT_EQ(rb.counters.drawCount.w, casts ? 1u : 0u);
      if (casts && rb.shadowPointDraws.size() == 1) {
        EXPECT_EQ(rb.shadowPointDraws[0].indexCount, 1u);  // one vertex: this character
      }
      framePixels = rb.impostorQuads[0].size.z;
      return px;
    };
    const auto unshadowed = render(0.0f, false);
    const auto allCast = render(0.0f, true), below = render(10.0f, true), noneCast = render(1000.0f, true);
    EXPECT_GT(framePixels, 10.0f);
    EXPECT_LT(framePixels, 1000.0f);
    const float lit = luminanceAt(unshadowed, v.cam, v.shadow);
    EXPECT_LT(luminanceAt(allCast, v.cam, v.shadow), 0.8f * lit);
    EXPECT_LT(luminanceAt(below, v.cam, v.shadow), 0.8f * lit);  // 10 px: the frame is larger, it casts
    EXPECT_TRUE(noneCast == unshadowed);  // nothing else casts a shadow here
  }
}

// Scenery of a one-sided material (glTF's default) is culled from behind; a double-sided one is
// drawn from both sides. From under the pitch: the sky where the pitch is one-sided, grass where
// it is double-sided.
TEST_F(SceneRender, SceneryBackFacesAreCulledUnlessItsMaterialIsDoubleSided) {
  const Crowd crowd = oneCharacter();
  ASSERT_EQ(crowd.instances.size(), 1u);
  const Character oneSided = twoRowStadium();
  Character doubleSided = oneSided;
  for (Material& m : doubleSided.materials) m.doubleSided = true;

  GlobalCamera below;
  below.position = {0.0f, -6.0f, 4.0f};
  below.lookAt = {0.0f, 0.0f, 0.0f};
  render::SceneRenderOptions options;
  options.lighting.shadows = false;
  auto frame = [&](const Character* scenery) {
    render::SceneRenderer renderer(*ctx_, crowd, scenery, render::kOffscreenColorFormat, render::kDepthFormat,
                                   1, options);
    return renderScene(*ctx_, renderer, below);
  };
  const auto sky = frame(nullptr), culled = frame(&oneSided), drawn = frame(&doubleSided);
  const glm::vec3 pitch(3.0f, 0.0f, 1.0f);  // clear of the character
  EXPECT_NEAR(luminanceAt(culled, below, pitch), luminanceAt(sky, below, pitch), 1.0f);
  EXPECT_LT(luminanceAt(drawn, below, pitch), 0.8f * luminanceAt(sky, below, pitch));
}

TEST_F(SceneRender, UnormTargetShowsTheFrameAnSrgbTargetShows) {
  const StandView view;
  std::vector<std::uint8_t> frames[2];
  const VkFormat formats[2] = {VK_FORMAT_R8G8B8A8_SRGB, VK_FORMAT_R8G8B8A8_UNORM};
  for (int i = 0; i < 2; ++i) {
    render::SceneRenderer renderer(*ctx_, view.scene.crowd, &view.scene.stadium, formats[i],
                                   render::kDepthFormat, 1, view.options);
    frames[i] = renderScene(*ctx_, renderer, view.camera, formats[i]);
  }
  ASSERT_EQ(frames[0].size(), frames[1].size());
  // The shaders' encode is within half a step of the exact curve; scenery and impostors blend
  // encoded colours (soft shadow edges, filtered atlas texels): a step or two apart there.
  std::size_t close = 0, pixels = frames[0].size() / 4;
  double sum = 0.0;
  for (std::size_t p = 0; p < pixels; ++p) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(int(frames[0][4 * p + c]) - int(frames[1][4 * p + c])));
    close += worst <= 2;
    sum += worst;
  }
  EXPECT_GT(double(close) / double(pixels), 0.999);
  EXPECT_LT(sum / double(pixels), 0.5);
}

// The procedural stands are drawn in relief (crowd/stadium.h: slopes whose fragment shader finds
// the tread or riser under each pixel): from the pitch, close to the first rows, with the crowd
// and its shadows, the frame is the one the steps themselves give, but for pixels along the
// steps' edges and the seated characters' feet (the slope lies in front of the treads).
TEST_F(SceneRender, ReliefStandsShowWhatTheStepsShow) {
  const StandView view;
  const Scene& scene = view.scene;
  ASSERT_TRUE(scene.seatSurface.has_value());
  ASSERT_GT(scene.stadium.materials[1].reliefRise, 0.0f);
  auto settled = [&](const Character& stands, const GlobalCamera& camera) {
    render::SceneRenderer renderer(*ctx_, scene.crowd, &stands, render::kOffscreenColorFormat,
                                   render::kDepthFormat, 1, view.options);
    renderScene(*ctx_, renderer, camera);  // by the second frame the map holds this camera's casters
    return renderScene(*ctx_, renderer, camera);
  };
  GlobalCamera above = view.camera;  // the rows from above, the treads in view
  above.position = {0.0f, 14.0f, -12.0f};
  above.lookAt = {0.0f, 6.0f, -34.0f};
  for (const GlobalCamera& camera : {view.camera, above}) {
    const auto steps = settled(*scene.seatSurface, camera), relief = settled(scene.stadium, camera);
    ASSERT_EQ(steps.size(), relief.size());
    std::size_t differ = 0;
    double sum = 0.0;
    for (std::size_t i = 0; i < steps.size(); i += 4) {
      int most = 0;
      for (int c = 0; c < 3; ++c) most = std::max(most, std::abs(int(steps[i + c]) - int(relief[i + c])));
      differ += most > 40;
      sum += most;
    }
    const double pixels = double(steps.size() / 4);
    EXPECT_LT(double(differ) / pixels, 0.03) << differ << " pixels differ by more than 40";
    EXPECT_LT(sum / pixels, 4.0) << "mean difference (largest channel)";
  }
}

TEST_F(SceneRender, SceneryOutOfViewIsSkippedAndNothingInViewIsMissed) {
  const StandView view;
  const Scene& scene = view.scene;
  render::SceneRenderer renderer(*ctx_, scene.crowd, &scene.stadium, render::kOffscreenColorFormat,
                                 render::kDepthFormat, 1, view.options);
  // The second of two frames from `camera`: the shadow map is redrawn every other frame, so by
  // the second it holds this camera's casters, whatever the renderer drew before.
  auto settled = [&](const GlobalCamera& camera, const render::SceneFrameSettings& settings) {
    renderScene(*ctx_, renderer, camera, render::kOffscreenColorFormat, settings);
    return renderScene(*ctx_, renderer, camera, render::kOffscreenColorFormat, settings);
  };
  const auto culled = settled(view.camera, {});
  const std::uint32_t drawn = renderer.environment().drawnTriangleCount(0);
  render::SceneFrameSettings everything;
  everything.cullScenery = false;
  const auto all = settled(view.camera, everything);
  EXPECT_EQ(renderer.environment().drawnTriangleCount(0), renderer.environment().triangleCount());
  EXPECT_GT(drawn, 0u);
  EXPECT_LT(drawn, renderer.environment().triangleCount() / 2);
  EXPECT_TRUE(culled == all) << "the frame changed when the chunks out of view were skipped";
  // Along the scene's own path, and from high above the pitch: the same frames either way.
  std::vector<GlobalCamera> others;
  for (float t : {1.0f, 3.5f, 6.0f, 9.5f}) others.push_back(scene.camera(t));
  others.push_back(scene.camera(0.0f));
  others.back().position = {0.0f, 80.0f, 5.0f};
  others.back().lookAt = {0.0f, 0.0f, 0.0f};
  for (const GlobalCamera& c : others)
    EXPECT_TRUE(settled(c, {}) == settled(c, everything))
        << "camera at " << c.position.x << "," << c.position.y << "," << c.position.z;
}

TEST_F(SceneRender, FarCharactersAsSpritesLookAsQuadsDoEvenAtTheEdges) {
  // Far characters a few pixels tall become sprites, points or wide lines (FarSpriteClassGpu),
  // neighbours side by side a line for the two; those whose square crosses the view's edge stay
  // quads (a point whose centre leaves the view is dropped whole). From across the stadium, at the
  // test's small size, most of the crowd is tiny, and the view cuts through it. Frames: quads
  // only, points only, lines, lines with pairs (the default). 10,000 characters fill most seats,
  // so that neighbours sit side by side.
  const StandView view(10000);
  const Scene& scene = view.scene;
  GlobalCamera camera = scene.camera(0.0f);
  camera.position = {0.0f, 6.0f, 20.0f};
  camera.lookAt = {0.0f, 8.0f, -30.0f};
  constexpr int kVariants = 4;
  std::vector<std::uint8_t> frames[kVariants];
  std::size_t pointRecords[kVariants], lineRecords[kVariants], lines[kVariants], sprites[kVariants];
  for (int i = 0; i < kVariants; ++i) {
    render::SceneRenderOptions options = view.options;
    if (i == 0) options.crowd.pointSpritePixels = 0.0f;
    options.crowd.lineSprites = i >= 2;
    options.crowd.pairSprites = i == 3;
    render::SceneRenderer renderer(*ctx_, scene.crowd, &scene.stadium, render::kOffscreenColorFormat,
                                   render::kDepthFormat, 1, options);
    renderScene(*ctx_, renderer, camera);  // the next frame's shadow map holds this camera's casters
    frames[i] = renderScene(*ctx_, renderer, camera);
    const auto rb = render::readBackCrowd(renderer.crowd());
    pointRecords[i] = rb.counters.drawCount.z;
    lineRecords[i] = rb.lineDraws.size();
    lines[i] = sprites[i] = 0;
    for (const auto& d : rb.lineDraws) lines[i] += d.indexCount / 2;
    for (std::size_t slot = 0; slot < rb.slots.size(); ++slot)
      sprites[i] += rb.slots[slot].info.y % VANTAGE_MAX_LODS == 2 && rb.impostorQuads[slot].tile.z != 0;
  }
  EXPECT_EQ(pointRecords[0] + lineRecords[0] + sprites[0], 0u);
  EXPECT_GT(pointRecords[1], 0u);
  EXPECT_EQ(lineRecords[1], 0u);
  if (ctx_->limits().lineWidthRange[1] >= 3.0f) {  // wide lines (lavapipe: up to 255 px)
    EXPECT_EQ(pointRecords[2], 0u);  // none here is wider than the widest line
    EXPECT_EQ(lines[2], sprites[2]);  // one line each
    // Pairs: one line for two.
    EXPECT_GE(lines[3], sprites[3] / 2);
    EXPECT_LT(lines[3], sprites[3] * 9 / 10);
  }
  // Filtering differs a little (a sprite's texels are sampled without the quad's perspective), so
  // compare coverage: pixels far apart in colour, over the frame and in its edge columns.
  for (int v = 1; v < kVariants; ++v) {
    SCOPED_TRACE(v == 1 ? "points" : v == 2 ? "lines" : "pairs");
    auto differs = [&](std::size_t x, std::size_t y) {
      const std::size_t i = 4 * (y * kSize.width + x);
      int worst = 0;
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(int(frames[0][i + c]) - int(frames[v][i + c])));
      return worst > 40;
    };
    std::size_t all = 0, edges = 0;
    for (std::size_t y = 0; y < kSize.height; ++y)
      for (std::size_t x = 0; x < kSize.width; ++x) {
        const bool d = differs(x, y);
        all += d;
        edges += d && (x < 3 || x + 3 >= kSize.width);
      }
    const double pixels = double(kSize.width) * kSize.height;
    // Measured: 1.9 % of the frame for points and lines, 2.1 % with pairs (1,632 lines for 2,492
    // sprites); none of the edge columns (points dropped at the edges would be a few %).
    EXPECT_LT(double(all) / pixels, 0.03);
    EXPECT_LT(double(edges) / (6.0 * kSize.height), 0.01);
  }
  // Lines and points cut the same covered parts: nearly the same pixels.
  std::size_t same = 0;
  for (std::size_t i = 0; i < frames[1].size(); ++i) same += frames[1][i] == frames[2][i];
  EXPECT_GT(double(same) / double(frames[1].size()), 0.995);
}

// The counts the map pass keeps while it lists characters: every visible character counted in its
// bucket (frameCounts: the viewer's and the stats' LOD histogram; the sprites, which no draw
// record counts, too), and the shadow pass's casters exactly the sprites at least shadowPixels
// tall. Across the stadium: thousands of sprites, some casting.
TEST_F(SceneRender, EveryDrawnCharacterIsCountedInItsBucketAndLargeSpritesCast) {
  const StandView view(10000);
  GlobalCamera camera = view.scene.camera(0.0f);
  camera.position = {0.0f, 6.0f, 20.0f};
  camera.lookAt = {0.0f, 8.0f, -30.0f};
  render::SceneRenderOptions options = view.options;
  options.lighting.shadowPixels = 6.0f;  // the nearer sprites cast, the farther do not
  render::SceneRenderer renderer(*ctx_, view.scene.crowd, &view.scene.stadium, render::kOffscreenColorFormat,
                                 render::kDepthFormat, 1, options);
  renderScene(*ctx_, renderer, camera);
  const auto rb = render::readBackCrowd(renderer.crowd());
  const auto counts = renderer.crowd().frameCounts(0);
  std::vector<std::uint32_t> perBucket(counts.perBucket.size(), 0);
  std::uint32_t sprites = 0, casters = 0;
  for (std::size_t slot = 0; slot < rb.slots.size(); ++slot) {
    const std::uint32_t bucket = rb.slots[slot].info.y;
    ASSERT_LT(bucket, perBucket.size());
    ++perBucket[bucket];
    if (bucket % VANTAGE_MAX_LODS == 2 && rb.impostorQuads[slot].tile.z != 0) {
      ++sprites;
      casters += rb.impostorQuads[slot].size.z >= options.lighting.shadowPixels;
    }
  }
  EXPECT_EQ(counts.perBucket, perBucket);
  std::uint32_t listed = 0;
  for (const auto& d : rb.shadowPointDraws) listed += d.indexCount;  // one vertex a caster
  EXPECT_EQ(listed, casters);
  EXPECT_GT(sprites, 1000u);
  EXPECT_GT(casters, 10u);
  EXPECT_LT(casters, sprites / 2);
}

// A host drawing into part of its framebuffer (an editor's panel) gives the viewport's offset in
// SceneFrameSettings: the frame there is the one drawn at the origin, the sky's bands and the far
// characters' line sprites (placed by pixel position) included.
TEST_F(SceneRender, AViewportAwayFromTheOriginShowsTheSameFrame) {
  const StandView view;
  GlobalCamera camera = view.scene.camera(0.0f);
  camera.position = {0.0f, 6.0f, 20.0f};  // across the stadium: far characters and sky
  camera.lookAt = {0.0f, 8.0f, -30.0f};
  render::SceneRenderer renderer(*ctx_, view.scene.crowd, &view.scene.stadium, render::kOffscreenColorFormat,
                                 render::kDepthFormat, 1, view.options);
  renderScene(*ctx_, renderer, camera);  // the shadow map holds this camera's casters
  const auto atOrigin = renderScene(*ctx_, renderer, camera);
  if (ctx_->limits().lineWidthRange[1] >= 3.0f && ctx_->limits().pointSizeRange[1] > 1.0f) {
    ASSERT_GT(render::readBackCrowd(renderer.crowd()).lineDraws.size(), 0u);  // wide lines (lavapipe)
  }

  const VkExtent2D wide{2 * kSize.width, kSize.height};
  render::OffscreenTarget target(*ctx_, wide);
  render::SceneFrameSettings settings;
  settings.viewportOffset = {std::int32_t(kSize.width), 0};  // the right half
  renderer.update(0, camera, kSize, settings);
  ctx_->submitAndWait([&](VkCommandBuffer cb) {
    renderer.recordBeforeRendering(cb, 0);
    target.begin(cb, glm::vec4(0.0f, 0.0f, 1.0f, 1.0f));
    const VkViewport viewport{float(kSize.width), 0.0f, float(kSize.width), float(kSize.height), 0.0f, 1.0f};
    const VkRect2D scissor{settings.viewportOffset, kSize};
    vkCmdSetViewport(cb, 0, 1, &viewport);
    vkCmdSetScissor(cb, 0, 1, &scissor);
    renderer.recordDraw(cb, 0);
    target.endAndCopy(cb);
  });
  const auto px = target.pixels();
  std::size_t differ = 0, untouched = 0;
  for (std::size_t y = 0; y < kSize.height; ++y)
    for (std::size_t x = 0; x < kSize.width; ++x) {
      const std::size_t left = 4 * (y * wide.width + x), right = left + 4 * kSize.width;
      differ += !std::equal(px.begin() + right, px.begin() + right + 4, atOrigin.begin() + 4 * (y * kSize.width + x));
      untouched += px[left] == 0 && px[left + 1] == 0 && px[left + 2] == 255;  // the clear
    }
  // lavapipe: none differs (without either offset 1,304 or 10,262 do); other drivers may round a
  // few pixels differently at another position.
  EXPECT_LE(differ, 20u);
  EXPECT_EQ(untouched, std::size_t{kSize.width} * kSize.height);
}

TEST_F(SceneRender, ShadowMapIsRedrawnEveryOtherFrameWithItsCasters) {
  // The map is redrawn whole every other frame, with the characters that frame's camera sees; the
  // frame between shows the casters of the one before. A renderer whose first frame looks at the
  // sky (no characters: no casters) shows its second, at a stand, without the crowd's shadows; its
  // third, redrawing the map, as a new renderer's first frame there; its fourth, which records no
  // shadow pass, the same.
  const StandView view;
  const Scene& scene = view.scene;
  GlobalCamera sky = view.camera;
  sky.lookAt = sky.position + glm::vec3(0.0f, 100.0f, 1.0f);
  auto renderer = [&] {
    return std::make_unique<render::SceneRenderer>(*ctx_, scene.crowd, &scene.stadium,
                                                   render::kOffscreenColorFormat, render::kDepthFormat,
                                                   1, view.options);
  };
  const auto fresh = renderScene(*ctx_, *renderer(), view.camera);
  const auto turns = renderer();
  renderScene(*ctx_, *turns, sky);
  EXPECT_TRUE(renderScene(*ctx_, *turns, view.camera) != fresh) << "the sky frame's map held casters";
  EXPECT_TRUE(renderScene(*ctx_, *turns, view.camera) == fresh) << "the third frame did not redraw the map";
  EXPECT_TRUE(renderScene(*ctx_, *turns, view.camera) == fresh) << "the fourth frame lost the third's casters";
}

// The sky's bands cover the frame: a colour target begun without a clear (what targetClear asks
// for with the sky drawn) shows the frame a cleared one does, whatever it held before.
TEST_F(SceneRender, TheSkyPaintsEveryPixelSoTheTargetNeedsNoClear) {
  StandView v;
  render::SceneRenderer renderer(*ctx_, v.scene.crowd, &v.scene.stadium, render::kOffscreenColorFormat,
                                 render::kDepthFormat, 1, v.options);
  render::OffscreenTarget target(*ctx_, kSize);
  auto frame = [&](const render::SceneFrameSettings& settings, std::optional<glm::vec4> clear) {
    renderer.update(0, v.camera, kSize, settings);
    ctx_->submitAndWait([&](VkCommandBuffer cb) {
      renderer.recordBeforeRendering(cb, 0);
      target.begin(cb, clear);
      renderer.recordDraw(cb, 0);
      target.endAndCopy(cb);
    });
    return target.pixels();
  };
  const auto cleared = frame({}, glm::vec4(0.0f, 1.0f, 0.0f, 1.0f));
  EXPECT_FALSE(renderer.targetClear(0, glm::vec4(1.0f)));
  // The target then holds magenta wherever the frame without a sky left its clear showing: a
  // pixel the sky missed would show magenta, not the first frame's green.
  render::SceneFrameSettings noSky;
  noSky.layers.sky = false;
  ASSERT_NE(frame(noSky, glm::vec4(1.0f, 0.0f, 1.0f, 1.0f)), cleared);
  EXPECT_EQ(renderer.targetClear(0, glm::vec4(1.0f)), glm::vec4(1.0f));
  EXPECT_EQ(frame({}, std::nullopt), cleared);
}

// The sky's gradient follows the direction of each row's ray, whatever the depth range: a
// renderer embedded in another engine may be handed any near and far planes (a scene file's are
// held to 1e6 : 1), and unprojecting the far plane through a 1e30 : 1 projection gave NaN
// colours (black bands).
TEST_F(SceneRender, TheSkyDoesNotDependOnTheDepthRange) {
  StandView v;
  render::SceneRenderer renderer(*ctx_, v.scene.crowd, &v.scene.stadium, render::kOffscreenColorFormat,
                                 render::kDepthFormat, 1, v.options);
  render::SceneFrameSettings skyOnly;
  skyOnly.layers.scenery = false;
  skyOnly.layers.crowd.meshes = skyOnly.layers.crowd.impostors = false;
  GlobalCamera camera = v.camera;
  camera.lookAt = camera.position + glm::vec3(0.0f, 0.3f, -1.0f);  // the horizon low in the frame
  const auto expected = renderScene(*ctx_, renderer, camera, render::kOffscreenColorFormat, skyOnly);
  // The gradient is in the frame: the top row bluer than the bottom one.
  const std::size_t bottom = 4 * std::size_t(kSize.height - 1) * kSize.width;
  EXPECT_GT(int(expected[2]) - int(expected[0]), int(expected[bottom + 2]) - int(expected[bottom]));
  for (const auto& [nearPlane, farPlane] : {std::pair{1e-3f, 1e3f}, std::pair{0.5f, 1e30f}, std::pair{1e-30f, 400.0f}}) {
    camera.nearPlane = nearPlane;
    camera.farPlane = farPlane;
    EXPECT_TRUE(renderScene(*ctx_, renderer, camera, render::kOffscreenColorFormat, skyOnly) == expected)
        << "near " << nearPlane << ", far " << farPlane;
  }
}

// A host application's own Vulkan instance (validation on, its own messenger counting warnings
// and errors) and device, created the way render::SceneRenderer's users would: the device on
// the fixture's physical device, with `features` (gpu::DeviceFeatures, or less).
struct HostDevice {
  VkInstance instance = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
  VkPhysicalDevice physical = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;
  std::uint32_t family = 0;
  std::uint32_t messages = 0;

  static VKAPI_ATTR VkBool32 VKAPI_CALL count(VkDebugUtilsMessageSeverityFlagBitsEXT, VkDebugUtilsMessageTypeFlagsEXT,
                                              const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
    ++static_cast<HostDevice*>(user)->messages;
    ADD_FAILURE() << "host's validation: " << data->pMessage;
    return VK_FALSE;
  }
  HostDevice(const std::string& deviceName, const VkPhysicalDeviceFeatures2* features) {
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.apiVersion = VK_API_VERSION_1_3;
    const char* layer = "VK_LAYER_KHRONOS_validation";
    const char* extension = VK_EXT_DEBUG_UTILS_EXTENSION_NAME;
    VkInstanceCreateInfo ici{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    ici.pApplicationInfo = &app;
    ici.enabledLayerCount = ici.enabledExtensionCount = 1;
    ici.ppEnabledLayerNames = &layer;
    ici.ppEnabledExtensionNames = &extension;
    EXPECT_EQ(vkCreateInstance(&ici, nullptr, &instance), VK_SUCCESS);
    VkDebugUtilsMessengerCreateInfoEXT mci{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    mci.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    mci.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT;
    mci.pfnUserCallback = &count;
    mci.pUserData = this;
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance, "vkCreateDebugUtilsMessengerEXT"));
    EXPECT_EQ(create(instance, &mci, nullptr, &messenger), VK_SUCCESS);
    std::uint32_t n = 0;
    vkEnumeratePhysicalDevices(instance, &n, nullptr);
    std::vector<VkPhysicalDevice> all(n);
    vkEnumeratePhysicalDevices(instance, &n, all.data());
    for (VkPhysicalDevice d : all) {
      VkPhysicalDeviceProperties props;
      vkGetPhysicalDeviceProperties(d, &props);
      if (deviceName == props.deviceName) physical = d;
    }
    EXPECT_NE(physical, VK_NULL_HANDLE) << deviceName;
    const float priority = 1.0f;
    VkDeviceQueueCreateInfo qci{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    qci.queueFamilyIndex = family;  // 0: graphics and compute on lavapipe (adopt checks)
    qci.queueCount = 1;
    qci.pQueuePriorities = &priority;
    VkDeviceCreateInfo dci{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, features};
    dci.queueCreateInfoCount = 1;
    dci.pQueueCreateInfos = &qci;
    EXPECT_EQ(vkCreateDevice(physical, &dci, nullptr, &device), VK_SUCCESS);
    vkGetDeviceQueue(device, family, 0, &queue);
  }
  ~HostDevice() {
    vkDestroyDevice(device, nullptr);
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
    destroy(instance, messenger, nullptr);
    vkDestroyInstance(instance, nullptr);
  }
  gpu::ExternalDevice external(const VkPhysicalDeviceFeatures2* features) const {
    return {instance, physical, device, queue, family, features, ""};
  }
};

// An application with its own instance and device hands them to gpu::Context::adopt: the scene
// renderer draws on them the frame it draws on a device of its own, the host's validation layer
// reports nothing, and the host's device outlives the Context (destroyed by the host, after).
TEST_F(SceneRender, DrawsOnAHostApplicationsOwnDevice) {
  const StandView v;
  render::SceneRenderer own(*ctx_, v.scene.crowd, &v.scene.stadium, render::kOffscreenColorFormat,
                            render::kDepthFormat, 1, v.options);
  const auto expected = renderScene(*ctx_, own, v.camera);

  VkPhysicalDevice physical = ctx_->physicalDevice();
  const gpu::DeviceFeatures features(physical);
  HostDevice host(ctx_->info().name, &features.features);
  {
    auto adopted = gpu::Context::adopt(host.external(&features.features));
    ASSERT_TRUE(adopted.ok()) << adopted.error().message;
    gpu::Context& ctx = **adopted;
    EXPECT_EQ(ctx.device(), host.device);
    render::SceneRenderer embedded(ctx, v.scene.crowd, &v.scene.stadium, render::kOffscreenColorFormat,
                                   render::kDepthFormat, 1, v.options);
    EXPECT_TRUE(renderScene(ctx, embedded, v.camera) == expected);
  }
  // The host's device still works after the Context is gone.
  VkFence fence = VK_NULL_HANDLE;
  const VkFenceCreateInfo fci{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  EXPECT_EQ(vkCreateFence(host.device, &fci, nullptr, &fence), VK_SUCCESS);
  vkDestroyFence(host.device, fence, nullptr);
  EXPECT_EQ(vkDeviceWaitIdle(host.device), VK_SUCCESS);
  EXPECT_EQ(host.messages, 0u);
}

// A device created without what Vantage needs is refused, naming what it lacks.
TEST_F(SceneRender, AdoptingADeviceWithoutTheFeaturesItNeedsFails) {
  const VkPhysicalDeviceFeatures2 none{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  HostDevice host(ctx_->info().name, &none);
  auto adopted = gpu::Context::adopt(host.external(&none));
  ASSERT_FALSE(adopted.ok());
  EXPECT_NE(adopted.error().message.find("was not created with dynamicRendering, synchronization2"), std::string::npos)
      << adopted.error().message;
  EXPECT_NE(adopted.error().message.find("multiDrawIndirect"), std::string::npos) << adopted.error().message;
  gpu::ExternalDevice noQueue = host.external(&none);
  noQueue.queue = VK_NULL_HANDLE;
  EXPECT_FALSE(gpu::Context::adopt(noQueue).ok());
}

// The 1.3 features may come in their own (promoted) structs, as a host written against the
// extensions enables them: adopted, and the frame drawn with them matches.
TEST_F(SceneRender, AdoptingAcceptsThePromotedFeatureStructs) {
  VkPhysicalDeviceMaintenance4Features maintenance4{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_4_FEATURES};
  maintenance4.maintenance4 = VK_TRUE;
  VkPhysicalDeviceSynchronization2Features sync2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SYNCHRONIZATION_2_FEATURES,
                                                 &maintenance4};
  sync2.synchronization2 = VK_TRUE;
  VkPhysicalDeviceDynamicRenderingFeatures rendering{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DYNAMIC_RENDERING_FEATURES,
                                                     &sync2};
  rendering.dynamicRendering = VK_TRUE;
  VkPhysicalDeviceVulkan12Features v12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES, &rendering};
  v12.drawIndirectCount = VK_TRUE;
  VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &v12};
  features.features.multiDrawIndirect = features.features.drawIndirectFirstInstance = VK_TRUE;
  features.features.largePoints = features.features.wideLines = VK_TRUE;
  HostDevice host(ctx_->info().name, &features);
  auto adopted = gpu::Context::adopt(host.external(&features));
  ASSERT_TRUE(adopted.ok()) << adopted.error().message;
  const StandView v;
  render::SceneRenderer own(*ctx_, v.scene.crowd, &v.scene.stadium, render::kOffscreenColorFormat,
                            render::kDepthFormat, 1, v.options);
  render::SceneRenderer embedded(**adopted, v.scene.crowd, &v.scene.stadium, render::kOffscreenColorFormat,
                                 render::kDepthFormat, 1, v.options);
  EXPECT_TRUE(renderScene(**adopted, embedded, v.camera) == renderScene(*ctx_, own, v.camera));
}

class SceneRenderSync : public test::GpuTest,
                        public ::testing::WithParamInterface<render::CrowdSkinning> {
 protected:
  bool syncValidation() const override { return true; }
};

TEST_P(SceneRenderSync, FramesInFlightHaveNoHazards) {
  const Scene scene = test::loadWaveScene(2000);
  ASSERT_TRUE(scene.hasStadium);
  gpu::FrameRing frames(*ctx_);
  render::SceneRenderOptions options;
  options.lighting = scene.lighting;
  options.lighting.shadowMapSize = 256;
  options.crowd.skinning = GetParam();  // the shadow pass draws what the colour pass draws
  render::SceneRenderer renderer(*ctx_, scene.crowd, &scene.stadium, render::kOffscreenColorFormat,
                                 render::kDepthFormat, frames.size(), options);
  const VkExtent2D extent{320, 180};
  std::vector<std::unique_ptr<render::OffscreenTarget>> targets;
  for (std::uint32_t i = 0; i < frames.size(); ++i)
    targets.push_back(std::make_unique<render::OffscreenTarget>(*ctx_, extent));
  // Close to the first rows, so that meshes (both levels) and impostors are drawn and cast.
  std::uint32_t meshes = 0, impostors = 0;
  for (int f = 0; f < 6; ++f) {
    gpu::FrameSlot& slot = frames.begin();
    if (f >= int(frames.size())) {  // that slot's frame has retired: its counts are valid
      const auto counts = renderer.crowd().frameCounts(slot.index);
      for (std::size_t b = 0; b < counts.perBucket.size(); ++b)
        (b % VANTAGE_MAX_LODS == 2 ? impostors : meshes) += counts.perBucket[b];
    }
    GlobalCamera cam = scene.camera(0.3f * float(f));
    cam.position = {0.5f * float(f), 2.0f, -18.0f};
    cam.lookAt = {0.0f, 2.0f, -30.0f};
    renderer.update(slot.index, cam, extent);
    renderer.recordBeforeRendering(slot.cmd, slot.index);
    // As the tools begin it: without a colour clear, the sky painting every pixel.
    targets[slot.index]->begin(slot.cmd, renderer.targetClear(slot.index, glm::vec4(0.2f)));
    renderer.recordDraw(slot.cmd, slot.index);
    targets[slot.index]->endAndCopy(slot.cmd);
    frames.submit(slot);
  }
  frames.waitAll();
  EXPECT_GT(meshes, 0u);
  EXPECT_GT(impostors, 0u);
}

INSTANTIATE_TEST_SUITE_P(Skinning, SceneRenderSync, test::kSkinningModes, test::skinningName);

}  // namespace
}  // namespace vantage
