// libFuzzer target: command-line parsing (tools/vantage/cli.h). The input is split at NUL bytes
// into arguments, as the kernel hands them over.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "cli.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace vantage::cli;
  std::vector<std::string> words(1, "vantage");
  words.emplace_back();
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == 0)
      words.emplace_back();
    else
      words.back() += char(data[i]);
  }
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  auto args = parse(int(words.size()), argv.data(), 1,
                    {"--out", "--size", "--frames", "--camera", "--time"}, {"--validation"});
  if (!args) return 0;
  for (const auto& [flag, value] : args->values) {
    (void)parseFloat(flag, value);
    (void)parseUint(flag, value, 1, 100000);
    (void)parseSize(flag, value);
    (void)parseVec3(flag, value);
  }
  return 0;
}
