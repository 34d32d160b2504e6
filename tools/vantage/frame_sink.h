// Where `vantage render SCENE` sends its frames: numbered PNGs, one PNG, or an MP4 encoded by an
// ffmpeg child process. Nothing half-written ever carries the output's name: each PNG is
// written atomically, and the MP4 is encoded beside its name and renamed once ffmpeg finished.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "core/result.h"
#include "output_name.h"

namespace vantage::cli {

class FrameSink {
 public:
  // Starts ffmpeg for an MP4 (its folder must exist); makes a folder output's folder.
  static Result<std::unique_ptr<FrameSink>> open(const OutputName& out, std::uint32_t width,
                                                 std::uint32_t height, float fps);
  ~FrameSink();  // an MP4 not closed: ffmpeg stopped and its partial file removed
  FrameSink(const FrameSink&) = delete;
  FrameSink& operator=(const FrameSink&) = delete;

  // Frame `index`, tightly packed RGBA8. Errors name the output.
  Status write(std::uint32_t index, std::span<const std::uint8_t> rgba);
  // Ends the output: an MP4's ffmpeg is waited for and its file takes the output's name.
  Status close();
  std::uint32_t framesWritten() const { return written_; }
  // From a fatal-error path that will not unwind: stops the open MP4's ffmpeg and removes its
  // partial file. Safe when none is open.
  static void abandonOpenMovie();

 private:
  explicit FrameSink(const OutputName& out) : out_(out) {}
  void abandon();  // an MP4 not closed: ffmpeg stopped, its partial file removed
  OutputName out_;
  std::uint32_t width_ = 0, height_ = 0, written_ = 0;
  // An MP4: ffmpeg's pid, the pipe to its stdin, the file it writes.
  pid_t ffmpeg_ = -1;
  int pipe_ = -1;
  std::string partial_;
};

}  // namespace vantage::cli
