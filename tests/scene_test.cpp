// Scene files: the shipped Mexican-wave scene loads and lays out its crowd; bad scenes get an
// error naming the file and the JSON path.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "crowd/reference.h"
#include "io/scene_json.h"

namespace vantage {
namespace {

const std::string kWave = std::string(VANTAGE_DEMOS_DIR) + "/mexican_wave";

TEST(SceneFile, MexicanWaveLoads) {
  auto scene = loadScene(kWave + "/scene.json");
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  EXPECT_EQ(scene->crowd.archetypes.size(), 3u);
  EXPECT_EQ(scene->crowd.instances.size(), 10000u);
  EXPECT_EQ(scene->crowd.instances[5].mapping, MappingKind::kWave);
  // Its sun: shadows on, travelling down and away from the first camera.
  EXPECT_TRUE(scene->lighting.shadows);
  EXPECT_EQ(scene->lighting.shadowMapSize, 1024u);
  EXPECT_NEAR(glm::length(scene->lighting.direction), 1.0f, 1e-5f);
  EXPECT_LT(scene->lighting.direction.y, 0.0f);
  // Placed by ray casts on the stands: every character stands on a tread (height a multiple of
  // the row rise) and faces the pitch.
  ASSERT_TRUE(scene->hasStadium);
  for (const Instance& in : scene->crowd.instances) {
    const float rows = in.position.y / scene->stadiumOptions.rowRise;
    EXPECT_NEAR(rows, std::round(rows), 1e-3f);
    const glm::vec2 facing(std::sin(in.yaw), std::cos(in.yaw));
    EXPECT_LT(glm::dot(facing, glm::vec2(in.position.x, in.position.z)), 0.0f);
  }
  EXPECT_GT(scene->duration(), 0.0f);
  // The crest stands in front of the look-at: the character nearest the look-at direction gets
  // the middle of its wave path (the crest key view).
  const GlobalCamera cam = scene->camera(0.0f);
  const Instance* front = nullptr;
  float best = -2.0f;
  for (const Instance& in : scene->crowd.instances) {
    const float c = glm::dot(glm::normalize(glm::vec2(in.position.x, in.position.z)),
                             glm::normalize(glm::vec2(cam.lookAt.x, cam.lookAt.z)));
    if (c > best) best = c, front = &in;
  }
  ASSERT_NE(front, nullptr);
  const Archetype& a = scene->crowd.archetypes[front->archetype];
  const ViewCamera local = mapCamera(scene->crowd, *front, cam);
  const KeyView* nearest = nullptr;
  float nd = 1e9f;
  for (const KeyView& k : a.viewSpace->keyViews())
    if (glm::length(k.direction - local.direction) < nd) nd = glm::length(k.direction - local.direction), nearest = &k;
  ASSERT_NE(nearest, nullptr);
  EXPECT_EQ(nearest->id, "crest");
  // Far from the look-at, the wave has not arrived (or has passed): seated.
  const Instance* back = nullptr;
  best = 2.0f;
  for (const Instance& in : scene->crowd.instances) {
    const float c = glm::dot(glm::normalize(glm::vec2(in.position.x, in.position.z)),
                             glm::normalize(glm::vec2(cam.lookAt.x, cam.lookAt.z)));
    if (c < best) best = c, back = &in;
  }
  const ViewCamera away = mapCamera(scene->crowd, *back, cam);
  nd = 1e9f;
  for (const KeyView& k : scene->crowd.archetypes[back->archetype].viewSpace->keyViews())
    if (glm::length(k.direction - away.direction) < nd) nd = glm::length(k.direction - away.direction), nearest = &k;
  EXPECT_NE(nearest->id.find("seated"), std::string::npos) << nearest->id;
}

struct BadScene {
  const char* name;
  const char* from;
  const char* to;
  const char* expected;
};

class SceneBadInput : public ::testing::TestWithParam<BadScene> {};

TEST_P(SceneBadInput, ClearErrorNamingThePath) {
  std::ifstream in(kWave + "/scene.json");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t at = text.find(GetParam().from);
  ASSERT_NE(at, std::string::npos) << GetParam().from;
  text.replace(at, std::string(GetParam().from).size(), GetParam().to);
  // Written beside the original so relative view-space paths still resolve.
  const std::string path = kWave + "/bad_" + GetParam().name + ".json.tmp";
  std::ofstream(path) << text;
  auto scene = loadScene(path);
  std::filesystem::remove(path);
  ASSERT_FALSE(scene.ok());
  EXPECT_NE(scene.error().message.find(GetParam().expected), std::string::npos) << scene.error().message;
  EXPECT_NE(scene.error().message.find("bad_"), std::string::npos);
  EXPECT_EQ(scene.error().message.find('\n'), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, SceneBadInput,
    ::testing::Values(
        BadScene{"MissingViewSpace", "\"wave_red.json\"", "\"wave_green.json\"", "archetypes[1].viewSpace"},
        BadScene{"EscapingViewSpace", "\"wave_red.json\"", "\"../viewspaces/sphere_1a.json\"", "outside"},
        BadScene{"WaveWidthOutOfRange", "\"width\": 1.2", "\"width\": -3", "crowd.mapping.width: must be in"},
        BadScene{"UnknownMapping", "\"kind\": \"wave\"", "\"kind\": \"tsunami\"", "crowd.mapping.kind"},
        BadScene{"UnknownCameraKeyField", "\"time\": 4,", "\"unused\": 4,", "camera.keys[1].unused: unknown key"},
        BadScene{"TooManyCharacters", "\"characters\": 10000", "\"characters\": 9000000", "crowd.characters"},
        BadScene{"DuplicateName", "\"name\": \"red\"", "\"name\": \"blue\"", "used twice"},
        BadScene{"NearAfterFar", "\"near\": 0.5", "\"near\": 500", "near < far"},
        BadScene{"MoreCharactersThanSeats", "\"characters\": 10000", "\"characters\": 200000", "seats"},
        BadScene{"StadiumNoRayHits", "\"rows\": 40", "\"rows\": 40, \"file\": \"humanoid_blue.glb\"",
                 "no seat ray hits the stadium"},
        BadScene{"StadiumRowsOutOfRange", "\"rows\": 40", "\"rows\": 0", "stadium.rows"},
        BadScene{"SunPointingUp", "-0.75", "0.75", "lights.sun.direction: must point down"},
        BadScene{"ShadowsNotBoolean", "\"shadows\": true", "\"shadows\": \"yes\"", "lights.sun.shadows: expected true or false"},
        BadScene{"ShadowMapTooSmall", "\"shadowMapSize\": 1024", "\"shadowMapSize\": 100", "lights.sun.shadowMapSize: must be in [256, 8192]"},
        BadScene{"NegativeIntensity", "\"intensity\": 1.7", "\"intensity\": -1", "lights.sun.intensity"},
        BadScene{"UnknownLightKey", "\"skyZenith\"", "\"skyTop\"", "lights.skyTop: unknown key"}),
    [](const auto& p) { return std::string(p.param.name); });

TEST(SceneFile, CameraPathWithOneKeyframeIsRefused) {
  const std::string path = kWave + "/bad_onekey.json.tmp";
  std::ofstream(path) << R"({"format": "vantage-scene", "version": 1,
    "archetypes": [{"name": "blue", "viewSpace": "wave_blue.json"}],
    "crowd": {"characters": 10},
    "camera": {"keys": [{"time": 0, "position": [0, 6, 11], "lookAt": [0, 3, -20]}]}})";
  auto scene = loadScene(path);
  std::filesystem::remove(path);
  ASSERT_FALSE(scene.ok());
  EXPECT_NE(scene.error().message.find("camera.keys: a camera path needs at least 2 keyframes"),
            std::string::npos) << scene.error().message;
}

}  // namespace
}  // namespace vantage
