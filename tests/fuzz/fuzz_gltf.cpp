// libFuzzer target: glTF and GLB import from bytes (asset/gltf_import.h). External URIs resolve
// inside tests/data/bad, as they would inside an asset's folder.
#include <cstddef>
#include <cstdint>
#include <span>

#include "asset/gltf_import.h"
#include "core/log.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool quiet = (vantage::setLogLevel(vantage::LogLevel::kError), true);
  (void)quiet;
  const std::span<const std::uint8_t> bytes(data, size);
  // Both containers: the same bytes as a .gltf and as a .glb name.
  (void)vantage::importGltfFromMemory(bytes, VANTAGE_TEST_DATA_DIR "/bad", "fuzz.gltf");
  (void)vantage::importGltfFromMemory(bytes, VANTAGE_TEST_DATA_DIR "/bad", "fuzz.glb");
  return 0;
}
