// libFuzzer target: --out names (tools/vantage/output_name.h): parsed, then a frame's name and
// the stats path made from whatever was accepted.
#include <cstddef>
#include <cstdint>
#include <string>

#include "output_name.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto out =
      vantage::cli::OutputName::parse(std::string(reinterpret_cast<const char*>(data), size));
  if (!out) return 0;
  // A name that was accepted never holds a conversion printf would act on.
  const std::string frame = out->frame(4294967295u) + out->statsPath();
  if (out->kind() == vantage::cli::OutputKind::kNumberedPngs &&
      frame.find("4294967295") == std::string::npos)
    __builtin_trap();
  return 0;
}
