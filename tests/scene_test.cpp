// Scene files: the shipped Mexican-wave scene loads and lays out its crowd; bad scenes get an
// error naming the file and the JSON path. Which scenery triangles the crowd's shadow can reach.
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "crowd/picking.h"
#include "crowd/reference.h"
#include "crowd/shadow_receivers.h"
#include "crowd/stadium.h"
#include "io/scene_json.h"
#include "viewspace/evaluator.h"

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
  EXPECT_EQ(scene->lighting.shadowPixels, 16.0f);  // the default
  EXPECT_EQ(scene->farPose, FarPose::kWavePoses);    // the default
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
        BadScene{"WaveWidthOutOfRange", "\"width\": 0.8", "\"width\": -3", "crowd.mapping.width: must be in"},
        BadScene{"UnknownMapping", "\"kind\": \"wave\"", "\"kind\": \"tsunami\"", "crowd.mapping.kind"},
        BadScene{"UnknownCameraKeyField", "\"time\": 4,", "\"unused\": 4,", "camera.keys[1].unused: unknown key"},
        BadScene{"TooManyCharacters", "\"characters\": 10000", "\"characters\": 9000000", "crowd.characters"},
        BadScene{"DuplicateName", "\"name\": \"red\"", "\"name\": \"blue\"", "used twice"},
        BadScene{"NearAfterFar", "\"near\": 0.5", "\"near\": 500", "near < far"},
        BadScene{"NearPlaneTooClose", "\"near\": 0.5", "\"near\": 1e-30", "far <= 1e6 * near"},
        BadScene{"FarPlaneTooFar", "\"far\": 400", "\"far\": 1e30", "far <= 1e6 * near"},
        BadScene{"MoreCharactersThanSeats", "\"characters\": 10000", "\"characters\": 200000", "seats"},
        BadScene{"StadiumNoRayHits", "\"rows\": 40", "\"rows\": 40, \"file\": \"humanoid_blue.glb\"",
                 "no seat ray hits the stadium"},
        BadScene{"StadiumRowsOutOfRange", "\"rows\": 40", "\"rows\": 0", "stadium.rows"},
        BadScene{"UnknownArchetypeInMix", "\"seed\": 1,", "\"seed\": 1, \"mix\": {\"blue\": 1, \"green\": 2},",
                 "crowd.mix.green: unknown archetype (the scene's archetypes: blue, red, yellow)"},
        BadScene{"ZeroMixWeight", "\"seed\": 1,", "\"seed\": 1, \"mix\": {\"blue\": 0},", "crowd.mix.blue: weight must be >= 1"},
        BadScene{"SunPointingUp", "-0.75", "0.75", "lights.sun.direction: must point down"},
        BadScene{"ShadowsNotBoolean", "\"shadows\": true", "\"shadows\": \"yes\"", "lights.sun.shadows: expected true or false"},
        BadScene{"ShadowMapTooSmall", "\"shadowMapSize\": 1024", "\"shadowMapSize\": 100", "lights.sun.shadowMapSize: must be in [256, 8192]"},
        BadScene{"NegativeIntensity", "\"intensity\": 1.7", "\"intensity\": -1", "lights.sun.intensity"},
        BadScene{"NegativeShadowPixels", "\"shadowStrength\": 0.8", "\"shadowStrength\": 0.8, \"shadowPixels\": -2",
                 "lights.sun.shadowPixels: must be in [0, 100000] pixels"},
        BadScene{"UnknownLightKey", "\"skyZenith\"", "\"skyTop\"", "lights.skyTop: unknown key"},
        BadScene{"LodPixelsOutOfOrder", "\"lodPixels\": [\n      90,\n      40\n    ]", "\"lodPixels\": [40, 90]",
                 "render.lodPixels: the full mesh's threshold must be >= the simplified mesh's"},
        BadScene{"LodPixelsNegative", "\"lodPixels\": [\n      90,\n      40\n    ]", "\"lodPixels\": [90, -1]",
                 "render.lodPixels[1]: must be in [0, 100000] pixels"},
        BadScene{"LodPixelsNotAPair", "\"lodPixels\": [\n      90,\n      40\n    ]", "\"lodPixels\": [90]",
                 "render.lodPixels: expected [full mesh, simplified mesh]"},
        BadScene{"UnknownFarPose", "\"lodPixels\": [\n      90,\n      40\n    ]",
                 "\"lodPixels\": [90, 40], \"farPose\": \"nearest\"",
                 "render.farPose: expected \"wave-poses\" or \"key-pose\", got 'nearest'"}),
    [](const auto& p) { return std::string(p.param.name); });

