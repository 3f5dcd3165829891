// `spiraldnc post`: check a program in the 802D dialect, or re-post it with other settings.
//   spiraldnc post --check PROGRAM          every error as "PROGRAM:LINE:COLUMN: reason"; exit 2 if any
//   spiraldnc post PROGRAM -o OUT [...]     read into moves, merge/fit, write OUT
#include <iostream>
#include <memory>

#include "app/commands/command_table.h"
#include "common/error.h"
#include "common/machine_profile.h"
#include "common/port_profile.h"
#include "common/profile_locator.h"
#include "common/tool_profile.h"
#include "dnc/flow/line_rate.h"
#include "engine/gcode/dialect.h"
#include "engine/gcode/number_format.h"
#include "engine/gcode/post_program.h"
#include "engine/gcode/program_name.h"
#include "engine/gcode/program_reader.h"

namespace app {
namespace {

struct PostOptions {
  std::string program;
  std::string output;
  bool check = false;
  std::string machine = "siemens-802d";
  std::string tool;
  std::string port = "802d-default";
  std::string name;
  bool no_block_numbers = false;
  int block_start = -1;
  int block_step = -1;
  int decimals = -1;
  double tolerance_mm = 0;
  bool arcs = false;
};

int run_check(const PostOptions& o, const common::MachineProfile& machine) {
  engine::ReadOptions read;
  read.limits = engine::dialect_limits_for(machine);
  read.stop_at_first_error = false;
  read.max_errors = 1000;
  engine::ToolPath moves;
  const engine::ReadResult r = engine::read_program_file(o.program, moves, read);
  for (const auto& e : r.errors) std::cout << o.program << ":" << e.message() << "\n";
  if (!r.ok()) {
    std::cerr << "spiraldnc: " << o.program << ": " << r.errors.size() << (r.errors.size() == 1 ? " error" : " errors")
              << (r.errors.size() >= read.max_errors ? " (more not shown)" : "") << "\n";
    return common::kExitInput;
  }
  if (!r.program_end_seen) {
    // The control raises "illegal end of file" when the data ends without M30/M02 (simulator alarm 14000).
    std::cerr << "spiraldnc: " << o.program << ":" << r.lines << ": program ends without M30 or M02\n";
    return common::kExitInput;
  }
  std::cout << o.program << ": ok: " << r.lines << " lines, " << r.blocks << " blocks, " << r.moves << " moves, "
            << r.bytes << " bytes" << (r.program_name.empty() ? " (no %_N_NAME_MPF header)" : "") << "\n";
  return common::kExitOk;
}

// The re-post keeps the motion only (one tool, one spindle speed): a program that changes the tool, spindle,
// feed mode or stops between its moves is refused rather than silently flattened.
engine::BlockObserver motion_only_guard(const std::string& program, const engine::ToolPath& moves) {
  auto spindle_stopped = std::make_shared<bool>(false);  // an M5 after the first move
  return [&program, &moves, spindle_stopped](const engine::Block& b, const engine::ModalState&, std::size_t) {
    if (moves.moves().empty()) return;
    const auto& spindle = b.m_word(engine::MGroup::Spindle);
    const auto& stop = b.m_word(engine::MGroup::Stop);
    const bool ends = stop && (*stop == 2 || *stop == 30 || *stop == 17);
    const bool changes = b.t || b.d || b.s || b.m_word(engine::MGroup::ToolChange) || (stop && !ends) ||
                         (spindle && *spindle != 5) || b.non_modal || b.g_word(engine::GGroup::FeedMode) ||
                         b.g_word(engine::GGroup::Units) || b.g_word(engine::GGroup::WorkOffset);
    if (changes || (*spindle_stopped && b.has_axis_words())) {
      throw common::InputError(program + ":" + std::to_string(b.line_number) +
                               ": post re-posts programs with one tool and spindle setting only; this block changes "
                               "tool, spindle, units, offsets or stops between moves");
    }
    if (spindle && *spindle == 5) *spindle_stopped = true;
  };
}

engine::PostSettings settings_for(const PostOptions& o, const common::MachineProfile& machine,
                                  const engine::ReadResult& read) {
  common::ToolProfile tool;
  if (!o.tool.empty()) tool = common::load_tool_profile(common::locate_profile(common::ProfileKind::Tool, o.tool));
  const std::string stem = std::filesystem::path(o.output).stem().string();
  const std::string name = !o.name.empty() ? o.name
                           : !read.program_name.empty()
                               ? read.program_name
                               : engine::program_name_from_stem(stem, machine.program_name_max_chars);
  engine::PostSettings s = engine::post_settings_for(machine, tool, name);
  // Keep the program's own tool, offset and spindle unless a tool profile was named.
  const engine::ModalState& st = read.final_state;
  if (o.tool.empty() && st.tool > 0) s.tool_number = st.tool;
  if (o.tool.empty() && st.offset > 0) s.offset_number = st.offset;
  if (st.spindle_rpm > 0) s.spindle_rpm = st.spindle_rpm;
  if (st.spindle == engine::SpindleState::Ccw) s.spindle_cw = false;
  if (o.no_block_numbers) s.block_numbers = false;
  if (o.block_start >= 0) s.block_number_start = o.block_start;
  if (o.block_step >= 0) s.block_number_step = o.block_step;
  if (o.decimals >= 0) s.decimals = o.decimals;
  s.header_comments.push_back("re-posted by spiraldnc from " +
                              engine::program_name_from_stem(std::filesystem::path(o.program).filename().string(), 60));
  return s;
}

int run_repost(const PostOptions& o, const common::MachineProfile& machine) {
  if (o.output.empty()) throw common::InputError("post: -o OUT is required (or --check to only check)");
  if (o.tolerance_mm < 0 || o.tolerance_mm > 1) {
    throw common::InputError("post: --tolerance " + engine::format_decimal(o.tolerance_mm, 4) +
                             " is out of range 0..1 mm");
  }
  if (o.arcs && o.tolerance_mm <= 0) throw common::InputError("post: --arcs needs --tolerance above 0");
  const common::PortProfile port = common::load_port_profile(common::locate_profile(common::ProfileKind::Port, o.port));
  engine::ReadOptions read;
  read.limits = engine::dialect_limits_for(machine);
  // The control's position before the program is unknown: the writer's approach goes up to safe Z first and
  // then to XY, so the input is read as starting at safe Z above X0 Y0 (its own approach and retract stay
  // moves of the path, never a plunge from an assumed Z0).
  read.start_tip_mm = {0, 0, machine.safe_z_mm};
  engine::ToolPath moves;
  const engine::ReadResult r = engine::read_program_file(o.program, moves, read, motion_only_guard(o.program, moves));
  if (!r.ok()) throw engine::GcodeInputError(o.program, r.errors.front());
  const engine::PostSettings settings = settings_for(o, machine, r);
  engine::MergeOptions merge;
  merge.chord_tolerance_mm = o.tolerance_mm;
  merge.fit_arcs = o.arcs;
  if (o.tolerance_mm > 0) {
    std::cerr << "spiraldnc: warning: merged segments stay within " << engine::format_decimal(o.tolerance_mm, 4)
              << " mm of the program's points but are not re-checked against a surface (post has no mesh)\n";
  }
  const engine::PostResult result = engine::post_program(moves, settings, merge, o.output);
  const auto& rep = result.report;
  std::cout << o.output << ": " << rep.bytes << " bytes, " << rep.blocks << " blocks (" << r.blocks << " before), "
            << result.merge.moves_in << " moves -> " << result.merge.moves_out << " (" << result.merge.arcs_out
            << " arcs), " << rep.resume_points << " resume points\n";
  std::cout << "streaming needs " << engine::format_decimal(rep.mean_bytes_per_s, 0) << " B/s mean, "
            << engine::format_decimal(rep.peak_bytes_per_s, 0) << " B/s peak at the programmed feed; port '"
            << port.name << "' carries " << engine::format_decimal(port.line_bytes_per_s(), 0) << " B/s\n";
  if (const std::string warning = dnc::line_rate_warning(rep, port); !warning.empty())
    std::cerr << "spiraldnc: " << warning << "\n";
  return common::kExitOk;
}

}  // namespace

void add_post_command(CLI::App& root, CommandTable& table) {
  auto o = std::make_shared<PostOptions>();
  CLI::App* cmd = root.add_subcommand("post", "Check or re-post a program in the 802D dialect");
  cmd->add_option("PROGRAM", o->program, "An 802D program (%_N_NAME_MPF ...)")->required();
  cmd->add_flag("--check", o->check, "Only check: print every error as PROGRAM:LINE:COLUMN: reason (exit 2 if any)");
  cmd->add_option("-o,--output", o->output, "Program to write");
  cmd->add_option("--profile", o->machine, "Machine profile name or path")->capture_default_str();
  cmd->add_option("--tool", o->tool, "Tool profile for T and D (default: keep the program's)");
  cmd->add_option("--port", o->port, "Port profile whose line rate the bytes per second are checked against")
      ->capture_default_str();
  cmd->add_option("--name", o->name, "Program name (letters, digits, _; default: the input's)");
  cmd->add_flag("--no-block-numbers", o->no_block_numbers, "Write no N numbers (saves bytes on a slow line)");
  cmd->add_option("--block-start", o->block_start, "First N number (default: the profile's)");
  cmd->add_option("--block-step", o->block_step, "N number step (default: the profile's)");
  cmd->add_option("--decimals", o->decimals, "Decimals of X Y Z I J K F (default: the profile's)")
      ->check(CLI::Range(0, 6));
  cmd->add_option("--tolerance", o->tolerance_mm, "Merge points within this chord deviation, mm (default 0: none)");
  cmd->add_flag("--arcs", o->arcs, "Fit G2/G3 arcs within the same tolerance");
  table.push_back({cmd, [o]() -> int {
                     const common::MachineProfile machine =
                         common::load_machine_profile(common::locate_profile(common::ProfileKind::Machine, o->machine));
                     return o->check ? run_check(*o, machine) : run_repost(*o, machine);
                   }});
}

}  // namespace app
