#include "io/scene_json.h"

#include <filesystem>
#include <map>

#include "asset/gltf_import.h"
#include "core/file.h"
#include "core/text.h"
#include "crowd/placement.h"
#include "io/json_read.h"
#include "io/viewspace_json.h"

namespace vantage {
namespace {

using json::Json;
using json::element;
using json::member;

constexpr std::uint32_t kMaxCharacters = 500000;
constexpr float kMaxDepthRange = 1e6f;  // far / near

Result<std::vector<Archetype>> parseArchetypes(const Json& doc, const std::string& folder,
                                               const std::string& root,
                                               std::map<std::string, std::uint32_t>& names) {
  if (!doc.contains("archetypes")) return Error{"archetypes: required"};
  const Json& list = doc["archetypes"];
  VANTAGE_RETURN_IF_ERROR(json::requireArray(list, "archetypes"));
  if (list.empty()) return Error{"archetypes: needs at least one archetype"};
  std::vector<Archetype> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string p = element("archetypes", i);
    VANTAGE_RETURN_IF_ERROR(json::requireObject(list[i], p));
    VANTAGE_RETURN_IF_ERROR(json::checkKeys(list[i], p, {"name", "viewSpace"}));
    if (!list[i].contains("name") || !list[i].contains("viewSpace"))
      return Error{p + ": needs name and viewSpace"};
    VANTAGE_TRY(name, json::toString(list[i]["name"], member(p, "name")));
    if (names.count(*name)) return Error{member(p, "name") + ": " + quoteText(*name) + " is used twice"};
    VANTAGE_TRY(file, json::toString(list[i]["viewSpace"], member(p, "viewSpace")));
    VANTAGE_TRY(resolved, resolveWithin(root, folder, *file));
    ViewSpaceLoadOptions vo;
    vo.assetRoot = root;
    auto loaded = loadViewSpace(*resolved, vo);
    if (!loaded) return Error{member(p, "viewSpace") + ": " + loaded.error().message};
    auto vs = std::make_shared<const ViewSpace>(std::move(loaded->viewSpace));
    auto a = makeArchetype(loaded->character, vs, loaded->stencil);
    if (!a) return Error{member(p, "viewSpace") + ": " + a.error().message};
    names[*name] = std::uint32_t(out.size());
    out.push_back(std::move(a).value());
  }
  return out;
}

Status parseStadium(const Json& doc, const std::string& folder, const std::string& root, Scene& scene) {
  if (!doc.contains("stadium")) return Ok{};
  const Json& s = doc["stadium"];
  VANTAGE_RETURN_IF_ERROR(json::requireObject(s, "stadium"));
  VANTAGE_RETURN_IF_ERROR(json::checkKeys(s, "stadium", {"rows", "file"}));
  StadiumOptions& o = scene.stadiumOptions;
  o.innerRadiusX = scene.layout.innerRadiusX;
  o.innerRadiusZ = scene.layout.innerRadiusZ;
  o.rowDepth = scene.layout.rowDepth;
  o.rowRise = scene.layout.rowRise;
  o.seatWidth = scene.layout.seatWidth;
  if (s.contains("rows")) {
    VANTAGE_TRY(r, json::toUint(s["rows"], "stadium.rows", 2000));
    o.rows = *r;
  }
  VANTAGE_RETURN_IF_ERROR(validateStadium(o));
  if (s.contains("file")) {  // the user's own stands: seats found by the same ray casts
    VANTAGE_TRY(file, json::toString(s["file"], "stadium.file"));
    VANTAGE_TRY(resolved, resolveWithin(root, folder, *file));
    auto c = importGltf(*resolved, {false});
    if (!c) return Error{"stadium.file: " + c.error().message};
    scene.stadium = std::move(c).value();
  } else {  // seats on the steps; drawn in relief
    scene.seatSurface = buildStadium(o);
    scene.stadium = buildStadiumRelief(o);
  }
  scene.hasStadium = true;
  return Ok{};
}

// "crowd.mix": {"name": weight, ...}, positive integer weights: the proportions in which seats
// take the named archetypes (others: none).
Status parseMix(const Json& mix, const std::map<std::string, std::uint32_t>& names, StadiumGridOptions& o) {
  VANTAGE_RETURN_IF_ERROR(json::requireObject(mix, "crowd.mix"));
  if (mix.empty()) return Error{"crowd.mix: needs at least one archetype"};
  o.archetypeWeights.assign(names.size(), 0);
  for (auto it = mix.begin(); it != mix.end(); ++it) {
    const std::string p = member("crowd.mix", it.key());
    const auto found = names.find(it.key());
    if (found == names.end()) {
      std::string known;
      for (const auto& [name, index] : names) known += (known.empty() ? "" : ", ") + name;
      return Error{p + ": unknown archetype (the scene's archetypes: " + known + ")"};
    }
    VANTAGE_TRY(w, json::toUint(it.value(), p, 1000));
    if (*w == 0) return Error{p + ": weight must be >= 1"};
    o.archetypeWeights[found->second] = *w;
  }
  return Ok{};
}

Status parseCrowd(const Json& doc, const std::map<std::string, std::uint32_t>& names, StadiumGridOptions& o) {
  if (!doc.contains("crowd")) return Error{"crowd: required"};
  const Json& c = doc["crowd"];
  VANTAGE_RETURN_IF_ERROR(json::requireObject(c, "crowd"));
  VANTAGE_RETURN_IF_ERROR(json::checkKeys(c, "crowd", {"layout", "characters", "innerRadius", "rowDepth",
                                                       "rowRise", "seatWidth", "seed", "mapping", "mix"}));
  if (c.contains("mix")) VANTAGE_RETURN_IF_ERROR(parseMix(c["mix"], names, o));
  if (c.contains("layout") && c["layout"] != "stadiumGrid" && c["layout"] != "stadium")
    return Error{"crowd.layout: must be \"stadium\" (seats on the stands) or \"stadiumGrid\""};
  if (c.contains("characters")) {
    VANTAGE_TRY(n, json::toUint(c["characters"], "crowd.characters", kMaxCharacters));
    if (*n == 0) return Error{"crowd.characters: must be >= 1"};
    o.characters = *n;
  }
  // The keys that shape the stands take the stands' limits (kStadiumLimits), whichever layout.
  const StadiumLimits& l = kStadiumLimits;
  auto within = [&](const Json& value, const std::string& path, float lo, float hi, bool closedLo) -> Result<float> {
    VANTAGE_TRY(v, json::toFloat(value, path));
    if (!(closedLo ? *v >= lo : *v > lo) || !(*v < hi))
      return Error{path + ": must be in " + (closedLo ? "[" : "(") + json::number(lo) + ", " + json::number(hi) + ")"};
    return *v;
  };
  if (c.contains("innerRadius")) {
    const Json& r = c["innerRadius"];
    if (!r.is_array() || r.size() != 2) return Error{"crowd.innerRadius: expected [x, z]"};
    VANTAGE_TRY(x, within(r[0], "crowd.innerRadius[0]", l.innerRadiusMin, l.innerRadiusMax, false));
    VANTAGE_TRY(z, within(r[1], "crowd.innerRadius[1]", l.innerRadiusMin, l.innerRadiusMax, false));
    o.innerRadiusX = *x;
    o.innerRadiusZ = *z;
  }
  if (c.contains("rowDepth")) {
    VANTAGE_TRY(v, within(c["rowDepth"], "crowd.rowDepth", l.rowDepthMin, l.rowDepthMax, false));
    o.rowDepth = *v;
  }
  if (c.contains("seatWidth")) {
    VANTAGE_TRY(v, within(c["seatWidth"], "crowd.seatWidth", l.seatWidthMin, l.seatWidthMax, false));
    o.seatWidth = *v;
  }
  if (c.contains("rowRise")) {
    VANTAGE_TRY(v, within(c["rowRise"], "crowd.rowRise", l.rowRiseMin, l.rowRiseMax, true));
    o.rowRise = *v;
  }
  if (c.contains("seed")) {
    VANTAGE_TRY(v, json::toUint(c["seed"], "crowd.seed", 0xFFFFFFFFu));
    o.seed = *v;
  }
  if (c.contains("mapping")) {
    const Json& m = c["mapping"];
    VANTAGE_RETURN_IF_ERROR(json::requireObject(m, "crowd.mapping"));
    VANTAGE_RETURN_IF_ERROR(json::checkKeys(m, "crowd.mapping", {"kind", "width"}));
    VANTAGE_TRY(kind, json::toString(m.value("kind", Json("wave")), "crowd.mapping.kind"));
    if (*kind == "wave") o.mapping = MappingKind::kWave;
    else if (*kind == "rigid") o.mapping = MappingKind::kRigid;
    else return Error{"crowd.mapping.kind: " + quoteText(*kind) + ": expected wave or rigid"};
    if (m.contains("width")) {
      VANTAGE_TRY(w, json::toFloat(m["width"], "crowd.mapping.width"));
      if (*w <= 0.0f || *w > 6.2832f) return Error{"crowd.mapping.width: must be in (0, 2 pi] radians"};
      o.waveWidth = *w;
    }
  }
  return Ok{};
}

Status parseCamera(const Json& doc, Scene& scene) {
  if (!doc.contains("camera")) return Error{"camera: required"};
  const Json& c = doc["camera"];
  VANTAGE_RETURN_IF_ERROR(json::requireObject(c, "camera"));
  VANTAGE_RETURN_IF_ERROR(json::checkKeys(c, "camera", {"fovY", "near", "far", "keys"}));
  if (c.contains("fovY")) {
    VANTAGE_TRY(v, json::toFloat(c["fovY"], "camera.fovY"));
    if (*v < 1.0f || *v > 170.0f) return Error{"camera.fovY: must be in [1, 170] degrees"};
    scene.fovYDegrees = *v;
  }
  if (c.contains("near")) {
    VANTAGE_TRY(v, json::toFloat(c["near"], "camera.near"));
    scene.nearPlane = *v;
  }
  if (c.contains("far")) {
    VANTAGE_TRY(v, json::toFloat(c["far"], "camera.far"));
    scene.farPlane = *v;
  }
  // A depth range wider than a million to one leaves the depth buffer nothing to tell surfaces
  // apart with (and a far plane beyond float range breaks the projection).
  if (!(scene.nearPlane > 0.0f) || !(scene.farPlane > scene.nearPlane) ||
      !(scene.farPlane <= kMaxDepthRange * scene.nearPlane))
    return Error{"camera: needs 0 < near < far <= 1e6 * near"};
  if (!c.contains("keys")) return Error{"camera.keys: required"};
  const Json& keys = c["keys"];
  VANTAGE_RETURN_IF_ERROR(json::requireArray(keys, "camera.keys"));
  std::vector<CameraKey> out;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const std::string p = element("camera.keys", i);
    VANTAGE_RETURN_IF_ERROR(json::requireObject(keys[i], p));
    VANTAGE_RETURN_IF_ERROR(json::checkKeys(keys[i], p, {"time", "position", "lookAt"}));
    if (!keys[i].contains("time") || !keys[i].contains("position") || !keys[i].contains("lookAt"))
      return Error{p + ": needs time, position and lookAt"};
    VANTAGE_TRY(t, json::toFloat(keys[i]["time"], member(p, "time")));
    VANTAGE_TRY(pos, json::toVec3(keys[i]["position"], member(p, "position")));
    VANTAGE_TRY(look, json::toVec3(keys[i]["lookAt"], member(p, "lookAt")));
    auto cam = cameraLookingAt(*pos, *look);
    if (!cam) return Error{p + ": " + cam.error().message};
    out.push_back({*t, *cam});
  }
  auto path = CameraPath::create(std::move(out));
  if (!path) return Error{"camera." + path.error().message};
  scene.cameraPath = std::move(path).value();
  return Ok{};
}