TEST(SceneFile, MixTakesArchetypesInProportion) {
  auto scene = loadScene(kWave + "/rigid_scene.json");  // mix: blue 2, red 1, yellow 1
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  std::uint32_t count[3] = {};
  for (const Instance& in : scene->crowd.instances) ++count[in.archetype];
  const float n = float(scene->crowd.instances.size());  // 4,000: a few per cent of noise
  EXPECT_NEAR(count[0] / n, 0.5f, 0.04f);
  EXPECT_NEAR(count[1] / n, 0.25f, 0.04f);
  EXPECT_NEAR(count[2] / n, 0.25f, 0.04f);
  // Drawn at random, not cycled: the sequence along the seats is not periodic with period 4.
  std::uint32_t samePeriod = 0;
  for (std::size_t i = 4; i < scene->crowd.instances.size(); ++i)
    samePeriod += scene->crowd.instances[i].archetype == scene->crowd.instances[i - 4].archetype;
  EXPECT_LT(samePeriod / n, 0.6f);
}

// The wave mapping reads its local path from a table (the same on the GPU): exact at the samples,
// within a small fraction of the path between them.
TEST(WavePath, TableFollowsThePath) {
  Scene scene = loadScene(kWave + "/scene.json", {"", 10}).value();
  for (const Archetype& a : scene.crowd.archetypes) {
    ASSERT_EQ(a.waveSamples.size(), kWaveSamples);
    const CameraPath& path = a.wavePath;
    float worstDirection = 0.0f, worstLookAt = 0.0f, worstDistance = 0.0f;
    for (int i = 0; i <= 1000; ++i) {
      const float s = float(i) / 1000.0f;
      const ViewCamera table = waveCamera(a.waveSamples, s);
      const ViewCamera exact = path.evaluate(path.startTime() + s * (path.endTime() - path.startTime()));
      worstDirection = std::max(worstDirection, glm::length(table.direction - exact.direction));
      worstLookAt = std::max(worstLookAt, glm::length(table.lookAt - exact.lookAt));
      worstDistance = std::max(worstDistance, std::abs(table.distance - exact.distance));
    }
    EXPECT_LT(worstDirection, 2e-3f);
    EXPECT_LT(worstLookAt, 1e-3f);
    EXPECT_LT(worstDistance, 1e-3f);
    const ViewCamera atSample = waveCamera(a.waveSamples, 17.0f / float(kWaveSamples - 1));
    EXPECT_NEAR(glm::length(atSample.direction - a.waveSamples[17].direction), 0.0f, 1e-5f);
  }
}

// A ten-character scene beside the wave's view spaces with `extra` (JSON members) added, loaded
// from a temporary file `name` that is removed again.
Result<Scene> loadSmallScene(const std::string& name, const std::string& extra) {
  const std::string path = kWave + "/" + name;
  std::ofstream(path) << R"({"format": "vantage-scene", "version": 1,
    "archetypes": [{"name": "blue", "viewSpace": "wave_blue.json"}],
    "crowd": {"characters": 10},
    "camera": {"keys": [{"time": 0, "position": [0, 6, 11], "lookAt": [0, 3, -20]},
                        {"time": 4, "position": [11, 6, 0], "lookAt": [-30, 3, 0]}]},
    )" + extra + "}";
  auto scene = loadScene(path);
  std::filesystem::remove(path);
  return scene;
}

