// glTF assembly: one buffer, one buffer view per accessor, the skeleton as nodes 0..18 (the
// joint enum's order), then the LOD nodes, the skin, materials and clips.
#include <cassert>
#include <cmath>
#include <cstring>
#include <numbers>

#include <glm/gtc/quaternion.hpp>

#include "body.h"
#include "gltf_out.h"

namespace vantage::humanoid {
namespace {

// Appends data to buffer 0 and creates views and accessors over it.
class Writer {
 public:
  explicit Writer(tinygltf::Model& m) : m_(m) {
    if (m_.buffers.empty()) m_.buffers.emplace_back();
  }

  // A view of `bytes` bytes of `data`, 4-byte aligned (the widest component we write).
  int view(const void* data, std::size_t bytes, int target) {
    std::vector<unsigned char>& buf = m_.buffers[0].data;
    buf.resize((buf.size() + 3) & ~std::size_t(3), 0);
    tinygltf::BufferView v;
    v.buffer = 0;
    v.byteOffset = buf.size();
    v.byteLength = bytes;
    v.target = target;
    const auto* p = static_cast<const unsigned char*>(data);
    buf.insert(buf.end(), p, p + bytes);
    m_.bufferViews.push_back(v);
    return int(m_.bufferViews.size() - 1);
  }

  int accessor(int view, int componentType, int type, std::size_t count,
               std::vector<double> min = {}, std::vector<double> max = {}) {
    tinygltf::Accessor a;
    a.bufferView = view;
    a.componentType = componentType;
    a.type = type;
    a.count = count;
    a.minValues = std::move(min);
    a.maxValues = std::move(max);
    m_.accessors.push_back(a);
    return int(m_.accessors.size() - 1);
  }

  template <class T>
  int accessorOf(const std::vector<T>& values, int componentType, int type, int target) {
    const int v = view(values.data(), values.size() * sizeof(T), target);
    return accessor(v, componentType, type, values.size());
  }

