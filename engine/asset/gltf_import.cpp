// glTF 2.0 -> Character. tinygltf only parses JSON and fetches buffers; everything it hands
// back (indices, offsets, strides, counts) is treated as hostile and checked here before use.
// Order of work: nodes (order, cycles) -> skins -> images -> materials -> meshes -> clips.
#include "asset/gltf_import.h"

#include <stb_image.h>
#include <tiny_gltf.h>

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstring>
#include <exception>
#include <filesystem>
#include <limits>
#include <utility>

#include <glm/gtc/type_ptr.hpp>

#include "core/file.h"
#include "core/json_check.h"
#include "core/log.h"
#include "core/text.h"

namespace vantage {
namespace {

// glTF is little-endian; accessors are decoded with memcpy into native integers.
static_assert(std::endian::native == std::endian::little, "big-endian hosts are not supported");

// Limits on what one file may make us allocate. Each is far above any real character and far
// below what would exhaust memory; they are checked before the allocation they bound.
constexpr std::size_t kMaxAccessorCount = std::size_t{1} << 26;  // elements per accessor
constexpr std::size_t kMaxVertices = std::size_t{1} << 26;       // over the whole character
constexpr std::size_t kMaxLods = 4;                              // detail levels incl. the base
constexpr std::size_t kMaxIndices = std::size_t{1} << 27;
constexpr std::size_t kMaxMorphDeltas = std::size_t{1} << 26;
constexpr std::size_t kMaxAnimationFloats = std::size_t{1} << 27;  // over all clips
constexpr std::size_t kMaxNodes = std::size_t{1} << 20;
constexpr std::size_t kMaxPalette = 0xFFFF;  // Vertex::joints are 16-bit

template <class T>
std::string str(T v) {
  return std::to_string(v);
}

// tinygltf's messages may span lines; an Error is one line, of bounded length.
constexpr std::size_t kMaxMessageBytes = 300;
std::string oneLine(const std::string& text) {
  std::string out;
  for (char ch : text) {
    if (ch == '\n' || ch == '\r') {
      if (!out.empty() && out.back() != ' ') out += "; ";
    } else {
      out += ch;
    }
  }
  while (!out.empty() && (out.back() == ' ' || out.back() == ';')) out.pop_back();
  return printable(out, kMaxMessageBytes);  // they may quote a whole data: URI
}

// glTF numbers arrive as doubles and are stored as floats: each must be finite as a float (1e39
// is a finite double and an infinite float).
bool finite(std::span<const double> values) {
  return std::all_of(values.begin(), values.end(),
                     [](double v) { return std::isfinite(static_cast<float>(v)); });
}

// ---------------------------------------------------------------------------------------------
// File system callbacks: tinygltf may only read files inside the asset's folder.

struct FsContext {
  std::string baseDir;    // exactly the base_dir string given to tinygltf
  std::string violation;  // first refused URI, reported instead of tinygltf's "file not found"
};

// tinygltf joins base_dir and the (percent-decoded) URI itself before calling us. Recover the
// URI so resolveConfined can judge it ("/etc/passwd" arrives as "dir//etc/passwd", which would
// otherwise normalise to a harmless-looking path inside the folder). Paths that were not built
// from base_dir (tinygltf's fallback search in ".") are refused.
bool uriFromJoined(const FsContext& ctx, const std::string& joined, std::string* uri) {
  if (ctx.baseDir.empty()) {
    *uri = joined;
    return true;
  }
  const std::string prefix = ctx.baseDir.back() == '/' ? ctx.baseDir : ctx.baseDir + "/";
  if (joined.size() <= prefix.size() || joined.compare(0, prefix.size(), prefix) != 0) return false;
  *uri = joined.substr(prefix.size());
  return true;
}

// The confined path for `joined`, or "" (recording why when the URI itself escapes).
std::string confinedPath(const std::string& joined, void* user) {
  auto* ctx = static_cast<FsContext*>(user);
  std::string uri;
  if (!uriFromJoined(*ctx, joined, &uri)) return {};
  Result<std::string> resolved = resolveConfined(ctx->baseDir, uri);
  if (!resolved.ok()) {
    if (ctx->violation.empty()) ctx->violation = "external file " + resolved.error().message;
    return {};
  }
  return resolved.value();
}

// Anything that exists "exists": fsReadWholeFile then says what it is (a FIFO is no "file not
// found").
bool fsFileExists(const std::string& path, void* user) {
  const std::string resolved = confinedPath(path, user);
  std::error_code ec;
  return !resolved.empty() && std::filesystem::exists(resolved, ec);
}

// Never the default: tinygltf's ExpandFilePath runs wordexp() on asset-controlled strings.
std::string fsExpandFilePath(const std::string& path, void*) {
  return path;
}

bool fsReadWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                     void* user) {
  const std::string resolved = confinedPath(path, user);
  if (resolved.empty()) {
    if (err) *err = "refused";
    return false;
  }
  Result<std::vector<std::uint8_t>> bytes = readFile(resolved);
  if (!bytes.ok()) {
    if (err) *err = bytes.error().message;
    return false;
  }
  *out = std::move(bytes).value();
  return true;
}

bool fsWriteWholeFile(std::string* err, const std::string&, const std::vector<unsigned char>&,
                      void*) {
  if (err) *err = "the importer never writes files";
  return false;
}

// Images: tinygltf reads a URI image (data URI or confined file) and hands its encoded bytes to
// this callback, which keeps them as they are (`as_is`); an image in a bufferView is left alone,
// because tinygltf hands us a pointer into the buffer without checking the view's range. Both are
// decoded in Importer::buildImages, after the view is validated and the declared size checked.
struct ImageContext {
  bool keep = true;
};

bool loadImageCallback(tinygltf::Image* image, const int /*index*/, std::string* /*err*/,
                       std::string* /*warn*/, int /*reqWidth*/, int /*reqHeight*/,
                       const unsigned char* bytes, int size, void* user) {
  const auto* ctx = static_cast<const ImageContext*>(user);
  if (!ctx->keep || image->bufferView >= 0) return true;
  image->image.assign(bytes, bytes + size);
  image->as_is = true;
  return true;
}

// A texture's side at most this: a small file must not make the importer decode gigabytes (a
// 16384 x 16384 PNG of one colour is 0.8 MB, 1 GB decoded).
constexpr int kMaxTextureSide = 8192;

// Decodes an encoded image (PNG, JPEG, ...) into `image` if its texels fit in `budgetBytes`;
// false with the reason otherwise.
bool decodeImage(tinygltf::Image& image, int index, std::span<const std::uint8_t> encoded,
                 std::uint64_t budgetBytes, std::string* why) {
  if (encoded.size() > std::size_t(std::numeric_limits<int>::max())) return *why = "encoded image too large", false;
  const int size = int(encoded.size());
  int w = 0, h = 0, comp = 0;
  if (!stbi_info_from_memory(encoded.data(), size, &w, &h, &comp))
    return *why = "cannot decode (not an image format stb_image reads)", false;
  if (w > kMaxTextureSide || h > kMaxTextureSide)
    return *why = std::to_string(w) + " x " + std::to_string(h) + " texels, more than " +
                  std::to_string(kMaxTextureSide) + " a side",
           false;
  if (std::uint64_t(w) * std::uint64_t(h) * 4 > budgetBytes)
    return *why = "its texels would pass the bytes a character's textures may hold (" +
                  std::to_string(budgetBytes) + " left)",
           false;
  std::string err, warn;
  image.as_is = false;
  image.image.clear();
  if (!tinygltf::LoadImageData(&image, index, &err, &warn, 0, 0, encoded.data(), size, nullptr)) {
    image.image.clear();
    return *why = "cannot decode (" + oneLine(err) + ")", false;
  }
  return true;
}

// ---------------------------------------------------------------------------------------------
// Accessors.

enum ComponentBit : std::uint32_t {
  kI8 = 1u << 0,
  kU8 = 1u << 1,
  kI16 = 1u << 2,
  kU16 = 1u << 3,
  kU32 = 1u << 4,
  kF32 = 1u << 5,
};

std::uint32_t componentBit(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
      return kI8;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return kU8;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
      return kI16;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return kU16;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
      return kU32;
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return kF32;
    default:
      return 0;  // INT and DOUBLE are not glTF 2.0 accessor types
  }
}

