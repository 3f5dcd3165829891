#include "dnc/stream/gcode_block_checker.h"

#include "engine/gcode/parser.h"

namespace dnc {
namespace {

// "LINE:COLUMN: reason", as `post --check` prints it after the file name.
std::string located(const engine::GcodeError& error) { return error.message(); }

}  // namespace

GcodeBlockChecker::GcodeBlockChecker(const common::MachineProfile& machine, engine::ModalState state, bool z_known)
    : limits_(engine::dialect_limits_for(machine)),
      safe_z_mm_(machine.safe_z_mm),
      state_(std::move(state)),
      z_known_(z_known) {}

BlockVerdict GcodeBlockChecker::check(std::string_view line, std::size_t line_number) {
  BlockVerdict verdict;
  const engine::ParseResult parsed = engine::parse_block(line, line_number, limits_);
  if (!parsed.ok()) {
    verdict.error = located(parsed.error());
    return verdict;
  }
  const engine::Block& block = parsed.block();
  const bool defining = flow_.storing() || block.kind == engine::BlockKind::Header;
  if (auto e = flow_.take(block, state_)) {
    verdict.error = located(*e);
    return verdict;
  }
  if (defining || block.kind != engine::BlockKind::Normal) {
    while (flow_.next()) {
    }
    return verdict;
  }
  if (engine::resume_index_of_comment(block.comment) >= 0) after_resume_comment_ = true;
  if (!block.has_words()) {
    while (flow_.next()) {
    }
    return verdict;
  }
  const bool starts_at_safe_z =
      z_known_ && state_.distance == engine::DistanceMode::Absolute && state_.position_tip_mm.z >= safe_z_mm_ - 1e-9;
  // The line and, for a call, every block it runs, each validated against the state the one before left.
  const std::optional<engine::GcodeError> error = flow_.run_all([&](const engine::FlowStep& step) {
    const engine::ModalState::Effect effect = state_.apply(*step.block, limits_);
    if (effect.ok() && step.block->z) z_known_ = true;
    return effect.error;
  });
  if (error) {
    verdict.error = located(*error);
    return verdict;
  }
  verdict.resume_point = !state_before_ended_ && (after_resume_comment_ || starts_at_safe_z);
  state_before_ended_ = state_.program_ended;
  after_resume_comment_ = false;
  return verdict;
}

std::unique_ptr<BlockChecker> make_gcode_checker(const common::MachineProfile& machine) {
  return std::make_unique<GcodeBlockChecker>(machine, engine::ModalState{}, false);
}

}  // namespace dnc