 private:
  tinygltf::Model& m_;
};

void addPrimitiveAttributes(Writer& w, const Region& r, tinygltf::Primitive& prim) {
  std::vector<glm::vec3> pos, nrm;
  std::vector<std::array<std::uint8_t, 4>> joints;
  std::vector<glm::vec4> weights;
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  for (const BodyVertex& v : r.vertices) {
    pos.push_back(v.position);
    nrm.push_back(v.normal);
    joints.push_back(v.joints);
    weights.push_back(v.weights);
    lo = glm::min(lo, v.position);
    hi = glm::max(hi, v.position);
  }
  constexpr int kArray = TINYGLTF_TARGET_ARRAY_BUFFER;
  const int posView = w.view(pos.data(), pos.size() * sizeof(glm::vec3), kArray);
  prim.attributes["POSITION"] =
      w.accessor(posView, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, pos.size(),
                 {lo.x, lo.y, lo.z}, {hi.x, hi.y, hi.z});
  prim.attributes["NORMAL"] =
      w.accessorOf(nrm, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, kArray);
  prim.attributes["JOINTS_0"] =
      w.accessorOf(joints, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_TYPE_VEC4, kArray);
  prim.attributes["WEIGHTS_0"] =
      w.accessorOf(weights, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, kArray);
}

int addMesh(tinygltf::Model& m, Writer& w, const Body& body, int lod) {
  tinygltf::Mesh mesh;
  mesh.name = "humanoid_lod" + std::to_string(lod);
  for (int region = 0; region < kRegionCount; ++region) {
    const Region& r = body[std::size_t(region)];
    assert(r.vertices.size() <= 0x10000);  // 16-bit indices
    tinygltf::Primitive prim;
    addPrimitiveAttributes(w, r, prim);
    const std::vector<std::uint16_t> idx(r.indices.begin(), r.indices.end());
    prim.indices = w.accessorOf(idx, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_SCALAR,
                                TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    prim.material = region;  // materials are written in RegionKind order
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    mesh.primitives.push_back(prim);
  }
  m.meshes.push_back(mesh);
  return int(m.meshes.size() - 1);
}

void addSkeleton(tinygltf::Model& m, Writer& w, const Skeleton& sk) {
  std::vector<glm::mat4> inverseBind;
  tinygltf::Skin skin;
  skin.name = "humanoid";
  skin.skeleton = kHips;
  for (int j = 0; j < kJointCount; ++j) {
    tinygltf::Node n;
    n.name = kJointNames[std::size_t(j)];
    const std::uint8_t parent = kJointParents[std::size_t(j)];
    const glm::vec3 local = sk.position[std::size_t(j)] -
                            (parent == kJointCount ? glm::vec3(0.0f) : sk.position[parent]);
    n.translation = {local.x, local.y, local.z};
    for (int c = j + 1; c < kJointCount; ++c)
      if (kJointParents[std::size_t(c)] == j) n.children.push_back(c);
    m.nodes.push_back(n);
    skin.joints.push_back(j);
    // Rest rotations are identity, so a joint's bind transform is a pure translation.
    inverseBind.push_back(glm::mat4(1.0f));
    inverseBind.back()[3] = glm::vec4(-sk.position[std::size_t(j)], 1.0f);
  }
  skin.inverseBindMatrices =
      w.accessorOf(inverseBind, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_MAT4, 0);
  m.skins.push_back(skin);
}

void addMaterials(tinygltf::Model& m, const HumanoidParams& p) {
  const std::array<glm::vec3, kRegionCount> colour = {p.skin, p.shirt, p.trousers, p.shoes};
  const std::array<double, kRegionCount> roughness = {0.6, 0.85, 0.9, 0.5};
  for (int r = 0; r < kRegionCount; ++r) {
    tinygltf::Material mat;
    mat.name = kRegionNames[std::size_t(r)];
    const glm::vec3 c = colour[std::size_t(r)];
    mat.pbrMetallicRoughness.baseColorFactor = {c.r, c.g, c.b, 1.0};
    mat.pbrMetallicRoughness.metallicFactor = 0.0;
    mat.pbrMetallicRoughness.roughnessFactor = roughness[std::size_t(r)];
    m.materials.push_back(mat);
  }
}

// LOD0 carries the chain (MSFT_lod); LOD1 and LOD2 are root nodes outside every scene, so a
// viewer without the extension shows LOD0 alone. Coverage is the fraction of the screen below
// which the next level takes over; the last 0 keeps LOD2 drawn however small.
void addLodNodes(tinygltf::Model& m, const std::array<int, kLodCount>& meshes) {
  const int first = int(m.nodes.size());
  for (int lod = 0; lod < kLodCount; ++lod) {
    tinygltf::Node n;
    n.name = "lod" + std::to_string(lod);
    n.mesh = meshes[std::size_t(lod)];
    n.skin = 0;
    m.nodes.push_back(n);
  }
  tinygltf::Value::Array ids;
  for (int lod = 1; lod < kLodCount; ++lod) ids.emplace_back(first + lod);
  tinygltf::Value::Object ext;
  ext["ids"] = tinygltf::Value(ids);
  m.nodes[std::size_t(first)].extensions["MSFT_lod"] = tinygltf::Value(ext);
  tinygltf::Value::Object extras;
  extras["MSFT_screencoverage"] = tinygltf::Value(
      tinygltf::Value::Array{tinygltf::Value(0.2), tinygltf::Value(0.05), tinygltf::Value(0.0)});
  m.nodes[std::size_t(first)].extras = tinygltf::Value(extras);
  m.extensionsUsed.push_back("MSFT_lod");

  tinygltf::Scene scene;
  scene.name = "humanoid";
  scene.nodes = {kHips, first};
  m.scenes.push_back(scene);
  m.defaultScene = 0;
}

}  // namespace

tinygltf::Model assemble(const HumanoidParams& p, const Skeleton& sk,
                         const std::array<Body, kLodCount>& lods) {
  tinygltf::Model m;
  m.asset.version = "2.0";
  m.asset.generator = "vantage-humanoid";
  Writer w(m);
  addSkeleton(m, w, sk);
  addMaterials(m, p);
  std::array<int, kLodCount> meshes{};
  for (int lod = 0; lod < kLodCount; ++lod)
    meshes[std::size_t(lod)] = addMesh(m, w, lods[std::size_t(lod)], lod);
  addLodNodes(m, meshes);
  if (p.clips) addClips(m);
  m.buffers[0].name = "humanoid";
  return m;
}

// --- clips -----------------------------------------------------------------------------------

namespace {

// One rotation track: a quaternion per key time.
struct Track {
  Joint joint;
  std::vector<glm::quat> keys;
};

glm::quat rot(float degrees, glm::vec3 axis) {
  return glm::angleAxis(degrees * std::numbers::pi_v<float> / 180.0f, axis);
}

void addClip(tinygltf::Model& m, const std::string& name, const std::vector<float>& times,
             const std::vector<Track>& tracks) {
  Writer w(m);
  tinygltf::Animation anim;
  anim.name = name;
  const int timeView = w.view(times.data(), times.size() * sizeof(float), 0);
  const int input = w.accessor(timeView, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR,
                               times.size(), {times.front()}, {times.back()});
  for (const Track& t : tracks) {
    assert(t.keys.size() == times.size());
    std::vector<glm::vec4> xyzw;
    for (const glm::quat& q : t.keys) xyzw.emplace_back(q.x, q.y, q.z, q.w);
    tinygltf::AnimationSampler s;
    s.input = input;
    s.output = w.accessorOf(xyzw, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, 0);
    s.interpolation = "LINEAR";
    anim.samplers.push_back(s);
    tinygltf::AnimationChannel c;
    c.sampler = int(anim.samplers.size() - 1);
    c.target_node = t.joint;
    c.target_path = "rotation";
    anim.channels.push_back(c);
  }
  m.animations.push_back(anim);
}

// Arms lowered from the T-pose (about Z) with the forearms bent forward (about the upper arm's
// Y), mirrored for the right side.
void armTracks(std::vector<Track>& tracks, const std::vector<float>& down,
               const std::vector<float>& elbow) {
  Track ul{kUpperArmL, {}}, ur{kUpperArmR, {}}, ll{kLowerArmL, {}}, lr{kLowerArmR, {}};
  for (std::size_t k = 0; k < down.size(); ++k) {
    ul.keys.push_back(rot(-down[k], {0, 0, 1}));
    ur.keys.push_back(rot(down[k], {0, 0, 1}));
    ll.keys.push_back(rot(-elbow[k], {0, 1, 0}));
    lr.keys.push_back(rot(elbow[k], {0, 1, 0}));
  }
  tracks.insert(tracks.end(), {ul, ur, ll, lr});
}

// "idle": 4 s loop of breathing (chest, shoulders) and a slow arm sway, sampled every 0.5 s.
void addIdle(tinygltf::Model& m) {
  std::vector<float> times, down, elbow;
  Track chest{kChest, {}}, spine{kSpine, {}}, head{kHead, {}};
  Track shoulderL{kShoulderL, {}}, shoulderR{kShoulderR, {}};
  for (int k = 0; k <= 8; ++k) {
    const float t = 0.5f * float(k), phase = std::sin(0.5f * std::numbers::pi_v<float> * t);
    times.push_back(t);
    down.push_back(68.0f + 3.0f * phase);
    elbow.push_back(14.0f + 4.0f * phase);
    chest.keys.push_back(rot(-1.5f * phase, {1, 0, 0}));  // breathing in lifts the chest
    spine.keys.push_back(rot(-0.8f * phase, {1, 0, 0}));
    head.keys.push_back(rot(1.5f * phase, {1, 0, 0}) * rot(4.0f * phase, {0, 1, 0}));
    shoulderL.keys.push_back(rot(1.5f * phase, {0, 0, 1}));
    shoulderR.keys.push_back(rot(-1.5f * phase, {0, 0, 1}));
  }
  std::vector<Track> tracks = {chest, spine, head, shoulderL, shoulderR};
  armTracks(tracks, down, elbow);
  addClip(m, "idle", times, tracks);
}

// "flex": rest → deep bend → rest over 2 s, for looking at elbows, knees, hips and spine.
void addFlex(tinygltf::Model& m) {
  const std::vector<float> times = {0.0f, 1.0f, 2.0f};
  auto bend = [](Joint j, glm::quat q) {
    return Track{j, {glm::quat(1, 0, 0, 0), q, glm::quat(1, 0, 0, 0)}};
  };
  std::vector<Track> tracks = {
      bend(kUpperLegL, rot(-75.0f, {1, 0, 0})), bend(kLowerLegL, rot(95.0f, {1, 0, 0})),
      bend(kUpperLegR, rot(-30.0f, {1, 0, 0})), bend(kLowerLegR, rot(60.0f, {1, 0, 0})),
      bend(kFootL, rot(-20.0f, {1, 0, 0})),     bend(kSpine, rot(15.0f, {1, 0, 0})),
      bend(kChest, rot(10.0f, {1, 0, 0})),      bend(kHead, rot(30.0f, {0, 1, 0}))};
  armTracks(tracks, {0.0f, 60.0f, 0.0f}, {0.0f, 100.0f, 0.0f});
  addClip(m, "flex", times, tracks);
}

}  // namespace

void addClips(tinygltf::Model& m) {
  addIdle(m);
  addFlex(m);
}

}  // namespace vantage::humanoid
