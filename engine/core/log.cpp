#include "core/log.h"

#include <cstdarg>
#include <cstdlib>
#include <cstring>

namespace vantage {
namespace {

LogLevel initialLevel() {
  const char* env = std::getenv("VANTAGE_LOG");
  if (!env) return LogLevel::kInfo;
  if (!std::strcmp(env, "debug")) return LogLevel::kDebug;
  if (!std::strcmp(env, "warning")) return LogLevel::kWarning;
  if (!std::strcmp(env, "error")) return LogLevel::kError;
  return LogLevel::kInfo;
}

LogLevel g_level = initialLevel();

}  // namespace

void setLogLevel(LogLevel level) { g_level = level; }
LogLevel logLevel() { return g_level; }

void log(LogLevel level, const char* format, ...) {
  if (level > g_level) return;
  static const char* const kPrefix[] = {"error: ", "warning: ", "", "debug: "};
  std::fputs(kPrefix[static_cast<int>(level)], stderr);
  va_list args;
  va_start(args, format);
  std::vfprintf(stderr, format, args);
  va_end(args);
  std::fputc('\n', stderr);
}

}  // namespace vantage
