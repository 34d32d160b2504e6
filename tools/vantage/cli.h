// Command-line parsing for the `vantage` tool: positional arguments and --flags with values,
// with errors that name the flag. Exit codes: 0 success, 1 bad input, 2 usage error.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/result.h"

namespace vantage::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 1;
inline constexpr int kExitUsage = 2;

struct Args {
  std::vector<std::string> positional;
  std::map<std::string, std::string> values;  // --name VALUE
  std::vector<std::string> switches;          // --name (no value)

  bool has(const std::string& name) const;
  std::optional<std::string> get(const std::string& name) const;
};

// `valueFlags` take a value; `switchFlags` don't. Anything else starting with "-" is an error.
Result<Args> parse(int argc, char** argv, int first, const std::vector<std::string>& valueFlags,
                   const std::vector<std::string>& switchFlags);

Result<float> parseFloat(const std::string& flag, const std::string& text);
Result<std::uint32_t> parseUint(const std::string& flag, const std::string& text,
                                std::uint32_t min, std::uint32_t max);
// "WxH" with each side in [16, 8192].
struct Size {
  std::uint32_t width, height;
};
Result<Size> parseSize(const std::string& flag, const std::string& text);

}  // namespace vantage::cli

namespace vantage::cli {
// "X,Y,Z" -> vec3 (finite numbers).
Result<glm::vec3> parseVec3(const std::string& flag, const std::string& text);
}  // namespace vantage::cli
