// libFuzzer target: scene JSON (io/scene_json.h), as if it lay beside the shipped wave scene so
// that its references reach the shipped view spaces.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/log.h"
#include "io/scene_json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool quiet = (vantage::setLogLevel(vantage::LogLevel::kError), true);
  (void)quiet;
  // Crowds stay small: the fuzzer looks for bad input, not for a slow layout of 500,000 seats.
  vantage::SceneLoadOptions options;
  options.characters = 64;
  (void)vantage::parseScene(std::string(reinterpret_cast<const char*>(data), size),
                            VANTAGE_DEMOS_DIR "/mexican_wave/fuzz.json", options);
  return 0;
}
