#include "engine/gcode/scan.h"

#include <algorithm>
#include <cmath>
#include <fstream>

#include "engine/gcode/line_splitter.h"
#include "engine/gcode/parser.h"
#include "engine/gcode/program_flow.h"

namespace engine {
namespace {

// Walks the lines up to the target, keeping the state before each block and the last resume point.
class ScanLoop {
 public:
  ScanLoop(BlockTarget target, const ScanOptions& options) : target_(target), options_(options) {
    state_.position_tip_mm = options.start_tip_mm;
  }

  // Returns true when the target was reached (result_ is then complete).
  bool line(const LineSplitter& splitter) {
    const std::size_t number = splitter.line_number();
    if (splitter.line_length() > options_.limits.block_length_max_chars) {
      throw GcodeInputError("", block_too_long_error(number, splitter.line_length(), options_.limits));
    }
    ParseResult parsed = parse_block(splitter.line(), number, options_.limits);
    if (!parsed.ok()) throw GcodeInputError("", parsed.error());
    const Block& block = parsed.block();
    const bool words = block.has_words();
    // Lines of a subprogram's definition are stored, not run: no target, no resume point among them.
    const bool defining = flow_.storing() || (block.kind == BlockKind::Header && block.program_suffix == "SPF");
    const bool is_target =
        !defining && (target_.by == BlockTarget::By::Line ? static_cast<long>(number) == target_.value
                                                          : (block.n && *block.n == target_.value));
    if (block.kind == BlockKind::Header && !defining && !result_.main_header_offset) {
      result_.main_header_offset = splitter.line_offset();
    }
    if (std::optional<GcodeError> e = flow_.take(block, state_)) throw GcodeInputError("", *e);
    if (defining) return false;
    if (!words) {
      while (flow_.next()) {
      }
      return is_target ? reached(splitter) : false;
    }
    note_reentry(block, number, splitter.line_offset());
    if (is_target) return reached(splitter);
    // The line and, for a call, every block it runs (the state after a call is where the subprogram left it).
    const std::optional<GcodeError> e = flow_.run_all([&](const FlowStep& step) -> std::optional<GcodeError> {
      if (!step.block->has_words()) return std::nullopt;
      const double z_before = state_.position_tip_mm.z;
      ModalState::Effect effect = state_.apply(*step.block, options_.limits);
      if (!effect.ok()) return effect.error;
      if (effect.move) {
        const bool arc = effect.move->kind == MoveKind::ArcCw || effect.move->kind == MoveKind::ArcCcw;
        inside_helix_ = arc && std::abs(state_.position_tip_mm.z - z_before) > 1e-9;
      }
      if (step.block->z) z_known_ = true;
      if (z_known_) result_.highest_tip_z_mm = std::max(result_.highest_tip_z_mm, state_.position_tip_mm.z);
      return std::nullopt;
    });
    if (e) throw GcodeInputError("", *e);
    ++result_.blocks_scanned;
    return false;
  }

  ScanResult finish() {
    result_.state_before = state_;
    return std::move(result_);
  }

 private:
  // Keeps the block as the last re-entry point, or says why it is not one (see scan.h).
  void note_reentry(const Block& block, std::size_t number, std::size_t offset) {
    const bool modal_arc = state_.motion == MotionMode::ArcCw || state_.motion == MotionMode::ArcCcw;
    const char* why = nullptr;
    if (state_.program_ended)
      why = "after the program's end";
    else if (!z_known_)
      why = "before the program's first Z";
    else if (modal_arc && !block.g_word(GGroup::Motion))
      why = "it continues a G2/G3 arc without its own G word";
    else if (inside_helix_)
      why = "it starts inside a helix (a G2/G3 that changes Z)";
    if (why) {
      result_.not_reentry_why = "line " + std::to_string(number) + ": " + why;
      return;
    }
    ReentryPoint rp;
    rp.block_number = block.n ? *block.n : -1;
    rp.line = number;
    rp.byte_offset = offset;
    rp.state_before = state_;
    result_.reentry_point = rp;
    result_.not_reentry_why.clear();
  }

  bool reached(const LineSplitter& splitter) {
    result_.found = true;
    result_.line = splitter.line_number();
    result_.byte_offset = splitter.line_offset();
    return true;
  }

  BlockTarget target_;
  const ScanOptions& options_;
  ModalState state_;
  ProgramFlow flow_;
  ScanResult result_;
  bool z_known_ = false;
  bool inside_helix_ = false;  // the last move was a helix: the tool is inside what it is cutting
};

}  // namespace

ScanResult scan_to_block(std::istream& program, BlockTarget target, const ScanOptions& options) {
  LineSplitter splitter(options.limits.block_length_max_chars + 1);
  ScanLoop loop(target, options);
  char buffer[1 << 14];
  bool done = false;
  while (!done && program) {
    program.read(buffer, sizeof buffer);
    const std::streamsize got = program.gcount();
    for (std::streamsize i = 0; i < got && !done; ++i) {
      if (splitter.push(buffer[i])) done = loop.line(splitter);
    }
  }
  if (program.bad()) throw common::RuntimeError("read error while scanning the program");
  if (!done && splitter.finish()) loop.line(splitter);
  return loop.finish();
}

ScanResult scan_file_to_block(const std::filesystem::path& program, BlockTarget target, const ScanOptions& options) {
  std::ifstream in(program, std::ios::binary);
  if (!in) throw common::InputError(program.string() + ": cannot open the program");
  try {
    return scan_to_block(in, target, options);
  } catch (const GcodeInputError& e) {
    throw GcodeInputError(program.string(), e.error());
  }
}

}  // namespace engine