std::size_t componentBytes(std::uint32_t bit) {
  if (bit & (kI8 | kU8)) return 1;
  if (bit & (kI16 | kU16)) return 2;
  return 4;
}

int typeComponents(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return 1;
    case TINYGLTF_TYPE_VEC2:
      return 2;
    case TINYGLTF_TYPE_VEC3:
      return 3;
    case TINYGLTF_TYPE_VEC4:
      return 4;
    case TINYGLTF_TYPE_MAT2:
      return 4;
    case TINYGLTF_TYPE_MAT3:
      return 9;
    case TINYGLTF_TYPE_MAT4:
      return 16;
    default:
      return 0;
  }
}

const char* typeName(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return "SCALAR";
    case TINYGLTF_TYPE_VEC2:
      return "VEC2";
    case TINYGLTF_TYPE_VEC3:
      return "VEC3";
    case TINYGLTF_TYPE_VEC4:
      return "VEC4";
    case TINYGLTF_TYPE_MAT2:
      return "MAT2";
    case TINYGLTF_TYPE_MAT3:
      return "MAT3";
    case TINYGLTF_TYPE_MAT4:
      return "MAT4";
    default:
      return "unknown";
  }
}

// What a use of an accessor accepts.
struct AccessorSpec {
  int type = TINYGLTF_TYPE_SCALAR;
  std::uint32_t components = kF32;  // allowed component types (ComponentBit)
  bool integer = false;             // read as integers (indices, joints): must not be normalized;
                                    // otherwise integer components must be normalized (glTF 3.11)
};

// A validated accessor: every element (and sparse entry) lies inside its buffer.
struct AccessorView {
  std::size_t count = 0;
  int components = 0;
  std::uint32_t component = 0;  // ComponentBit
  std::size_t elementBytes = 0;
  const std::uint8_t* data = nullptr;  // element 0, or nullptr when the base is all zeros
  std::size_t stride = 0;
  std::size_t sparseCount = 0;
  const std::uint8_t* sparseIndices = nullptr;
  std::uint32_t sparseIndexComponent = 0;
  const std::uint8_t* sparseValues = nullptr;
};

std::uint32_t toUint(const std::uint8_t* p, std::uint32_t bit) {
  if (bit & (kI8 | kU8)) return p[0];
  if (bit & (kI16 | kU16)) {
    std::uint16_t v;
    std::memcpy(&v, p, 2);
    return v;
  }
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}

// Normalised integers per glTF 2.0 section 3.11 (signed: max(c / MAX, -1)).
float toFloat(const std::uint8_t* p, std::uint32_t bit) {
  switch (bit) {
    case kF32: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
    case kU8:
      return static_cast<float>(p[0]) / 255.0f;
    case kI8:
      return std::max(static_cast<float>(static_cast<std::int8_t>(p[0])) / 127.0f, -1.0f);
    case kU16:
      return static_cast<float>(toUint(p, kU16)) / 65535.0f;
    case kI16: {
      const auto v = static_cast<std::int16_t>(toUint(p, kU16));
      return std::max(static_cast<float>(v) / 32767.0f, -1.0f);
    }
    default:
      return static_cast<float>(toUint(p, bit));
  }
}

// ---------------------------------------------------------------------------------------------
// Small math helpers.

// TRS of an affine matrix. Shear cannot be represented and is dropped (as every engine does).
Transform decompose(const glm::mat4& m) {
  Transform t;
  t.translation = glm::vec3(m[3]);
  glm::vec3 cols[3] = {glm::vec3(m[0]), glm::vec3(m[1]), glm::vec3(m[2])};
  t.scale = glm::vec3(glm::length(cols[0]), glm::length(cols[1]), glm::length(cols[2]));
  if (glm::determinant(glm::mat3(m)) < 0.0f) t.scale.x = -t.scale.x;
  if (t.scale.x == 0.0f || t.scale.y == 0.0f || t.scale.z == 0.0f) return t;  // rotation unknown
  const glm::mat3 r(cols[0] / t.scale.x, cols[1] / t.scale.y, cols[2] / t.scale.z);
  t.rotation = glm::normalize(glm::quat_cast(r));
  return t;
}

// Area-weighted smooth normals, for primitives that have none.
void computeNormals(std::span<Vertex> verts, std::span<const std::uint32_t> tris) {
  std::vector<glm::vec3> sum(verts.size(), glm::vec3(0.0f));
  for (std::size_t i = 0; i + 2 < tris.size(); i += 3) {
    const glm::vec3 a = verts[tris[i]].position, b = verts[tris[i + 1]].position,
                    c = verts[tris[i + 2]].position;
    const glm::vec3 n = glm::cross(b - a, c - a);  // length = 2 * area
    sum[tris[i]] += n;
    sum[tris[i + 1]] += n;
    sum[tris[i + 2]] += n;
  }
  for (std::size_t v = 0; v < verts.size(); ++v) {
    const float len = glm::length(sum[v]);
    verts[v].normal = len > 0.0f ? sum[v] / len : glm::vec3(0.0f, 1.0f, 0.0f);
  }
}

// Converts 8- or 16-bit, 1..4 channel pixels from tinygltf to RGBA8.
bool toRgba8(const tinygltf::Image& src, Image* out) {
  if (src.width <= 0 || src.height <= 0 || src.component < 1 || src.component > 4) return false;
  if (src.bits != 8 && src.bits != 16) return false;
  const std::size_t pixels = std::size_t(src.width) * std::size_t(src.height);
  const std::size_t bytesPer = std::size_t(src.bits / 8);
  const std::size_t comp = std::size_t(src.component);
  if (src.image.size() != pixels * comp * bytesPer) return false;
  out->width = static_cast<std::uint32_t>(src.width);
  out->height = static_cast<std::uint32_t>(src.height);
  out->rgba8.assign(pixels * 4, 255);
  for (std::size_t p = 0; p < pixels; ++p) {
    std::uint8_t px[4] = {0, 0, 0, 255};
    for (std::size_t c = 0; c < comp; ++c) {
      const std::uint8_t* s = &src.image[(p * comp + c) * bytesPer];
      px[c] = bytesPer == 1 ? s[0]
                            : static_cast<std::uint8_t>(
                                  (std::uint32_t(toUint(s, kU16)) * 255u + 32767u) / 65535u);
    }
    if (comp <= 2) {  // grey (+ alpha)
      px[3] = comp == 2 ? px[1] : 255;
      px[1] = px[2] = px[0];
    }
    std::memcpy(&out->rgba8[p * 4], px, 4);
  }
  return true;
}

// ---------------------------------------------------------------------------------------------
// The importer proper: one instance per load, state is the model being converted.

struct MeshInstance {
  std::uint32_t node = 0;  // Character node holding the mesh
  int sourceNode = 0;
  int mesh = 0;
  int skin = -1;
  std::uint32_t slot = kNoIndex;
  std::uint32_t targetCount = 0;
  std::uint32_t lod = 0;  // 0: the node itself; k: its k-th MSFT_lod alternative
};

class Importer {
 public:
  Importer(tinygltf::Model& model, std::string name, const GltfImportOptions& options)
      : m_(model), name_(std::move(name)), options_(options) {}

  Result<Character> run();

 private:
  Error fail(const std::string& where, const std::string& problem) const {
    return Error{name_ + ": " + where + ": " + problem};
  }

  // Accessors and buffer views.
  Result<std::span<const std::uint8_t>> bufferView(int index, const std::string& where) const;
  Result<AccessorView> viewAccessor(int index, const std::string& where,
                                    const AccessorSpec& spec) const;
  Status viewSparse(const tinygltf::Accessor& a, const std::string& self, AccessorView& v) const;
  template <class T, class Convert>
  Result<std::vector<T>> decode(const AccessorView& v, const std::string& self,
                                Convert convert) const;
  Result<std::vector<float>> readFloats(int index, const std::string& where,
                                        const AccessorSpec& spec) const;
  Result<std::vector<std::uint32_t>> readUints(int index, const std::string& where,
                                               const AccessorSpec& spec) const;

