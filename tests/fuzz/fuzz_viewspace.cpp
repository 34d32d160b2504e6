// libFuzzer target: view-space JSON (io/viewspace_json.h) on the shipped humanoid.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "asset/gltf_import.h"
#include "core/log.h"
#include "io/viewspace_json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::shared_ptr<const vantage::Character> character = [] {
    vantage::setLogLevel(vantage::LogLevel::kError);
    auto c = vantage::importGltf(VANTAGE_DEMOS_DIR "/viewspaces/humanoid.glb");
    if (!c) __builtin_trap();
    return std::make_shared<const vantage::Character>(std::move(c).value());
  }();
  (void)vantage::parseViewSpace(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json",
                                character);
  return 0;
}
