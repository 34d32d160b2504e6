// `vantage stadium --out stadium.glb`: the procedural stands written as glTF, so a scene can use
// them through `stadium.file` like any user's stadium (and a user can start from them).
#include <cstdio>
#include <cstring>

#include <tiny_gltf.h>

#include "app.h"
#include "cli.h"
#include "commands.h"
#include "crowd/stadium.h"
#include "humanoid/humanoid.h"

namespace vantage::cli {
namespace {

template <class T>
int appendView(tinygltf::Model& m, const std::vector<T>& data, int target) {
  tinygltf::Buffer& b = m.buffers[0];
  const std::size_t offset = b.data.size();
  b.data.resize(offset + data.size() * sizeof(T));
  std::memcpy(b.data.data() + offset, data.data(), data.size() * sizeof(T));
  tinygltf::BufferView v;
  v.buffer = 0;
  v.byteOffset = offset;
  v.byteLength = data.size() * sizeof(T);
  v.target = target;
  m.bufferViews.push_back(v);
  return int(m.bufferViews.size() - 1);
}

int appendAccessor(tinygltf::Model& m, int view, int component, int type, std::size_t count) {
  tinygltf::Accessor a;
  a.bufferView = view;
  a.componentType = component;
  a.type = type;
  a.count = count;
  m.accessors.push_back(a);
  return int(m.accessors.size() - 1);
}

// A static Character (one node, rigid) as a glTF document: positions, normals, indices, one
// material per primitive.
tinygltf::Model toGltf(const Character& c) {
  tinygltf::Model m;
  m.asset.version = "2.0";
  m.asset.generator = "vantage stadium";
  m.buffers.resize(1);
  std::vector<float> pos, nrm;
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  for (const Vertex& v : c.vertices) {
    pos.insert(pos.end(), {v.position.x, v.position.y, v.position.z});
    nrm.insert(nrm.end(), {v.normal.x, v.normal.y, v.normal.z});
    lo = glm::min(lo, v.position);
    hi = glm::max(hi, v.position);
  }
  const int position = appendAccessor(m, appendView(m, pos, TINYGLTF_TARGET_ARRAY_BUFFER),
                                      TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, c.vertices.size());
  m.accessors[position].minValues = {lo.x, lo.y, lo.z};
  m.accessors[position].maxValues = {hi.x, hi.y, hi.z};
  const int normal = appendAccessor(m, appendView(m, nrm, TINYGLTF_TARGET_ARRAY_BUFFER),
                                    TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, c.vertices.size());
  tinygltf::Mesh mesh;
  for (const Primitive& p : c.primitives) {
    std::vector<std::uint32_t> idx(c.indices.begin() + p.firstIndex, c.indices.begin() + p.firstIndex + p.indexCount);
    tinygltf::Primitive prim;
    prim.attributes["POSITION"] = position;
    prim.attributes["NORMAL"] = normal;
    prim.indices = appendAccessor(m, appendView(m, idx, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
                                  TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, idx.size());
    prim.material = int(p.material);
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    mesh.primitives.push_back(prim);
  }
  m.meshes.push_back(mesh);
  for (const Material& mat : c.materials) {
    tinygltf::Material g;
    g.name = mat.name;
    g.pbrMetallicRoughness.baseColorFactor = {mat.baseColorFactor.r, mat.baseColorFactor.g,
                                              mat.baseColorFactor.b, mat.baseColorFactor.a};
    g.pbrMetallicRoughness.metallicFactor = 0.0;
    m.materials.push_back(g);
  }
  tinygltf::Node node;
  node.name = "stadium";
  node.mesh = 0;
  m.nodes.push_back(node);
  m.scenes.push_back({});
  m.scenes[0].nodes = {0};
  m.defaultScene = 0;
  return m;
}

}  // namespace

int runStadium(int argc, char** argv) {
  auto args = parse(argc, argv, 2, {"--out", "--rows", "--inner-radius", "--row-depth", "--row-rise"}, {});
  auto usage = [](const std::string& m) {
    return usageError("stadium", m);
  };
  if (!args) return usage(args.error().message);
  auto out = args->get("--out");
  if (!out || !args->positional.empty()) return usage("expected --out FILE.glb|FILE.gltf");
  StadiumOptions o;
  if (auto v = args->get("--rows")) {
    auto r = parseUint("--rows", *v, 1, 2000);
    if (!r) return usage(r.error().message);
    o.rows = *r;
  }
  if (auto v = args->get("--inner-radius")) {  // "X,Z"
    auto p = parseVec3("--inner-radius", *v + ",0");
    if (!p) return usage("--inner-radius: expected X,Z");
    o.innerRadiusX = p->x;
    o.innerRadiusZ = p->y;
  }
  if (auto v = args->get("--row-depth")) {
    auto f = parseFloat("--row-depth", *v);
    if (!f) return usage(f.error().message);
    o.rowDepth = *f;
  }
  if (auto v = args->get("--row-rise")) {
    auto f = parseFloat("--row-rise", *v);
    if (!f) return usage(f.error().message);
    o.rowRise = *f;
  }
  if (auto st = validateStadium(o); !st) return inputError(st.error());
  const Character stadium = buildStadium(o);
  if (auto st = humanoid::write(toGltf(stadium), *out); !st)
    return inputError(st.error());
  std::fprintf(stderr, "wrote %s: %u rows, %zu triangles\n", out->c_str(), o.rows, stadium.indices.size() / 3);
  return kExitOk;
}

}  // namespace vantage::cli
