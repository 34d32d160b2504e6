// Reading JSON documents with errors that name the JSON path ("samples[2].views[0].direction:
// expected 3 numbers"). Shared by every JSON loader (view spaces, scenes).
#pragma once

#include <cstdint>
#include <initializer_list>
#include <string>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "core/result.h"

namespace vantage::json {

using Json = nlohmann::json;

// Parses text after checkJsonStructure (core/json_check.h): errors give the byte position
// ("NAME: invalid JSON at byte 42"), too deep a nesting or a duplicate key with its JSON path.
Result<Json> parse(const std::string& text, const std::string& name);

// "a.b" + "c" -> "a.b.c"; "" + "c" -> "c". The key is made printable (core/text.h).
std::string member(const std::string& path, const std::string& key);
// "a" + 2 -> "a[2]".
std::string element(const std::string& path, std::size_t index);
// A limit as a message states it: 0.1 -> "0.1", 10000 -> "10000".
std::string number(float value);

// Errors on any key of `object` that is not in `allowed` (catches typos).
Status checkKeys(const Json& object, const std::string& path,
                 std::initializer_list<const char*> allowed);

Status requireObject(const Json& value, const std::string& path);
Status requireArray(const Json& value, const std::string& path);

// Typed reads of a finite number, a string, a vector; `path` names the value itself.
Result<float> toFloat(const Json& value, const std::string& path);
Result<std::uint32_t> toUint(const Json& value, const std::string& path, std::uint32_t max);
Result<std::string> toString(const Json& value, const std::string& path);
Result<glm::vec3> toVec3(const Json& value, const std::string& path);
Result<glm::vec4> toVec4(const Json& value, const std::string& path);

}  // namespace vantage::json