  // Stages.
  Status buildNodes();
  Status orderNodes(const std::vector<int>& parent);
  Result<Transform> nodeTransform(int index) const;
  Status markScene();
  Status validateSkins();
  Status buildImages();
  Status buildMaterials();
  Status buildMeshes();
  Status makeMorphSlot(MeshInstance& inst);
  Status emitLods(const MeshInstance& base, const tinygltf::Node& node);
  Status emitPrimitive(const MeshInstance& inst, int primIndex);
  Status readSurface(const tinygltf::Primitive& prim, const std::string& where,
                     std::vector<Vertex>& verts, bool* hasNormals) const;
  Status readSkinning(const tinygltf::Primitive& prim, const std::string& where,
                      const MeshInstance& inst, std::vector<Vertex>& verts);
  Result<std::vector<std::uint32_t>> readTriangles(const tinygltf::Primitive& prim,
                                                   const std::string& where,
                                                   std::size_t vertexCount) const;
  Status readMorphTargets(const tinygltf::Primitive& prim, const std::string& where,
                          const MeshInstance& inst, std::size_t vertexCount);
  Result<std::uint32_t> primitiveMaterial(int material, const std::string& where);
  Result<std::uint32_t> paletteEntry(std::uint32_t node, const glm::mat4& inverseBind);
  Status buildClips();
  bool channelTarget(const tinygltf::AnimationChannel& src, const std::string& where, Channel& out,
                     AccessorSpec& spec) const;
  Status buildChannel(const tinygltf::Animation& anim, std::size_t channelIndex,
                      const std::string& where, Clip& clip);

  tinygltf::Model& m_;
  std::string name_;
  GltfImportOptions options_;
  Character c_;
  std::vector<std::uint32_t> nodeMap_;  // glTF node -> Character node
  std::vector<bool> inScene_;           // by glTF node: reachable from the scene we show
  std::vector<std::vector<glm::mat4>> skinInverseBind_;    // by glTF skin, validated
  std::vector<std::vector<std::uint32_t>> skinPalette_;    // glTF skin -> entries (lazy)
  std::vector<std::vector<std::uint32_t>> entriesOfNode_;  // Character node -> entries
  std::vector<std::uint32_t> slotOfNode_;                  // Character node -> morph slot
  std::vector<std::uint32_t> imageMap_;                    // glTF image -> Character image
  std::uint32_t defaultMaterial_ = kNoIndex;
  std::size_t animationFloats_ = 0;
};

Result<std::span<const std::uint8_t>> Importer::bufferView(int index,
                                                           const std::string& where) const {
  if (index < 0 || std::size_t(index) >= m_.bufferViews.size())
    return fail(where, "bufferView " + str(index) + " does not exist");
  const tinygltf::BufferView& view = m_.bufferViews[std::size_t(index)];
  const std::string self = "bufferView " + str(index);
  if (view.buffer < 0 || std::size_t(view.buffer) >= m_.buffers.size())
    return fail(self, "buffer " + str(view.buffer) + " does not exist");
  const std::vector<unsigned char>& data = m_.buffers[std::size_t(view.buffer)].data;
  if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset)
    return fail(self, "offset " + str(view.byteOffset) + " + length " + str(view.byteLength) +
                          " exceeds buffer " + str(view.buffer) + " (" + str(data.size()) +
                          " bytes)");
  return std::span<const std::uint8_t>(data.data() + view.byteOffset, view.byteLength);
}

Result<AccessorView> Importer::viewAccessor(int index, const std::string& where,
                                            const AccessorSpec& spec) const {
  if (index < 0 || std::size_t(index) >= m_.accessors.size())
    return fail(where, "accessor " + str(index) + " does not exist");
  const tinygltf::Accessor& a = m_.accessors[std::size_t(index)];
  const std::string self = "accessor " + str(index);
  if (a.type != spec.type)
    return fail(where,
                self + " has type " + typeName(a.type) + ", expected " + typeName(spec.type));
  AccessorView v;
  v.component = componentBit(a.componentType);
  if (!(v.component & spec.components))
    return fail(where, self + " has unsupported component type " + str(a.componentType));
  if (v.component != kF32 && a.normalized == spec.integer)
    return fail(where, self + (spec.integer ? " must not be normalized" : " must be normalized"));
  if (a.count == 0) return fail(self, "count is 0");
  if (a.count > kMaxAccessorCount)
    return fail(self, "count " + str(a.count) + " exceeds the limit of " + str(kMaxAccessorCount));
  v.count = a.count;
  v.components = typeComponents(a.type);
  v.elementBytes = componentBytes(v.component) * std::size_t(v.components);
  if (a.bufferView >= 0) {
    Result<std::span<const std::uint8_t>> bytes = bufferView(a.bufferView, self);
    if (!bytes.ok()) return bytes.error();
    const std::size_t declared = m_.bufferViews[std::size_t(a.bufferView)].byteStride;
    v.stride = declared ? declared : v.elementBytes;
    if (v.stride < v.elementBytes || v.stride > 252 || v.stride % componentBytes(v.component))
      return fail(self, "byteStride " + str(v.stride) + " of bufferView " + str(a.bufferView) +
                            " is invalid for " + str(v.elementBytes) + "-byte elements");
    const std::uint64_t need =
        std::uint64_t(a.byteOffset) + std::uint64_t(v.stride) * (v.count - 1) + v.elementBytes;
    if (a.byteOffset > bytes->size() || need > bytes->size())
      return fail(self, "count*stride exceeds bufferView " + str(a.bufferView) + " (needs " +
                            std::to_string(need) + " bytes, has " + str(bytes->size()) + ")");
    v.data = bytes->data() + a.byteOffset;
  }
  if (a.sparse.isSparse) VANTAGE_RETURN_IF_ERROR(viewSparse(a, self, v));
  return v;
}

Status Importer::viewSparse(const tinygltf::Accessor& a, const std::string& self,
                            AccessorView& v) const {
  if (a.sparse.count < 1 || std::size_t(a.sparse.count) > v.count)
    return fail(self,
                "sparse count " + str(a.sparse.count) + " is out of range 1.." + str(v.count));
  v.sparseCount = std::size_t(a.sparse.count);
  v.sparseIndexComponent = componentBit(a.sparse.indices.componentType);
  if (!(v.sparseIndexComponent & (kU8 | kU16 | kU32)))
    return fail(self, "sparse indices have component type " + str(a.sparse.indices.componentType));
  struct Part {
    int view, offset;
    std::size_t bytes;
    const char* what;
    const std::uint8_t** out;
  };
  const Part parts[2] = {
      {a.sparse.indices.bufferView, a.sparse.indices.byteOffset,
       componentBytes(v.sparseIndexComponent), "sparse indices", &v.sparseIndices},
      {a.sparse.values.bufferView, a.sparse.values.byteOffset, v.elementBytes, "sparse values",
       &v.sparseValues}};
  for (const Part& part : parts) {
    Result<std::span<const std::uint8_t>> bytes = bufferView(part.view, self + " " + part.what);
    if (!bytes.ok()) return bytes.error();
    const std::uint64_t need =
        std::uint64_t(part.offset) + std::uint64_t(part.bytes) * v.sparseCount;
    if (part.offset < 0 || need > bytes->size())
      return fail(self, std::string(part.what) + " exceed bufferView " + str(part.view));
    *part.out = bytes->data() + part.offset;
  }
  return Ok{};
}