Status parseRender(const Json& doc, Scene& scene) {
  if (!doc.contains("render")) return Ok{};
  const Json& r = doc["render"];
  VANTAGE_RETURN_IF_ERROR(json::requireObject(r, "render"));
  VANTAGE_RETURN_IF_ERROR(json::checkKeys(r, "render", {"size", "frames", "fps", "lodPixels", "farPose"}));
  if (r.contains("size")) {
    const Json& s = r["size"];
    if (!s.is_array() || s.size() != 2) return Error{"render.size: expected [width, height]"};
    VANTAGE_TRY(w, json::toUint(s[0], "render.size[0]", 8192));
    VANTAGE_TRY(h, json::toUint(s[1], "render.size[1]", 8192));
    if (*w < 16 || *h < 16) return Error{"render.size: each side in [16, 8192]"};
    scene.width = *w;
    scene.height = *h;
  }
  if (r.contains("frames")) {
    VANTAGE_TRY(f, json::toUint(r["frames"], "render.frames", 100000));
    if (*f == 0) return Error{"render.frames: must be >= 1"};
    scene.frames = *f;
  }
  if (r.contains("fps")) {
    VANTAGE_TRY(f, json::toFloat(r["fps"], "render.fps"));
    if (*f <= 0.0f || *f > 1000.0f) return Error{"render.fps: must be in (0, 1000]"};
    scene.fps = *f;
  }
  if (r.contains("lodPixels")) {
    const Json& l = r["lodPixels"];
    if (!l.is_array() || l.size() != 2) return Error{"render.lodPixels: expected [full mesh, simplified mesh]"};
    for (std::size_t k = 0; k < 2; ++k) {
      const std::string path = "render.lodPixels[" + std::to_string(k) + "]";
      VANTAGE_TRY(px, json::toFloat(l[k], path));
      if (!(*px >= 0.0f && *px <= 100000.0f)) return Error{path + ": must be in [0, 100000] pixels"};
      scene.lod.pixels[k] = *px;
    }
    if (scene.lod.pixels[0] < scene.lod.pixels[1])
      return Error{"render.lodPixels: the full mesh's threshold must be >= the simplified mesh's"};
  }
  if (r.contains("farPose")) {
    VANTAGE_TRY(name, json::toString(r["farPose"], "render.farPose"));
    if (*name == "wave-poses") scene.farPose = FarPose::kWavePoses;
    else if (*name == "key-pose") scene.farPose = FarPose::kKeyPose;
    else return Error{"render.farPose: expected \"wave-poses\" or \"key-pose\", got " + quoteText(*name)};
  }
  return Ok{};
}

