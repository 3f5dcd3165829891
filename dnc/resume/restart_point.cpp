#include "dnc/resume/restart_point.h"

#include <fstream>

#include "common/error.h"
#include "engine/gcode/parser.h"
#include "engine/gcode/scan.h"

namespace dnc {
namespace {

// The line at `offset` of `program` and whether it programs a motion word.
bool line_has_motion_word(const std::filesystem::path& program, std::uintmax_t offset, std::size_t line,
                          const engine::DialectLimits& limits) {
  std::ifstream in(program, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(offset));
  std::string text;
  std::getline(in, text);
  if (!text.empty() && text.back() == '\r') text.pop_back();
  const engine::ParseResult parsed = engine::parse_block(text, line, limits);
  return parsed.ok() && parsed.block().g_word(engine::GGroup::Motion);
}

// The first line with words (after %_N_ header, ;$PATH and comments) and its offset.
void first_line_with_words(const std::filesystem::path& program, const engine::DialectLimits& limits,
                           RestartChoice& choice) {
  std::ifstream in(program, std::ios::binary);
  std::string text;
  std::uintmax_t offset = 0;
  for (std::size_t n = 1; std::getline(in, text); ++n) {
    const std::uintmax_t length = text.size() + 1;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    const engine::ParseResult parsed = engine::parse_block(text, n, limits);
    if (parsed.ok() && parsed.block().has_words()) {
      choice.restart_line = n;
      choice.restart_offset = offset;
      return;
    }
    offset += length;
  }
  choice.restart_line = 1;
  choice.restart_offset = 0;
}

// True when a line before `line` programs Z: only then is the state's position a real re-entry point.
bool z_programmed_before(const std::filesystem::path& program, std::size_t line, const engine::DialectLimits& limits) {
  std::ifstream in(program, std::ios::binary);
  std::string text;
  for (std::size_t n = 1; n < line && std::getline(in, text); ++n) {
    if (!text.empty() && text.back() == '\r') text.pop_back();
    const engine::ParseResult parsed = engine::parse_block(text, n, limits);
    if (parsed.ok() && parsed.block().z) return true;
  }
  return false;
}

}  // namespace

std::size_t first_unsure_line(const JournalState& journal, const std::filesystem::path& program,
                              std::size_t buffer_size_bytes, std::size_t margin_bytes) {
  const SegmentRecord& seg = journal.segment;
  const std::uintmax_t drained = journal.progress ? journal.progress->drained_bytes : 0;
  const std::uintmax_t behind = seg.preamble_bytes + buffer_size_bytes + margin_bytes;
  if (drained <= behind) return seg.restart_block;
  const std::uintmax_t executed_before = drained - behind;  // program wire bytes surely out of the buffer
  const std::size_t end_bytes = journal.job.line_ending == "CRLF" ? 2 : 1;
  std::ifstream in(program, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(seg.restart_offset));
  std::uintmax_t wire = 0;
  std::size_t line = seg.restart_block;
  std::string text;
  while (std::getline(in, text)) {
    if (!text.empty() && text.back() == '\r') text.pop_back();
    wire += text.size() + end_bytes;
    if (wire > executed_before) break;  // `line` holds the first byte that may still be in the buffer
    ++line;
  }
  return line > seg.restart_block ? line - 1 : seg.restart_block;
}

RestartChoice choose_restart(const JournalState& journal, const std::filesystem::path& program,
                             const common::MachineProfile& machine, OperatorTarget target, std::size_t margin_bytes) {
  engine::ScanOptions options;
  options.limits = engine::dialect_limits_for(machine);
  RestartChoice choice;
  if (target.by != OperatorTarget::By::None) {
    const auto block = target.by == OperatorTarget::By::Line ? engine::BlockTarget::line(target.value)
                                                             : engine::BlockTarget::block_number(target.value);
    const engine::ScanResult scan = engine::scan_file_to_block(program, block, options);
    const std::string name =
        (target.by == OperatorTarget::By::Line ? "line " : "block N") + std::to_string(target.value);
    if (!scan.found) throw common::InputError(program.string() + ": no " + name + " in the program");
    choice.restart_line = choice.first_unsure_line = scan.line;
    choice.restart_offset = scan.byte_offset;
    choice.state_before = scan.state_before;
    choice.from_start = false;
    choice.why = "operator's " + name + " (line " + std::to_string(scan.line) + ")";
  } else {
    const std::size_t buffer = std::max(machine.buffer_size_bytes, journal.job.buffer_size_bytes);
    choice.first_unsure_line = first_unsure_line(journal, program, buffer, margin_bytes);
    const engine::ScanResult scan =
        engine::scan_file_to_block(program, engine::BlockTarget::line(long(choice.first_unsure_line)), options);
    if (scan.reentry_point) {
      choice.restart_line = scan.reentry_point->line;
      choice.restart_offset = scan.reentry_point->byte_offset;
      choice.state_before = scan.reentry_point->state_before;
      choice.from_start = false;
      if (choice.restart_line == choice.first_unsure_line) {
        choice.why = "the block before the first that may not have executed";
      } else {
        choice.why = "line " + std::to_string(choice.first_unsure_line) + " cannot be entered from above (" +
                     scan.not_reentry_why + "): stepped back to line " + std::to_string(choice.restart_line);
      }
    } else {
      choice.why = "no block before line " + std::to_string(choice.first_unsure_line) + " can be entered from above (" +
                   scan.not_reentry_why + "): the whole program again";
    }
  }
  if (choice.from_start) {
    first_line_with_words(program, options.limits, choice);
    choice.state_before = engine::ModalState{};
  }
  choice.restart_has_motion_word =
      line_has_motion_word(program, choice.restart_offset, choice.restart_line, options.limits);
  choice.position_known = z_programmed_before(program, choice.restart_line, options.limits);
  return choice;
}

}  // namespace dnc
