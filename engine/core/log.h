// Progress, timing and diagnostics go to stderr; stdout is reserved for a command's output.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdio>
#include <string_view>

namespace vantage {

enum class LogLevel { kError, kWarning, kInfo, kDebug };

// A logged message longer than this is cut (its control characters are always escaped).
inline constexpr std::size_t kMaxLogLineBytes = 4000;

// Messages above this level are dropped. Default kInfo; VANTAGE_LOG=debug|info|warning|error.
void setLogLevel(LogLevel level);
LogLevel logLevel();

void log(LogLevel level, const char* format, ...) __attribute__((format(printf, 2, 3)));
#define VANTAGE_INFO(...) ::vantage::log(::vantage::LogLevel::kInfo, __VA_ARGS__)
#define VANTAGE_WARN(...) ::vantage::log(::vantage::LogLevel::kWarning, __VA_ARGS__)
#define VANTAGE_ERROR(...) ::vantage::log(::vantage::LogLevel::kError, __VA_ARGS__)
#define VANTAGE_DEBUG(...) ::vantage::log(::vantage::LogLevel::kDebug, __VA_ARGS__)

// Wall-clock stopwatch for timing lines on stderr.
class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  double elapsedMs() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_)
        .count();
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

}  // namespace vantage
