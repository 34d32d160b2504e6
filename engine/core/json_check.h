// The shape of a JSON document checked before any parser builds it: every loader (glTF, view
// space, scene) runs this first, so a recursive parser never sees deep nesting and no key is
// silently overwritten by a second one of the same name.
#pragma once

#include <string>
#include <string_view>

#include "core/result.h"

namespace vantage {

// Deeper than this is refused: the shipped formats nest fewer than 10 levels; glTF `extras`
// may nest freely, but not deeply enough to exhaust a recursive parser's stack.
inline constexpr int kMaxJsonDepth = 64;

// Checks that `text` is one well-formed JSON value, nested at most kMaxJsonDepth levels, with no
// key twice in one object. The parse is iterative (a SAX pass), so any input is safe.
// Errors, prefixed with `name`: "NAME: invalid JSON at byte 42",
// "NAME: a.b[3]: nested deeper than 64 levels", "NAME: a.b: duplicate key 'c'".
Status checkJsonStructure(std::string_view text, const std::string& name);

}  // namespace vantage