template <class T, class Convert>
Result<std::vector<T>> Importer::decode(const AccessorView& v, const std::string& self,
                                        Convert convert) const {
  const std::size_t comps = std::size_t(v.components);
  const std::size_t compBytes = componentBytes(v.component);
  std::vector<T> out(v.count * comps, T{});
  if (v.data) {
    for (std::size_t i = 0; i < v.count; ++i)
      for (std::size_t c = 0; c < comps; ++c)
        out[i * comps + c] = convert(v.data + i * v.stride + c * compBytes, v.component);
  }
  const std::size_t indexBytes = componentBytes(v.sparseIndexComponent);
  for (std::size_t s = 0; s < v.sparseCount; ++s) {
    const std::uint32_t target = toUint(v.sparseIndices + s * indexBytes, v.sparseIndexComponent);
    const bool increasing =
        s == 0 || target > toUint(v.sparseIndices + (s - 1) * indexBytes, v.sparseIndexComponent);
    if (target >= v.count || !increasing)
      return fail(self,
                  "sparse index " + std::to_string(target) + " is out of range or not increasing");
    for (std::size_t c = 0; c < comps; ++c)
      out[target * comps + c] = convert(v.sparseValues + (s * comps + c) * compBytes, v.component);
  }
  return out;
}

Result<std::vector<float>> Importer::readFloats(int index, const std::string& where,
                                                const AccessorSpec& spec) const {
  Result<AccessorView> view = viewAccessor(index, where, spec);
  if (!view.ok()) return view.error();
  const std::string self = "accessor " + str(index);
  Result<std::vector<float>> values = decode<float>(*view, self, toFloat);
  if (!values.ok()) return values;
  if (!std::all_of(values->begin(), values->end(), [](float f) { return std::isfinite(f); }))
    return fail(self, "contains NaN or infinity");
  return values;
}

Result<std::vector<std::uint32_t>> Importer::readUints(int index, const std::string& where,
                                                       const AccessorSpec& spec) const {
  Result<AccessorView> view = viewAccessor(index, where, spec);
  if (!view.ok()) return view.error();
  return decode<std::uint32_t>(*view, "accessor " + str(index), toUint);
}

// ---------------------------------------------------------------------------------------------
// Nodes.

Status Importer::buildNodes() {
  const std::size_t n = m_.nodes.size();
  if (n > kMaxNodes) return Error{name_ + ": " + str(n) + " nodes exceed the limit"};
  // One parent per node, found from the children lists. A cycle where every node has one
  // parent has no root, so orderNodes() never reaches it: that is how cycles are detected,
  // with no recursion that a hostile file could make infinite.
  std::vector<int> parent(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    const tinygltf::Node& node = m_.nodes[i];
    const std::string where = "node " + str(i);
    for (int child : node.children) {
      if (child < 0 || std::size_t(child) >= n)
        return fail(where, "child " + str(child) + " does not exist");
      if (std::size_t(child) == i) return fail(where, "node hierarchy has a cycle");
      if (parent[std::size_t(child)] >= 0)
        return fail(
            "node " + str(child),
            "has two parents (nodes " + str(parent[std::size_t(child)]) + " and " + str(i) + ")");
      parent[std::size_t(child)] = int(i);
    }
    if (node.mesh >= 0 && std::size_t(node.mesh) >= m_.meshes.size())
      return fail(where, "mesh " + str(node.mesh) + " does not exist");
    if (node.skin >= 0 && std::size_t(node.skin) >= m_.skins.size())
      return fail(where, "skin " + str(node.skin) + " does not exist");
  }
  VANTAGE_RETURN_IF_ERROR(orderNodes(parent));
  for (std::uint32_t i = 0; i < c_.nodes.size(); ++i) {
    Result<Transform> rest = nodeTransform(int(c_.nodes[i].sourceIndex));
    if (!rest.ok()) return rest.error();
    c_.nodes[i].rest = *rest;
  }
  return markScene();
}

// Depth-first pre-order from the roots (file order), so parents precede children.
Status Importer::orderNodes(const std::vector<int>& parent) {
  const std::size_t n = m_.nodes.size();
  nodeMap_.assign(n, kNoIndex);
  c_.nodes.reserve(n);
  std::vector<int> stack;
  for (std::size_t root = 0; root < n; ++root) {
    if (parent[root] >= 0) continue;
    stack.push_back(int(root));
    while (!stack.empty()) {
      const int src = stack.back();
      stack.pop_back();
      const tinygltf::Node& node = m_.nodes[std::size_t(src)];
      Node out;
      out.name = node.name;
      out.sourceIndex = std::uint32_t(src);
      const int p = parent[std::size_t(src)];
      out.parent = p < 0 ? kNoIndex : nodeMap_[std::size_t(p)];
      nodeMap_[std::size_t(src)] = std::uint32_t(c_.nodes.size());
      c_.nodes.push_back(std::move(out));
      for (auto it = node.children.rbegin(); it != node.children.rend(); ++it) stack.push_back(*it);
    }
  }
  for (std::size_t i = 0; i < n; ++i)
    if (nodeMap_[i] == kNoIndex) return fail("node " + str(i), "node hierarchy has a cycle");
  return Ok{};
}

Result<Transform> Importer::nodeTransform(int index) const {
  const tinygltf::Node& node = m_.nodes[std::size_t(index)];
  const std::string where = "node " + str(index);
  if (!finite(node.matrix) || !finite(node.translation) || !finite(node.rotation) ||
      !finite(node.scale) || !finite(node.weights))
    return fail(where, "transform contains NaN, infinity or a number beyond a float's range");
  if (!node.matrix.empty()) {
    if (node.matrix.size() != 16) return fail(where, "matrix must have 16 numbers");
    glm::mat4 m;
    for (int i = 0; i < 16; ++i) glm::value_ptr(m)[i] = float(node.matrix[std::size_t(i)]);
    if (m[0][3] != 0.0f || m[1][3] != 0.0f || m[2][3] != 0.0f || m[3][3] != 1.0f)
      return fail(where, "matrix is not affine");
    return decompose(m);
  }
  Transform t;
  if (!node.translation.empty()) {
    if (node.translation.size() != 3) return fail(where, "translation must have 3 numbers");
    t.translation = glm::vec3(node.translation[0], node.translation[1], node.translation[2]);
  }
  if (!node.rotation.empty()) {
    if (node.rotation.size() != 4) return fail(where, "rotation must have 4 numbers");
    const glm::quat q(float(node.rotation[3]), float(node.rotation[0]), float(node.rotation[1]),
                      float(node.rotation[2]));
    if (glm::length(q) < 1e-6f) return fail(where, "rotation is not a unit quaternion");
    t.rotation = glm::normalize(q);
  }
  if (!node.scale.empty()) {
    if (node.scale.size() != 3) return fail(where, "scale must have 3 numbers");
    t.scale = glm::vec3(node.scale[0], node.scale[1], node.scale[2]);
  }
  return t;
}

// Only meshes under the scene we show are drawn: model.defaultScene, else scene 0, else all
// root nodes (a file without scenes).
Status Importer::markScene() {
  const std::size_t n = m_.nodes.size();
  inScene_.assign(n, false);
  std::vector<int> stack;
  const int scene = m_.defaultScene >= 0 ? m_.defaultScene : (m_.scenes.empty() ? -1 : 0);
  if (scene >= 0) {
    if (std::size_t(scene) >= m_.scenes.size())
      return Error{name_ + ": scene " + str(scene) + " does not exist"};
    for (int root : m_.scenes[std::size_t(scene)].nodes) {
      if (root < 0 || std::size_t(root) >= n)
        return fail("scene " + str(scene), "node " + str(root) + " does not exist");
      stack.push_back(root);
    }
  } else {
    for (const Node& node : c_.nodes)
      if (node.parent == kNoIndex) stack.push_back(int(node.sourceIndex));
  }
  while (!stack.empty()) {  // the hierarchy is a forest now, so this terminates
    const std::size_t src = std::size_t(stack.back());
    stack.pop_back();
    if (inScene_[src]) continue;
    inScene_[src] = true;
    for (int child : m_.nodes[src].children) stack.push_back(child);
  }
  return Ok{};
}

// ---------------------------------------------------------------------------------------------
// Skins and the palette.

