// The procedural humanoid (tools/humanoid), checked through the engine's own importer: what a
// user of vantage-humanoid gets back is what matters.
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "asset/gltf_import.h"
#include "humanoid/humanoid.h"

namespace {

using vantage::Character;
using vantage::kNoIndex;
namespace hm = vantage::humanoid;

struct Variant {
  const char* name;
  hm::HumanoidParams params;
};

std::vector<Variant> variants() {
  hm::HumanoidParams tall;
  tall.height = 2.1f;
  tall.legLength = 1.3f;
  tall.armLength = 1.2f;
  tall.limbThickness = 0.7f;
  tall.headSize = 0.8f;
  tall.shoulderWidth = 1.3f;
  hm::HumanoidParams stocky;
  stocky.height = 1.1f;
  stocky.headSize = 1.6f;
  stocky.legLength = 0.7f;
  stocky.torsoLength = 1.2f;
  stocky.hipWidth = 1.5f;
  stocky.limbThickness = 1.8f;
  stocky.shoulderWidth = 0.6f;
  stocky.shirt = {0.6f, 0.1f, 0.05f};
  stocky.clips = false;
  return {{"default", {}}, {"tall", tall}, {"stocky", stocky}};
}

// Encodes the model and imports it back.
Character roundTrip(const tinygltf::Model& model, hm::Container container) {
  auto bytes = hm::encode(model, container);
  EXPECT_TRUE(bytes.ok());
  auto c = vantage::importGltfFromMemory(*bytes, "", "humanoid");
  EXPECT_TRUE(c.ok()) << c.error().message;
  return c.ok() ? std::move(c).value() : Character{};
}

// Signed volume of one primitive: positive iff its closed parts wind outwards.
double signedVolume(const Character& c, const vantage::Primitive& p) {
  double v = 0.0;
  for (std::uint32_t i = p.firstIndex; i < p.firstIndex + p.indexCount; i += 3) {
    const glm::dvec3 a = c.vertices[c.indices[i]].position,
                     b = c.vertices[c.indices[i + 1]].position;
    const glm::dvec3 d = c.vertices[c.indices[i + 2]].position;
    v += glm::dot(a, glm::cross(b, d)) / 6.0;
  }
  return v;
}

class HumanoidTest : public ::testing::TestWithParam<Variant> {};

TEST_P(HumanoidTest, JointsAreNamedAndParentsComeFirst) {
  auto model = hm::build(GetParam().params);
  ASSERT_TRUE(model.ok()) << model.error().message;
  const Character c = roundTrip(*model, hm::Container::kGlb);
  for (int j = 0; j < hm::kJointCount; ++j) {
    const std::uint32_t n = c.findNode(hm::kJointNames[std::size_t(j)]);
    ASSERT_NE(n, kNoIndex) << hm::kJointNames[std::size_t(j)];
    const std::uint8_t parent = hm::kJointParents[std::size_t(j)];
    if (parent == hm::kJointCount) {
      EXPECT_EQ(c.nodes[n].parent, kNoIndex);
    } else {
      ASSERT_NE(c.nodes[n].parent, kNoIndex);
      EXPECT_LT(c.nodes[n].parent, n);
      EXPECT_EQ(c.nodes[c.nodes[n].parent].name, hm::kJointNames[parent]);
    }
  }
  EXPECT_EQ(c.palette.size(), std::size_t(hm::kJointCount));
}

// Rest pose = bind pose: model(rest) * inverseBind is the identity for every joint.
TEST_P(HumanoidTest, InverseBindMatricesMatchTheRestPose) {
  auto model = hm::build(GetParam().params);
  ASSERT_TRUE(model.ok());
  const Character c = roundTrip(*model, hm::Container::kGlb);
  std::vector<glm::mat4> world(c.nodes.size());
  for (std::size_t i = 0; i < c.nodes.size(); ++i)
    world[i] = (c.nodes[i].parent == kNoIndex ? glm::mat4(1.0f) : world[c.nodes[i].parent]) *
               vantage::toMatrix(c.nodes[i].rest);
  for (const vantage::PaletteEntry& e : c.palette) {
    const glm::mat4 m = world[e.node] * e.inverseBind;
    for (int col = 0; col < 4; ++col)
      for (int row = 0; row < 4; ++row)
        EXPECT_NEAR(m[col][row], col == row ? 1.0f : 0.0f, 1e-5f) << c.nodes[e.node].name;
  }
}

TEST_P(HumanoidTest, FeetOnTheFloorHeadAtHeightFacingPlusZ) {
  const hm::HumanoidParams& p = GetParam().params;
  auto model = hm::build(p);
  ASSERT_TRUE(model.ok());
  const Character c = roundTrip(*model, hm::Container::kGltf);
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  for (const vantage::Primitive& prim : c.primitives) {
    if (prim.lod != 0) continue;
    for (std::uint32_t i = prim.firstVertex; i < prim.firstVertex + prim.vertexCount; ++i) {
      lo = glm::min(lo, c.vertices[i].position);
      hi = glm::max(hi, c.vertices[i].position);
    }
  }
  for (const vantage::Vertex& v : c.vertices) {  // no level reaches below the floor or above the head
    EXPECT_GE(v.position.y, -1e-4f);
    EXPECT_LE(v.position.y, p.height * (1.0f + 1e-4f));
  }
  EXPECT_NEAR(lo.y, 0.0f, 1e-4f);
  EXPECT_NEAR(hi.y, p.height, 1e-4f * p.height);
  // Shoes reach further forward than back; the left hand (+X) is on the +X side.
  const std::uint32_t handL = c.findNode("hand_l");
  for (const vantage::Primitive& prim : c.primitives) {
    if (c.materials[prim.material].name == "shoes") {
      float front = -INFINITY, back = INFINITY;
      for (std::uint32_t v = prim.firstVertex; v < prim.firstVertex + prim.vertexCount; ++v) {
        front = std::max(front, c.vertices[v].position.z);
        back = std::min(back, c.vertices[v].position.z);
      }
      EXPECT_GT(front, 2.0f * -back);
    }
    for (std::uint32_t v = prim.firstVertex; v < prim.firstVertex + prim.vertexCount; ++v)
      if (c.palette[c.vertices[v].joints[0]].node == handL && c.vertices[v].weights[0] > 0.5f) {
        EXPECT_GT(c.vertices[v].position.x, 0.0f);
      }
  }
}

TEST_P(HumanoidTest, EveryLodHasUnitNormalsNormalisedWeightsAndClosedParts) {
  auto model = hm::build(GetParam().params);
  ASSERT_TRUE(model.ok());
  // The importer follows MSFT_lod: one import yields every level, tagged Primitive::lod.
  const Character c = roundTrip(*model, hm::Container::kGlb);
  ASSERT_EQ(c.lodCount, std::uint32_t(hm::kLodCount));
  std::size_t previous = SIZE_MAX;
  for (int lod = 0; lod < hm::kLodCount; ++lod) {
    std::size_t triangles = 0, primitives = 0;
    for (const vantage::Primitive& prim : c.primitives) {
      if (prim.lod != std::uint32_t(lod)) continue;
      ++primitives;
      triangles += prim.indexCount / 3;
      for (std::uint32_t v = prim.firstVertex; v < prim.firstVertex + prim.vertexCount; ++v) {
        const vantage::Vertex& vert = c.vertices[v];
        EXPECT_NEAR(glm::length(vert.normal), 1.0f, 1e-3f);
        EXPECT_NEAR(vert.weights.x + vert.weights.y + vert.weights.z + vert.weights.w, 1.0f, 1e-5f);
        EXPECT_GE(glm::min(glm::min(vert.weights.x, vert.weights.y),
                           glm::min(vert.weights.z, vert.weights.w)),
                  0.0f);
      }
      if (lod < 2) {  // the far level is open, double-sided quads by design
        EXPECT_GT(signedVolume(c, prim), 0.0) << "lod " << lod << " " << c.materials[prim.material].name;
      }
    }
    EXPECT_EQ(primitives, 4u) << "lod " << lod;
    EXPECT_LT(triangles, previous) << "lod " << lod;
    previous = triangles;
  }
}

INSTANTIATE_TEST_SUITE_P(Variants, HumanoidTest, ::testing::ValuesIn(variants()),
                         [](const auto& test) { return std::string(test.param.name); });

TEST(Humanoid, DefaultIsInTheTriangleBudgetWithCoarseMiddleLodAndStickFigure) {
  hm::HumanoidStats stats;
  auto model = hm::build({}, &stats);
  ASSERT_TRUE(model.ok());
  EXPECT_GE(stats.triangles[0], 2000u);
  EXPECT_LE(stats.triangles[0], 4000u);
  // The middle level: about 8 % of the full mesh (the simplifier's error bound may stop it early).
  EXPECT_NEAR(double(stats.triangles[1]), stats.triangles[0] * 0.08, stats.triangles[0] * 0.03);
  EXPECT_GE(stats.triangles[2], 20u);  // the far level: a few triangles per body segment
  EXPECT_LE(stats.triangles[2], 64u);
}

TEST(Humanoid, Lod0NodeReferencesTheOthersThroughMsftLod) {
  auto model = hm::build({});
  ASSERT_TRUE(model.ok());
  ASSERT_EQ(model->extensionsUsed, std::vector<std::string>{"MSFT_lod"});
  const tinygltf::Node& lod0 = model->nodes[hm::kJointCount];
  EXPECT_EQ(lod0.name, "lod0");
  const tinygltf::Value& ids = lod0.extensions.at("MSFT_lod").Get("ids");
  ASSERT_EQ(ids.ArrayLen(), 2u);
  EXPECT_EQ(ids.Get(0).GetNumberAsInt(), hm::kJointCount + 1);
  EXPECT_EQ(ids.Get(1).GetNumberAsInt(), hm::kJointCount + 2);
  EXPECT_EQ(model->scenes[0].nodes, (std::vector<int>{hm::kHips, hm::kJointCount}));
}

TEST(Humanoid, ClipsImportWithTheirNames) {
  auto model = hm::build({});
  ASSERT_TRUE(model.ok());
  const Character c = roundTrip(*model, hm::Container::kGlb);
  EXPECT_NE(c.findClip("idle"), kNoIndex);
  EXPECT_NE(c.findClip("flex"), kNoIndex);
  EXPECT_GT(c.clips[c.findClip("idle")].duration, 1.0f);
}

TEST(Humanoid, WritesGlbAndGltfFilesByExtension) {
  auto model = hm::build({});
  ASSERT_TRUE(model.ok());
  const std::filesystem::path dir = std::filesystem::temp_directory_path();
  for (const char* name : {"vantage_humanoid_test.glb", "vantage_humanoid_test.GLTF"}) {
    const std::string path = (dir / name).string();
    ASSERT_TRUE(hm::write(*model, path).ok()) << path;
    auto c = vantage::importGltf(path);
    EXPECT_TRUE(c.ok()) << c.error().message;
    std::filesystem::remove(path);
  }
  auto bad = hm::write(*model, (dir / "humanoid.obj").string());
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("unknown extension"), std::string::npos);
}

