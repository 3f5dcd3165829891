#pragma once
// ProgramFeed: the bytes of one send, piece by piece, in constant memory (the program is read as it is sent):
//   leader (leader_bytes x leader_char) | preamble lines (resume) | program lines from `start_offset` |
//   trailer (trailer_bytes x leader_char) | end-of-transmission char (when the profile has one)
// Program lines are sent verbatim with the profile's line end (a CR before LF in the file is dropped and the
// profile's end written instead). Each program line is checked with the BlockChecker before it is handed out
// (CheckMode Off ignores its errors; resume points are still marked).
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "common/port_profile.h"
#include "dnc/stream/block_checker.h"

namespace dnc {

struct WirePiece {
  enum class Kind { Leader, Preamble, Program, Trailer, EndOfTransmission } kind = Kind::Program;
  std::string bytes;               // exactly what goes on the wire
  std::size_t line = 0;            // program line (1-based) for Kind::Program, else 0
  std::uintmax_t file_offset = 0;  // offset of the line in the program file
  bool resume_point = false;
  std::optional<std::string> check_error;  // set when the checker rejected this line
};

struct FeedSettings {
  std::filesystem::path program;
  std::uintmax_t start_offset = 0;         // byte offset of the first program line to send
  std::size_t start_line = 1;              // its line number
  std::vector<std::string> preamble;       // lines sent before the program (without line ends)
  std::size_t max_line_bytes = 64 * 1024;  // longer lines are refused (constant memory)
};

class ProgramFeed {
 public:
  /// Opens the program; throws InputError naming it when it cannot be read.
  ProgramFeed(FeedSettings settings, const common::PortProfile& port, BlockChecker* checker, CheckMode mode);

  /// The next piece, or nothing at the end. Throws InputError "<program>:<line>: line longer than N bytes".
  std::optional<WirePiece> next();
  /// Wire bytes of one program line of `text_bytes` characters under this profile.
  std::size_t wire_line_bytes(std::size_t text_bytes) const { return text_bytes + line_end_.size(); }
  const std::string& line_end() const { return line_end_; }

 private:
  enum class Phase { Leader, Preamble, Program, Trailer, EndOfTransmission, Done };
  std::optional<WirePiece> next_program_line();
  FeedSettings settings_;
  const common::PortProfile& port_;
  BlockChecker* checker_;
  CheckMode mode_;
  std::ifstream in_;
  std::string line_end_;
  std::string text_;
  Phase phase_ = Phase::Leader;
  std::size_t preamble_index_ = 0;
  std::size_t line_ = 0;
  std::uintmax_t offset_ = 0;
};

/// Line end bytes of a profile: "\n" or "\r\n".
std::string line_end_bytes(const common::PortProfile& port);

}  // namespace dnc