// "lights": the sun (direction, colour, intensity, shadows), ambient and sky colours.
Status parseLights(const Json& doc, Lighting& l) {
  if (!doc.contains("lights")) return Ok{};
  const Json& j = doc["lights"];
  VANTAGE_RETURN_IF_ERROR(json::requireObject(j, "lights"));
  VANTAGE_RETURN_IF_ERROR(json::checkKeys(j, "lights", {"sun", "ambient", "skyAmbient", "skyHorizon", "skyZenith"}));
  auto color = [](const Json& parent, const std::string& parentPath, const char* key, glm::vec3& out) -> Status {
    if (!parent.contains(key)) return Ok{};
    const std::string path = json::member(parentPath, key);
    VANTAGE_TRY(c, json::toVec3(parent[key], path));
    if (glm::any(glm::lessThan(*c, glm::vec3(0.0f))) || glm::any(glm::greaterThan(*c, glm::vec3(16.0f))))
      return Error{path + ": each component must be in [0, 16]"};
    out = *c;
    return Ok{};
  };
  VANTAGE_RETURN_IF_ERROR(color(j, "lights", "ambient", l.ambient));
  VANTAGE_RETURN_IF_ERROR(color(j, "lights", "skyAmbient", l.sky));
  VANTAGE_RETURN_IF_ERROR(color(j, "lights", "skyHorizon", l.skyHorizon));
  VANTAGE_RETURN_IF_ERROR(color(j, "lights", "skyZenith", l.skyZenith));
  if (!j.contains("sun")) return Ok{};
  const Json& s = j["sun"];
  VANTAGE_RETURN_IF_ERROR(json::requireObject(s, "lights.sun"));
  VANTAGE_RETURN_IF_ERROR(json::checkKeys(s, "lights.sun", {"direction", "color", "intensity", "shadows",
                                                           "shadowMapSize", "shadowStrength", "shadowPixels"}));
  if (s.contains("direction")) {
    VANTAGE_TRY(d, json::toVec3(s["direction"], "lights.sun.direction"));
    if (!(d->y < 0.0f))
      return Error{"lights.sun.direction: must point down (y < 0): it is the direction the light travels"};
    l.direction = glm::normalize(*d);
  }
  VANTAGE_RETURN_IF_ERROR(color(s, "lights.sun", "color", l.color));
  if (s.contains("intensity")) {
    VANTAGE_TRY(v, json::toFloat(s["intensity"], "lights.sun.intensity"));
    if (*v < 0.0f || *v > 100.0f) return Error{"lights.sun.intensity: must be in [0, 100]"};
    l.intensity = *v;
  }
  if (s.contains("shadows")) {
    if (!s["shadows"].is_boolean()) return Error{"lights.sun.shadows: expected true or false"};
    l.shadows = s["shadows"].get<bool>();
  }
  if (s.contains("shadowMapSize")) {
    VANTAGE_TRY(v, json::toUint(s["shadowMapSize"], "lights.sun.shadowMapSize", 8192));
    if (*v < 256) return Error{"lights.sun.shadowMapSize: must be in [256, 8192]"};
    l.shadowMapSize = *v;
  }
  if (s.contains("shadowStrength")) {
    VANTAGE_TRY(v, json::toFloat(s["shadowStrength"], "lights.sun.shadowStrength"));
    if (*v < 0.0f || *v > 1.0f) return Error{"lights.sun.shadowStrength: must be in [0, 1]"};
    l.shadowStrength = *v;
  }
  if (s.contains("shadowPixels")) {
    VANTAGE_TRY(v, json::toFloat(s["shadowPixels"], "lights.sun.shadowPixels"));
    if (!(*v >= 0.0f && *v <= 100000.0f)) return Error{"lights.sun.shadowPixels: must be in [0, 100000] pixels"};
    l.shadowPixels = *v;
  }
  return Ok{};
}

}  // namespace

