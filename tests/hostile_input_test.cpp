// Hostile and careless input that needs no device: output names from the command line, JSON
// shapes that would hurt a parser, text from files on the terminal, writes that fail.
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "core/file.h"
#include "core/json_check.h"
#include "core/text.h"
#include "output_name.h"

namespace vantage {
namespace {

namespace fs = std::filesystem;
using cli::OutputKind;
using cli::OutputName;

// ---------------------------------------------------------------------------------------------
// --out: a name from the command line is data, never a printf format.

TEST(OutputName, ConversionsOtherThanOneNumberAreRefused) {
  for (const char* out : {"f_%s.png", "f_%n.png", "f_%d_%p.png", "100%.png", "f_%x.png",
                          "f_%5d.png", "f_%0d.png", "f_%d_%d.png", "trailing%", "f_%ld.png"}) {
    const auto r = OutputName::parse(out);
    ASSERT_FALSE(r.ok()) << out;
    EXPECT_NE(r.error().message.find("--out "), std::string::npos) << r.error().message;
    EXPECT_NE(r.error().message.find("NAME_%04d.png"), std::string::npos) << r.error().message;
  }
}

TEST(OutputName, TheNumberIsSubstitutedAndPercentPercentIsLiteral) {
  auto r = OutputName::parse("out/f_%04d.png");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->kind(), OutputKind::kNumberedPngs);
  EXPECT_EQ(r->frame(7), "out/f_0007.png");
  EXPECT_EQ(r->frame(123456), "out/f_123456.png");
  EXPECT_EQ(r->statsPath(), "out/stats.json");
  r = OutputName::parse("100%%_%d.png");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->frame(3), "100%_3.png");
  EXPECT_EQ(r->statsPath(), "./stats.json");
  r = OutputName::parse("100%%.png");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->kind(), OutputKind::kOnePng);
  EXPECT_EQ(r->file(), "100%.png");
}

TEST(OutputName, ExtensionsAreRecognisedInAnyCase) {
  EXPECT_EQ(OutputName::parse("a.PNG")->kind(), OutputKind::kOnePng);
  EXPECT_EQ(OutputName::parse("a.Png")->kind(), OutputKind::kOnePng);
  EXPECT_EQ(OutputName::parse("a.MP4")->kind(), OutputKind::kMp4);
  EXPECT_EQ(OutputName::parse("f_%02d.PNG")->kind(), OutputKind::kNumberedPngs);
  for (const char* out : {"a.gif", "a.webm", "a.jpg", "a.png.txt"}) {
    const auto r = OutputName::parse(out);
    ASSERT_FALSE(r.ok()) << out;
    EXPECT_NE(r.error().message.find("unknown extension"), std::string::npos) << r.error().message;
  }
  EXPECT_FALSE(OutputName::parse("f_%d.mp4").ok());  // an MP4 is one file
}

TEST(OutputName, FoldersAreNamedAsFolders) {
  for (const char* out : {".", "..", "/", "//", "a/..", "a/.", ""})
    EXPECT_FALSE(OutputName::parse(out).ok()) << out;
  auto r = OutputName::parse("./");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->kind(), OutputKind::kFolder);
  EXPECT_EQ(r->frame(2), "./frame_0002.png");
  r = OutputName::parse("frames");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->kind(), OutputKind::kFolder);
  EXPECT_EQ(r->statsPath(), "frames/stats.json");
  EXPECT_FALSE(OutputName::parse("a_%d/x.png").ok());  // the number belongs in the file name
}

TEST(OutputName, APngFlagTakesOnlyAPngName) {
  EXPECT_EQ(cli::parsePngName("--png", "shot.PNG").value(), "shot.PNG");
  EXPECT_EQ(cli::parsePngName("--png", "100%%.png").value(), "100%.png");
  for (const char* name : {"shot.jpg", "shot_%d.png", "dir/", "shot"}) {
    const auto r = cli::parsePngName("--screenshot", name);
    ASSERT_FALSE(r.ok()) << name;
    EXPECT_EQ(r.error().message, std::string("--screenshot ") + name + ": expected NAME.png");
  }
}

// ---------------------------------------------------------------------------------------------
// JSON: nesting bounded and duplicate keys refused before any parser builds the document.

std::string nested(int depth) {
  return std::string(std::size_t(depth), '[') + std::string(std::size_t(depth), ']');
}

