// Reading files and confining asset-relative paths to the asset's folder.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/result.h"

namespace vantage {

// Upper bound on any single file Vantage reads (assets, JSON): refuses absurd inputs early.
inline constexpr std::uint64_t kMaxFileBytes = 1ull << 30;

// Reads a whole regular file. Errors: "PATH: no such file", "PATH: is a directory",
// "PATH: not a regular file" (a FIFO, device or socket is never opened: it could block or never
// end), "PATH: file too large".
Result<std::vector<std::uint8_t>> readFile(const std::string& path);
// readFile's checks without the read: the file exists and is a regular file.
Status checkReadableFile(const std::string& path);

// Creates the folder that will hold `path` (as `mkdir -p` does), so that an output named in a
// folder not made yet is written, and one that cannot be is reported before the work that
// produces it. Error: "PATH: cannot create its folder (REASON)".
Status makeParentFolder(const std::string& path);

// Writes `bytes` to `path` so that no half-written file ever carries the name: into a new file
// beside it (same folder), every write and the close checked, then renamed over `path`. On any
// failure the temporary file is removed and `path` is left as it was. The folder must exist.
// Errors: "PATH: cannot write (REASON)", e.g. "No space left on device".
Status writeFileAtomically(const std::string& path, std::span<const std::uint8_t> bytes);

// Writes `text` to `path` (atomically, as above), its folder made first. Errors name the file.
Status writeTextFile(const std::string& path, const std::string& text);

// A name beside `path` for its content while it is written ("DIR/.NAME.partial-PID-N"): hidden,
// in the same folder (so a rename replaces `path` atomically), unique within the process.
std::string partialPathFor(const std::string& path);

// Resolves `relative` (a URI path from an asset, already percent-decoded) against `baseDir` and
// returns the resulting path only if it stays inside `baseDir` after normalisation and symlink
// resolution. Absolute paths, "..", and links leading outside are errors.
Result<std::string> resolveConfined(const std::string& baseDir, const std::string& relative);

// Resolves `relative` against `fromDir` and requires the result to stay inside `root` (a folder
// that contains fromDir, e.g. a project's asset root given with --asset-root).
Result<std::string> resolveWithin(const std::string& root, const std::string& fromDir,
                                  const std::string& relative);

}  // namespace vantage
