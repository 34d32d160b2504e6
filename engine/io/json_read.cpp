#include "io/json_read.h"

#include <cmath>
#include <cstdio>

#include "core/json_check.h"
#include "core/text.h"

namespace vantage::json {

Result<Json> parse(const std::string& text, const std::string& name) {
  VANTAGE_RETURN_IF_ERROR(checkJsonStructure(text, name));
  Json doc = Json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded()) return Error{name + ": invalid JSON"};  // checked above: not reached
  return doc;
}

std::string member(const std::string& path, const std::string& key) {
  const std::string k = printable(key, kMaxQuotedBytes);  // keys come from the file
  return path.empty() ? k : path + "." + k;
}

std::string element(const std::string& path, std::size_t index) {
  return path + "[" + std::to_string(index) + "]";
}

std::string number(float value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", double(value));
  return text;
}

Status checkKeys(const Json& object, const std::string& path,
                 std::initializer_list<const char*> allowed) {
  for (auto it = object.begin(); it != object.end(); ++it) {
    bool known = false;
    for (const char* a : allowed) known |= it.key() == a;
    if (!known) return Error{member(path, it.key()) + ": unknown key"};
  }
  return Ok{};
}

Status requireObject(const Json& value, const std::string& path) {
  if (!value.is_object()) return Error{(path.empty() ? "document" : path) + ": expected an object"};
  return Ok{};
}

Status requireArray(const Json& value, const std::string& path) {
  if (!value.is_array()) return Error{path + ": expected an array"};
  return Ok{};
}

Result<float> toFloat(const Json& value, const std::string& path) {
  if (!value.is_number()) return Error{path + ": expected a number"};
  const double d = value.get<double>();
  const float f = static_cast<float>(d);
  if (!std::isfinite(d) || !std::isfinite(f)) return Error{path + ": must be finite"};
  return f;
}

Result<std::uint32_t> toUint(const Json& value, const std::string& path, std::uint32_t max) {
  if (!value.is_number_integer() || value.get<std::int64_t>() < 0 ||
      value.get<std::int64_t>() > std::int64_t{max})
    return Error{path + ": expected an integer in [0, " + std::to_string(max) + "]"};
  return static_cast<std::uint32_t>(value.get<std::int64_t>());
}

Result<std::string> toString(const Json& value, const std::string& path) {
  if (!value.is_string()) return Error{path + ": expected a string"};
  return value.get<std::string>();
}

namespace {
template <int N>
Result<glm::vec<N, float>> toVec(const Json& value, const std::string& path) {
  if (!value.is_array() || value.size() != N)
    return Error{path + ": expected " + std::to_string(N) + " numbers"};
  glm::vec<N, float> v(0.0f);
  for (int i = 0; i < N; ++i) {
    auto f = toFloat(value[static_cast<std::size_t>(i)], element(path, static_cast<std::size_t>(i)));
    if (!f) return f.error();
    v[i] = *f;
  }
  return v;
}
}  // namespace

Result<glm::vec3> toVec3(const Json& value, const std::string& path) { return toVec<3>(value, path); }
Result<glm::vec4> toVec4(const Json& value, const std::string& path) { return toVec<4>(value, path); }

}  // namespace vantage::json