GlobalCamera Scene::camera(float t) const {
  const ViewCamera c = cameraPath.evaluate(t);
  GlobalCamera g;
  g.position = c.position();
  g.lookAt = c.lookAt;
  g.fovYDegrees = fovYDegrees;
  g.nearPlane = nearPlane;
  g.farPlane = farPlane;
  g.time = t;
  return g;
}

Status layoutCrowd(Scene& scene, std::uint32_t characters) {
  scene.layout.characters = characters;
  if (!scene.hasStadium) {
    fillStadiumGrid(scene.crowd, scene.layout);
    return Ok{};
  }
  VANTAGE_TRY(seats, placeOnStadium(scene.seatSurface ? *scene.seatSurface : scene.stadium,
                                     seatCandidates(scene.stadiumOptions)));
  if (seats->size() < characters)
    return Error{"crowd.characters: " + std::to_string(characters) + " characters but the stadium has " +
                 std::to_string(seats->size()) + " seats (add stadium.rows)"};
  // Take seats evenly over the whole bowl, then the same variety as the grid.
  StadiumGridOptions grid = scene.layout;
  fillStadiumGrid(scene.crowd, grid);  // tint, scale, phase, mapping per instance
  for (std::uint32_t i = 0; i < characters; ++i) {
    const Seat& s = (*seats)[std::size_t(std::uint64_t(i) * seats->size() / characters)];
    scene.crowd.instances[i].position = s.position;
    scene.crowd.instances[i].yaw = s.yaw;
  }
  return Ok{};
}

