// The frames' fingerprints: small renders of the shipped wave scene, hashed and compared with
// tests/data/frame_hashes.txt, so that a change which alters a frame shows it (and a refactor
// meant to keep every frame proves it does). The table is recorded for one device and driver;
// elsewhere the test is skipped. A change meant to alter frames records a new table:
//   VANTAGE_RECORD_FRAME_HASHES=1 build/tests/vantage_frame_hash_tests
// A refactor checks more than the table holds with VANTAGE_FRAME_HASHES_LARGE=FILE: 1,000, 10,000
// and 100,000 characters at 1280x720, hashes written to FILE when it does not exist (before the
// change) and compared with it when it does (after).
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "crowd_frame.h"
#include "gpu_fixture.h"
#include "render/scene_renderer.h"
#include "render/target.h"

namespace vantage {
namespace {

const std::string kTable = std::string(VANTAGE_TEST_DATA_DIR) + "/frame_hashes.txt";

std::uint64_t fnv1a(const std::vector<std::uint8_t>& bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (const std::uint8_t b : bytes) h = (h ^ b) * 1099511628211ull;
  return h;
}

// "name hash" lines after a "device: ..." line.
struct Table {
  std::string device;
  std::map<std::string, std::string> hashes;
};

Table readTable(const std::string& path) {
  Table t;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (line.rfind("device: ", 0) == 0) {
      t.device = line.substr(8);
      continue;
    }
    std::istringstream row(line);
    std::string name, hash;
    row >> name >> hash;
    t.hashes[name] = hash;
  }
  return t;
}

class FrameHashes : public test::GpuTest {};

TEST_F(FrameHashes, SmallRendersOfTheWaveMatchTheRecordedOnes) {
  const std::string device = ctx_->info().name + " | " + ctx_->info().driverVersion;
  const char* large = std::getenv("VANTAGE_FRAME_HASHES_LARGE");
  const std::string tablePath = large ? large : kTable;
  const bool record = large ? !std::ifstream(tablePath).good()
                            : std::getenv("VANTAGE_RECORD_FRAME_HASHES") != nullptr;
  const Table table = readTable(tablePath);
  if (!record && table.device != device)
    GTEST_SKIP() << "frame hashes are recorded for '" << table.device << "', not '" << device
                 << "'";
  const VkExtent2D extent = large ? VkExtent2D{1280, 720} : VkExtent2D{160, 90};
  const std::vector<std::uint32_t> counts =
      large ? std::vector<std::uint32_t>{1000, 10000, 100000} : std::vector<std::uint32_t>{1000, 10000};
  std::map<std::string, std::string> got;
  for (const std::uint32_t characters : counts) {
    const Scene scene = test::loadWaveScene(characters, characters > 20000 ? "scene_100k.json" : "scene.json");
    ASSERT_TRUE(scene.hasStadium);
    for (const render::CrowdSkinning skinning :
         {render::CrowdSkinning::kVertexShader, render::CrowdSkinning::kCompute}) {
      render::SceneRenderOptions options;
      options.lighting = scene.lighting;
      options.lod = scene.lod;
      options.crowd.skinning = skinning;
      render::SceneRenderer renderer(*ctx_, scene.crowd, &scene.stadium,
                                     render::kOffscreenColorFormat, render::kDepthFormat, 1,
                                     options);
      render::OffscreenTarget target(*ctx_, extent);
      // The path's wide view at three times (its far crowd), and close to the first rows
      // (meshes at both levels, skinned either way).
      for (const float t : {0.0f, 6.0f, 12.0f, -1.0f}) {
        GlobalCamera camera = scene.camera(t < 0.0f ? 3.0f : t);
        if (t < 0.0f) {
          camera.position = {1.0f, 2.0f, -18.0f};
          camera.lookAt = {0.0f, 2.0f, -30.0f};
        }
        renderer.update(0, camera, extent);
        ctx_->submitAndWait([&](VkCommandBuffer cb) {
          renderer.recordBeforeRendering(cb, 0);
          target.begin(cb, renderer.targetClear(0, glm::vec4(0.2f)));
          renderer.recordDraw(cb, 0);
          target.endAndCopy(cb);
        });
        std::ostringstream name, hash;
        name << "wave_" << characters << "_"
             << (skinning == render::CrowdSkinning::kCompute ? "compute" : "vertex")
             << (t < 0.0f ? std::string("_near") : "_t" + std::to_string(int(t)));
        hash << std::hex << fnv1a(target.pixels());
        got[name.str()] = hash.str();
      }
    }
  }
  if (record) {
    std::ofstream out(tablePath);
    out << "# FNV-1a 64 of the RGBA bytes of each frame (tests/frame_hashes_test.cpp).\n"
        << "device: " << device << "\n";
    for (const auto& [name, hash] : got) out << name << " " << hash << "\n";
    return;
  }
  for (const auto& [name, hash] : got) {
    const auto it = table.hashes.find(name);
    ASSERT_NE(it, table.hashes.end()) << name << " is not in " << tablePath;
    EXPECT_EQ(hash, it->second) << name << ": the frame changed";
  }
  EXPECT_EQ(got.size(), table.hashes.size());
}

}  // namespace
}  // namespace vantage
