#include "cli.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace vantage::cli {

bool Args::has(const std::string& name) const {
  return values.count(name) ||
         std::find(switches.begin(), switches.end(), name) != switches.end();
}

std::optional<std::string> Args::get(const std::string& name) const {
  auto it = values.find(name);
  if (it == values.end()) return std::nullopt;
  return it->second;
}

Result<Args> parse(int argc, char** argv, int first, const std::vector<std::string>& valueFlags,
                   const std::vector<std::string>& switchFlags) {
  Args args;
  for (int i = first; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.size() > 1 && a[0] == '-') {
      const bool takesValue = std::find(valueFlags.begin(), valueFlags.end(), a) != valueFlags.end();
      const bool isSwitch = std::find(switchFlags.begin(), switchFlags.end(), a) != switchFlags.end();
      if (takesValue) {
        if (i + 1 >= argc) return Error{a + ": missing value"};
        if (args.values.count(a)) return Error{a + ": given twice"};
        args.values[a] = argv[++i];
      } else if (isSwitch) {
        args.switches.push_back(a);
      } else {
        return Error{a + ": unknown option"};
      }
    } else {
      args.positional.push_back(a);
    }
  }
  return args;
}

Result<float> parseFloat(const std::string& flag, const std::string& text) {
  errno = 0;
  char* end = nullptr;
  const float v = std::strtof(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    return Error{flag + " '" + text + "': not a finite number"};
  return v;
}

Result<std::uint32_t> parseUint(const std::string& flag, const std::string& text,
                                std::uint32_t min, std::uint32_t max) {
  errno = 0;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
  if (text.empty() || text[0] == '-' || *end != '\0' || errno == ERANGE || v < min || v > max)
    return Error{flag + " '" + text + "': expected an integer in [" + std::to_string(min) + ", " +
                 std::to_string(max) + "]"};
  return static_cast<std::uint32_t>(v);
}

Result<Size> parseSize(const std::string& flag, const std::string& text) {
  const auto x = text.find('x');
  if (x == std::string::npos) return Error{flag + " '" + text + "': expected WxH, e.g. 1280x720"};
  auto w = parseUint(flag, text.substr(0, x), 16, 8192);
  if (!w) return w.error();
  auto h = parseUint(flag, text.substr(x + 1), 16, 8192);
  if (!h) return h.error();
  return Size{*w, *h};
}

}  // namespace vantage::cli

namespace vantage::cli {

Result<glm::vec3> parseVec3(const std::string& flag, const std::string& text) {
  glm::vec3 v(0.0f);
  std::size_t start = 0;
  for (int i = 0; i < 3; ++i) {
    const std::size_t comma = text.find(',', start);
    const bool last = i == 2;
    if (last != (comma == std::string::npos))
      return Error{flag + " '" + text + "': expected X,Y,Z"};
    auto f = parseFloat(flag, text.substr(start, last ? std::string::npos : comma - start));
    if (!f) return Error{flag + " '" + text + "': expected X,Y,Z with finite numbers"};
    v[i] = *f;
    start = comma + 1;
  }
  return v;
}

}  // namespace vantage::cli