constexpr std::size_t kMaxSceneBytes = 64u << 20;

Result<DocumentKind> documentKind(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  const bool json = ext.size() == 5 && endsWithIgnoringCase(ext, ".json");
  if (!json) {
    VANTAGE_RETURN_IF_ERROR(checkReadableFile(path));
    return DocumentKind::kCharacter;
  }
  VANTAGE_TRY(bytes, readFile(path));
  if (bytes->empty()) return Error{path + ": empty file"};
  if (bytes->size() > kMaxSceneBytes) return Error{path + ": larger than 64 MiB"};
  VANTAGE_TRY(doc, json::parse(std::string(bytes->begin(), bytes->end()), path));
  return doc->is_object() && doc->value("format", Json()) == "vantage-scene" ? DocumentKind::kScene
                                                                            : DocumentKind::kViewSpace;
}

Result<Scene> loadScene(const std::string& path, const SceneLoadOptions& options) {
  VANTAGE_TRY(bytes, readFile(path));
  if (bytes->empty()) return Error{path + ": empty file"};
  if (bytes->size() > kMaxSceneBytes) return Error{path + ": larger than 64 MiB"};
  return parseScene(std::string(bytes->begin(), bytes->end()), path, options);
}

Result<Scene> parseScene(const std::string& text, const std::string& path, const SceneLoadOptions& options) {
  VANTAGE_TRY(doc, json::parse(text, path));
  auto fail = [&](const Error& e) { return Error{path + ": " + e.message}; };
  if (auto st = json::requireObject(*doc, ""); !st) return fail(st.error());
  if (auto st = json::checkKeys(*doc, "", {"$schema", "format", "version", "archetypes", "crowd",
                                           "stadium", "camera", "lights", "render"});
      !st)
    return fail(st.error());
  if (doc->value("format", Json()) != "vantage-scene") return fail(Error{"format: must be \"vantage-scene\""});
  if (doc->value("version", Json()) != 1) return fail(Error{"version: must be 1"});
  const std::string folder = std::filesystem::path(path).parent_path().string();
  const std::string root = options.assetRoot.empty() ? folder : options.assetRoot;
  Scene scene;
  std::map<std::string, std::uint32_t> names;
  auto archetypes = parseArchetypes(*doc, folder, root, names);
  if (!archetypes) return fail(archetypes.error());
  scene.crowd.archetypes = std::move(archetypes).value();
  if (auto st = parseCrowd(*doc, names, scene.layout); !st) return fail(st.error());
  const bool stadiumLayout = (*doc)["crowd"].value("layout", Json("stadiumGrid")) == "stadium";
  if (stadiumLayout && !doc->contains("stadium"))
    return fail(Error{"stadium: required by crowd.layout \"stadium\""});
  if (auto st = parseStadium(*doc, folder, root, scene); !st) return fail(st.error());
  if (auto st = parseCamera(*doc, scene); !st) return fail(st.error());
  if (auto st = parseLights(*doc, scene.lighting); !st) return fail(st.error());
  if (auto st = parseRender(*doc, scene); !st) return fail(st.error());
  if (auto st = layoutCrowd(scene, options.characters ? options.characters : scene.layout.characters); !st)
    return fail(st.error());
  return scene;
}

}  // namespace vantage
