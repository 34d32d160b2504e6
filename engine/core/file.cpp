#include "core/file.h"

#include <filesystem>
#include <fstream>

namespace vantage {

namespace fs = std::filesystem;

Result<std::vector<std::uint8_t>> readFile(const std::string& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) return Error{path + ": no such file"};
  if (fs::is_directory(st)) return Error{path + ": is a directory, expected a file"};
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) return Error{path + ": cannot read (" + ec.message() + ")"};
  if (size > kMaxFileBytes) return Error{path + ": file too large"};
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path + ": cannot open for reading"};
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
  if (size > 0 && !in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size)))
    return Error{path + ": read failed"};
  return bytes;
}

Status makeParentFolder(const std::string& path) {
  const fs::path folder = fs::path(path).parent_path();
  if (folder.empty()) return Ok{};
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) return Error{path + ": cannot create its folder (" + ec.message() + ")"};
  return Ok{};
}

Status writeTextFile(const std::string& path, const std::string& text) {
  VANTAGE_RETURN_IF_ERROR(makeParentFolder(path));
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) return Error{path + ": cannot open for writing"};
  out << text;
  out.close();
  if (!out) return Error{path + ": write failed"};
  return Ok{};
}

Result<std::string> resolveWithin(const std::string& root, const std::string& fromDir,
                                  const std::string& relative) {
  if (relative.empty()) return Error{"empty path"};
  const fs::path rel(relative);
  if (rel.is_absolute() || rel.has_root_name())
    return Error{"'" + relative + "': absolute paths are not allowed in assets"};
  std::error_code ec;
  const fs::path base = fs::weakly_canonical(fs::absolute(root.empty() ? "." : root), ec);
  if (ec) return Error{"'" + root + "': cannot resolve folder"};
  const fs::path from = fs::absolute(fromDir.empty() ? "." : fromDir, ec);
  if (ec) return Error{"'" + fromDir + "': cannot resolve folder"};
  const fs::path full = fs::weakly_canonical(from / rel, ec);
  if (ec) return Error{"'" + relative + "': cannot resolve path"};
  // Compare component-wise: `full` must start with every component of `base`.
  auto b = base.begin(), f = full.begin();
  for (; b != base.end(); ++b, ++f) {
    if (f == full.end() || *b != *f)
      return Error{"'" + relative + "': path leads outside the asset's folder"};
  }
  return full.string();
}

Result<std::string> resolveConfined(const std::string& baseDir, const std::string& relative) {
  return resolveWithin(baseDir, baseDir, relative);
}

}  // namespace vantage
