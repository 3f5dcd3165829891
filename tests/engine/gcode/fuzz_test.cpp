// Fuzz-style robustness: random bytes and random mutations of valid programs go through the whole reader
// (splitter, parser, modal state) and the scan. Nothing may crash, hang or throw anything but the documented
// GcodeInputError from the scan; every error must name a line inside the input and a column.
#include <gtest/gtest.h>

#include <random>
#include <sstream>

#include "engine/gcode/gcode_test_paths.h"
#include "engine/gcode/gcode_writer.h"
#include "engine/gcode/program_reader.h"
#include "engine/gcode/scan.h"

namespace engine {
namespace {

class CountingSink : public MoveSink {
 public:
  void move(const Move& m) override {
    ++moves;
    ASSERT_TRUE(std::isfinite(m.end_tip_mm.x) && std::isfinite(m.end_tip_mm.y) && std::isfinite(m.end_tip_mm.z));
  }
  std::size_t moves = 0;
};

void feed_everything(const std::string& bytes) {
  std::size_t lines = 1;
  for (char c : bytes) lines += c == '\n';
  ReadOptions options;
  options.stop_at_first_error = false;
  options.limits.block_length_max_chars = 80;
  std::istringstream in(bytes);
  CountingSink sink;
  const ReadResult r = read_program(in, sink, options);
  EXPECT_EQ(r.bytes, bytes.size());
  for (const GcodeError& e : r.errors) {
    EXPECT_GE(e.line, 1u);
    EXPECT_LE(e.line, lines);
    EXPECT_GE(e.column, 1u);
    EXPECT_FALSE(e.reason.empty());
  }
  std::istringstream again(bytes);
  try {
    scan_to_block(again, BlockTarget::line(static_cast<long>(lines / 2 + 1)));
  } catch (const GcodeInputError& e) {
    EXPECT_GE(e.error().line, 1u);
  }
}

TEST(GcodeFuzz, RandomBytesNeverCrashOrHang) {
  std::mt19937 rng(12345);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<int> length(0, 400);
  for (int round = 0; round < 400; ++round) {
    std::string bytes(static_cast<std::size_t>(length(rng)), '\0');
    for (char& c : bytes) c = static_cast<char>(byte(rng));
    feed_everything(bytes);
  }
  // Printable noise drawn from the dialect's own alphabet reaches deeper into the parser.
  const std::string alphabet = "GMXYZIJKFSTDNCR=.-+0123456789 ;%_\n\r";
  std::uniform_int_distribution<std::size_t> pick(0, alphabet.size() - 1);
  for (int round = 0; round < 600; ++round) {
    std::string bytes(static_cast<std::size_t>(length(rng)), ' ');
    for (char& c : bytes) c = alphabet[pick(rng)];
    feed_everything(bytes);
  }
}

TEST(GcodeFuzz, MutationsOfAValidProgramNeverCrashOrHang) {
  std::ostringstream out;
  GcodeWriter writer(PostSettings{}, out);
  test_paths::parallel_rows(2, 5, 1, 0.5, 1000).replay(writer);
  const std::string valid = out.str();
  feed_everything(valid);
  std::mt19937 rng(777);
  std::uniform_int_distribution<std::size_t> where(0, valid.size() - 1);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<int> op(0, 3);
  for (int round = 0; round < 500; ++round) {
    std::string text = valid;
    const int edits = 1 + round % 8;
    for (int e = 0; e < edits && !text.empty(); ++e) {
      const std::size_t at = where(rng) % text.size();
      switch (op(rng)) {
        case 0:
          text[at] = static_cast<char>(byte(rng));
          break;  // flip a byte
        case 1:
          text.erase(at, 1 + at % 5);
          break;  // delete a few
        case 2:
          text.insert(at, text.substr(where(rng) % text.size(), 7));
          break;  // duplicate a piece
        default:
          text.insert(at, 1, "GXZF.-=;\n%"[at % 10]);
          break;  // insert a dialect character
      }
    }
    feed_everything(text);
  }
}

}  // namespace
}  // namespace engine
