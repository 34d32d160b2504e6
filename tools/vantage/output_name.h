// What `--out` names: one PNG, numbered PNGs (a pattern with one %d), a folder of numbered PNGs,
// or an MP4. The pattern is expanded here, never handed to printf: a name from the command line
// is data, not a format.
#pragma once

#include <cstdint>
#include <string>

#include "core/result.h"

namespace vantage::cli {

enum class OutputKind { kOnePng, kNumberedPngs, kFolder, kMp4 };

class OutputName {
 public:
  // Judges `out` (usage errors, naming the flag):
  // - "NAME.png" (any case; "%%" is a literal %): one PNG;
  // - a name with exactly one "%d" or "%0Nd" (N in 1..9) ending in .png: numbered PNGs;
  // - "NAME.mp4" (any case, no %d): one MP4;
  // - a name ending in "/", or without an extension: a folder, frame_0000.png on;
  // - anything else: an unknown extension, another conversion (%s, %n, %p, a lone %), two
  //   numbers, ".", "..", "/" or an empty name, is refused with the accepted forms.
  static Result<OutputName> parse(const std::string& out);

  OutputKind kind() const { return kind_; }
  const std::string& text() const { return text_; }
  // One PNG or an MP4: the file's name ("%%" made "%").
  const std::string& file() const { return file_; }
  // Numbered PNGs or a folder: the name of frame `index`.
  std::string frame(std::uint32_t index) const;
  // Where the stats JSON goes: beside the file, or in the frames' folder.
  std::string statsPath() const;

 private:
  OutputKind kind_ = OutputKind::kOnePng;
  std::string text_;    // as given
  std::string file_;    // kOnePng, kMp4
  std::string before_;  // kNumberedPngs: the literal text around the number
  std::string after_;
  int width_ = 0;  // %0Nd: at least N digits, zero-padded
};

// A flag naming one PNG (bench --png, view --screenshot): the file's name, or a usage error
// "FLAG NAME: expected NAME.png" (any case; %% is a literal %).
Result<std::string> parsePngName(const std::string& flag, const std::string& text);

}  // namespace vantage::cli
