#include "core/json_check.h"

#include <cstdint>
#include <unordered_set>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/text.h"

namespace vantage {
namespace {

using Json = nlohmann::json;

// Walks the document as SAX events, keeping the path to the current value (for messages), the
// depth, and each open object's keys.
class StructureCheck final : public nlohmann::json_sax<Json> {
 public:
  std::string problem;  // "" while the document is fine

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override { return open(false); }
  bool start_array(std::size_t) override { return open(true); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }
  bool key(string_t& k) override {
    Frame& f = stack_.back();
    if (!f.keys.insert(k).second) {
      problem = path(false) + "duplicate key " + quoteText(k);
      return false;
    }
    f.key = k;
    return true;
  }
  bool parse_error(std::size_t position, const std::string&,
                   const nlohmann::detail::exception& e) override {
    // A number too large for a double is reported as such; other errors by position.
    problem = e.id == 406 ? "number overflow at byte " + std::to_string(position)
                          : "invalid JSON at byte " + std::to_string(position);
    return false;
  }

 private:
  struct Frame {
    bool array = false;
    std::size_t elements = 0;  // an array's values begun so far
    std::string key;           // an object's current key
    std::unordered_set<std::string> keys;
  };

  // A value begins in the current container.
  bool value() {
    if (!stack_.empty() && stack_.back().array) ++stack_.back().elements;
    return true;
  }
  bool open(bool array) {
    value();
    if (stack_.size() >= std::size_t(kMaxJsonDepth)) {
      problem = path(true) + "nested deeper than " + std::to_string(kMaxJsonDepth) + " levels";
      return false;
    }
    stack_.push_back(Frame{array, 0, {}, {}});
    return true;
  }
  bool close() {
    stack_.pop_back();
    return true;
  }
  // "a.b[3]: " for the current value (`withCurrent`) or for the current container.
  std::string path(bool withCurrent) const {
    std::string p;
    const std::size_t n = stack_.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Frame& f = stack_[i];
      if (!withCurrent && i + 1 == n) break;
      if (f.array) {
        p += "[" + std::to_string(f.elements ? f.elements - 1 : 0) + "]";
      } else {
        if (!p.empty()) p += ".";
        p += printable(f.key, kMaxQuotedBytes);
      }
    }
    return p.empty() ? std::string() : p + ": ";
  }

  std::vector<Frame> stack_;
};

}  // namespace

Status checkJsonStructure(std::string_view text, const std::string& name) {
  StructureCheck check;
  bool ok = false;
  try {
    ok = Json::sax_parse(text.begin(), text.end(), &check, nlohmann::detail::input_format_t::json,
                         true);
  } catch (const std::exception& e) {  // bad_alloc; the parser reports the rest through the SAX
    return Error{name + ": cannot parse JSON (" + printable(e.what(), kMaxQuotedBytes) + ")"};
  }
  if (!ok)
    return Error{name + ": " +
                 (check.problem.empty() ? std::string("invalid JSON") : check.problem)};
  return Ok{};
}

}  // namespace vantage
