// glTF importer: the shipped characters load with the counts their README gives, and hostile
// or broken files fail with one-line errors that name the file and the problem.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include <stb_image_write.h>
#include <unistd.h>

#include "asset/gltf_import.h"
#include "core/file.h"

namespace vantage {
namespace {

namespace fs = std::filesystem;

std::string assetPath(const std::string& rel) {
  return std::string(VANTAGE_ASSETS_DIR) + "/" + rel;
}
std::string badPath(const std::string& file) {
  return std::string(VANTAGE_TEST_DATA_DIR) + "/bad/" + file;
}

Character load(const std::string& path, const GltfImportOptions& options = {}) {
  Result<Character> result = importGltf(path, options);
  EXPECT_TRUE(result.ok()) << (result.ok() ? "" : result.error().message);
  return result.ok() ? std::move(result).value() : Character{};
}

std::size_t triangleCount(const Character& c) {
  std::size_t n = 0;
  for (const Primitive& p : c.primitives) n += p.indexCount / 3;
  return n;
}

// Invariants every imported character must satisfy, whatever the file.
void expectWellFormed(const Character& c) {
  for (std::size_t i = 0; i < c.nodes.size(); ++i)
    EXPECT_TRUE(c.nodes[i].parent == kNoIndex || c.nodes[i].parent < i) << "node " << i;
  for (const PaletteEntry& e : c.palette) EXPECT_LT(e.node, c.nodes.size());
  for (const Vertex& v : c.vertices) {
    for (int k = 0; k < 4; ++k) EXPECT_LT(v.joints[k], c.palette.size());
    EXPECT_NEAR(v.weights.x + v.weights.y + v.weights.z + v.weights.w, 1.0f, 1e-5f);
    EXPECT_TRUE(std::isfinite(v.position.x) && std::isfinite(v.normal.x));
  }
  std::uint32_t weightCount = 0;
  for (const MorphSlot& s : c.morphSlots) {
    EXPECT_EQ(s.weightOffset, weightCount);
    EXPECT_EQ(s.restWeights.size(), s.targetCount);
    weightCount += s.targetCount;
  }
  EXPECT_EQ(weightCount, c.morphWeightCount);
  for (const Primitive& p : c.primitives) {
    EXPECT_EQ(p.indexCount % 3, 0u);
    EXPECT_LT(p.material, c.materials.size());
    EXPECT_LE(std::size_t(p.firstVertex) + p.vertexCount, c.vertices.size());
    for (std::uint32_t i = 0; i < p.indexCount; ++i) {
      const std::uint32_t index = c.indices[p.firstIndex + i];
      EXPECT_TRUE(index >= p.firstVertex && index < p.firstVertex + p.vertexCount);
    }
    if (p.morphSlot != kNoIndex) {
      ASSERT_LT(p.morphSlot, c.morphSlots.size());
      EXPECT_LE(p.firstDelta + std::size_t(c.morphSlots[p.morphSlot].targetCount) * p.vertexCount,
                c.morphDeltas.size());
    }
  }
  for (const Clip& clip : c.clips) {
    for (const Channel& ch : clip.channels) {
      EXPECT_LT(ch.node, c.nodes.size());
      ASSERT_FALSE(ch.times.empty());
      EXPECT_LE(ch.times.back(), clip.duration);
      const std::size_t perKey =
          ch.components * (ch.interpolation == Interpolation::kCubicSpline ? 3 : 1);
      EXPECT_EQ(ch.values.size(), ch.times.size() * perKey);
    }
  }
  for (const Material& m : c.materials)
    EXPECT_TRUE(m.baseColorImage == kNoIndex || m.baseColorImage < c.images.size());
  for (const Image& img : c.images)
    EXPECT_EQ(img.rgba8.size(), std::size_t(img.width) * img.height * 4);
}

// The nodes the skinned vertices of `c` are bound to (weight > 0).
std::set<std::uint32_t> skinnedJointNodes(const Character& c) {
  std::set<std::uint32_t> nodes;
  for (const Vertex& v : c.vertices)
    for (int k = 0; k < 4; ++k)
      if (v.weights[k] > 0.0f) nodes.insert(c.palette[v.joints[k]].node);
  return nodes;
}

// An Error is one line that starts with the file and contains the problem.
void expectError(const Result<Character>& result, const std::string& file,
                 const std::string& problem) {
  ASSERT_FALSE(result.ok()) << "expected an error mentioning: " << problem;
  const std::string& msg = result.error().message;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  EXPECT_EQ(msg.find('\r'), std::string::npos) << msg;
  EXPECT_NE(msg.find(file), std::string::npos) << msg;
  EXPECT_NE(msg.find(problem), std::string::npos) << msg;
}

std::vector<std::uint8_t> readBytes(const std::string& path) {
  Result<std::vector<std::uint8_t>> bytes = readFile(path);
  EXPECT_TRUE(bytes.ok());
  return bytes.ok() ? std::move(bytes).value() : std::vector<std::uint8_t>{};
}

void writeBytes(const fs::path& path, std::span<const std::uint8_t> bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

void writeText(const fs::path& path, const std::string& text) {
  writeBytes(path, std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

std::string readText(const std::string& path) {
  const std::vector<std::uint8_t> bytes = readBytes(path);
  return std::string(bytes.begin(), bytes.end());
}

// A fresh folder per test, removed afterwards.
class TempDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("vantage_asset_test_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

std::vector<std::uint8_t> decodeBase64(const std::string& text) {
  std::vector<std::uint8_t> out;
  std::uint32_t acc = 0;
  int bits = 0;
  for (char ch : text) {
    const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    const char* p = ch ? std::strchr(table, ch) : nullptr;
    if (!p) continue;  // '=' and anything else
    acc = (acc << 6) | std::uint32_t(p - table);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(std::uint8_t(acc >> bits));
    }
  }
  return out;
}

// valid_triangle.gltf with its data URI moved to an external file named `uri` in `dir`.
void writeExternalTriangle(const fs::path& dir, const std::string& uri, bool writeBin) {
  std::string json = readText(badPath("valid_triangle.gltf"));
  const std::string prefix = "data:application/octet-stream;base64,";
  const std::size_t start = json.find(prefix);
  ASSERT_NE(start, std::string::npos);
  const std::size_t end = json.find('"', start);
  const std::vector<std::uint8_t> bin =
      decodeBase64(json.substr(start + prefix.size(), end - start - prefix.size()));
  json.replace(start, end - start, uri);
  writeText(dir / "tri.gltf", json);
  if (writeBin) writeBytes(dir / uri, bin);
}

// ---------------------------------------------------------------------------------------------
// The shipped characters (demos/assets/README.md).

TEST(GltfImport, SimpleSkinMatchesReadme) {
  const Character c = load(assetPath("SimpleSkin/SimpleSkin.gltf"));
  expectWellFormed(c);
  EXPECT_EQ(c.nodes.size(), 3u);
  EXPECT_EQ(c.palette.size(), 2u);  // 2 joints; the skinned mesh node gets no entry of its own
  EXPECT_EQ(triangleCount(c), 8u);
  EXPECT_EQ(c.vertices.size(), 10u);
  ASSERT_EQ(c.clips.size(), 1u);
  EXPECT_FLOAT_EQ(c.clips[0].duration, 5.5f);
  ASSERT_EQ(c.clips[0].channels.size(), 1u);
  EXPECT_EQ(c.clips[0].channels[0].times.size(), 12u);
  EXPECT_EQ(c.clips[0].channels[0].path, ChannelPath::kRotation);
  // No material in the file: the appended default is white.
  ASSERT_EQ(c.materials.size(), 1u);
  EXPECT_EQ(c.materials[0].baseColorFactor, glm::vec4(1.0f));
  // No NORMAL in the file: computed from the planar triangles (the plane z = 0).
  for (const Vertex& v : c.vertices) EXPECT_NEAR(std::abs(v.normal.z), 1.0f, 1e-6f);
  // Both inverse binds are translate(0, -1, 0) (SOURCE.md).
  for (const PaletteEntry& e : c.palette) EXPECT_FLOAT_EQ(e.inverseBind[3].y, -1.0f);
}

TEST(GltfImport, RiggedFigureMatchesReadme) {
  const Character c = load(assetPath("RiggedFigure/RiggedFigure.glb"));
  expectWellFormed(c);
  EXPECT_EQ(c.nodes.size(), 22u);
  EXPECT_EQ(c.palette.size(), 19u);
  EXPECT_EQ(triangleCount(c), 256u);
  EXPECT_EQ(c.clips.size(), 1u);
  EXPECT_EQ(c.findNode("neck_joint_2") != kNoIndex, true);
  EXPECT_EQ(c.images.size(), 0u);
}

TEST(GltfImport, CesiumManMatchesReadme) {
  const Character c = load(assetPath("CesiumMan/CesiumMan.glb"));
  expectWellFormed(c);
  EXPECT_EQ(c.palette.size(), 19u);
  EXPECT_EQ(triangleCount(c), 4672u);
  ASSERT_EQ(c.clips.size(), 1u);
  float first = 1e9f;
  for (const Channel& ch : c.clips[0].channels) first = std::min(first, ch.times.front());
  EXPECT_NEAR(first, 0.042f, 0.001f);  // "first key at t = 0.042"
  ASSERT_EQ(c.images.size(), 1u);
  EXPECT_EQ(c.images[0].width, 1024u);
  EXPECT_EQ(c.images[0].height, 1024u);
  ASSERT_EQ(c.materials.size(), 1u);
  EXPECT_EQ(c.materials[0].baseColorImage, 0u);
}

TEST(GltfImport, SkipsImageDecodeWhenAsked) {
  const Character c = load(assetPath("CesiumMan/CesiumMan.glb"), {.loadImages = false});
  expectWellFormed(c);
  EXPECT_TRUE(c.images.empty());
  EXPECT_EQ(c.materials[0].baseColorImage, kNoIndex);
  EXPECT_EQ(triangleCount(c), 4672u);
}

TEST(GltfImport, RobotExpressiveSharesOnePaletteAcrossFourSkins) {
  const Character c = load(assetPath("RobotExpressive/RobotExpressive.glb"));
  expectWellFormed(c);
  EXPECT_EQ(c.clips.size(), 14u);
  EXPECT_EQ(triangleCount(c), 3237u);
  // 4 skins x 43 joints over one skeleton deduplicate to 43 entries; plus one entry per rigid
  // mesh (15 of them).
  std::size_t skinEntries = 0, rigidEntries = 0;
  for (const PaletteEntry& e : c.palette)
    (e.inverseBind == glm::mat4(1.0f) ? rigidEntries : skinEntries) += 1;
  EXPECT_EQ(skinEntries, 43u);
  EXPECT_EQ(rigidEntries, 15u);
  EXPECT_EQ(c.palette.size(), 58u);
  std::set<std::pair<std::uint32_t, int>> unique;
  for (const PaletteEntry& e : c.palette) {
    const bool fresh = unique.insert({e.node, e.inverseBind == glm::mat4(1.0f)}).second;
    EXPECT_TRUE(fresh) << "duplicate palette entry for node " << c.nodes[e.node].name;
  }
}

TEST(GltfImport, RobotExpressiveRigidMeshesFollowJoints) {
  const Character c = load(assetPath("RobotExpressive/RobotExpressive.glb"));
  std::set<std::uint32_t> skinJoints;
  for (const PaletteEntry& e : c.palette)
    if (e.inverseBind != glm::mat4(1.0f)) skinJoints.insert(e.node);
  std::size_t rigid = 0;
  for (const PaletteEntry& e : c.palette) {
    if (e.inverseBind != glm::mat4(1.0f)) continue;
    ++rigid;
    // Some hang directly under a joint (FootL_1 <- FootL), some under a group node that is
    // (Head_2 <- Head_1 <- Head).
    std::uint32_t up = c.nodes[e.node].parent;
    while (up != kNoIndex && !skinJoints.count(up)) up = c.nodes[up].parent;
    EXPECT_NE(up, kNoIndex) << c.nodes[e.node].name << " is not under a joint";
  }
  EXPECT_EQ(rigid, 15u);
  // Rigid vertices use their one entry with weight 1.
  for (const Primitive& p : c.primitives) {
    const Vertex& v = c.vertices[p.firstVertex];
    if (c.palette[v.joints.x].inverseBind == glm::mat4(1.0f)) {
      EXPECT_EQ(v.weights, glm::vec4(1.0f, 0.0f, 0.0f, 0.0f));
    }
  }
}

TEST(GltfImport, RobotExpressiveMorphTargets) {
  const Character c = load(assetPath("RobotExpressive/RobotExpressive.glb"));
  ASSERT_EQ(c.morphSlots.size(), 3u);  // Head_2/3/4, three expressions each
  for (const MorphSlot& s : c.morphSlots) EXPECT_EQ(s.targetCount, 3u);
  EXPECT_EQ(c.morphWeightCount, 9u);
  bool anyDelta = false;
  for (const MorphDelta& d : c.morphDeltas) anyDelta |= glm::length(d.position) > 0.0f;
  EXPECT_TRUE(anyDelta);
  std::size_t weightChannels = 0;
  for (const Clip& clip : c.clips)
    for (const Channel& ch : clip.channels)
      if (ch.path == ChannelPath::kWeights) {
        ++weightChannels;
        EXPECT_EQ(ch.components, 3u);
        bool hasSlot = false;
        for (const MorphSlot& s : c.morphSlots) hasSlot |= s.node == ch.node;
        EXPECT_TRUE(hasSlot);
      }
  EXPECT_GT(weightChannels, 0u);
}

// Knight is the asset with u8 JOINTS_0 (all the others use u16).
TEST(GltfImport, KnightU8JointsAndHelperBones) {
  const Character c = load(assetPath("KayKit_Knight/Knight.glb"));
  expectWellFormed(c);
  EXPECT_EQ(c.clips.size(), 76u);
  EXPECT_EQ(triangleCount(c), 6952u);
  std::size_t skinEntries = 0;
  for (const PaletteEntry& e : c.palette) skinEntries += e.inverseBind != glm::mat4(1.0f);
  EXPECT_GE(skinEntries, 39u);  // 41 joints; an identity inverse bind would count as rigid
  EXPECT_EQ(c.palette.size(), 41u + 9u);  // + the 9 rigid accessories
  // 23 joints deform; the rest are IK/helper bones without weights.
  const std::size_t deform = skinnedJointNodes(c).size();
  EXPECT_LE(deform, 23u + 9u);
  EXPECT_GE(deform, 9u + 20u);
  EXPECT_NE(c.findNode("handslot.r"), kNoIndex);
  EXPECT_EQ(c.nodes[c.findNode("1H_Sword")].parent, c.findNode("handslot.r"));
}

TEST(GltfImport, FoxGeneratesIndicesAndNormals) {
  const Character c = load(assetPath("Fox/Fox.glb"));
  expectWellFormed(c);
  EXPECT_EQ(c.palette.size(), 24u);
  EXPECT_EQ(c.clips.size(), 3u);
  EXPECT_EQ(triangleCount(c), 576u);  // non-indexed: 1,728 vertices
  EXPECT_EQ(c.vertices.size(), 1728u);
  for (std::uint32_t i = 0; i < c.indices.size(); ++i) EXPECT_EQ(c.indices[i], i);
  for (const Vertex& v : c.vertices) EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-4f);
  EXPECT_NE(c.findClip("Walk"), kNoIndex);
}

TEST(GltfImport, ValidTriangleFixtureLoads) {
  const Character c = load(badPath("valid_triangle.gltf"));
  expectWellFormed(c);
  EXPECT_EQ(c.vertices.size(), 3u);
  EXPECT_EQ(c.palette.size(), 2u);
  EXPECT_EQ(c.vertices[1].joints.x, c.vertices[2].joints.x);
  ASSERT_EQ(c.clips.size(), 1u);
  EXPECT_EQ(c.clips[0].name, "bend");
}

TEST_F(TempDirTest, ExternalBufferInsideTheFolderLoads) {
  writeExternalTriangle(dir_, "tri.bin", true);
  const Character c = load((dir_ / "tri.gltf").string());
  EXPECT_EQ(c.vertices.size(), 3u);
}

// ---------------------------------------------------------------------------------------------
// Broken and hostile input.

// All textures together decode to at most GltfImportOptions::maxTexelBytes: four 64 x 64
// images against a budget of three, the fourth dropped.
TEST_F(TempDirTest, TexturesPastTheTexelBudgetAreDropped) {
  writeExternalTriangle(dir_, "tri.bin", true);
  const std::vector<std::uint8_t> texels(64 * 64 * 4, 120);
  ASSERT_TRUE(stbi_write_png((dir_ / "t.png").c_str(), 64, 64, 4, texels.data(), 64 * 4));
  std::string json = readText((dir_ / "tri.gltf").string());
  const std::size_t at = json.find("\"meshes\"");
  ASSERT_NE(at, std::string::npos);
  json.insert(at, "\"images\": [{\"uri\": \"t.png\"}, {\"uri\": \"t.png\"}, {\"uri\": \"t.png\"}, {\"uri\": \"t.png\"}], ");
  writeText(dir_ / "tri.gltf", json);
  GltfImportOptions options;
  options.maxTexelBytes = 3 * texels.size();
  Result<Character> c = importGltf((dir_ / "tri.gltf").string(), options);
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_EQ(c->images.size(), 3u);
  options.maxTexelBytes = 4 * texels.size();
  c = importGltf((dir_ / "tri.gltf").string(), options);
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_EQ(c->images.size(), 4u);
}

// A texture may be at most 8192 texels a side: a larger one is dropped, with a warning, before it
// is decoded (a small PNG of one colour can declare 1 GB of texels). Images one row tall here.
TEST_F(TempDirTest, TextureWiderThan8192TexelsIsDropped) {
  for (const int width : {8192, 8193}) {
    writeExternalTriangle(dir_, "tri.bin", true);
    const std::vector<std::uint8_t> row(std::size_t(width) * 4, 200);
    ASSERT_TRUE(stbi_write_png((dir_ / "wide.png").c_str(), width, 1, 4, row.data(), width * 4));
    std::string json = readText((dir_ / "tri.gltf").string());
    const std::size_t at = json.find("\"meshes\"");
    ASSERT_NE(at, std::string::npos);
    json.insert(at, "\"images\": [{\"uri\": \"wide.png\"}], \"textures\": [{\"source\": 0}], "
                    "\"materials\": [{\"pbrMetallicRoughness\": {\"baseColorTexture\": {\"index\": 0}}}], ");
    const std::size_t indices = json.find("\"indices\": 4");
    ASSERT_NE(indices, std::string::npos);
    json.insert(indices, "\"material\": 0, ");
    writeText(dir_ / "tri.gltf", json);
    const Character c = load((dir_ / "tri.gltf").string());
    ASSERT_EQ(c.materials.size(), 1u);
    if (width == 8192) {
      ASSERT_EQ(c.images.size(), 1u);
      EXPECT_EQ(c.images[0].width, 8192u);
      EXPECT_EQ(c.materials[0].baseColorImage, 0u);
    } else {
      EXPECT_TRUE(c.images.empty());
      EXPECT_EQ(c.materials[0].baseColorImage, kNoIndex);
    }
  }
}

TEST(GltfImportErrors, MissingFile) {
  expectError(importGltf(badPath("does_not_exist.glb")), "does_not_exist.glb", "no such file");
}

TEST_F(TempDirTest, EmptyFile) {
  writeText(dir_ / "empty.glb", "");
  writeText(dir_ / "empty.gltf", "");
  expectError(importGltf((dir_ / "empty.glb").string()), "empty.glb", "empty file");
  expectError(importGltf((dir_ / "empty.gltf").string()), "empty.gltf", "empty file");
}

TEST_F(TempDirTest, TruncatedGlb) {
  const std::vector<std::uint8_t> bytes = readBytes(assetPath("RiggedFigure/RiggedFigure.glb"));
  ASSERT_GT(bytes.size(), 1000u);
  for (std::size_t keep : {bytes.size() / 2, std::size_t(100), std::size_t(8)}) {
    const fs::path path = dir_ / "RiggedFigure_cut.glb";
    writeBytes(path, std::span(bytes.data(), keep));
    expectError(importGltf(path.string()), "RiggedFigure_cut.glb", "truncated");
  }
}

TEST_F(TempDirTest, GlbWithWrongMagic) {
  std::vector<std::uint8_t> bytes = readBytes(assetPath("RiggedFigure/RiggedFigure.glb"));
  std::copy_n("JUNK", 4, bytes.begin());
  writeBytes(dir_ / "magic.glb", bytes);
  expectError(importGltf((dir_ / "magic.glb").string()), "magic.glb",
              "not a glTF binary (bad magic)");
}

TEST(GltfImportErrors, JointsOutOfRange) {
  expectError(importGltf(badPath("joints_out_of_range.gltf")), "joints_out_of_range.gltf",
              "mesh 0 primitive 0: JOINTS_0 index 5 out of range for skin 0 (2 joints)");
}

TEST(GltfImportErrors, SkinReferencesMissingNode) {
  expectError(importGltf(badPath("skin_missing_node.gltf")), "skin_missing_node.gltf",
              "skin 0: joint 1 references missing node 99");
}

TEST(GltfImportErrors, NodeCycle) {
  expectError(importGltf(badPath("node_cycle.gltf")), "node_cycle.gltf",
              "node hierarchy has a cycle");
}

TEST(GltfImportErrors, UriEscapingTheFolderIsRefused) {
  expectError(importGltf(badPath("uri_escape.gltf")), "uri_escape.gltf",
              "'../outside.bin': path leads outside the asset's folder");
}

TEST(GltfImportErrors, AbsoluteUriIsRefused) {
  expectError(importGltf(badPath("uri_absolute.gltf")), "uri_absolute.gltf",
              "'/etc/passwd': absolute paths are not allowed");
}

TEST_F(TempDirTest, SymlinkLeavingTheFolderIsRefused) {
  const fs::path inside = dir_ / "asset", outside = dir_ / "secret";
  fs::create_directories(inside);
  fs::create_directories(outside);
  writeExternalTriangle(outside, "tri.bin", true);  // the real .bin lives outside
  writeExternalTriangle(inside, "tri.bin", false);
  fs::create_symlink(outside / "tri.bin", inside / "tri.bin");
  expectError(importGltf((inside / "tri.gltf").string()), "tri.gltf", "outside the asset's folder");
}

TEST_F(TempDirTest, MissingExternalBuffer) {
  writeExternalTriangle(dir_, "gone.bin", false);
  const Result<Character> result = importGltf((dir_ / "tri.gltf").string());
  expectError(result, "tri.gltf", "gone.bin");
}

TEST(GltfImportErrors, IndexOutOfRange) {
  expectError(importGltf(badPath("index_out_of_range.gltf")), "index_out_of_range.gltf",
              "mesh 0 primitive 0: index 7 out of range (3 vertices)");
}

TEST(GltfImportErrors, AccessorExceedsBufferView) {
  expectError(importGltf(badPath("accessor_overflow.gltf")), "accessor_overflow.gltf",
              "accessor 0: count*stride exceeds bufferView 0");
}

TEST(GltfImportErrors, NanPosition) {
  expectError(importGltf(badPath("nan_position.gltf")), "nan_position.gltf",
              "accessor 0: contains NaN or infinity");
}

TEST(GltfImportErrors, SamplerOutputCountMismatch) {
  expectError(importGltf(badPath("bad_sampler_output.gltf")), "bad_sampler_output.gltf",
              "animation 0 channel 0: output has 4 numbers, expected 2 keys x 4");
}

// Variations of the valid fixture made in memory, one defect each.
class FixtureEdit : public ::testing::Test {
 public:
  static Result<Character> importEdited(const std::string& from, const std::string& to) {
    return importEdits({{from, to}});
  }
  static Result<Character> importEdits(
      const std::vector<std::pair<std::string, std::string>>& edits) {
    std::string json = readText(badPath("valid_triangle.gltf"));
    for (const auto& [from, to] : edits) {
      const std::size_t at = json.find(from);
      EXPECT_NE(at, std::string::npos) << from;
      if (at != std::string::npos) json.replace(at, from.size(), to);
    }
    return importGltfFromMemory(
        std::span(reinterpret_cast<const std::uint8_t*>(json.data()), json.size()),
        VANTAGE_TEST_DATA_DIR "/bad", "edited.gltf");
  }
};

// Accessor 0 (POSITION) gets a sparse override of vertex 1 from a second buffer holding
// u16 index `sparseBase64` names, padded to 4 bytes, then the value (5, 6, 7).
Result<Character> importWithSparsePosition(const std::string& sparseBase64) {
  return FixtureEdit::importEdits(
      {{"\"count\": 3,\n   \"type\": \"VEC3\"",
        "\"count\": 3, \"type\": \"VEC3\", \"sparse\": {\"count\": 1, \"indices\": "
        "{\"bufferView\": 7, \"componentType\": 5123}, \"values\": {\"bufferView\": 8}}"},
       {"\n ],\n \"accessors\": [",
        ",{\"buffer\": 1, \"byteLength\": 4}, {\"buffer\": 1, \"byteOffset\": 4, "
        "\"byteLength\": 12}\n ],\n \"accessors\": ["},
       {"\n ],\n \"bufferViews\": [",
        ",{\"byteLength\": 16, \"uri\": \"data:application/octet-stream;base64," + sparseBase64 +
            "\"}\n ],\n \"bufferViews\": ["}});
}

TEST(FixtureSparse, SparseAccessorOverridesBaseValues) {
  const Result<Character> r = importWithSparsePosition("AQAAAAAAoEAAAMBAAADgQA==");  // index 1
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r->vertices.size(), 3u);
  EXPECT_EQ(r->vertices[0].position, glm::vec3(0, 0, 0));
  EXPECT_EQ(r->vertices[1].position, glm::vec3(5, 6, 7));
  EXPECT_EQ(r->vertices[2].position, glm::vec3(0, 1, 0));
}

TEST(FixtureSparse, SparseIndexOutOfRange) {
  expectError(importWithSparsePosition("CQAAAAAAoEAAAMBAAADgQA=="), "edited.gltf",  // index 9
              "accessor 0: sparse index 9 is out of range");
}

TEST_F(FixtureEdit, ChildIndexOutOfRange) {
  expectError(importEdited("\"children\": [\n    2\n   ]", "\"children\": [42]"), "edited.gltf",
              "node 1: child 42 does not exist");
}

TEST_F(FixtureEdit, NodeWithTwoParents) {
  expectError(importEdited("\"mesh\": 0,", "\"mesh\": 0, \"children\": [2],"), "edited.gltf",
              "node 2: has two parents");
}

TEST_F(FixtureEdit, SelfParentIsACycle) {
  expectError(importEdited("\"children\": [\n    2\n   ]", "\"children\": [1]"), "edited.gltf",
              "node 1: node hierarchy has a cycle");
}

TEST_F(FixtureEdit, WrongAttributeType) {
  expectError(
      importEdited("\"count\": 3,\n   \"type\": \"VEC3\"", "\"count\": 3, \"type\": \"VEC2\""),
      "edited.gltf", "POSITION: accessor 0 has type VEC2, expected VEC3");
}

TEST_F(FixtureEdit, BadInterpolation) {
  expectError(importEdited("\"LINEAR\"", "\"SMOOTH\""), "edited.gltf",
              "interpolation 'SMOOTH' is not supported");
}

TEST_F(FixtureEdit, ChannelTargetsMissingNode) {
  expectError(importEdited("\"node\": 2,", "\"node\": 17,"), "edited.gltf",
              "animation 0 channel 0: target node 17 does not exist");
}

TEST_F(FixtureEdit, TooFewInverseBindMatrices) {
  expectError(
      importEdited("\"count\": 2,\n   \"type\": \"MAT4\"", "\"count\": 1, \"type\": \"MAT4\""),
      "edited.gltf", "skin 0: inverseBindMatrices has 1 matrices, fewer than its 2 joints");
}

TEST_F(FixtureEdit, HugeCountIsRefusedBeforeAllocating) {
  expectError(importEdited("\"count\": 3,\n   \"type\": \"VEC3\"",
                           "\"count\": 4000000000, \"type\": \"VEC3\""),
              "edited.gltf", "accessor 0: count 4000000000 exceeds the limit");
}

TEST_F(FixtureEdit, OverflowingNumberIsRefused) {
  // JSON has no NaN literal and the parser refuses 1e999, so non-finite values reach the
  // importer only through binary data (nan_position.gltf).
  expectError(importEdited("\"translation\": [\n    0,\n    1,", "\"translation\": [0, 1e999,"),
              "edited.gltf", "number overflow");
}

TEST_F(FixtureEdit, NumberBeyondAFloatIsRefused) {
  // 1e39 is a finite double but an infinite float: judged as the float it is stored as.
  expectError(importEdited("\"translation\": [\n    0,\n    1,", "\"translation\": [0, 1e39,"),
              "edited.gltf", "node 2: transform contains NaN, infinity or a number beyond a float's range");
}

TEST_F(FixtureEdit, DeepNestingIsRefusedBeforeTinygltf) {
  // tinygltf converts extras recursively: 20,000 levels would overflow its stack.
  const std::string deep = std::string(20000, '[') + std::string(20000, ']');
  expectError(importEdited("\"generator\":", "\"extras\": " + deep + ", \"generator\":"), "edited.gltf",
              "asset.extras[0][0]");
  expectError(importEdited("\"generator\":", "\"extras\": " + deep + ", \"generator\":"), "edited.gltf",
              "nested deeper than 64 levels");
}

TEST_F(FixtureEdit, DuplicateKeyIsRefused) {
  expectError(importEdited("\"version\": \"2.0\",", "\"version\": \"2.0\", \"version\": \"1.0\","),
              "edited.gltf", "asset: duplicate key 'version'");
}

TEST_F(FixtureEdit, LongBadUriMakesAShortMessage) {
  // A data: URI that does not decode is quoted by tinygltf: the message stays one short line.
  const std::string junk(4 << 20, '!');
  const Result<Character> r =
      importEdited("\"uri\": \"data:application/octet-stream;base64,", "\"uri\": \"data:application/octet-stream;base64," + junk);
  ASSERT_FALSE(r.ok());
  EXPECT_LT(r.error().message.size(), 1000u) << r.error().message.size();
  EXPECT_EQ(r.error().message.find('\n'), std::string::npos);
}

TEST_F(FixtureEdit, MalformedJson) {
  const Result<Character> r = importEdited("\"scene\": 0,", "\"scene\": 0,,,");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message.rfind("edited.gltf: ", 0), 0u) << r.error().message;
  EXPECT_EQ(r.error().message.find('\n'), std::string::npos);
}

TEST(GltfImportErrors, DeepHierarchyHasNoRecursionLimit) {
  // A 100,000-node chain: the importer must not recurse per level.
  std::string json = R"({"asset":{"version":"2.0"},"nodes":[)";
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    json += i + 1 < n ? "{\"children\":[" + std::to_string(i + 1) + "]}," : "{}";
  }
  json += "]}";
  Result<Character> r = importGltfFromMemory(
      std::span(reinterpret_cast<const std::uint8_t*>(json.data()), json.size()), "", "chain.gltf");
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r->nodes.size(), std::size_t(n));
  for (std::size_t i = 1; i < r->nodes.size(); ++i) ASSERT_EQ(r->nodes[i].parent, i - 1);
}

