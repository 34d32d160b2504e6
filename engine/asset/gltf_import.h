// glTF 2.0 importer (.gltf and .glb) on top of tinygltf. Assets are untrusted: every index,
// count, offset and stride is checked before use, external files are confined to the asset's
// folder, and every failure is an Error "FILE: WHAT[INDEX]: PROBLEM" rather than a crash.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "core/result.h"
#include "asset/character.h"

namespace vantage {

struct GltfImportOptions {
  bool loadImages = true;  // decode textures (off for tools that only need the skeleton)
  // All textures together decode to at most this many bytes (RGBA8); an image past it is
  // dropped with a warning, as an unreadable one is. One file cannot list enough small, highly
  // compressed images to exhaust memory.
  std::uint64_t maxTexelBytes = 512ull << 20;
};

// Loads the file at `path` (extension decides text or binary; the magic is checked too).
Result<Character> importGltf(const std::string& path, const GltfImportOptions& options = {});

// Loads from memory. `baseDir` is the folder external URIs are resolved in (and confined to);
// `name` is used in messages. A pure function of its inputs (fuzzing entry point).
Result<Character> importGltfFromMemory(std::span<const std::uint8_t> bytes,
                                       const std::string& baseDir, const std::string& name,
                                       const GltfImportOptions& options = {});

}  // namespace vantage