TEST(SceneFile, LodPixelsSetTheLevelThresholds) {
  auto scene = loadSmallScene("lod_pixels.json.tmp", R"("render": {"lodPixels": [120, 60.5]})");
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  EXPECT_EQ(scene->lod.pixels[0], 120.0f);
  EXPECT_EQ(scene->lod.pixels[1], 60.5f);
  EXPECT_EQ(scene->lod.pixels[2], 0.0f);
}

TEST(SceneFile, SunShadowPixelsSetTheSmallestCaster) {
  auto scene = loadSmallScene("shadow_pixels.json.tmp", R"("lights": {"sun": {"shadowPixels": 0}})");
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  EXPECT_EQ(scene->lighting.shadowPixels, 0.0f);  // every impostor casts
}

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

// The centroid of an instance's CPU-posed LOD-0 vertices in world space (inside the torso).
glm::vec3 posedCentroid(const Crowd& crowd, const Instance& in, const GlobalCamera& cam) {
  const Archetype& a = crowd.archetypes[in.archetype];
  Evaluation e;
  prepareEvaluation(*a.character, e);
  evaluate(*a.character, *a.viewSpace, mapCamera(crowd, in, cam), a.stencil, e);
  std::vector<SkinnedVertex> verts(a.character->vertices.size());
  skinVertices(*a.character, e.pose, e.palette, verts);
  glm::vec3 sum(0.0f);
  for (const SkinnedVertex& v : verts) sum += v.position;
  return glm::vec3(placementMatrix(in) * glm::vec4(sum / float(verts.size()), 1.0f));
}

TEST(Picking, PicksTheFrontCharacterTheRayHitsAndNothingBesideIt) {
  // Two spectators of the wave scene, one 3 m behind the other, facing the camera.
  Scene scene = loadScene(kWave + "/rigid_scene.json").value();
  Crowd crowd;
  crowd.archetypes = scene.crowd.archetypes;
  crowd.instances.resize(2);
  crowd.instances[1].position = {0.0f, 0.0f, -3.0f};
  GlobalCamera cam;
  cam.position = {0.0f, 1.2f, 10.0f};
  cam.lookAt = {0.0f, 0.8f, 0.0f};
  const glm::vec3 front = posedCentroid(crowd, crowd.instances[0], cam);
  const glm::vec3 back = posedCentroid(crowd, crowd.instances[1], cam);

  auto at = [&](const glm::vec3& target) {
    return pickCharacter(crowd, cam, cam.position, glm::normalize(target - cam.position));
  };
  ASSERT_TRUE(at(front).has_value());
  EXPECT_EQ(at(front)->instance, 0u);
  EXPECT_LT(at(front)->distance, glm::length(front - cam.position));  // the surface, before the centre
  // Toward the one behind, through the front one: the front one.
  ASSERT_TRUE(at(back).has_value());
  EXPECT_EQ(at(back)->instance, 0u);
  // Straight down onto the one behind: that one.
  const auto fromAbove = pickCharacter(crowd, cam, back + glm::vec3(0.0f, 8.0f, 0.0f), {0.0f, -1.0f, 0.0f});
  ASSERT_TRUE(fromAbove.has_value());
  EXPECT_EQ(fromAbove->instance, 1u);
  // Inside both bounds (radius over a metre) but beside the bodies: nothing.
  const float radius = worldBound(crowd.archetypes[0], crowd.instances[0]).radius;
  ASSERT_GT(radius, 0.9f);
  EXPECT_FALSE(pickCharacter(crowd, cam, front + glm::vec3(0.75f, 6.0f, 0.0f), {0.0f, -1.0f, 0.0f}).has_value());
  // The sky: nothing.
  EXPECT_FALSE(at(cam.position + glm::vec3(0.0f, 10.0f, -1.0f)).has_value());

  // The ray through a pixel: the centre pixel looks at the look-at point.
  glm::vec3 o, d;
  pixelRay(cam, 99.5f, 49.5f, 200.0f, 100.0f, &o, &d);
  EXPECT_NEAR(glm::dot(d, glm::normalize(cam.lookAt - cam.position)), 1.0f, 1e-4f);
  EXPECT_LT(glm::length(o - cam.position), cam.nearPlane * 1.5f);
}