// Cheap deterministic fuzzing: corrupted and cut copies of a real .glb never crash or hang, and
// every failure is a one-line message naming the file.
TEST(GltfImportErrors, CorruptedGlbNeverCrashes) {
  const std::vector<std::uint8_t> original = readBytes(assetPath("RiggedFigure/RiggedFigure.glb"));
  std::uint32_t rng = 12345;
  auto next = [&rng] { return rng = rng * 1664525u + 1013904223u; };
  for (int round = 0; round < 300; ++round) {
    std::vector<std::uint8_t> bytes = original;
    const int edits = 1 + int(next() % 8);
    for (int e = 0; e < edits; ++e) bytes[next() % bytes.size()] = std::uint8_t(next() >> 24);
    if (round % 5 == 0) bytes.resize(next() % bytes.size());
    Result<Character> r = importGltfFromMemory(bytes, "", "fuzz.glb", {.loadImages = false});
    if (r.ok()) {
      expectWellFormed(*r);
    } else {
      EXPECT_EQ(r.error().message.rfind("fuzz.glb: ", 0), 0u) << r.error().message;
      EXPECT_EQ(r.error().message.find('\n'), std::string::npos) << r.error().message;
    }
  }
}

}  // namespace
}  // namespace vantage

namespace vantage {
namespace {

// Prefixes of each shipped GLB, each in a freshly allocated buffer of exactly its size so that
// AddressSanitizer sees any read past it: every prefix through the first 4 KiB and around each
// chunk boundary (64 bytes either side), and 200 spread over the rest. Each is tried as it is
// (its header then claims more bytes than there are) and with the header's length made the
// prefix's, so the parser itself meets a truncated JSON or binary chunk. Every one is refused
// with one line naming the file; none is read beyond its end.
TEST(ShippedGlbPrefixes, EachIsRefusedWithoutReadingPastItsEnd) {
  std::vector<std::string> files;
  for (const auto& dir : fs::directory_iterator(VANTAGE_ASSETS_DIR))
    if (dir.is_directory())
      for (const auto& f : fs::directory_iterator(dir.path()))
        if (f.path().extension() == ".glb") files.push_back(f.path().string());
  files.push_back(std::string(VANTAGE_DEMOS_DIR) + "/viewspaces/humanoid.glb");
  ASSERT_GE(files.size(), 6u);
  for (const std::string& file : files) {
    const std::vector<std::uint8_t> whole = readBytes(file);
    ASSERT_GT(whole.size(), 28u) << file;
    std::uint32_t jsonLength = 0;
    std::memcpy(&jsonLength, whole.data() + 12, 4);
    std::set<std::size_t> lengths;
    for (std::size_t n = 0; n < std::min<std::size_t>(4096, whole.size()); ++n) lengths.insert(n);
    for (std::size_t boundary : {std::size_t(20) + jsonLength, std::size_t(28) + jsonLength, whole.size()})
      for (std::size_t n = boundary > 64 ? boundary - 64 : 0; n <= boundary + 64 && n < whole.size(); ++n)
        lengths.insert(n);
    for (std::size_t k = 0; k < 200; ++k) lengths.insert(whole.size() * k / 200);
    for (const std::size_t n : lengths) {
      for (const bool patched : {false, true}) {
        if (patched && n < 12) continue;
        auto* exact = new std::uint8_t[n ? n : 1];  // exactly n bytes: ASan's redzone follows
        std::memcpy(exact, whole.data(), n);
        if (patched) {
          const auto length = std::uint32_t(n);
          std::memcpy(exact + 8, &length, 4);
        }
        const Result<Character> r = importGltfFromMemory(std::span<const std::uint8_t>(exact, n),
                                                         fs::path(file).parent_path().string(), file);
        delete[] exact;
        ASSERT_FALSE(r.ok()) << file << ": prefix of " << n << " bytes was accepted";
        ASSERT_EQ(r.error().message.find('\n'), std::string::npos) << r.error().message;
        ASSERT_NE(r.error().message.find(file), std::string::npos) << r.error().message;
      }
    }
  }
}

}  // namespace
}  // namespace vantage