Status Importer::validateSkins() {
  skinInverseBind_.resize(m_.skins.size());
  skinPalette_.resize(m_.skins.size());
  for (std::size_t s = 0; s < m_.skins.size(); ++s) {
    const tinygltf::Skin& skin = m_.skins[s];
    const std::string where = "skin " + str(s);
    if (skin.joints.empty()) return fail(where, "has no joints");
    if (skin.joints.size() > kMaxPalette) return fail(where, "has too many joints");
    for (std::size_t j = 0; j < skin.joints.size(); ++j)
      if (skin.joints[j] < 0 || std::size_t(skin.joints[j]) >= m_.nodes.size())
        return fail(where, "joint " + str(j) + " references missing node " + str(skin.joints[j]));
    if (skin.skeleton >= 0 && std::size_t(skin.skeleton) >= m_.nodes.size())
      return fail(where, "skeleton references missing node " + str(skin.skeleton));
    std::vector<glm::mat4>& ibm = skinInverseBind_[s];
    ibm.assign(skin.joints.size(), glm::mat4(1.0f));  // glTF: absent means identity
    if (skin.inverseBindMatrices < 0) continue;
    Result<std::vector<float>> values = readFloats(
        skin.inverseBindMatrices, where + ": inverseBindMatrices", {TINYGLTF_TYPE_MAT4, kF32});
    if (!values.ok()) return values.error();
    if (values->size() / 16 < skin.joints.size())
      return fail(where, "inverseBindMatrices has " + str(values->size() / 16) +
                             " matrices, fewer than its " + str(skin.joints.size()) + " joints");
    for (std::size_t j = 0; j < ibm.size(); ++j)
      std::memcpy(glm::value_ptr(ibm[j]), values->data() + j * 16, sizeof(glm::mat4));
  }
  return Ok{};
}

// Entries are shared when node and inverse bind agree exactly, so several skins over one
// skeleton (RobotExpressive has four) cost one palette.
Result<std::uint32_t> Importer::paletteEntry(std::uint32_t node, const glm::mat4& inverseBind) {
  for (std::uint32_t e : entriesOfNode_[node])
    if (c_.palette[e].inverseBind == inverseBind) return e;
  if (c_.palette.size() >= kMaxPalette)
    return Error{name_ + ": skin palette exceeds " + str(kMaxPalette) + " entries"};
  const auto e = std::uint32_t(c_.palette.size());
  c_.palette.push_back({node, inverseBind});
  entriesOfNode_[node].push_back(e);
  return e;
}

// ---------------------------------------------------------------------------------------------
// Images and materials.

Status Importer::buildImages() {
  imageMap_.assign(m_.images.size(), kNoIndex);
  if (!options_.loadImages) return Ok{};
  std::uint64_t texelBytes = 0;  // decoded so far, at most options_.maxTexelBytes
  for (std::size_t i = 0; i < m_.images.size(); ++i) {
    tinygltf::Image& image = m_.images[i];
    const std::string where = "image " + str(i);
    std::vector<std::uint8_t> uriBytes;  // a URI image's encoded bytes (loadImageCallback)
    std::span<const std::uint8_t> encoded;
    if (image.bufferView >= 0) {
      Result<std::span<const std::uint8_t>> bytes = bufferView(image.bufferView, where);
      if (!bytes.ok()) return bytes.error();
      encoded = *bytes;
    } else if (image.as_is) {
      uriBytes.swap(image.image);
      encoded = uriBytes;
    }
    // An image that cannot be used is not worth failing the character for: warn, drop the texture.
    std::string why;
    Image out;
    if (encoded.empty())
      why = "no image data";
    else if (decodeImage(image, int(i), encoded, options_.maxTexelBytes - std::min(texelBytes, options_.maxTexelBytes), &why) && !toRgba8(image, &out))
      why = "unsupported pixel format";
    if (!why.empty()) {
      VANTAGE_WARN("%s: %s: %s, texture ignored", name_.c_str(), where.c_str(), why.c_str());
      continue;
    }
    imageMap_[i] = std::uint32_t(c_.images.size());
    texelBytes += out.rgba8.size();
    c_.images.push_back(std::move(out));
  }
  return Ok{};
}

Status Importer::buildMaterials() {
  for (std::size_t i = 0; i < m_.materials.size(); ++i) {
    const tinygltf::Material& src = m_.materials[i];
    const std::string where = "material " + str(i);
    Material out;
    out.name = src.name;
    out.doubleSided = src.doubleSided;
    const std::vector<double>& f = src.pbrMetallicRoughness.baseColorFactor;
    if (f.size() != 4 || !finite(f)) return fail(where, "baseColorFactor must be 4 finite numbers");
    out.baseColorFactor = glm::vec4(f[0], f[1], f[2], f[3]);
    const int texture = src.pbrMetallicRoughness.baseColorTexture.index;
    if (texture >= 0) {
      if (std::size_t(texture) >= m_.textures.size())
        return fail(where, "texture " + str(texture) + " does not exist");
      const int source = m_.textures[std::size_t(texture)].source;
      if (source >= 0 && std::size_t(source) >= m_.images.size())
        return fail("texture " + str(texture), "image " + str(source) + " does not exist");
      if (source >= 0) out.baseColorImage = imageMap_[std::size_t(source)];
    }
    c_.materials.push_back(std::move(out));
  }
  return Ok{};
}

Result<std::uint32_t> Importer::primitiveMaterial(int material, const std::string& where) {
  if (material >= 0) {
    if (std::size_t(material) >= c_.materials.size())
      return fail(where, "material " + str(material) + " does not exist");
    return std::uint32_t(material);
  }
  if (defaultMaterial_ == kNoIndex) {
    defaultMaterial_ = std::uint32_t(c_.materials.size());
    Material white;
    white.name = "default";
    c_.materials.push_back(white);
  }
  return defaultMaterial_;
}

// ---------------------------------------------------------------------------------------------
// Meshes.

Status Importer::buildMeshes() {
  entriesOfNode_.assign(c_.nodes.size(), {});
  slotOfNode_.assign(c_.nodes.size(), kNoIndex);
  for (std::uint32_t i = 0; i < c_.nodes.size(); ++i) {
    const int src = int(c_.nodes[i].sourceIndex);
    const tinygltf::Node& node = m_.nodes[std::size_t(src)];
    if (node.mesh < 0 || !inScene_[std::size_t(src)]) continue;
    MeshInstance inst;
    inst.node = i;
    inst.sourceNode = src;
    inst.mesh = node.mesh;
    inst.skin = node.skin;
    VANTAGE_RETURN_IF_ERROR(makeMorphSlot(inst));
    const tinygltf::Mesh& mesh = m_.meshes[std::size_t(node.mesh)];
    for (std::size_t p = 0; p < mesh.primitives.size(); ++p)
      VANTAGE_RETURN_IF_ERROR(emitPrimitive(inst, int(p)));
    VANTAGE_RETURN_IF_ERROR(emitLods(inst, node));
  }
  return Ok{};
}

// MSFT_lod: node.extensions.MSFT_lod.ids lists nodes whose meshes are coarser versions of this
// node's mesh (highest detail first). Their primitives are emitted with lod = 1, 2, ... and are
// drawn only by LOD-aware renderers; they are skinned by the same skin, placed at this node.
Status Importer::emitLods(const MeshInstance& base, const tinygltf::Node& node) {
  auto ext = node.extensions.find("MSFT_lod");
  if (ext == node.extensions.end()) return Ok{};
  const std::string where = "node " + str(base.sourceNode) + ": MSFT_lod";
  const tinygltf::Value& ids = ext->second.Get("ids");
  if (!ids.IsArray()) return fail(where, "ids must be an array");
  if (ids.ArrayLen() > kMaxLods - 1)
    return fail(where, "more than " + str(kMaxLods - 1) + " levels");
  for (std::size_t level = 0; level < ids.ArrayLen(); ++level) {
    const tinygltf::Value& id = ids.Get(int(level));
    const int lodNode = id.IsInt() ? id.Get<int>() : -1;
    if (lodNode < 0 || std::size_t(lodNode) >= m_.nodes.size() || lodNode == base.sourceNode)
      return fail(where, "ids[" + str(level) + "] is not another node");
    const tinygltf::Node& alt = m_.nodes[std::size_t(lodNode)];
    if (alt.mesh < 0 || std::size_t(alt.mesh) >= m_.meshes.size())
      return fail(where, "node " + str(lodNode) + " has no mesh");
    MeshInstance inst = base;
    inst.mesh = alt.mesh;
    inst.skin = alt.skin >= 0 ? alt.skin : base.skin;
    inst.slot = kNoIndex;  // coarse levels carry no morph targets
    inst.targetCount = 0;
    inst.lod = std::uint32_t(level + 1);
    const tinygltf::Mesh& mesh = m_.meshes[std::size_t(alt.mesh)];
    for (std::size_t p = 0; p < mesh.primitives.size(); ++p)
      VANTAGE_RETURN_IF_ERROR(emitPrimitive(inst, int(p)));
    c_.lodCount = std::max(c_.lodCount, inst.lod + 1);
  }
  return Ok{};
}

