// GPU tests on the default device (lavapipe on CI) with validation on: skinning held to the CPU
// reference, a rendered frame that shows a lit character, frames in flight under
// synchronization validation, uploads read back, and proof that the validation hook really fails
// a test.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "anim/pose.h"
#include "asset/gltf_import.h"
#include "gpu/commands.h"
#include "gpu/resources.h"
#include "gpu_fixture.h"
#include "render/character_renderer.h"
#include "render/target.h"

namespace vantage {
namespace {

using test::GpuTest;

std::string asset(const std::string& relative) { return std::string(VANTAGE_ASSETS_DIR) + "/" + relative; }

struct Posed {
  Pose pose;
  std::vector<glm::mat4> palette;
};

Posed poseAt(const Character& c, std::uint32_t clip, float t) {
  Posed p{restPose(c), std::vector<glm::mat4>(c.palette.size())};
  if (clip != kNoIndex) sampleClip(c, c.clips[clip], t, p.pose);
  std::vector<glm::mat4> model(c.nodes.size());
  computeModelMatrices(c, p.pose, model);
  computeSkinPalette(c, model, p.palette);
  return p;
}

// Largest |gpu - cpu| over all vertex positions, relative to the character's size.
struct SkinCase {
  const char* file;
  const char* clip;  // nullptr: clip 0
};

class GpuSkinning : public GpuTest, public ::testing::WithParamInterface<SkinCase> {};

TEST_P(GpuSkinning, MatchesCpuReferenceAtSeveralClipTimes) {
  auto c = importGltf(asset(GetParam().file));
  ASSERT_TRUE(c.ok()) << c.error().message;
  ASSERT_FALSE(c->clips.empty());
  const std::uint32_t clip = GetParam().clip ? c->findClip(GetParam().clip) : 0u;
  ASSERT_NE(clip, kNoIndex);
  render::CharacterRenderer renderer(*ctx_, *c, render::kOffscreenColorFormat,
                                     render::kDepthFormat, 1);
  const float duration = c->clips[clip].duration;
  for (float fraction : {0.0f, 0.13f, 0.5f, 0.77f, 1.0f}) {
    const float t = fraction * duration;
    Posed p = poseAt(*c, clip, t);
    // Exercise the morph path with non-trivial weights (clips rarely animate all of them).
    for (std::size_t k = 0; k < p.pose.morphWeights.size(); ++k)
      p.pose.morphWeights[k] = 0.5f + 0.5f * std::sin(float(k) + 7.0f * fraction);
    renderer.update(0, p.palette, p.pose.morphWeights, gpu::FrameUniforms{});
    ctx_->submitAndWait([&](VkCommandBuffer cb) { renderer.recordSkin(cb, 0); });
    const std::vector<gpu::SkinnedVertexGpu> gpuVerts = renderer.readSkinned(0);
    std::vector<SkinnedVertex> cpuVerts(c->vertices.size());
    skinVertices(*c, p.pose, p.palette, cpuVerts);
    ASSERT_EQ(gpuVerts.size(), cpuVerts.size());
    float scale = 1.0f, worst = 0.0f, worstNormal = 0.0f;
    for (const SkinnedVertex& v : cpuVerts)
      scale = std::max(scale, std::max({std::abs(v.position.x), std::abs(v.position.y),
                                        std::abs(v.position.z)}));
    for (std::size_t i = 0; i < cpuVerts.size(); ++i) {
      worst = std::max(worst, glm::length(glm::vec3(gpuVerts[i].position) - cpuVerts[i].position));
      worstNormal =
          std::max(worstNormal, glm::length(glm::vec3(gpuVerts[i].normal) - cpuVerts[i].normal));
    }
    EXPECT_LE(worst / scale, 1e-4f) << GetParam().file << " t=" << t;
    EXPECT_LE(worstNormal, 1e-4f) << GetParam().file << " t=" << t;
  }
}

INSTANTIATE_TEST_SUITE_P(SharedCharacters, GpuSkinning,
                         ::testing::Values(SkinCase{"RiggedFigure/RiggedFigure.glb", nullptr},
                                           SkinCase{"CesiumMan/CesiumMan.glb", nullptr},
                                           SkinCase{"RobotExpressive/RobotExpressive.glb", "Wave"},
                                           SkinCase{"Fox/Fox.glb", nullptr},
                                           SkinCase{"SimpleSkin/SimpleSkin.gltf", nullptr}),
                         [](const auto& param) {
                           std::string name = param.param.file;
                           return name.substr(0, name.find('/'));
                         });

// Renders a character and checks the picture: the character covers a sensible part of the
// frame, is lit (not black, not flat), and the background shows around it.
class GpuRender : public GpuTest {};

TEST_F(GpuRender, CharacterCoversFrameAndIsLit) {
  auto c = importGltf(asset("RiggedFigure/RiggedFigure.glb"));
  ASSERT_TRUE(c.ok()) << c.error().message;
  const VkExtent2D extent{256, 256};
  render::OffscreenTarget target(*ctx_, extent);
  render::CharacterRenderer renderer(*ctx_, *c, target.colorFormat(), render::kDepthFormat, 1);
  Posed p = poseAt(*c, 0, 0.5f);
  std::vector<SkinnedVertex> skinned(c->vertices.size());
  skinVertices(*c, p.pose, p.palette, skinned);
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  for (const auto& v : skinned) {
    lo = glm::min(lo, v.position);
    hi = glm::max(hi, v.position);
  }
  const Camera camera = render::frameBox(lo, hi, 1.0f);
  renderer.update(0, p.palette, p.pose.morphWeights,
                  render::makeFrameUniforms(camera, 1.0f, Lighting{}));
  const glm::vec4 clear(0.0f, 0.0f, 1.0f, 1.0f);  // pure blue: easy to tell apart
  ctx_->submitAndWait([&](VkCommandBuffer cb) {
    renderer.recordSkin(cb, 0);
    target.begin(cb, clear);
    renderer.recordDraw(cb, 0, glm::mat4(1.0f));
    target.endAndCopy(cb);
  });
  const std::vector<std::uint8_t> px = target.pixels();
  std::size_t covered = 0;
  double lumaSum = 0.0, lumaSq = 0.0;
  for (std::size_t i = 0; i < px.size(); i += 4) {
    const bool background = px[i] == 0 && px[i + 1] == 0 && px[i + 2] == 255;
    if (background) continue;
    ++covered;
    const double luma = 0.3 * px[i] + 0.59 * px[i + 1] + 0.11 * px[i + 2];
    lumaSum += luma;
    lumaSq += luma * luma;
  }
  const double total = double(extent.width) * extent.height;
  EXPECT_GT(covered / total, 0.05);  // a framed humanoid covers well over 5 % ...
  EXPECT_LT(covered / total, 0.6);   // ... and leaves background around it
  ASSERT_GT(covered, 0u);
  const double mean = lumaSum / covered;
  const double stddev = std::sqrt(std::max(0.0, lumaSq / covered - mean * mean));
  EXPECT_GT(mean, 40.0);    // lit, not black
  EXPECT_GT(stddev, 4.0);   // shaded, not a flat silhouette
  // The frame's centre row crosses the character.
  bool centreHit = false;
  for (std::uint32_t x = 0; x < extent.width; ++x) {
    const std::size_t i = (std::size_t{extent.height / 2} * extent.width + x) * 4;
    centreHit |= !(px[i] == 0 && px[i + 1] == 0 && px[i + 2] == 255);
  }
  EXPECT_TRUE(centreHit);
}

// Several frames through a FrameRing (two frames in flight, resources per slot) with
// synchronization validation: any missing barrier or hazard across frames is reported.
class GpuSyncValidation : public GpuTest {
 protected:
  bool syncValidation() const override { return true; }
};

TEST_F(GpuSyncValidation, FramesInFlightHaveNoHazards) {
  auto c = importGltf(asset("RobotExpressive/RobotExpressive.glb"));
  ASSERT_TRUE(c.ok()) << c.error().message;
  const VkExtent2D extent{128, 128};
  gpu::FrameRing frames(*ctx_);
  std::vector<std::unique_ptr<render::OffscreenTarget>> targets;
  for (std::uint32_t i = 0; i < frames.size(); ++i)
    targets.push_back(std::make_unique<render::OffscreenTarget>(*ctx_, extent));
  render::CharacterRenderer renderer(*ctx_, *c, render::kOffscreenColorFormat,
                                     render::kDepthFormat, frames.size());
  Camera camera;
  camera.position = {0.0f, 3.0f, 12.0f};
  camera.lookAt = {0.0f, 2.0f, 0.0f};
  camera.fovYDegrees = 35.0f;
  camera.nearPlane = 0.05f;
  camera.farPlane = 100.0f;
  for (int frame = 0; frame < 6; ++frame) {
    gpu::FrameSlot& slot = frames.begin();
    Posed p = poseAt(*c, 0, 0.1f * frame);
    renderer.update(slot.index, p.palette, p.pose.morphWeights,
                    render::makeFrameUniforms(camera, 1.0f, Lighting{}));
    renderer.recordSkin(slot.cmd, slot.index);
    targets[slot.index]->begin(slot.cmd, glm::vec4(0.2f));
    renderer.recordDraw(slot.cmd, slot.index, glm::mat4(1.0f));
    targets[slot.index]->endAndCopy(slot.cmd);
    frames.submit(slot);
  }
  frames.waitAll();
}

// uploadBuffer's bytes reach the device whichever way it took: written in place where the
// device's memory is unified (lavapipe's is), staged and copied elsewhere. Read back by a GPU copy.
class GpuUpload : public GpuTest {
 protected:
  bool syncValidation() const override { return true; }
};

TEST_F(GpuUpload, BufferHoldsItsBytesWhereverItLives) {
  std::vector<std::uint8_t> bytes((3u << 20) + 13u);
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = std::uint8_t((i * 2654435761u) >> 13);
  const gpu::Buffer buffer = gpu::uploadBuffer<std::uint8_t>(*ctx_, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
  if (ctx_->info().isCpu()) {
    EXPECT_TRUE(ctx_->unifiedMemory());
    EXPECT_NE(buffer.mapped(), nullptr) << "written in place";
  }
  gpu::Buffer readback(*ctx_, bytes.size(), VK_BUFFER_USAGE_TRANSFER_DST_BIT, gpu::MemoryDomain::kReadback);
  ctx_->submitAndWait([&](VkCommandBuffer cb) {
    const VkBufferCopy region{0, 0, bytes.size()};
    vkCmdCopyBuffer(cb, buffer.handle(), readback.handle(), 1, &region);
    gpu::memoryBarrier(cb, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                       VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
  });
  readback.invalidate();
  const auto* got = static_cast<const std::uint8_t*>(readback.mapped());
  EXPECT_TRUE(std::equal(bytes.begin(), bytes.end(), got));
}

// A pipeline cache file from elsewhere (or garbage) is ignored; the context saves a valid one
// for this device when it is destroyed.
TEST(GpuPipelineCache, DamagedFileIsIgnoredAndAValidOneIsSaved) {
  const std::string path = ::testing::TempDir() + "/vantage_cache_test.bin";
  { std::ofstream(path, std::ios::binary) << "not a pipeline cache at all, just some bytes here"; }
  {
    gpu::ContextOptions options;
    options.validation = true;
    options.pipelineCachePath = path;
    auto ctx = gpu::Context::create(options);
    ASSERT_TRUE(ctx.ok()) << ctx.error().message;
    ASSERT_NE((*ctx)->pipelineCache(), VK_NULL_HANDLE);
    auto c = importGltf(asset("RiggedFigure/RiggedFigure.glb"));
    ASSERT_TRUE(c.ok());
    render::CharacterRenderer renderer(**ctx, *c, render::kOffscreenColorFormat, render::kDepthFormat, 1);
    EXPECT_EQ((*ctx)->validationMessageCount(), 0u) << (*ctx)->lastValidationMessage();
  }
  std::ifstream in(path, std::ios::binary);
  std::uint32_t header[2] = {0, 0};
  in.read(reinterpret_cast<char*>(header), sizeof header);
  EXPECT_GE(header[0], 32u);  // header size
  EXPECT_EQ(header[1], std::uint32_t(VK_PIPELINE_CACHE_HEADER_VERSION_ONE));
}

// The validation hook must be able to fail: a deliberately invalid call is counted.
TEST(GpuValidationHook, CountsAnInvalidCall) {
  auto ctx = test::makeValidatedContext();
  ASSERT_NE(ctx, nullptr);
  VkBufferCreateInfo bci{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  bci.size = 0;  // invalid: size must be greater than 0
  bci.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  VkBuffer buffer = VK_NULL_HANDLE;
  const VkResult r = vkCreateBuffer(ctx->device(), &bci, nullptr, &buffer);
  if (r == VK_SUCCESS) vkDestroyBuffer(ctx->device(), buffer, nullptr);
  EXPECT_GT(ctx->validationMessageCount(), 0u);
}

// A leaked Vulkan object fails a GPU test: vkDestroyDevice reports it, after the context's own
// count could be read, so GpuTest's teardown reads the counter that outlives the context. Here
// a buffer is leaked on purpose through the same path, and the counter sees it.
TEST(GpuValidationHook, CountsALeakReportedAtDestruction) {
  std::atomic<std::uint32_t> messages{0};
  auto ctx = test::makeValidatedContext(false, &messages);
  ASSERT_NE(ctx, nullptr);
  VkBufferCreateInfo bci{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  bci.size = 256;
  bci.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  VkBuffer leaked = VK_NULL_HANDLE;
  ASSERT_EQ(vkCreateBuffer(ctx->device(), &bci, nullptr, &leaked), VK_SUCCESS);
  EXPECT_EQ(messages.load(), 0u);
  EXPECT_EQ(ctx->validationMessageCount(), 0u);  // what the teardown read before: nothing yet
  ctx.reset();
  EXPECT_GT(messages.load(), 0u) << "the leaked VkBuffer was not reported";
}

}  // namespace
}  // namespace vantage
