#include "io/viewspace_json.h"

#include <filesystem>
#include <map>

#include <glm/gtc/quaternion.hpp>

#include "anim/ik.h"
#include "asset/gltf_import.h"
#include "core/file.h"
#include "core/text.h"
#include "io/json_read.h"

namespace vantage {
namespace {

using json::Json;

constexpr std::size_t kMaxBaseChain = 64;
constexpr std::uint64_t kMaxViewSpaceBytes = 64ull << 20;  // far above any authored view space
using json::member;
using json::element;

// A joint by name: prefer a node the skin palette uses (mesh nodes may repeat joint names).
std::uint32_t findJoint(const Character& c, const std::string& name) {
  std::uint32_t fallback = kNoIndex;
  for (std::uint32_t i = 0; i < c.nodes.size(); ++i) {
    if (c.nodes[i].name != name) continue;
    for (const PaletteEntry& e : c.palette)
      if (e.node == i) return i;
    if (fallback == kNoIndex) fallback = i;
  }
  return fallback;
}

Result<std::uint32_t> jointByName(const Character& c, const std::string& name,
                                  const std::string& path) {
  const std::uint32_t j = findJoint(c, name);
  if (j == kNoIndex) return Error{path + ": unknown joint " + quoteText(name) + " (not in " + c.sourcePath + ")"};
  return j;
}

// Euler angles in degrees, applied about X, then Y, then Z (extrinsic): q = qz * qy * qx.
glm::quat fromEulerDegrees(const glm::vec3& deg) {
  const glm::vec3 r = glm::radians(deg);
  return glm::angleAxis(r.z, glm::vec3(0, 0, 1)) * glm::angleAxis(r.y, glm::vec3(0, 1, 0)) *
         glm::angleAxis(r.x, glm::vec3(1, 0, 0));
}

Status applyJointOverride(const Json& spec, const std::string& path, Transform& t) {
  VANTAGE_RETURN_IF_ERROR(json::requireObject(spec, path));
  VANTAGE_RETURN_IF_ERROR(json::checkKeys(spec, path, {"rotation", "euler", "translation", "scale"}));
  if (spec.contains("rotation") && spec.contains("euler"))
    return Error{path + ": give either rotation or euler, not both"};
  if (spec.contains("rotation")) {
    VANTAGE_TRY(q, json::toVec4(spec["rotation"], member(path, "rotation")));
    if (glm::length(*q) < 1e-6f) return Error{member(path, "rotation") + ": zero quaternion"};
    const glm::vec4 n = glm::normalize(*q);
    t.rotation = glm::quat(n.w, n.x, n.y, n.z);  // file order x, y, z, w (as glTF)
  }
  if (spec.contains("euler")) {
    VANTAGE_TRY(e, json::toVec3(spec["euler"], member(path, "euler")));
    t.rotation = fromEulerDegrees(*e);
  }
  if (spec.contains("translation")) {
    VANTAGE_TRY(v, json::toVec3(spec["translation"], member(path, "translation")));
    t.translation = *v;
  }
  if (spec.contains("scale")) {
    const Json& s = spec["scale"];
    if (s.is_number()) {
      VANTAGE_TRY(f, json::toFloat(s, member(path, "scale")));
      t.scale = glm::vec3(*f);
    } else {
      VANTAGE_TRY(v, json::toVec3(s, member(path, "scale")));
      t.scale = *v;
    }
    if (t.scale.x <= 0.0f || t.scale.y <= 0.0f || t.scale.z <= 0.0f)
      return Error{member(path, "scale") + ": must be > 0"};
  }
  return Ok{};
}

class PoseBuilder {
 public:
  PoseBuilder(const Json& poses, const Character& c) : poses_(poses), c_(c) {}

  Result<Pose> get(const std::string& name, const std::string& path) {
    if (auto it = done_.find(name); it != done_.end()) return it->second;
    if (!poses_.contains(name)) return Error{path + ": no pose named " + quoteText(name)};
    if (inProgress_.count(name)) return Error{member("poses", name) + ".base: poses form a cycle"};
    // Each base link recurses once: bound the chain so a hostile file cannot exhaust the stack.
    if (inProgress_.size() >= kMaxBaseChain)
      return Error{member("poses", name) + ".base: chain of bases deeper than " +
                   std::to_string(kMaxBaseChain)};
    inProgress_[name] = true;
    auto pose = build(poses_[name], member("poses", name));
    inProgress_.erase(name);
    if (!pose) return pose.error();
    done_[name] = *pose;
    return pose;
  }

 private:
  Result<Pose> build(const Json& spec, const std::string& path);
  Status applyClip(const Json& spec, const std::string& path, Pose& pose);
  Status applyIk(const Json& list, const std::string& path, Pose& pose);