// The procedural pitch is closed: every edge inside the oval is shared by two of its triangles
// (a T-junction between slices would leave cracks the sky shows through); the rest lie on its rim.
TEST(Stadium, PitchHasNoCracks) {
  StadiumOptions so;
  so.rows = 2;
  const Character st = buildStadium(so);
  std::map<std::pair<std::array<float, 3>, std::array<float, 3>>, int> edges;
  auto key = [](const glm::vec3& p) { return std::array<float, 3>{p.x, p.y, p.z}; };
  ASSERT_EQ(st.primitives.size(), 3u);  // the stands, then the pitch's two shades
  for (std::size_t p = 1; p < st.primitives.size(); ++p) {
    const Primitive& prim = st.primitives[p];
    for (std::uint32_t i = prim.firstIndex; i < prim.firstIndex + prim.indexCount; i += 3) {
      const glm::vec3 p0 = st.vertices[st.indices[i]].position, p1 = st.vertices[st.indices[i + 1]].position,
                      p2 = st.vertices[st.indices[i + 2]].position;
      if (glm::length(glm::cross(p1 - p0, p2 - p0)) < 1e-9f) continue;  // at the oval's tips: no area
      for (int k = 0; k < 3; ++k) {
        auto a = key(st.vertices[st.indices[i + k]].position), b = key(st.vertices[st.indices[i + (k + 1) % 3]].position);
        if (b < a) std::swap(a, b);
        ++edges[{a, b}];
      }
    }
  }
  const float rx = so.innerRadiusX, rz = so.innerRadiusZ;
  auto onRim = [&](const std::array<float, 3>& p) {
    return std::abs((p[0] / rx) * (p[0] / rx) + (p[2] / rz) * (p[2] / rz) - 1.0f) < 1e-3f;
  };
  std::size_t open = 0;
  for (const auto& [edge, count] : edges) {
    EXPECT_LE(count, 2);
    if (count == 1 && !(onRim(edge.first) && onRim(edge.second))) ++open;
  }
  EXPECT_EQ(open, 0u) << "edges used by one triangle inside the pitch";
}

// Every stands and pitch triangle winds counter-clockwise seen from the side its normals face
// (glTF's front face, which the scenery pipeline keeps while it culls back faces).
TEST(Stadium, TrianglesFaceTheirNormals) {
  StadiumOptions so;
  so.rows = 3;
  const Character st = buildStadium(so);
  std::size_t faces = 0;
  for (const Primitive& prim : st.primitives)
    for (std::uint32_t i = prim.firstIndex; i < prim.firstIndex + prim.indexCount; i += 3) {
      const Vertex& a = st.vertices[st.indices[i]];
      const glm::vec3 n = glm::cross(st.vertices[st.indices[i + 1]].position - a.position,
                                     st.vertices[st.indices[i + 2]].position - a.position);
      if (glm::length(n) < 1e-9f) continue;  // at the oval's tips: no area
      EXPECT_GT(glm::dot(glm::normalize(n), a.normal), 0.5f) << "triangle " << i / 3;
      ++faces;
    }
  EXPECT_GT(faces, 3u * 2u * so.segments);
  EXPECT_FALSE(st.materials[0].doubleSided);
}

