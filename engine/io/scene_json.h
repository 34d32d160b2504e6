// Crowd scenes as JSON files (docs/SCENE.md, schema docs/scene.schema.json): the archetypes'
// view spaces, the crowd layout and path mapping, the global camera's keyframes and render
// settings. Referenced files resolve relative to the scene and stay inside its folder (or
// --asset-root). Errors: "FILE: JSON.PATH: problem".
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/lighting.h"
#include "core/result.h"
#include "crowd/crowd.h"
#include "crowd/far_poses.h"
#include "crowd/reference.h"
#include "crowd/scenes.h"
#include "crowd/stadium.h"
#include "viewspace/camera_path.h"

namespace vantage {

struct Scene {
  Crowd crowd;                  // archetypes loaded, instances laid out
  StadiumGridOptions layout;    // what laid them out (the grid, or the stadium's rows)
  // "stadium" layout: the stands the crowd sits on (procedural or the scene's own glTF), drawn
  // with the crowd; the crowd was placed by ray casts onto it, or onto `seatSurface` when that
  // is set: the procedural stands' steps, whose relief (buildStadiumRelief) `stadium` then is.
  bool hasStadium = false;
  Character stadium;
  std::optional<Character> seatSurface;
  StadiumOptions stadiumOptions;
  CameraPath cameraPath;        // the global camera: look-at, direction, distance over time
  float fovYDegrees = 60.0f, nearPlane = 0.5f, farPlane = 400.0f;
  std::uint32_t width = 1280, height = 720, frames = 240;
  float fps = 30.0f;
  LodThresholds lod;            // "render.lodPixels"
  FarPose farPose = FarPose::kWavePoses;  // "render.farPose"
  Lighting lighting;            // "lights"

  // The global camera at runtime t.
  GlobalCamera camera(float t) const;
  float duration() const { return cameraPath.endTime() - cameraPath.startTime(); }
};

struct SceneLoadOptions {
  std::string assetRoot;              // "" = the scene file's folder
  std::uint32_t characters = 0;       // > 0 overrides crowd.characters
};

Result<Scene> loadScene(const std::string& path, const SceneLoadOptions& options = {});
// A scene from its text, as if read from `path` (its references resolve from path's folder).
Result<Scene> parseScene(const std::string& text, const std::string& path, const SceneLoadOptions& options = {});

// Lays out `characters` instances again (the grid, or seats on the stadium by ray casts).
// Errors: more characters than seats, no seat ray hits the stadium.
Status layoutCrowd(Scene& scene, std::uint32_t characters);

// What a file given to a command is: JSON (by its name) is a scene when its "format" is
// "vantage-scene" and a view space otherwise (whose loader then judges it); any other file a glTF
// character. Errors, so that a command reports them before it judges its other arguments: the
// file cannot be read (core/file.h's messages) or its JSON is malformed.
enum class DocumentKind { kCharacter, kViewSpace, kScene };
Result<DocumentKind> documentKind(const std::string& path);

}  // namespace vantage
