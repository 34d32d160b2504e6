#include "frame_sink.h"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "core/file.h"
#include "gpu/image_io.h"

extern char** environ;

namespace vantage::cli {
namespace {
FrameSink* g_openMovie = nullptr;  // the MP4 being encoded, for abandonOpenMovie
}  // namespace

Result<std::unique_ptr<FrameSink>> FrameSink::open(const OutputName& out, std::uint32_t width,
                                                   std::uint32_t height, float fps) {
  std::unique_ptr<FrameSink> s(new FrameSink(out));
  s->width_ = width;
  s->height_ = height;
  if (out.kind() == OutputKind::kFolder) {
    std::error_code ec;
    std::filesystem::create_directories(out.file(), ec);
    if (ec) return Error{out.file() + ": cannot create folder (" + ec.message() + ")"};
  }
  if (out.kind() == OutputKind::kOnePng || out.kind() == OutputKind::kMp4) {
    std::error_code ec;
    if (std::filesystem::is_directory(out.file(), ec)) return Error{out.file() + ": is a folder"};
  }
  if (out.kind() != OutputKind::kMp4) return s;

  // Raw RGBA on ffmpeg's stdin; yuv420p so every player can show it. No shell: the name is one
  // argument, whatever it holds.
  s->partial_ = partialPathFor(out.file());
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  const std::string rate = std::to_string(fps);
  std::vector<std::string> argv = {
      "ffmpeg",  "-nostdin", "-loglevel", "error", "-y",  "-f",       "rawvideo", "-pix_fmt",
      "rgba",    "-s",       size,        "-r",    rate,  "-i",       "pipe:0",   "-c:v",
      "libx264", "-pix_fmt", "yuv420p",   "-f",    "mp4", s->partial_};
  std::vector<char*> cargv;
  for (std::string& a : argv) cargv.push_back(a.data());
  cargv.push_back(nullptr);
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0)
    return Error{out.file() + ": cannot start ffmpeg (" + std::strerror(errno) + ")"};
  // An ffmpeg that exits early (a bad output, a full disk) makes the next write fail, not
  // SIGPIPE end the process without a word.
  std::signal(SIGPIPE, SIG_IGN);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  // Its own process group: a Ctrl-C at the terminal reaches vantage alone, which then ends the
  // stream so that ffmpeg finishes the file.
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  // What vantage ignores or handles (a closed pipe, a file-size limit, interrupts) is ffmpeg's
  // default again.
  sigset_t defaults;
  sigemptyset(&defaults);
  for (int sig : {SIGPIPE, SIGXFSZ, SIGINT, SIGTERM}) sigaddset(&defaults, sig);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGDEF);
  posix_spawnattr_setpgroup(&attr, 0);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  const int rc = posix_spawnp(&s->ffmpeg_, "ffmpeg", &actions, &attr, cargv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  ::close(fds[0]);
  if (rc != 0) {
    ::close(fds[1]);
    s->ffmpeg_ = -1;
    return Error{out.file() + ": cannot start ffmpeg (" + std::strerror(rc) + "; install ffmpeg)"};
  }
  s->pipe_ = fds[1];
  g_openMovie = s.get();
  return s;
}

void FrameSink::abandonOpenMovie() {
  if (g_openMovie) g_openMovie->abandon();
}

FrameSink::~FrameSink() {
  abandon();
}

void FrameSink::abandon() {
  if (g_openMovie == this) g_openMovie = nullptr;
  if (ffmpeg_ < 0) return;
  if (pipe_ >= 0) ::close(pipe_);
  pipe_ = -1;
  ::kill(ffmpeg_, SIGTERM);
  int status = 0;
  while (::waitpid(ffmpeg_, &status, 0) < 0 && errno == EINTR) {
  }
  ffmpeg_ = -1;
  ::unlink(partial_.c_str());
}

Status FrameSink::write(std::uint32_t index, std::span<const std::uint8_t> rgba) {
  if (out_.kind() != OutputKind::kMp4) {
    const std::string name = out_.kind() == OutputKind::kOnePng ? out_.file() : out_.frame(index);
    VANTAGE_RETURN_IF_ERROR(gpu::writePng(name, width_, height_, rgba));
    ++written_;
    return Ok{};
  }
  std::size_t done = 0;
  while (done < rgba.size()) {
    const ssize_t n = ::write(pipe_, rgba.data() + done, rgba.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return Error{out_.file() + ": ffmpeg stopped accepting frames"};
    done += std::size_t(n);
  }
  ++written_;
  return Ok{};
}

Status FrameSink::close() {
  if (ffmpeg_ < 0) return Ok{};
  ::close(pipe_);
  pipe_ = -1;
  int status = 0;
  pid_t got;
  while ((got = ::waitpid(ffmpeg_, &status, 0)) < 0 && errno == EINTR) {
  }
  ffmpeg_ = -1;
  if (g_openMovie == this) g_openMovie = nullptr;
  auto failed = [&](const std::string& why) {
    ::unlink(partial_.c_str());
    return Error{out_.file() + ": " + why};
  };
  if (got < 0) return failed("ffmpeg lost (" + std::string(std::strerror(errno)) + ")");
  if (!WIFEXITED(status))
    return failed("ffmpeg failed (signal " + std::to_string(WTERMSIG(status)) + ")");
  if (WEXITSTATUS(status) != 0)
    return failed("ffmpeg failed (exit " + std::to_string(WEXITSTATUS(status)) + ")");
  if (::rename(partial_.c_str(), out_.file().c_str()) != 0)
    return failed("cannot write (" + std::string(std::strerror(errno)) + ")");
  return Ok{};
}

}  // namespace vantage::cli