// The stands in relief (Material::reliefRise): each slope vertex lies on its row's front-edge oval
// at the step's height (row coordinate u: y = u * rise, radii grown by u * depth); its normal is
// the riser's, facing the pitch, and uv.y how fast u grows along the outward normal, checked by
// stepping a centimetre out; the last row's tread stays flat at the steps' top; the pitch follows.
TEST(Stadium, ReliefSlopesRunThroughTheStepsFrontEdges) {
  StadiumOptions so;
  so.rows = 20;
  const Character relief = buildStadiumRelief(so), steps = buildStadium(so);
  auto ovalAt = [&](const glm::vec3& p, float offset) {  // 0 on the oval grown by `offset`
    const float rx = so.innerRadiusX + offset, rz = so.innerRadiusZ + offset;
    return (p.x / rx) * (p.x / rx) + (p.z / rz) * (p.z / rz) - 1.0f;
  };
  std::size_t slopes = 0, checked = 0;
  float top = -1.0f;
  for (const Primitive& prim : relief.primitives) {
    const Material& m = relief.materials[prim.material];
    if (m.name == "pitch") continue;
    slopes += m.reliefRise > 0.0f;
    for (std::uint32_t v = prim.firstVertex; v < prim.firstVertex + prim.vertexCount; ++v) {
      const Vertex& x = relief.vertices[v];
      if (m.reliefRise == 0.0f) {  // the last tread
        EXPECT_FLOAT_EQ(x.position.y, float(so.rows - 1) * so.rowRise);
        top = std::max(top, x.position.y);
        continue;
      }
      EXPECT_FLOAT_EQ(m.reliefRise, so.rowRise);
      const float u = x.uv.x;
      EXPECT_NEAR(x.position.y, u * so.rowRise, 1e-4f);
      EXPECT_NEAR(ovalAt(x.position, u * so.rowDepth), 0.0f, 1e-5f);
      EXPECT_NEAR(x.normal.y, 0.0f, 1e-6f);
      EXPECT_LT(glm::dot(glm::vec2(x.normal.x, x.normal.z), glm::vec2(x.position.x, x.position.z)), 0.0f);
      constexpr float kStep = 0.01f;
      const glm::vec3 out = x.position - kStep * x.normal;
      EXPECT_NEAR(ovalAt(out, (u + kStep * x.uv.y) * so.rowDepth), 0.0f, 2e-6f) << "vertex " << v;
      ++checked;
    }
  }
  EXPECT_EQ(slopes, 3u);  // rows 0-8, 8-16, 16-19
  EXPECT_GT(checked, 0u);
  float stepsTop = -1.0f;
  for (const Vertex& x : steps.vertices) stepsTop = std::max(stepsTop, x.position.y);
  EXPECT_FLOAT_EQ(top, stepsTop);
  EXPECT_EQ(relief.materials.back().name, "pitch");
}

// The sun's orthographic clip space around a sphere of the scene (as render/scene_renderer.cpp).
glm::mat4 sunClip(const glm::vec3& direction, const glm::vec3& center, float radius) {
  const glm::vec3 d = glm::normalize(direction);
  const glm::mat4 view = glm::lookAt(center - d * (2.0f * radius), center, glm::vec3(0, 1, 0));
  return glm::orthoRH_ZO(-radius, radius, -radius, radius, 0.0f, 4.0f * radius) * view;
}

// Whether the sun's ray from p (against `direction`) meets the sphere.
bool rayToSunHits(const glm::vec3& p, const glm::vec3& direction, const BoundingSphere& s) {
  const glm::vec3 toSun = -glm::normalize(direction), m = p - s.center;
  const float b = glm::dot(m, toSun), c = glm::dot(m, m) - s.radius * s.radius;
  return c <= 0.0f || (b <= 0.0f && b * b >= c);
}