// One slot per mesh-bearing node with morph targets; its weights animate all its primitives.
Status Importer::makeMorphSlot(MeshInstance& inst) {
  const tinygltf::Mesh& mesh = m_.meshes[std::size_t(inst.mesh)];
  const std::string where = "mesh " + str(inst.mesh);
  if (mesh.primitives.empty()) return Ok{};
  const std::size_t targets = mesh.primitives[0].targets.size();
  for (std::size_t p = 1; p < mesh.primitives.size(); ++p)
    if (mesh.primitives[p].targets.size() != targets)
      return fail(where + " primitive " + str(p), "has " + str(mesh.primitives[p].targets.size()) +
                                                      " morph targets, primitive 0 has " +
                                                      str(targets));
  if (targets == 0) return Ok{};
  if (targets > 1024) return fail(where, "too many morph targets");
  const tinygltf::Node& node = m_.nodes[std::size_t(inst.sourceNode)];
  const std::vector<double>& rest = !node.weights.empty() ? node.weights : mesh.weights;
  if (!rest.empty() && rest.size() != targets)
    return fail(
        !node.weights.empty() ? "node " + str(inst.sourceNode) : where,
        "weights has " + str(rest.size()) + " entries for " + str(targets) + " morph targets");
  if (!finite(mesh.weights)) return fail(where, "weights contain NaN, infinity or a number beyond a float's range");
  MorphSlot slot;
  slot.node = inst.node;
  slot.targetCount = std::uint32_t(targets);
  slot.weightOffset = c_.morphWeightCount;
  slot.restWeights.assign(targets, 0.0f);
  for (std::size_t k = 0; k < rest.size(); ++k) slot.restWeights[k] = float(rest[k]);
  inst.slot = std::uint32_t(c_.morphSlots.size());
  inst.targetCount = slot.targetCount;
  slotOfNode_[inst.node] = inst.slot;
  c_.morphWeightCount += slot.targetCount;
  c_.morphSlots.push_back(std::move(slot));
  return Ok{};
}

int attribute(const tinygltf::Primitive& prim, const char* name) {
  const auto it = prim.attributes.find(name);
  return it == prim.attributes.end() ? -1 : it->second;
}

Status Importer::emitPrimitive(const MeshInstance& inst, int primIndex) {
  const tinygltf::Primitive& prim =
      m_.meshes[std::size_t(inst.mesh)].primitives[std::size_t(primIndex)];
  const std::string where = "mesh " + str(inst.mesh) + " primitive " + str(primIndex);
  if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
      prim.mode != TINYGLTF_MODE_TRIANGLE_FAN) {
    VANTAGE_WARN("%s: %s: mode %d is not triangles, skipped", name_.c_str(), where.c_str(),
                 prim.mode);
    return Ok{};
  }
  const int position = attribute(prim, "POSITION");
  if (position < 0) return fail(where, "has no POSITION attribute");
  Result<std::vector<float>> pos =
      readFloats(position, where + ": POSITION", {TINYGLTF_TYPE_VEC3, kF32});
  if (!pos.ok()) return pos.error();
  const std::size_t count = pos->size() / 3;
  if (c_.vertices.size() + count > kMaxVertices)
    return fail(where, "vertex total exceeds the limit of " + str(kMaxVertices));
  std::vector<Vertex> verts(count);
  for (std::size_t v = 0; v < count; ++v) verts[v].position = glm::make_vec3(pos->data() + v * 3);
  bool hasNormals = false;
  VANTAGE_RETURN_IF_ERROR(readSurface(prim, where, verts, &hasNormals));
  if (inst.skin >= 0) {
    VANTAGE_RETURN_IF_ERROR(readSkinning(prim, where, inst, verts));
  } else {  // rigid: follows its node through one palette entry
    Result<std::uint32_t> e = paletteEntry(inst.node, glm::mat4(1.0f));
    if (!e.ok()) return e.error();
    for (Vertex& v : verts) v.joints = glm::u16vec4(std::uint16_t(*e), 0, 0, 0);
  }
  Result<std::vector<std::uint32_t>> tris = readTriangles(prim, where, count);
  if (!tris.ok()) return tris.error();
  if (!hasNormals) computeNormals(verts, *tris);
  Primitive out;
  out.firstVertex = std::uint32_t(c_.vertices.size());
  out.vertexCount = std::uint32_t(count);
  out.firstIndex = std::uint32_t(c_.indices.size());
  out.indexCount = std::uint32_t(tris->size());
  out.morphSlot = inst.slot;
  out.meshIndex = std::uint32_t(inst.mesh);
  out.lod = inst.lod;
  out.firstDelta = std::uint32_t(c_.morphDeltas.size());
  Result<std::uint32_t> material = primitiveMaterial(prim.material, where);
  if (!material.ok()) return material.error();
  out.material = *material;
  VANTAGE_RETURN_IF_ERROR(readMorphTargets(prim, where, inst, count));
  c_.vertices.insert(c_.vertices.end(), verts.begin(), verts.end());
  for (std::uint32_t index : *tris) c_.indices.push_back(out.firstVertex + index);
  c_.primitives.push_back(out);
  return Ok{};
}

// NORMAL and TEXCOORD_0 (both optional; counts must match POSITION).
Status Importer::readSurface(const tinygltf::Primitive& prim, const std::string& where,
                             std::vector<Vertex>& verts, bool* hasNormals) const {
  const std::size_t count = verts.size();
  if (const int normal = attribute(prim, "NORMAL"); normal >= 0) {
    Result<std::vector<float>> n =
        readFloats(normal, where + ": NORMAL", {TINYGLTF_TYPE_VEC3, kF32});
    if (!n.ok()) return n.error();
    if (n->size() != count * 3) return fail(where, "NORMAL count differs from POSITION count");
    for (std::size_t v = 0; v < count; ++v) verts[v].normal = glm::make_vec3(n->data() + v * 3);
    *hasNormals = true;
  }
  if (const int uv = attribute(prim, "TEXCOORD_0"); uv >= 0) {
    Result<std::vector<float>> t =
        readFloats(uv, where + ": TEXCOORD_0", {TINYGLTF_TYPE_VEC2, kF32 | kU8 | kU16});
    if (!t.ok()) return t.error();
    if (t->size() != count * 2) return fail(where, "TEXCOORD_0 count differs from POSITION count");
    for (std::size_t v = 0; v < count; ++v) verts[v].uv = glm::make_vec2(t->data() + v * 2);
  }
  return Ok{};
}

