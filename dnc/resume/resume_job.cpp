#include "dnc/resume/resume_job.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "common/error.h"
#include "dnc/journal/program_hash.h"
#include "dnc/resume/reentry_preamble.h"
#include "dnc/stream/gcode_block_checker.h"
#include "engine/gcode/parser.h"
#include "engine/gcode/scan.h"

namespace dnc {
namespace {

common::Parity parity_of(const std::string& text) {
  if (text == "even") return common::Parity::Even;
  if (text == "odd") return common::Parity::Odd;
  return common::Parity::None;
}

common::Handshake handshake_of(const std::string& text) {
  if (text == "rtscts") return common::Handshake::RtsCts;
  if (text == "none") return common::Handshake::None;
  return common::Handshake::XonXoff;
}

// What the control needs again before the resumed lines: every subprogram sent before the main program (its
// calls must find them, even on a control that lost them with its power), then the main program's
// %_N_NAME_MPF and ;$PATH= lines, up to its first block with words.
std::vector<std::string> transfer_prologue(const std::filesystem::path& program, const engine::DialectLimits& limits) {
  std::vector<std::string> lines;
  std::ifstream in(program, std::ios::binary);
  std::string text;
  engine::ProgramFlow flow;
  engine::ModalState state;
  for (std::size_t n = 1; std::getline(in, text); ++n) {
    if (!text.empty() && text.back() == '\r') text.pop_back();
    const engine::ParseResult parsed = engine::parse_block(text, n, limits);
    if (!parsed.ok()) break;
    const engine::Block& block = parsed.block();
    const bool defining = flow.storing() || (block.kind == engine::BlockKind::Header && block.program_suffix == "SPF");
    if (!defining && block.has_words()) break;
    if (flow.take(block, state)) break;
    if (defining || block.kind != engine::BlockKind::Normal) lines.push_back(text);
  }
  return lines;
}

// The subprograms the prologue stores, for the checker of the lines after the restart.
engine::SubprogramLibrary subprograms_of(const std::vector<std::string>& prologue,
                                         const engine::DialectLimits& limits) {
  engine::ProgramFlow flow;
  engine::ModalState state;
  for (std::size_t i = 0; i < prologue.size(); ++i) {
    const engine::ParseResult parsed = engine::parse_block(prologue[i], i + 1, limits);
    if (parsed.ok()) flow.take(parsed.block(), state);
  }
  return flow.library();
}

void check_preamble(const std::vector<std::string>& lines, const common::MachineProfile& machine) {
  GcodeBlockChecker checker(machine, engine::ModalState{}, false);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (auto error = checker.check(lines[i], i + 1).error) {
      throw common::RuntimeError("re-entry preamble line '" + lines[i] + "' is refused by the G-code check: " + *error);
    }
  }
}

// The program's own safe height: the highest tip Z it moves to (planned programs rapid there between areas
// and at their ends; the safe height is the part's top plus a clearance, not a fixed Z). Re-entry retracts
// there, or to the profile's safe_z_mm when that is higher.
common::MachineProfile with_program_safe_height(const common::MachineProfile& machine,
                                                const std::filesystem::path& program) {
  engine::ScanOptions options;
  options.limits = engine::dialect_limits_for(machine);
  const engine::ScanResult whole = engine::scan_file_to_block(program, engine::BlockTarget::line(-1), options);
  common::MachineProfile out = machine;
  if (std::isfinite(whole.highest_tip_z_mm)) out.safe_z_mm = std::max(machine.safe_z_mm, whole.highest_tip_z_mm);
  return out;
}

}  // namespace

ResumePlan plan_resume(const ResumeRequest& request_in) {
  ResumeRequest request = request_in;
  ResumePlan plan;
  plan.journal = read_journal(request.journal);
  const JobRecord& job = plan.journal.job;
  if (plan.journal.torn_tail_bytes) {
    spdlog::warn("{}: torn last record ({} bytes) ignored", request.journal.string(), plan.journal.torn_tail_bytes);
  }
  if (plan.journal.completed() && !request.unfinished) {
    throw common::InputError(request.journal.string() + ": the job completed (" + job.program +
                             "): nothing to resume; if the control stopped before the program's end (a reset or "
                             "an alarm after the last byte was sent), resume with --unfinished");
  }
  const FileDigest now = sha256_file(job.program);
  if (now.sha256_hex != job.sha256_hex || now.size_bytes != job.size_bytes) {
    throw common::InputError(job.program + ": the program changed since the job started (SHA-256 " +
                             now.sha256_hex.substr(0, 12) + " is not the journal's " + job.sha256_hex.substr(0, 12) +
                             "): refusing to resume");
  }
  request.machine = with_program_safe_height(request_in.machine, job.program);
  plan.restart = choose_restart(plan.journal, job.program, request.machine, request.target);
  spdlog::info("resume: first line that may not have executed: {}; restart at line {} ({})",
               plan.restart.first_unsure_line, plan.restart.restart_line, plan.restart.why);

  StreamRequest& s = plan.stream;
  s.program = job.program;
  s.device = request.device.value_or(job.device);
  s.port = request.port;
  s.port.baud = job.baud;
  s.port.data_bits = job.data_bits;
  s.port.parity = parity_of(job.parity);
  s.port.stop_bits = job.stop_bits;
  s.port.handshake = handshake_of(job.handshake);
  s.port.line_ending = job.line_ending == "CRLF" ? common::LineEnding::CrLf : common::LineEnding::Lf;
  s.machine = request.machine;
  s.journal = request.journal;
  s.check = request.check;
  s.progress = request.progress;
  s.progress_out = request.progress_out;
  ResumeStart start;
  start.restart_line = plan.restart.restart_line;
  start.restart_offset = plan.restart.restart_offset;
  ReentryInput input;
  const engine::DialectLimits limits = engine::dialect_limits_for(request.machine);
  input.header_lines = transfer_prologue(job.program, limits);
  const engine::SubprogramLibrary subprograms = subprograms_of(input.header_lines, limits);
  input.state_before = plan.restart.state_before;
  input.restart_has_motion_word = plan.restart.restart_has_motion_word;
  input.position_known = plan.restart.position_known;
  start.preamble = reentry_preamble(input, request.machine);
  check_preamble(start.preamble, request.machine);
  // The checker continues from the state the preamble re-established (position: the re-entry point, or
  // the safe height when it is not known).
  engine::ModalState seed = plan.restart.state_before;
  if (!input.position_known) seed.position_tip_mm.z = request.machine.safe_z_mm;
  const common::MachineProfile machine = request.machine;
  s.make_checker = [seed, machine, subprograms] {
    auto checker = std::make_unique<GcodeBlockChecker>(machine, seed, true);
    checker->add_subprograms(subprograms);
    return checker;
  };
  s.resume = start;
  return plan;
}

StreamOutcome run_resume(const ResumeRequest& request) {
  const ResumePlan plan = plan_resume(request);
  return run_stream(plan.stream);
}

}  // namespace dnc
