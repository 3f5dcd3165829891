// `spiraldnc resume --journal FILE [--port DEV] [--from-block N] [--unfinished]`: resume an interrupted job
// (dnc::run_resume).
#include <iostream>

#include "app/commands/command_table.h"
#include "app/commands/stream_options.h"
#include "app/jobs/stream_outcome.h"
#include "common/error.h"
#include "common/machine_profile.h"
#include "common/port_profile.h"
#include "common/profile_locator.h"
#include "dnc/resume/resume_job.h"

namespace app {
namespace {

struct ResumeOptions {
  std::string journal;
  std::optional<std::string> device;
  std::optional<long> from_block;
  std::optional<long> from_line;
  bool unfinished = false;
  std::string machine = "siemens-802d";
  std::string port_profile = "802d-default";
  StreamCliOptions stream;  // --check, --progress (the line settings come from the journal)
};

int run(const ResumeOptions& o) {
  if (o.from_block && o.from_line) throw common::InputError("--from-block and --from-line exclude each other");
  dnc::ResumeRequest request;
  request.journal = o.journal;
  request.device = o.device;
  request.unfinished = o.unfinished;
  if (o.from_block) request.target = {dnc::OperatorTarget::By::BlockNumber, *o.from_block};
  if (o.from_line) request.target = {dnc::OperatorTarget::By::Line, *o.from_line};
  request.machine = common::load_machine_profile(common::locate_profile(common::ProfileKind::Machine, o.machine));
  request.port = common::load_port_profile(common::locate_profile(common::ProfileKind::Port, o.port_profile));
  apply_job_options(o.stream, request);
  const dnc::StreamOutcome outcome = dnc::run_resume(request);
  return report_stream_outcome(outcome);
}

}  // namespace

void add_resume_command(CLI::App& root, CommandTable& table) {
  auto o = std::make_shared<ResumeOptions>();
  CLI::App* sub = root.add_subcommand("resume", "Resume an interrupted job from its journal with safe re-entry");
  sub->add_option("--journal", o->journal, "Journal of the interrupted job")->required();
  sub->add_option("--port", o->device, "Serial device (default: the journal's)");
  sub->add_option("--from-block", o->from_block, "Restart at block N (the N number on the control's screen)");
  sub->add_option("--from-line", o->from_line, "Restart at line L of the program (programs without N numbers)");
  sub->add_flag("--unfinished", o->unfinished,
                "The job was sent whole but the control stopped before the program's end (a reset or an alarm "
                "after the last byte): resume it all the same");
  sub->add_option("--profile", o->machine, "Machine profile NAME|PATH (buffer size, safe Z, plunge feed)");
  sub->add_option("--port-profile", o->port_profile,
                  "Port profile NAME|PATH (framing, timeouts; line settings "
                  "come from the journal)");
  add_stream_cli_options(*sub, o->stream, false, false);
  table.push_back({sub, [o]() { return run(*o); }});
}

}  // namespace app