TEST(JsonStructure, NestingIsBoundedWithoutRecursion) {
  EXPECT_TRUE(checkJsonStructure(nested(kMaxJsonDepth), "x.json").ok());
  const Status deep = checkJsonStructure(nested(kMaxJsonDepth + 1), "x.json");
  ASSERT_FALSE(deep.ok());
  EXPECT_NE(deep.error().message.find("x.json: "), std::string::npos) << deep.error().message;
  EXPECT_NE(deep.error().message.find("nested deeper than 64 levels"), std::string::npos);
  // A million levels: the check itself is iterative, so it answers instead of overflowing.
  EXPECT_FALSE(checkJsonStructure(nested(1000000), "x.json").ok());
  const Status inObject =
      checkJsonStructure("{\"a\": {\"b\": [1, 2, " + nested(80) + "]}}", "x.json");
  ASSERT_FALSE(inObject.ok());
  EXPECT_NE(inObject.error().message.find("x.json: a.b[2][0]"), std::string::npos)
      << inObject.error().message;
}

TEST(JsonStructure, DuplicateKeysAreRefusedWithTheirPath) {
  const Status dup = checkJsonStructure(R"({"a": [{"k": 1}, {"k": 1, "k": 2}]})", "x.json");
  ASSERT_FALSE(dup.ok());
  EXPECT_EQ(dup.error().message, "x.json: a[1]: duplicate key 'k'");
  const Status top = checkJsonStructure(R"({"a": 1, "b": {"a": 2}, "a": 3})", "x.json");
  ASSERT_FALSE(top.ok());
  EXPECT_EQ(top.error().message, "x.json: duplicate key 'a'");
  EXPECT_TRUE(
      checkJsonStructure(R"({"a": {"a": {"a": 1}}, "b": [{"a": 1}, {"a": 2}]})", "x.json").ok());
}

TEST(JsonStructure, MalformedTextIsReportedByPosition) {
  EXPECT_EQ(checkJsonStructure("{\"a\": 1,,}", "x.json").error().message,
            "x.json: invalid JSON at byte 9");
  EXPECT_NE(checkJsonStructure("[1e999]", "x.json").error().message.find("number overflow"),
            std::string::npos);
  EXPECT_FALSE(checkJsonStructure("", "x.json").ok());
  EXPECT_FALSE(checkJsonStructure("[1] [2]", "x.json").ok());
}

// ---------------------------------------------------------------------------------------------
// Text from files reaches the terminal escaped and bounded.

TEST(PrintableText, ControlCharactersAreEscapedAndLengthCapped) {
  const std::string evil = std::string("a\nwrote fake.png\x1b[2J") + '\0' + "b\x7f";
  EXPECT_EQ(printable(evil), "a\\nwrote fake.png\\x1b[2J\\x00b\\x7f");
  EXPECT_EQ(printable("h\xc3\xa9llo"), "h\xc3\xa9llo");  // UTF-8 kept
  const std::string longText(5000, 'x');
  const std::string cut = quoteText(longText);
  EXPECT_EQ(cut, "'" + std::string(kMaxQuotedBytes, 'x') + "... (5000 bytes)'");
}

// ---------------------------------------------------------------------------------------------
// Files: a FIFO is never opened; a failed write never leaves a half-written file by the name.

class FileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) / ("vantage_file_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::size_t entries() const {
    return std::size_t(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()));
  }
  fs::path dir_;
};

TEST_F(FileTest, AFifoIsNotAFile) {
  const std::string fifo = (dir_ / "pipe.glb").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto r = readFile(fifo);  // would block forever if opened
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, fifo + ": not a regular file (a FIFO, device or socket)");
}

TEST_F(FileTest, AFailedWriteLeavesTheOldFileAndNoPartialOne) {
  const std::string path = (dir_ / "out.png").string();
  ASSERT_TRUE(writeTextFile(path, "old").ok());
  // RLIMIT_FSIZE makes the write fail part-way (EFBIG), as a full disk would.
  std::signal(SIGXFSZ, SIG_IGN);
  rlimit before{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &before), 0);
  rlimit limited = before;
  limited.rlim_cur = 1024;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &limited), 0);
  const std::string big(100000, 'x');
  const Status st = writeTextFile(path, big);
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &before), 0);
  std::signal(SIGXFSZ, SIG_DFL);
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.error().message, path + ": cannot write (File too large)");
  std::ifstream in(path);
  std::string kept((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(kept, "old");
  EXPECT_EQ(entries(), 1u);  // no partial file beside it
  ASSERT_TRUE(writeTextFile(path, big).ok());
  EXPECT_EQ(fs::file_size(path), big.size());
  EXPECT_EQ(entries(), 1u);
}

TEST_F(FileTest, AMissingAssetRootIsNamedAsSuch) {
  const auto r = resolveWithin((dir_ / "nonexistent").string(), dir_.string(), "a.json");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("no such folder"), std::string::npos) << r.error().message;
  EXPECT_EQ(r.error().message.find("outside"), std::string::npos) << r.error().message;
}

}  // namespace
}  // namespace vantage
