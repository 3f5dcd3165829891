#pragma once
// LineSplitter: bytes of a program (file, pipe or a serial line as it arrives) -> lines, in constant memory.
// LF ends a line; every other byte below 0x20 (CR, NUL leader, DC1/DC3, EOT 0x1A) is dropped here, as the
// control drops leader/trailer bytes. A line longer than `keep_chars` keeps its first keep_chars characters
// and reports its true length, so the parser can refuse it as too long without the splitter growing.
#include <cstddef>
#include <string>

namespace engine {

class LineSplitter {
 public:
  /// `keep_chars`: characters stored per line (use DialectLimits::block_length_max_chars + 1).
  explicit LineSplitter(std::size_t keep_chars = 513) : keep_chars_(keep_chars) {}

  /// Adds one byte. Returns true when it ended a line: then line() / line_length() / line_number() /
  /// line_offset() describe that line until the next push().
  bool push(char byte);
  /// At end of input: true when an unterminated last line remains (it becomes the current line).
  bool finish();

  const std::string& line() const { return line_; }         // kept characters (no LF, no control bytes)
  std::size_t line_length() const { return line_length_; }  // true characters of the line (may be > kept)
  std::size_t line_number() const { return line_number_; }  // 1-based
  std::size_t line_offset() const { return line_offset_; }  // byte offset of the line's first byte
  std::size_t bytes_seen() const { return bytes_seen_; }

 private:
  void complete_line();
  std::size_t keep_chars_;
  std::string pending_;
  std::size_t pending_length_ = 0;
  std::size_t pending_offset_ = 0;
  bool pending_started_ = false;
  std::string line_;
  std::size_t line_length_ = 0;
  std::size_t line_number_ = 0;
  std::size_t line_offset_ = 0;
  std::size_t bytes_seen_ = 0;
};

}  // namespace engine
