// View spaces as JSON files (format: docs/VIEWSPACE.md, schema: docs/viewspace.schema.json).
// A file names its character (a glTF file, resolved relative to the JSON and confined to the
// asset root), its key poses (a clip at a time, a base pose with per-joint overrides, two-bone
// IK targets, or a mix) and its samples of key views with stations.
#pragma once

#include <memory>
#include <string>

#include "asset/character.h"
#include "core/result.h"
#include "viewspace/stencil.h"
#include "viewspace/view_space.h"

namespace vantage {

struct LoadedViewSpace {
  std::shared_ptr<const Character> character;
  ViewSpace viewSpace;
  StencilOptions stencil;  // the file's defaults (r, weighting mode)
};

struct ViewSpaceLoadOptions {
  // Folder that referenced files must stay inside; "" = the JSON file's own folder.
  std::string assetRoot;
};

// Reads and validates a view-space file and the character it names. Errors are one line:
// "FILE: JSON.PATH: problem".
Result<LoadedViewSpace> loadViewSpace(const std::string& path,
                                      const ViewSpaceLoadOptions& options = {});

// The pure part: JSON text + an already loaded character -> view space. `name` prefixes errors.
Result<LoadedViewSpace> parseViewSpace(const std::string& text, const std::string& name,
                                       std::shared_ptr<const Character> character);

// "continuous" | "barycentric" | "inverse-distance".
Result<WeightingMode> parseWeightingMode(const std::string& text);
const char* weightingModeName(WeightingMode mode);

}  // namespace vantage