// JOINTS_0/WEIGHTS_0 through the skin's palette table. An influence with weight 0 may name any
// joint (exporters pad with garbage); one with weight > 0 must name a joint of the skin. A
// vertex whose weights sum to 0 is bound to its first listed joint with weight 1, so it still
// follows the skeleton instead of collapsing to the origin.
Status Importer::readSkinning(const tinygltf::Primitive& prim, const std::string& where,
                              const MeshInstance& inst, std::vector<Vertex>& verts) {
  const tinygltf::Skin& skin = m_.skins[std::size_t(inst.skin)];
  std::vector<std::uint32_t>& table = skinPalette_[std::size_t(inst.skin)];
  if (table.empty()) {
    for (std::size_t j = 0; j < skin.joints.size(); ++j) {
      Result<std::uint32_t> e = paletteEntry(nodeMap_[std::size_t(skin.joints[j])],
                                             skinInverseBind_[std::size_t(inst.skin)][j]);
      if (!e.ok()) return e.error();
      table.push_back(*e);
    }
  }
  const int jointsIndex = attribute(prim, "JOINTS_0"), weightsIndex = attribute(prim, "WEIGHTS_0");
  if (jointsIndex < 0 || weightsIndex < 0)
    return fail(where, "skinned by skin " + str(inst.skin) + " but has no JOINTS_0/WEIGHTS_0");
  if (attribute(prim, "JOINTS_1") >= 0 || attribute(prim, "WEIGHTS_1") >= 0)
    VANTAGE_WARN("%s: %s: JOINTS_1/WEIGHTS_1 ignored (4 influences at most)", name_.c_str(),
                 where.c_str());
  Result<std::vector<std::uint32_t>> joints =
      readUints(jointsIndex, where + ": JOINTS_0", {TINYGLTF_TYPE_VEC4, kU8 | kU16, true});
  if (!joints.ok()) return joints.error();
  Result<std::vector<float>> weights =
      readFloats(weightsIndex, where + ": WEIGHTS_0", {TINYGLTF_TYPE_VEC4, kF32 | kU8 | kU16});
  if (!weights.ok()) return weights.error();
  if (joints->size() != verts.size() * 4 || weights->size() != verts.size() * 4)
    return fail(where, "JOINTS_0/WEIGHTS_0 count differs from POSITION count");
  std::size_t unweighted = 0;
  for (std::size_t v = 0; v < verts.size(); ++v) {
    glm::vec4 w = glm::max(glm::make_vec4(weights->data() + v * 4), glm::vec4(0.0f));
    glm::u16vec4 j(0);
    for (int k = 0; k < 4; ++k) {
      const std::uint32_t joint = (*joints)[v * 4 + std::size_t(k)];
      if (joint >= table.size()) {
        if (w[k] > 0.0f)
          return fail(where, "JOINTS_0 index " + std::to_string(joint) + " out of range for skin " +
                                 str(inst.skin) + " (" + str(table.size()) + " joints)");
        continue;  // zero weight: harmless, keep palette entry of joint 0
      }
      j[k] = std::uint16_t(table[joint]);
    }
    const float sum = w.x + w.y + w.z + w.w;
    if (sum > 0.0f) {
      w /= sum;
    } else {
      w = glm::vec4(1.0f, 0.0f, 0.0f, 0.0f);
      ++unweighted;
    }
    verts[v].joints = j;
    verts[v].weights = w;
  }
  if (unweighted)
    VANTAGE_WARN("%s: %s: %zu vertices without weights bound to their first joint", name_.c_str(),
                 where.c_str(), unweighted);
  return Ok{};
}

// Triangle list with indices local to the primitive; strips and fans are converted
// (glTF 2.0 section 3.7.2.1 defines their winding).
Result<std::vector<std::uint32_t>> Importer::readTriangles(const tinygltf::Primitive& prim,
                                                           const std::string& where,
                                                           std::size_t vertexCount) const {
  std::vector<std::uint32_t> in;
  if (prim.indices >= 0) {
    Result<std::vector<std::uint32_t>> read = readUints(
        prim.indices, where + ": indices", {TINYGLTF_TYPE_SCALAR, kU8 | kU16 | kU32, true});
    if (!read.ok()) return read.error();
    in = std::move(read).value();
    for (std::uint32_t index : in)
      if (index >= vertexCount)
        return fail(where, "index " + std::to_string(index) + " out of range (" + str(vertexCount) +
                               " vertices)");
  } else {
    in.resize(vertexCount);
    for (std::size_t i = 0; i < vertexCount; ++i) in[i] = std::uint32_t(i);
  }
  if (c_.indices.size() + in.size() * 3 > kMaxIndices)
    return fail(where, "index total exceeds the limit of " + str(kMaxIndices));
  if (prim.mode == TINYGLTF_MODE_TRIANGLES) {
    if (in.size() % 3 != 0)
      return fail(where, "index count " + str(in.size()) + " is not a multiple of 3");
    return in;
  }
  std::vector<std::uint32_t> out;
  for (std::size_t i = 0; i + 2 < in.size(); ++i) {
    if (prim.mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
      out.insert(out.end(), {in[i], in[i + 1 + i % 2], in[i + 2 - i % 2]});
    } else {
      out.insert(out.end(), {in[i + 1], in[i + 2], in[0]});
    }
  }
  return out;
}

// POSITION/NORMAL deltas (TANGENT is not used by the engine), target-major per primitive.
Status Importer::readMorphTargets(const tinygltf::Primitive& prim, const std::string& where,
                                  const MeshInstance& inst, std::size_t vertexCount) {
  if (inst.targetCount == 0) return Ok{};
  const std::size_t first = c_.morphDeltas.size();
  if (first + std::size_t(inst.targetCount) * vertexCount > kMaxMorphDeltas)
    return fail(where, "morph target data exceeds the limit of " + str(kMaxMorphDeltas));
  c_.morphDeltas.resize(first + std::size_t(inst.targetCount) * vertexCount);
  for (std::size_t k = 0; k < prim.targets.size(); ++k) {
    for (const char* attr : {"POSITION", "NORMAL"}) {
      const auto it = prim.targets[k].find(attr);
      if (it == prim.targets[k].end()) continue;
      const std::string what = where + " target " + str(k) + ": " + attr;
      Result<std::vector<float>> d = readFloats(it->second, what, {TINYGLTF_TYPE_VEC3, kF32});
      if (!d.ok()) return d.error();
      if (d->size() != vertexCount * 3) return fail(what, "count differs from POSITION count");
      const bool isPosition = attr[0] == 'P';
      for (std::size_t v = 0; v < vertexCount; ++v) {
        MorphDelta& delta = c_.morphDeltas[first + k * vertexCount + v];
        (isPosition ? delta.position : delta.normal) = glm::make_vec3(d->data() + v * 3);
      }
    }
  }
  return Ok{};
}

// ---------------------------------------------------------------------------------------------
// Clips.

Status Importer::buildClips() {
  for (std::size_t a = 0; a < m_.animations.size(); ++a) {
    const tinygltf::Animation& anim = m_.animations[a];
    Clip clip;
    clip.name = anim.name.empty() ? "animation_" + str(a) : anim.name;
    for (std::size_t ch = 0; ch < anim.channels.size(); ++ch)
      VANTAGE_RETURN_IF_ERROR(buildChannel(anim, ch, "animation " + str(a) + " channel " + str(ch), clip));
    for (const Channel& channel : clip.channels)
      clip.duration = std::max(clip.duration, channel.times.back());
    c_.clips.push_back(std::move(clip));
  }
  return Ok{};
}

// Resolves a channel's target into `out` (node, path, components) and the accessor spec of its
// output. False (with a warning) for targets the engine does not animate.
bool Importer::channelTarget(const tinygltf::AnimationChannel& src, const std::string& where,
                             Channel& out, AccessorSpec& spec) const {
  const std::uint32_t anyNormalized = kF32 | kI8 | kU8 | kI16 | kU16;
  out.node = nodeMap_[std::size_t(src.target_node)];
  spec = {TINYGLTF_TYPE_VEC3, kF32};
  if (src.target_path == "translation") {
    out.path = ChannelPath::kTranslation, out.components = 3;
  } else if (src.target_path == "scale") {
    out.path = ChannelPath::kScale, out.components = 3;
  } else if (src.target_path == "rotation") {
    out.path = ChannelPath::kRotation, out.components = 4;
    spec = {TINYGLTF_TYPE_VEC4, anyNormalized};
  } else if (src.target_path == "weights") {
    const std::uint32_t slot = slotOfNode_[out.node];
    if (slot == kNoIndex) {
      VANTAGE_WARN("%s: %s: weights of a node without morph targets, skipped", name_.c_str(),
                   where.c_str());
      return false;
    }
    out.path = ChannelPath::kWeights, out.components = c_.morphSlots[slot].targetCount;
    spec = {TINYGLTF_TYPE_SCALAR, anyNormalized};
  } else {
    VANTAGE_WARN("%s: %s: path '%s' not supported, skipped", name_.c_str(), where.c_str(),
                 src.target_path.c_str());
    return false;
  }
  return true;
}