  const Json& poses_;
  const Character& c_;
  std::map<std::string, Pose> done_;
  std::map<std::string, bool> inProgress_;
};

Status PoseBuilder::applyClip(const Json& spec, const std::string& path, Pose& pose) {
  const Json& clip = spec["clip"];
  std::uint32_t index = kNoIndex;
  if (clip.is_string()) {
    index = c_.findClip(clip.get<std::string>());
    if (index == kNoIndex)
      return Error{member(path, "clip") + ": no clip named " + quoteText(clip.get<std::string>())};
  } else {
    if (c_.clips.empty()) return Error{member(path, "clip") + ": the character has no clips"};
    VANTAGE_TRY(i, json::toUint(clip, member(path, "clip"),
                                static_cast<std::uint32_t>(c_.clips.size() - 1)));
    index = *i;
  }
  float time = 0.0f;
  if (spec.contains("time")) {
    VANTAGE_TRY(t, json::toFloat(spec["time"], member(path, "time")));
    time = *t;
  }
  sampleClip(c_, c_.clips[index], time, pose);
  return Ok{};
}

Status PoseBuilder::applyIk(const Json& list, const std::string& path, Pose& pose) {
  VANTAGE_RETURN_IF_ERROR(json::requireArray(list, path));
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string ip = element(path, i);
    const Json& g = list[i];
    VANTAGE_RETURN_IF_ERROR(json::requireObject(g, ip));
    VANTAGE_RETURN_IF_ERROR(json::checkKeys(g, ip, {"end", "target", "pole"}));
    if (!g.contains("end") || !g.contains("target")) return Error{ip + ": needs end and target"};
    VANTAGE_TRY(endName, json::toString(g["end"], member(ip, "end")));
    VANTAGE_TRY(end, jointByName(c_, *endName, member(ip, "end")));
    VANTAGE_TRY(target, json::toVec3(g["target"], member(ip, "target")));
    TwoBoneIkTarget goal{*end, *target, std::nullopt};
    if (g.contains("pole")) {
      VANTAGE_TRY(pole, json::toVec3(g["pole"], member(ip, "pole")));
      goal.pole = *pole;
    }
    if (auto st = solveTwoBoneIk(c_, goal, pose); !st) return Error{ip + ": " + st.error().message};
  }
  return Ok{};
}

Result<Pose> PoseBuilder::build(const Json& spec, const std::string& path) {
  VANTAGE_RETURN_IF_ERROR(json::requireObject(spec, path));
  if (auto st = json::checkKeys(spec, path, {"base", "clip", "time", "joints", "ik", "morphWeights"});
      !st)
    return st.error();
  Pose pose = restPose(c_);
  if (spec.contains("base")) {
    VANTAGE_TRY(baseName, json::toString(spec["base"], member(path, "base")));
    VANTAGE_TRY(base, get(*baseName, member(path, "base")));
    pose = *base;
  }
  if (spec.contains("clip")) {
    VANTAGE_RETURN_IF_ERROR(applyClip(spec, path, pose));
  } else if (spec.contains("time")) {
    return Error{member(path, "time") + ": only meaningful with clip"};
  }
  if (spec.contains("joints")) {
    const Json& joints = spec["joints"];
    const std::string jp = member(path, "joints");
    VANTAGE_RETURN_IF_ERROR(json::requireObject(joints, jp));
    for (auto it = joints.begin(); it != joints.end(); ++it) {
      VANTAGE_TRY(j, jointByName(c_, it.key(), member(jp, it.key())));
      VANTAGE_RETURN_IF_ERROR(applyJointOverride(it.value(), member(jp, it.key()), pose.locals[*j]));
    }
  }
  if (spec.contains("ik")) {
    VANTAGE_RETURN_IF_ERROR(applyIk(spec["ik"], member(path, "ik"), pose));
  }
  if (spec.contains("morphWeights")) {
    const Json& w = spec["morphWeights"];
    const std::string wp = member(path, "morphWeights");
    if (!w.is_array() || w.size() != pose.morphWeights.size())
      return Error{wp + ": expected " + std::to_string(pose.morphWeights.size()) + " numbers"};
    for (std::size_t i = 0; i < w.size(); ++i) {
      VANTAGE_TRY(f, json::toFloat(w[i], element(wp, i)));
      pose.morphWeights[i] = *f;
    }
  }
  return pose;
}

Result<KeyViewDesc> parseKeyView(const Json& v, const std::string& path, PoseBuilder& poses,
                                 std::map<std::string, std::uint32_t>& poseIndex,
                                 ViewSpaceDesc& desc) {
  VANTAGE_RETURN_IF_ERROR(json::requireObject(v, path));
  VANTAGE_RETURN_IF_ERROR(json::checkKeys(v, path, {"id", "lookAt", "direction", "position", "stations"}));
  KeyViewDesc k;
  if (!v.contains("id")) return Error{member(path, "id") + ": required"};
  VANTAGE_TRY(id, json::toString(v["id"], member(path, "id")));
  k.id = *id;
  if (!v.contains("lookAt")) return Error{member(path, "lookAt") + ": required"};
  VANTAGE_TRY(lookAt, json::toVec3(v["lookAt"], member(path, "lookAt")));
  k.lookAt = *lookAt;
  if (v.contains("direction") == v.contains("position"))
    return Error{path + ": give exactly one of direction or position"};
  if (v.contains("direction")) {
    VANTAGE_TRY(d, json::toVec3(v["direction"], member(path, "direction")));
    k.direction = *d;  // buildViewSpace rejects zero length and normalises
  } else {
    VANTAGE_TRY(p, json::toVec3(v["position"], member(path, "position")));
    k.direction = k.lookAt - *p;
    if (glm::length(k.direction) < 1e-6f)
      return Error{member(path, "position") + ": the camera is at the look-at point"};
  }
  if (!v.contains("stations")) return Error{member(path, "stations") + ": required"};
  const Json& stations = v["stations"];
  const std::string sp = member(path, "stations");
  VANTAGE_RETURN_IF_ERROR(json::requireArray(stations, sp));
  for (std::size_t l = 0; l < stations.size(); ++l) {
    const std::string lp = element(sp, l);
    const Json& s = stations[l];
    VANTAGE_RETURN_IF_ERROR(json::requireObject(s, lp));
    VANTAGE_RETURN_IF_ERROR(json::checkKeys(s, lp, {"distance", "pose", "focalLength"}));
    if (!s.contains("distance") || !s.contains("pose")) return Error{lp + ": needs distance and pose"};
    StationDesc station;
    VANTAGE_TRY(d, json::toFloat(s["distance"], member(lp, "distance")));
    station.distance = *d;
    if (s.contains("focalLength")) {
      VANTAGE_TRY(f, json::toFloat(s["focalLength"], member(lp, "focalLength")));
      station.focalLength = *f;
    }
    VANTAGE_TRY(poseName, json::toString(s["pose"], member(lp, "pose")));
    if (!poseIndex.count(*poseName)) {
      VANTAGE_TRY(pose, poses.get(*poseName, member(lp, "pose")));
      poseIndex[*poseName] = static_cast<std::uint32_t>(desc.poses.size());
      desc.poses.push_back(*pose);
      desc.poseNames.push_back(*poseName);
    }
    station.pose = poseIndex[*poseName];
    k.stations.push_back(station);
  }
  return k;
}

Status parseStencilDefaults(const Json& doc, StencilOptions& out) {
  if (!doc.contains("stencil")) return Ok{};
  const Json& s = doc["stencil"];
  VANTAGE_RETURN_IF_ERROR(json::requireObject(s, "stencil"));
  VANTAGE_RETURN_IF_ERROR(json::checkKeys(s, "stencil", {"r", "weights"}));
  if (s.contains("r")) {
    VANTAGE_TRY(r, json::toUint(s["r"], "stencil.r", kMaxStencilKeys));
    if (*r < 1) return Error{"stencil.r: must be >= 1"};
    out.r = *r;
  }
  if (s.contains("weights")) {
    VANTAGE_TRY(name, json::toString(s["weights"], "stencil.weights"));
    VANTAGE_TRY(mode, parseWeightingMode(*name));
    out.mode = *mode;
  }
  return Ok{};
}

Result<LoadedViewSpace> parseDocument(const Json& doc, std::shared_ptr<const Character> character) {
  VANTAGE_RETURN_IF_ERROR(json::requireObject(doc, ""));
  if (auto st = json::checkKeys(doc, "", {"$schema", "format", "version", "character", "timeScale",
                                          "stencil", "poses", "samples"});
      !st)
    return st.error();
  if (!doc.contains("format") || doc["format"] != "vantage-viewspace")
    return Error{"format: must be \"vantage-viewspace\""};
  if (!doc.contains("version") || doc["version"] != 1) return Error{"version: must be 1"};
  ViewSpaceDesc desc;
  desc.jointCount = static_cast<std::uint32_t>(character->nodes.size());
  desc.morphWeightCount = character->morphWeightCount;
  if (doc.contains("timeScale")) {
    VANTAGE_TRY(s, json::toFloat(doc["timeScale"], "timeScale"));
    desc.timeScale = *s;
  }
  LoadedViewSpace out;
  VANTAGE_RETURN_IF_ERROR(parseStencilDefaults(doc, out.stencil));
  static const Json kNoPoses = Json::object();
  const Json& posesJson = doc.contains("poses") ? doc["poses"] : kNoPoses;
  VANTAGE_RETURN_IF_ERROR(json::requireObject(posesJson, "poses"));
  PoseBuilder poses(posesJson, *character);
  std::map<std::string, std::uint32_t> poseIndex;

  if (!doc.contains("samples")) return Error{"samples: required"};
  const Json& samples = doc["samples"];
  VANTAGE_RETURN_IF_ERROR(json::requireArray(samples, "samples"));
  for (std::size_t s = 0; s < samples.size(); ++s) {
    const std::string sp = element("samples", s);
    const Json& sample = samples[s];
    VANTAGE_RETURN_IF_ERROR(json::requireObject(sample, sp));
    VANTAGE_RETURN_IF_ERROR(json::checkKeys(sample, sp, {"time", "views"}));
    ViewSampleDesc sd;
    if (sample.contains("time")) {
      VANTAGE_TRY(t, json::toFloat(sample["time"], member(sp, "time")));
      sd.time = *t;
    }
    if (!sample.contains("views")) return Error{member(sp, "views") + ": required"};
    const Json& views = sample["views"];
    VANTAGE_RETURN_IF_ERROR(json::requireArray(views, member(sp, "views")));
    for (std::size_t v = 0; v < views.size(); ++v) {
      VANTAGE_TRY(k, parseKeyView(views[v], element(member(sp, "views"), v), poses, poseIndex, desc));
      sd.views.push_back(std::move(k).value());
    }
    desc.samples.push_back(std::move(sd));
  }
  // Every pose is checked, used or not: a typo in one that no station uses is still an error.
  for (auto it = posesJson.begin(); it != posesJson.end(); ++it)
    VANTAGE_RETURN_IF_ERROR(poses.get(it.key(), member("poses", it.key())));
  VANTAGE_TRY(vs, buildViewSpace(std::move(desc)));
  if (auto st = checkStencilOptions(*vs, out.stencil); !st) return Error{"stencil: " + st.error().message};
  out.character = std::move(character);
  out.viewSpace = std::move(vs).value();
  return out;
}

}  // namespace

