// run_stream: the set-up and close-out around StreamJob (stream_request.h, stream_session.h).
#include <sys/resource.h>
#include <unistd.h>

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <iostream>

#include "common/error.h"
#include "dnc/journal/journal_reader.h"
#include "dnc/journal/journal_writer.h"
#include "dnc/journal/program_hash.h"
#include "dnc/stream/stream_job.h"
#include "dnc/stream/stream_session.h"
#include "dnc/stream/streaming_priority.h"

namespace dnc {
namespace {

double cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) / 1e6;
}

std::unique_ptr<BlockChecker> make_checker(const StreamRequest& request) {
  return request.make_checker ? request.make_checker() : make_gcode_checker(request.machine);
}

// --check strict: the whole (remaining) program is checked before a byte is sent, so a bad block at the
// end never leaves a half-run program on the control.
void precheck(const StreamRequest& request, const FeedSettings& settings) {
  auto checker = make_checker(request);
  FeedSettings program_only = settings;
  program_only.preamble.clear();
  ProgramFeed feed(program_only, request.port, checker.get(), CheckMode::Strict);
  while (auto piece = feed.next()) {
    if (piece->check_error) {
      throw common::InputError(request.program.string() + ":" + *piece->check_error + " (nothing sent)");
    }
  }
}

JobRecord job_record(const StreamRequest& request, const FileDigest& digest) {
  JobRecord job;
  job.program = std::filesystem::absolute(request.program).lexically_normal().string();
  job.size_bytes = digest.size_bytes;
  job.sha256_hex = digest.sha256_hex;
  job.device = request.device;
  job.baud = request.port.baud;
  job.data_bits = request.port.data_bits;
  job.parity = common::to_string(request.port.parity);
  job.stop_bits = request.port.stop_bits;
  job.handshake = common::to_string(request.port.handshake);
  job.line_ending = request.port.line_ending == common::LineEnding::CrLf ? "CRLF" : "LF";
  job.buffer_size_bytes = request.machine.buffer_size_bytes;
  job.created_utc = utc_now_iso();
  return job;
}

ProgressDisplay::Style display_style(const StreamRequest& request, std::ostream& out) {
  switch (request.progress) {
    case ProgressStyle::Bar:
      return ProgressDisplay::Style::Bar;
    case ProgressStyle::Lines:
      return ProgressDisplay::Style::Lines;
    case ProgressStyle::None:
      return ProgressDisplay::Style::None;
    case ProgressStyle::Auto:
      break;
  }
  return (&out == &std::cerr && ::isatty(STDERR_FILENO)) ? ProgressDisplay::Style::Bar : ProgressDisplay::Style::Lines;
}

std::string summary_line(const StreamOutcome& o, const common::PortProfile& port) {
  char text[320];
  std::snprintf(text, sizeof text,
                "%s: %zu blocks, %ju bytes in %.1f s (%.0f B/s, %.1f%% of the %.0f B/s line), "
                "held by XOFF %zu times for %.1f s, CPU %.2f s",
                to_string(o.status), o.blocks_written, o.wire_bytes, o.seconds, o.bytes_per_s,
                100.0 * o.line_efficiency, port.line_bytes_per_s(), o.xoff_count, o.held_s, o.cpu_s);
  return text;
}

}  // namespace

std::filesystem::path default_journal_path(const std::filesystem::path& program) {
  return program.string() + ".journal";
}

int StreamOutcome::exit_code() const {
  if (status == StreamStatus::Completed) return common::kExitOk;
  return status == StreamStatus::Rejected ? common::kExitInput : common::kExitRuntime;
}

const char* to_string(StreamStatus status) {
  switch (status) {
    case StreamStatus::Completed:
      return "completed";
    case StreamStatus::Rejected:
      return "rejected";
    case StreamStatus::LineLost:
      return "line lost";
    case StreamStatus::XoffTimeout:
      return "XOFF timeout";
    case StreamStatus::StartTimeout:
      return "no start XON";
    case StreamStatus::Interrupted:
      return "interrupted";
    case StreamStatus::WriteError:
      return "write error";
  }
  return "?";
}

std::unique_ptr<StreamParts> prepare_stream(const StreamRequest& request) {
  auto parts = std::make_unique<StreamParts>();
  parts->request = request;
  parts->journal_path = request.journal.empty() ? default_journal_path(request.program) : request.journal;
  FeedSettings settings;
  settings.program = request.program;
  if (request.resume) {
    settings.start_line = request.resume->restart_line;
    settings.start_offset = request.resume->restart_offset;
    settings.preamble = request.resume->preamble;
  } else {
    require_free_for_new_job(parts->journal_path);
  }
  const FileDigest digest = sha256_file(request.program);
  if (request.check == CheckMode::Strict) precheck(request, settings);

  parts->line = open_line(request.device, request.port);  // exclusive from here on

  SegmentRecord segment;
  segment.restart_block = settings.start_line;
  segment.restart_offset = settings.start_offset;
  segment.preamble_bytes = request.port.leader_bytes;
  for (const auto& l : settings.preamble) segment.preamble_bytes += l.size() + line_end_bytes(request.port).size();
  segment.started_utc = utc_now_iso();
  if (request.resume) {
    const JournalState journal = read_journal(parts->journal_path);
    segment.index = journal.segments;
    parts->journal = JournalWriter::append_to(parts->journal_path, journal.torn_tail_bytes);
    parts->journal->append(encode(segment), false);
    parts->journal->sync();
  } else {
    parts->journal = JournalWriter::create(parts->journal_path, job_record(request, digest), segment);
  }
  parts->segment = segment.index;

  parts->checker = make_checker(request);
  parts->feed = std::make_unique<ProgramFeed>(settings, parts->request.port, parts->checker.get(), request.check);
  std::ostream& out = request.progress_out ? *request.progress_out : std::cerr;
  parts->display = std::make_unique<ProgressDisplay>(display_style(request, out), out);
  parts->total_wire_bytes = segment.preamble_bytes + (digest.size_bytes - settings.start_offset) +
                            request.port.trailer_bytes + (request.port.end_of_transmission_char ? 1 : 0);
  parts->cpu_before_s = cpu_seconds();
  return parts;
}

void start_stream(std::unique_ptr<StreamParts> parts, const boost::asio::any_io_executor& executor,
                  std::function<void(const StreamOutcome&)> done) {
  StreamParts* p = parts.get();  // owned by the job, which lives while its handlers (and this one) run
  auto job = std::make_shared<StreamJob>(std::move(parts), executor);
  auto finish = [p, done = std::move(done)](const StreamOutcome& ended) {
    StreamOutcome outcome = ended;
    outcome.cpu_s = cpu_seconds() - p->cpu_before_s;
    outcome.journal = p->journal_path;
    if (outcome.status != StreamStatus::Completed && outcome.status != StreamStatus::Rejected) {
      outcome.resume_hint = "resume with: spiraldnc resume --journal " + p->journal_path.string();
    }
    p->display->finish(summary_line(outcome, p->request.port));
    done(outcome);
  };
  // Started on the executor, like every later handler: the caller may be another thread (a work pool).
  boost::asio::post(executor, [job, finish = std::move(finish)]() mutable { job->start(std::move(finish)); });
}

StreamOutcome run_stream(const StreamRequest& request) {
  std::unique_ptr<StreamParts> parts = prepare_stream(request);
  boost::asio::io_context io;
  StreamOutcome outcome;
  start_stream(std::move(parts), io.get_executor(), [&outcome](const StreamOutcome& o) { outcome = o; });
  const StreamingPriority priority;
  io.run();
  return outcome;
}

}  // namespace dnc
