// Text that came from a file, made safe to print: every message that reaches the terminal may
// hold names, keys and URIs from untrusted assets.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace vantage {

// `text` with every control character (bytes below 0x20, and 0x7f) written as an escape ("\n",
// "\t", "\x1b"), so a NUL cannot cut a message and a newline or an ANSI escape cannot forge a
// line. Other bytes, UTF-8 included, are kept. At most `maxBytes` bytes of `text` are kept;
// a longer text ends in "... (N bytes)".
std::string printable(std::string_view text, std::size_t maxBytes = std::string::npos);

// File content quoted in a message: 'printable(text, maxBytes)'.
inline constexpr std::size_t kMaxQuotedBytes = 80;
std::string quoteText(std::string_view text, std::size_t maxBytes = kMaxQuotedBytes);

// True if `text` ends in `suffix`, ASCII letters compared without case (".PNG" ends in ".png").
bool endsWithIgnoringCase(std::string_view text, std::string_view suffix);

}  // namespace vantage