Result<WeightingMode> parseWeightingMode(const std::string& text) {
  if (text == "continuous") return WeightingMode::kContinuous;
  if (text == "barycentric") return WeightingMode::kBarycentric;
  if (text == "inverse-distance") return WeightingMode::kPlainInverseDistance;
  return Error{quoteText(text) + ": expected continuous, barycentric or inverse-distance"};
}

const char* weightingModeName(WeightingMode mode) {
  switch (mode) {
    case WeightingMode::kContinuous: return "continuous";
    case WeightingMode::kBarycentric: return "barycentric";
    case WeightingMode::kPlainInverseDistance: return "inverse-distance";
  }
  return "?";
}

Result<LoadedViewSpace> parseViewSpace(const std::string& text, const std::string& name,
                                       std::shared_ptr<const Character> character) {
  VANTAGE_TRY(doc, json::parse(text, name));
  auto loaded = parseDocument(*doc, std::move(character));
  if (!loaded) return Error{name + ": " + loaded.error().message};
  return loaded;
}

Result<LoadedViewSpace> loadViewSpace(const std::string& path, const ViewSpaceLoadOptions& options) {
  VANTAGE_TRY(bytes, readFile(path));
  if (bytes->empty()) return Error{path + ": empty file"};
  if (bytes->size() > kMaxViewSpaceBytes) return Error{path + ": larger than 64 MiB"};
  const std::string text(bytes->begin(), bytes->end());
  VANTAGE_TRY(doc, json::parse(text, path));
  if (!doc->is_object() || !doc->contains("character") || !(*doc)["character"].is_string())
    return Error{path + ": character: required (a glTF file relative to this file)"};
  const std::string folder = std::filesystem::path(path).parent_path().string();
  const std::string root = options.assetRoot.empty() ? folder : options.assetRoot;
  auto resolved = resolveWithin(root, folder, (*doc)["character"].get<std::string>());
  if (!resolved) return Error{path + ": character: " + resolved.error().message};
  VANTAGE_TRY(character, importGltf(*resolved));
  auto loaded = parseDocument(*doc, std::make_shared<const Character>(std::move(character).value()));
  if (!loaded) return Error{path + ": " + loaded.error().message};
  return loaded;
}

}  // namespace vantage
