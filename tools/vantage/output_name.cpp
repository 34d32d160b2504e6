#include "output_name.h"

#include <algorithm>
#include <filesystem>

#include "core/text.h"

namespace vantage::cli {
namespace {

constexpr const char* kForms =
    "expected NAME.png (one frame), NAME_%04d.png (numbered frames), NAME.mp4, or a folder (DIR/)";

Error bad(const std::string& out, const std::string& why) {
  return Error{"--out " + out + ": " + why + "; " + kForms};
}

}  // namespace

Result<OutputName> OutputName::parse(const std::string& out) {
  OutputName o;
  o.text_ = out;
  if (out.empty()) return bad(out, "empty name");
  // The text with "%%" made "%", and where the one number goes.
  std::string literal;
  std::size_t numberAt = std::string::npos;
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (out[i] != '%') {
      literal += out[i];
      continue;
    }
    if (i + 1 < out.size() && out[i + 1] == '%') {
      literal += '%';
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    int width = 0;
    if (j < out.size() && out[j] == '0') {
      ++j;
      if (j >= out.size() || out[j] < '1' || out[j] > '9')
        return bad(out, "'%0' must be followed by a width 1-9 and d");
      width = out[j++] - '0';
    }
    if (j >= out.size() || out[j] != 'd')
      return bad(out, "'" + out.substr(i, std::min<std::size_t>(j + 1, out.size()) - i) +
                          "' is not allowed (the frame number is %d or %0Nd; a literal % is %%)");
    if (numberAt != std::string::npos) return bad(out, "more than one %d");
    numberAt = literal.size();
    o.width_ = width;
    i = j;
  }
  const std::filesystem::path path(literal);
  const std::string last = path.filename().string();
  const bool folderSyntax = !literal.empty() && literal.back() == '/';
  if (literal == "/" || path.lexically_normal() == "/")
    return bad(out, "refusing the filesystem root");
  if (last == "." || last == "..")
    return bad(out, "a folder? name it with a trailing slash (" + literal + "/)");
  if (numberAt != std::string::npos) {
    if (!endsWithIgnoringCase(literal, ".png")) return bad(out, "numbered frames are PNG files");
    if (numberAt < literal.size() - last.size())
      return bad(out, "the frame number belongs in the file name, not the folder");
    o.kind_ = OutputKind::kNumberedPngs;
    o.before_ = literal.substr(0, numberAt);
    o.after_ = literal.substr(numberAt);
    return o;
  }
  if (folderSyntax) {
    o.kind_ = OutputKind::kFolder;
    o.file_ = literal.substr(0, literal.size() - 1);  // not empty: "/" is refused above
    return o;
  }
  const std::size_t dot = last.rfind('.');
  if (dot == std::string::npos || dot == 0) {  // no extension: a folder
    o.kind_ = OutputKind::kFolder;
    o.file_ = literal;
    return o;
  }
  if (endsWithIgnoringCase(last, ".png")) {
    o.kind_ = OutputKind::kOnePng;
  } else if (endsWithIgnoringCase(last, ".mp4")) {
    o.kind_ = OutputKind::kMp4;
  } else {
    return bad(out, "unknown extension '" + last.substr(dot) + "'");
  }
  o.file_ = literal;
  return o;
}

Result<std::string> parsePngName(const std::string& flag, const std::string& text) {
  const Result<OutputName> out = OutputName::parse(text);
  if (!out || out->kind() != OutputKind::kOnePng)
    return Error{flag + " " + text + ": expected NAME.png"};
  return out->file();
}

std::string OutputName::frame(std::uint32_t index) const {
  if (kind_ == OutputKind::kFolder) {
    std::string n = std::to_string(index);
    return file_ + "/frame_" + std::string(n.size() < 4 ? 4 - n.size() : 0, '0') + n + ".png";
  }
  std::string n = std::to_string(index);
  if (int(n.size()) < width_) n.insert(0, std::size_t(width_) - n.size(), '0');
  return before_ + n + after_;
}

std::string OutputName::statsPath() const {
  switch (kind_) {
    case OutputKind::kOnePng:
    case OutputKind::kMp4:
      return file_ + ".stats.json";
    case OutputKind::kFolder:
      return file_ + "/stats.json";
    case OutputKind::kNumberedPngs: {
      const std::string folder = std::filesystem::path(before_).parent_path().string();
      return (folder.empty() ? std::string(".") : folder) + "/stats.json";
    }
  }
  return {};
}

}  // namespace vantage::cli
