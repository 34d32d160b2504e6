#include "core/log.h"

#include <cstdarg>
#include <cstdlib>
#include <cstring>
#include <string>

#include "core/text.h"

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
  va_list args, again;
  va_start(args, format);
  va_copy(again, args);
  const int n = std::vsnprintf(nullptr, 0, format, args);
  va_end(args);
  std::string text(n > 0 ? std::size_t(n) : 0, '\0');
  if (n > 0) std::vsnprintf(text.data(), text.size() + 1, format, again);
  va_end(again);
  // Messages carry names and warnings from untrusted files: one line each, whatever they hold.
  const std::string line = std::string(kPrefix[static_cast<int>(level)]) + printable(text, kMaxLogLineBytes) + "\n";
  std::fputs(line.c_str(), stderr);
}

}  // namespace vantage
