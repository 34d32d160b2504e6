// Error policy (see docs/OVERVIEW.md): programming errors assert; input and asset failures return
// a Result whose Error names the file, the JSON path or glTF index, and the problem; Vulkan
// results are checked in every build. Nothing here throws through the frame loop.
#pragma once

#include <cassert>
#include <string>
#include <utility>
#include <variant>

namespace vantage {

// A failure caused by input (a file, JSON, a CLI argument). `message` is one line, already
// prefixed with what failed, e.g. "foo.glb: accessor 3: count exceeds buffer view".
struct Error {
  std::string message;
};

// Either a value or an Error. Small stand-in for std::expected (C++23).
template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : v_(std::move(value)) {}
  Result(Error error) : v_(std::move(error)) {}

  bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }

  T& value() & {
    assert(ok());
    return std::get<0>(v_);
  }
  T&& value() && {
    assert(ok());
    return std::get<0>(std::move(v_));
  }
  const T& value() const& {
    assert(ok());
    return std::get<0>(v_);
  }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

  const Error& error() const {
    assert(!ok());
    return std::get<1>(v_);
  }

 private:
  std::variant<T, Error> v_;
};

// Result of an operation that yields nothing but may fail.
struct Ok {};
using Status = Result<Ok>;

}  // namespace vantage

// `VANTAGE_TRY(x, expr);` evaluates a Result-returning expr into `x` and returns its Error from
// the enclosing function on failure.
#define VANTAGE_TRY(var, expr) \
  auto var = (expr);           \
  if (!var) return var.error()

// `VANTAGE_RETURN_IF_ERROR(expr);` returns the Error of a failed Status/Result expression.
#define VANTAGE_RETURN_IF_ERROR(expr)                                  \
  do {                                                                 \
    auto vantage_try_result_ = (expr);                                 \
    if (!vantage_try_result_.ok()) return vantage_try_result_.error(); \
  } while (0)