Status Importer::buildChannel(const tinygltf::Animation& anim, std::size_t channelIndex,
                              const std::string& where, Clip& clip) {
  const tinygltf::AnimationChannel& src = anim.channels[channelIndex];
  if (src.sampler < 0 || std::size_t(src.sampler) >= anim.samplers.size())
    return fail(where, "sampler " + str(src.sampler) + " does not exist");
  if (src.target_node < 0) return Ok{};  // targets something other than a node (extensions)
  if (std::size_t(src.target_node) >= m_.nodes.size())
    return fail(where, "target node " + str(src.target_node) + " does not exist");
  Channel out;
  AccessorSpec spec;
  if (!channelTarget(src, where, out, spec)) return Ok{};
  const tinygltf::AnimationSampler& sampler = anim.samplers[std::size_t(src.sampler)];
  if (sampler.interpolation == "LINEAR") {
    out.interpolation = Interpolation::kLinear;
  } else if (sampler.interpolation == "STEP") {
    out.interpolation = Interpolation::kStep;
  } else if (sampler.interpolation == "CUBICSPLINE") {
    out.interpolation = Interpolation::kCubicSpline;
  } else {
    return fail(where, "interpolation " + quoteText(sampler.interpolation) + " is not supported");
  }
  Result<std::vector<float>> times =
      readFloats(sampler.input, where + ": input", {TINYGLTF_TYPE_SCALAR, kF32});
  if (!times.ok()) return times.error();
  if (!std::is_sorted(times->begin(), times->end())) return fail(where, "key times decrease");
  Result<std::vector<float>> values = readFloats(sampler.output, where + ": output", spec);
  if (!values.ok()) return values.error();
  const std::size_t perKey =
      std::size_t(out.components) * (out.interpolation == Interpolation::kCubicSpline ? 3 : 1);
  if (values->size() != times->size() * perKey)
    return fail(where, "output has " + str(values->size()) + " numbers, expected " +
                           str(times->size()) + " keys x " + str(perKey));
  animationFloats_ += times->size() + values->size();
  if (animationFloats_ > kMaxAnimationFloats)
    return fail(where, "animation data exceeds the limit of " + str(kMaxAnimationFloats));
  out.times = std::move(times).value();
  out.values = std::move(values).value();
  clip.channels.push_back(std::move(out));
  return Ok{};
}

Result<Character> Importer::run() {
  c_.sourcePath = name_;
  VANTAGE_RETURN_IF_ERROR(buildNodes());
  VANTAGE_RETURN_IF_ERROR(validateSkins());
  VANTAGE_RETURN_IF_ERROR(buildImages());
  VANTAGE_RETURN_IF_ERROR(buildMaterials());
  VANTAGE_RETURN_IF_ERROR(buildMeshes());
  VANTAGE_RETURN_IF_ERROR(buildClips());
  return std::move(c_);
}

// GLB container checks done before tinygltf, so a truncated or mislabelled file gets a precise
// message. Returns the number of bytes the container declares.
Result<std::size_t> checkGlbHeader(std::span<const std::uint8_t> bytes, const std::string& name) {
  if (bytes.size() < 12)
    return Error{name + ": truncated glTF binary (" + str(bytes.size()) +
                 " bytes, the header needs 12)"};
  std::uint32_t version, length, jsonLength = 0, jsonType = 0;
  std::memcpy(&version, bytes.data() + 4, 4);
  std::memcpy(&length, bytes.data() + 8, 4);
  if (version != 2) return Error{name + ": glTF binary version " + str(version) + " (need 2)"};
  if (length > bytes.size())
    return Error{name + ": truncated glTF binary (header says " + std::to_string(length) +
                 " bytes, file has " + str(bytes.size()) + ")"};
  if (length >= 20) {
    std::memcpy(&jsonLength, bytes.data() + 12, 4);
    std::memcpy(&jsonType, bytes.data() + 16, 4);
  }
  if (length < 20 || jsonType != 0x4E4F534Au || std::uint64_t(jsonLength) + 20 > length)
    return Error{name + ": glTF binary has no valid JSON chunk"};
  // A BIN chunk must fit, its own 8-byte header included: tinygltf checks its data against the
  // declared length without that header, and so reads up to 8 bytes past the end.
  const std::uint64_t binAt = 20ull + jsonLength;
  if (binAt < length) {
    std::uint32_t binLength = 0;
    if (binAt + 8 <= length) std::memcpy(&binLength, bytes.data() + binAt, 4);
    if (binAt + 8 > length || binAt + 8 + binLength > length)
      return Error{name + ": truncated glTF binary (its BIN chunk runs past the " + str(length) + " bytes declared)"};
  }
  if (length < bytes.size())
    VANTAGE_WARN("%s: %zu bytes after the glTF binary ignored", name.c_str(),
                 bytes.size() - length);
  return std::size_t(length);
}

}  // namespace

Result<Character> importGltfFromMemory(std::span<const std::uint8_t> bytes,
                                       const std::string& baseDir, const std::string& name,
                                       const GltfImportOptions& options) {
  if (bytes.empty()) return Error{name + ": empty file"};
  const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
  if (!binary && endsWithIgnoringCase(name, ".glb"))
    return Error{name + ": not a glTF binary (bad magic)"};
  std::size_t length = bytes.size();
  if (binary) {
    Result<std::size_t> declared = checkGlbHeader(bytes, name);
    if (!declared.ok()) return declared.error();
    length = *declared;
  }
  if (length > std::numeric_limits<unsigned int>::max()) return Error{name + ": file too large"};
  // tinygltf converts JSON recursively: its nesting is bounded (and duplicate keys refused) first.
  {
    std::uint32_t jsonLength = std::uint32_t(length);
    if (binary) std::memcpy(&jsonLength, bytes.data() + 12, 4);
    const auto* text = reinterpret_cast<const char*>(bytes.data()) + (binary ? 20 : 0);
    VANTAGE_RETURN_IF_ERROR(checkJsonStructure(std::string_view(text, jsonLength), name));
  }

  tinygltf::TinyGLTF loader;
  FsContext fsContext{baseDir, {}};
  loader.SetFsCallbacks(
      {&fsFileExists, &fsExpandFilePath, &fsReadWholeFile, &fsWriteWholeFile, &fsContext});
  ImageContext imageContext{options.loadImages};
  loader.SetImageLoader(&loadImageCallback, &imageContext);
  tinygltf::Model model;
  std::string err, warn;
  bool loaded = false;
  try {  // nothing may throw through the caller; tinygltf can (bad_alloc, json)
    const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
    loaded =
        binary
            ? loader.LoadBinaryFromMemory(&model, &err, &warn, data, unsigned(length), baseDir)
            : loader.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(data),
                                         unsigned(length), baseDir);
  } catch (const std::exception& e) {
    return Error{name + ": cannot parse glTF (" + oneLine(e.what()) + ")"};
  }
  // An escaping URI is refused even when tinygltf only warned (missing images are warnings).
  if (!fsContext.violation.empty()) return Error{name + ": " + oneLine(fsContext.violation)};
  if (!loaded)
    return Error{name + ": " + (err.empty() ? std::string("cannot parse glTF") : oneLine(err))};
  if (!warn.empty()) VANTAGE_WARN("%s: %s", name.c_str(), oneLine(warn).c_str());
  try {
    return Importer(model, name, options).run();
  } catch (const std::exception& e) {  // bad_alloc despite the limits
    return Error{name + ": import failed (" + oneLine(e.what()) + ")"};
  }
}

Result<Character> importGltf(const std::string& path, const GltfImportOptions& options) {
  Result<std::vector<std::uint8_t>> bytes = readFile(path);
  if (!bytes.ok()) return bytes.error();
  const std::string baseDir = std::filesystem::path(path).parent_path().string();
  return importGltfFromMemory(*bytes, baseDir, path, options);
}

}  // namespace vantage
