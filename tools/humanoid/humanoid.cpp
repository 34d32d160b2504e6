#include "humanoid.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "body.h"
#include "core/file.h"
#include "gltf_out.h"

namespace vantage::humanoid {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

Status checkRange(const char* field, float v, float lo, float hi, const char* unit) {
  if (!std::isfinite(v))
    return Error{std::string("humanoid: ") + field + ": " + num(v) + " is not a finite number"};
  if (v < lo || v > hi)
    return Error{std::string("humanoid: ") + field + ": " + num(v) + " is outside [" + num(lo) +
                 ", " + num(hi) + "]" + unit};
  return Ok{};
}

Status checkColour(const char* field, glm::vec3 c) {
  for (int i = 0; i < 3; ++i) {
    const std::string name = std::string(field) + "[" + std::to_string(i) + "]";
    if (auto st = checkRange(name.c_str(), c[i], 0.0f, 1.0f, " (linear RGB)"); !st) return st;
  }
  return Ok{};
}

}  // namespace

Status validate(const HumanoidParams& p) {
  if (auto st = checkRange("height", p.height, 0.5f, 3.0f, " metres"); !st) return st;
  // The factor range keeps every part inside its neighbours' overlaps (cuffs, collar, waist).
  const std::pair<const char*, float> factors[] = {
      {"headSize", p.headSize},          {"shoulderWidth", p.shoulderWidth},
      {"hipWidth", p.hipWidth},          {"armLength", p.armLength},
      {"legLength", p.legLength},        {"torsoLength", p.torsoLength},
      {"limbThickness", p.limbThickness}};
  for (auto [name, v] : factors)
    if (auto st = checkRange(name, v, 0.5f, 2.0f, " (factor of the default figure)"); !st)
      return st;
  const std::pair<const char*, glm::vec3> colours[] = {
      {"skin", p.skin}, {"shirt", p.shirt}, {"trousers", p.trousers}, {"shoes", p.shoes}};
  for (auto [name, c] : colours)
    if (auto st = checkColour(name, c); !st) return st;
  return Ok{};
}

Result<tinygltf::Model> build(const HumanoidParams& params, HumanoidStats* stats) {
  if (auto st = validate(params); !st) return st.error();
  const Skeleton skeleton = buildSkeleton(params);
  const std::array<Body, kLodCount> lods = buildLods(buildBody(params, skeleton), skeleton);
  if (stats) {
    for (int lod = 0; lod < kLodCount; ++lod) {
      stats->triangles[std::size_t(lod)] = stats->vertices[std::size_t(lod)] = 0;
      for (const Region& r : lods[std::size_t(lod)]) {
        stats->triangles[std::size_t(lod)] += std::uint32_t(r.indices.size() / 3);
        stats->vertices[std::size_t(lod)] += std::uint32_t(r.vertices.size());
      }
    }
  }
  return assemble(params, skeleton, lods);
}

Result<std::vector<std::uint8_t>> encode(const tinygltf::Model& model, Container container) {
  std::ostringstream out(std::ios::binary);
  tinygltf::TinyGLTF gltf;
  const bool binary = container == Container::kGlb;
  if (!gltf.WriteGltfSceneToStream(&model, out, !binary, binary))
    return Error{"humanoid: the glTF writer failed"};
  const std::string bytes = std::move(out).str();
  return std::vector<std::uint8_t>(bytes.begin(), bytes.end());
}

Status write(const tinygltf::Model& model, const std::string& path) {
  std::string ext = path.size() >= 5 ? path.substr(path.size() - 5) : path;
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char ch) { return char(std::tolower(ch)); });
  Container container = Container::kGltf;
  if (ext.size() >= 4 && ext.substr(ext.size() - 4) == ".glb")
    container = Container::kGlb;
  else if (ext != ".gltf")
    return Error{path + ": unknown extension (expected .glb or .gltf)"};
  auto bytes = encode(model, container);
  if (!bytes) return Error{path + ": " + bytes.error().message};
  VANTAGE_RETURN_IF_ERROR(makeParentFolder(path));  // as every output of the tools
  return writeFileAtomically(path, *bytes);
}

}  // namespace vantage::humanoid