// The folder an output is named in is made (as `mkdir -p`), as for every output of the tools.
TEST(Humanoid, WritesIntoAFolderNotMadeYet) {
  auto model = hm::build({});
  ASSERT_TRUE(model.ok());
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("vantage_humanoid_folder_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const std::string path = (dir / "a" / "b" / "person.glb").string();
  ASSERT_TRUE(hm::write(*model, path).ok()) << path;
  EXPECT_TRUE(vantage::importGltf(path).ok());
  std::filesystem::remove_all(dir);
}

struct BadParam {
  const char* field;
  void (*apply)(hm::HumanoidParams&);
};

TEST(Humanoid, RejectsBadParamsNamingTheField) {
  const BadParam cases[] = {
      {"height", [](hm::HumanoidParams& p) { p.height = 0.0f; }},
      {"height", [](hm::HumanoidParams& p) { p.height = INFINITY; }},
      {"headSize", [](hm::HumanoidParams& p) { p.headSize = NAN; }},
      {"shoulderWidth", [](hm::HumanoidParams& p) { p.shoulderWidth = 2.5f; }},
      {"hipWidth", [](hm::HumanoidParams& p) { p.hipWidth = -1.0f; }},
      {"armLength", [](hm::HumanoidParams& p) { p.armLength = 0.1f; }},
      {"legLength", [](hm::HumanoidParams& p) { p.legLength = 3.0f; }},
      {"torsoLength", [](hm::HumanoidParams& p) { p.torsoLength = 0.0f; }},
      {"limbThickness", [](hm::HumanoidParams& p) { p.limbThickness = 9.0f; }},
      {"skin[1]", [](hm::HumanoidParams& p) { p.skin.y = 1.5f; }},
      {"shirt[0]", [](hm::HumanoidParams& p) { p.shirt.x = -0.1f; }},
      {"trousers[2]", [](hm::HumanoidParams& p) { p.trousers.z = NAN; }},
      {"shoes[0]", [](hm::HumanoidParams& p) { p.shoes.x = INFINITY; }},
  };
  for (const BadParam& bad : cases) {
    hm::HumanoidParams p;
    bad.apply(p);
    auto model = hm::build(p);
    ASSERT_FALSE(model.ok()) << bad.field;
    const std::string& m = model.error().message;
    EXPECT_EQ(m.rfind(std::string("humanoid: ") + bad.field + ": ", 0), 0u) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos);
  }
  EXPECT_TRUE(hm::validate({}).ok());
}

}  // namespace
