// libFuzzer target: arbitrary bytes as an 802D program through the reader (lexer, parser, modal state, moves).
// Any crash, hang, sanitizer report or exception other than the module's own error results is a finding.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "engine/gcode/program_reader.h"

namespace {

struct CountingSink : engine::MoveSink {
  std::size_t moves = 0;
  void move(const engine::Move&) override { ++moves; }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  CountingSink sink;
  (void)engine::read_program(in, sink);
  return 0;
}