TEST(ShadowReceivers, EveryShadowedCellAndFewOthersReceive) {
  // A 20 x 20 m ground of 1 m cells, one caster 1 m up, the sun low from -x: the shadow falls +x.
  std::vector<glm::vec3> positions;
  std::vector<std::uint32_t> indices;
  for (int z = -10; z < 10; ++z)
    for (int x = -10; x < 10; ++x) {
      const auto base = std::uint32_t(positions.size());
      for (const glm::vec2& c : {glm::vec2(x, z), glm::vec2(x + 1, z), glm::vec2(x + 1, z + 1), glm::vec2(x, z + 1)})
        positions.push_back({c.x, 0.0f, c.y});
      for (std::uint32_t k : {0u, 2u, 1u, 0u, 3u, 2u}) indices.push_back(base + k);
    }
  const BoundingSphere caster{{0.2f, 1.0f, 0.3f}, 0.5f};
  const glm::vec3 sun = glm::normalize(glm::vec3(1.0f, -0.8f, 0.0f));
  const glm::mat4 clip = sunClip(sun, glm::vec3(0.0f), 16.0f);
  const std::vector<bool> receives = shadowReceivers(positions, indices, {&caster, 1}, clip, 8.0f / 1024.0f);
  ASSERT_EQ(receives.size(), indices.size() / 3);
  std::size_t count = 0;
  for (std::size_t t = 0; t < receives.size(); ++t) {
    count += receives[t];
    // Conservative: a triangle with a corner or its centre in the caster's shadow receives.
    glm::vec3 centre(0.0f);
    for (int k = 0; k < 3; ++k) {
      const glm::vec3 p = positions[indices[3 * t + k]];
      centre += p / 3.0f;
      if (rayToSunHits(p, sun, caster)) {
        EXPECT_TRUE(receives[t]) << t;
      }
    }
    if (rayToSunHits(centre, sun, caster)) {
      EXPECT_TRUE(receives[t]) << t;
    }
  }
  // The shadow (about 1.3 m across, 1.2 m downwind) and a cell or two around it; nothing upwind.
  EXPECT_GT(count, 0u);
  EXPECT_LT(count, receives.size() / 20);
  const auto cellTriangle = [](int x, int z) { return std::size_t(((z + 10) * 20 + (x + 10)) * 2); };
  EXPECT_TRUE(receives[cellTriangle(1, 0)]);   // under the shadow's centre (1.45 m, 0.3 m)
  EXPECT_FALSE(receives[cellTriangle(-3, 0)]);  // upwind
  EXPECT_FALSE(receives[cellTriangle(1, 6)]);   // beside
}

// Without casters nothing is shadowed, not even triangles the test cannot place (out-of-range
// indices, non-finite corners), whatever the margin.
TEST(ShadowReceivers, WithoutCastersNoTriangleReceives) {
  const std::vector<glm::vec3> positions = {{0, 0, 0}, {1, 0, 0}, {0, 0, 1}, {NAN, 0, 0}};
  const std::vector<std::uint32_t> indices = {0, 1, 2, 0, 1, 3, 0, 1, 9};
  const glm::mat4 clip = sunClip(glm::normalize(glm::vec3(1.0f, -0.8f, 0.0f)), glm::vec3(0.0f), 16.0f);
  const std::vector<bool> receives = shadowReceivers(positions, indices, {}, clip, 8.0f);
  EXPECT_EQ(receives, std::vector<bool>(3, false));
}

TEST(ShadowReceivers, MostOfTheWavePitchIsOutOfReach) {
  auto scene = loadScene(kWave + "/scene.json");
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  ASSERT_TRUE(scene->hasStadium);
  std::vector<BoundingSphere> casters;
  for (const Instance& in : scene->crowd.instances)
    casters.push_back(worldBound(scene->crowd.archetypes[in.archetype], in));
  const Character& st = scene->stadium;
  std::vector<glm::vec3> positions;
  for (const Vertex& v : st.vertices) positions.push_back(v.position);
  const glm::mat4 clip = sunClip(scene->lighting.direction, glm::vec3(0.0f), 80.0f);
  // The stands' primitives (concrete), and the pitch's two shades (crowd/stadium.cpp).
  std::size_t stands = 0, standsIn = 0, pitch = 0, pitchIn = 0;
  for (const Primitive& prim : st.primitives) {
    const std::span<const std::uint32_t> tris(st.indices.data() + prim.firstIndex, prim.indexCount);
    const std::vector<bool> receives = shadowReceivers(positions, tris, casters, clip, 8.0f / 1024.0f);
    const auto in = std::size_t(std::count(receives.begin(), receives.end(), true));
    const bool isPitch = st.materials[prim.material].name == "pitch";
    (isPitch ? pitch : stands) += receives.size();
    (isPitch ? pitchIn : standsIn) += in;
  }
  EXPECT_GT(standsIn, stands / 2) << standsIn << " of " << stands;  // the crowd sits on them
  EXPECT_LT(pitchIn, pitch / 2) << pitchIn << " of " << pitch;       // only along the stands' edge
}

}  // namespace
}  // namespace vantage
