#include "core/file.h"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <fcntl.h>
#include <unistd.h>

#include "core/text.h"

namespace vantage {

namespace fs = std::filesystem;

Status checkReadableFile(const std::string& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) return Error{path + ": no such file"};
  if (fs::is_directory(st)) return Error{path + ": is a directory, expected a file"};
  if (!fs::is_regular_file(st)) return Error{path + ": not a regular file (a FIFO, device or socket)"};
  return Ok{};
}

Result<std::vector<std::uint8_t>> readFile(const std::string& path) {
  VANTAGE_RETURN_IF_ERROR(checkReadableFile(path));
  std::error_code ec;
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

std::string partialPathFor(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  const fs::path p(path);
  const std::string name = "." + p.filename().string() + ".partial-" + std::to_string(::getpid()) + "-" +
                           std::to_string(counter++);
  return (p.parent_path() / name).string();
}

Status writeFileAtomically(const std::string& path, std::span<const std::uint8_t> bytes) {
  const std::string partial = partialPathFor(path);
  auto failed = [&](int err) {
    ::unlink(partial.c_str());
    return Error{path + ": cannot write (" + std::strerror(err) + ")"};
  };
  const int fd = ::open(partial.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) return Error{path + ": cannot write (" + std::strerror(errno) + ")"};
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : EIO;
      ::close(fd);
      return failed(err);
    }
    done += std::size_t(n);
  }
  if (::close(fd) != 0) return failed(errno);
  if (::rename(partial.c_str(), path.c_str()) != 0) return failed(errno);
  return Ok{};
}

Status writeTextFile(const std::string& path, const std::string& text) {
  VANTAGE_RETURN_IF_ERROR(makeParentFolder(path));
  return writeFileAtomically(
      path, std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

Result<std::string> resolveWithin(const std::string& root, const std::string& fromDir,
                                  const std::string& relative) {
  if (relative.empty()) return Error{"empty path"};
  const fs::path rel(relative);
  if (rel.is_absolute() || rel.has_root_name())
    return Error{"'" + relative + "': absolute paths are not allowed in assets"};
  std::error_code ec;
  if (!root.empty() && !fs::is_directory(root, ec)) return Error{"asset root '" + root + "': no such folder"};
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
