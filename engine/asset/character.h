// The engine's own form of a rigged character, independent of any file format: a node
// hierarchy in parent-before-child order, one merged vertex/index array, a skin palette that
// covers every skin and every rigid (joint-parented) mesh, materials, images and clips.
// Produced by the glTF importer (gltf_import.h); consumed by anim/ (posing, CPU skinning) and by
// render/ (GPU upload). Plain data: copyable, no GPU handles.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace vantage {

inline constexpr std::uint32_t kNoIndex = 0xFFFFFFFFu;

// A local transform: translation, rotation, scale (glTF's TRS; matrices are decomposed).
struct Transform {
  glm::vec3 translation{0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};  // w, x, y, z (GLM order)
  glm::vec3 scale{1.0f};
};

glm::mat4 toMatrix(const Transform& t);

struct Node {
  std::string name;
  std::uint32_t parent = kNoIndex;  // always < this node's index, or kNoIndex for a root
  Transform rest;                   // local rest transform from the file
  std::uint32_t sourceIndex = 0;    // index of this node in the source glTF (for messages)
};

// One entry of the skin palette: palette[i] = model[node] * inverseBind.
// Skinned meshes reference entries for their skin's joints; a mesh parented to a node without a
// skin gets one entry (node, identity) and all its vertices use it with weight 1.
struct PaletteEntry {
  std::uint32_t node = 0;
  glm::mat4 inverseBind{1.0f};
};

struct Vertex {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f, 1.0f, 0.0f};
  glm::vec2 uv{0.0f};
  glm::u16vec4 joints{0};  // indices into Character::palette (already remapped from the skin)
  glm::vec4 weights{1.0f, 0.0f, 0.0f, 0.0f};  // normalised to sum 1
};

// Morph weights of one mesh instance live in Pose::morphWeights[weightOffset .. +targetCount).
struct MorphSlot {
  std::uint32_t node = 0;  // the node holding the mesh (its glTF `weights` animate this slot)
  std::uint32_t targetCount = 0;
  std::uint32_t weightOffset = 0;
  std::vector<float> restWeights;  // node.weights, else mesh.weights, else zeros
};

struct Primitive {
  std::uint32_t firstVertex = 0;  // into Character::vertices
  std::uint32_t vertexCount = 0;
  std::uint32_t firstIndex = 0;   // into Character::indices; index values are absolute
  std::uint32_t indexCount = 0;   // triangles only (a multiple of 3)
  std::uint32_t material = 0;     // into Character::materials (a default material is appended
                                  // when a primitive has none)
  std::uint32_t morphSlot = kNoIndex;  // into Character::morphSlots, or kNoIndex
  // Deltas of target k for local vertex v: morphDeltas[firstDelta + k * vertexCount + v].
  std::uint32_t firstDelta = 0;
  std::uint32_t meshIndex = 0;  // source glTF mesh index (for messages)
  // Level of detail: 0 is the mesh itself (what a plain render draws); k >= 1 is the k-th
  // coarser alternative (glTF MSFT_lod), drawn only by LOD-aware renderers.
  std::uint32_t lod = 0;
};

struct MorphDelta {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f};
};

struct Image {
  std::uint32_t width = 0, height = 0;
  std::vector<std::uint8_t> rgba8;  // width * height * 4 bytes, sRGB-encoded colour
};

struct Material {
  std::string name;
  glm::vec4 baseColorFactor{1.0f};
  std::uint32_t baseColorImage = kNoIndex;  // into Character::images
  bool doubleSided = false;
  // Not glTF: stair steps drawn in relief (the procedural stands, crowd/stadium.h). The mesh is
  // the slope through the steps' front edges; each vertex's uv holds (the row coordinate: 0 at
  // the first front edge, 1 a row; how fast it grows along the vertex normal, rows a metre), its
  // normal the risers' (facing the front), and this the risers' height (metres). 0: a surface.
  float reliefRise = 0.0f;
};

enum class Interpolation : std::uint8_t { kStep, kLinear, kCubicSpline };
enum class ChannelPath : std::uint8_t { kTranslation, kRotation, kScale, kWeights };

struct Channel {
  std::uint32_t node = 0;  // target node (for kWeights: the node whose morph slot is animated)
  ChannelPath path = ChannelPath::kTranslation;
  Interpolation interpolation = Interpolation::kLinear;
  std::vector<float> times;   // strictly increasing is not guaranteed; non-decreasing is
  // Per key: `components` floats (3 T/S, 4 R as x,y,z,w, targetCount W). CUBICSPLINE stores
  // (inTangent, value, outTangent) per key, i.e. 3 * components floats per key.
  std::vector<float> values;
  std::uint32_t components = 0;
};

struct Clip {
  std::string name;
  float duration = 0.0f;  // last key time over all channels
  std::vector<Channel> channels;
};

struct Character {
  std::string sourcePath;           // the file it came from (for messages)
  std::vector<Node> nodes;          // parent-before-child
  std::vector<PaletteEntry> palette;
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;
  std::vector<Primitive> primitives;
  std::vector<MorphSlot> morphSlots;
  std::vector<MorphDelta> morphDeltas;
  std::vector<Material> materials;
  std::vector<Image> images;
  std::vector<Clip> clips;
  std::uint32_t morphWeightCount = 0;  // sum of targetCount over morphSlots
  std::uint32_t lodCount = 1;          // 1 + the largest Primitive::lod

  // Index of the node with this name, or kNoIndex.
  std::uint32_t findNode(const std::string& name) const;
  // Index of the clip with this name, or kNoIndex.
  std::uint32_t findClip(const std::string& name) const;
};

}  // namespace vantage
