#include "engine/gcode/program_reader.h"

#include <fstream>

#include "engine/gcode/line_splitter.h"
#include "engine/gcode/parser.h"
#include "engine/gcode/program_flow.h"

namespace engine {
namespace {

// Feeds one completed line through parse -> apply -> sink. Returns false to stop.
class ReadLoop {
 public:
  ReadLoop(MoveSink& sink, const ReadOptions& options, const BlockObserver& observer)
      : sink_(sink), options_(options), observer_(observer) {
    state_.position_tip_mm = options.start_tip_mm;
  }

  bool line(const LineSplitter& splitter) {
    ++result_.lines;
    const std::size_t number = splitter.line_number();
    if (splitter.line_length() > options_.limits.block_length_max_chars) {
      return error(block_too_long_error(number, splitter.line_length(), options_.limits));
    }
    ParseResult parsed = parse_block(splitter.line(), number, options_.limits);
    if (!parsed.ok()) return error(parsed.error());
    const Block& block = parsed.block();
    if (options_.require_header && !header_seen_ && block.kind == BlockKind::Normal &&
        (block.has_words() || !block.comment.empty())) {
      return error({number, 1, GcodeErrorKind::BadHeader, "the program does not start with %_N_NAME_MPF"});
    }
    if (block.kind == BlockKind::Header) header_seen_ = true;
    if (std::optional<GcodeError> e = flow_.take(block, state_)) return error(std::move(*e));
    if (block.kind == BlockKind::Header && block.program_suffix != "SPF") result_.program_name = block.program_name;
    const std::size_t offset = splitter.line_offset();
    std::optional<GcodeError> e =
        flow_.run_all([&](const FlowStep& step) { return run(*step.block, step.depth, offset); });
    return e ? error(std::move(*e)) : true;
  }

  // One block to run: a main-program line (depth 0) or a called block.
  std::optional<GcodeError> run(const Block& block, std::size_t depth, std::size_t offset) {
    if (block.kind == BlockKind::Normal && !block.has_words()) {
      if (resume_index_of_comment(block.comment) >= 0) resume_pending_ = true;
      if (observer_ && depth == 0) observer_(block, state_, offset);
      return std::nullopt;
    }
    ModalState::Effect effect = state_.apply(block, options_.limits);
    if (!effect.ok()) return effect.error;
    if (block.has_words()) ++result_.blocks;
    if (effect.program_end) result_.program_end_seen = true;
    if (effect.move) {
      Move m = *effect.move;
      m.resume_point = resume_pending_;
      resume_pending_ = false;
      sink_.move(m);
      ++result_.moves;
    }
    if (observer_) observer_(block, state_, offset);
    return std::nullopt;
  }

  ReadResult finish(std::size_t bytes) {
    result_.bytes = bytes;
    result_.final_state = state_;
    return std::move(result_);
  }

 private:
  bool error(GcodeError e) {
    if (result_.errors.size() < options_.max_errors) result_.errors.push_back(std::move(e));
    return !options_.stop_at_first_error;
  }

  MoveSink& sink_;
  const ReadOptions& options_;
  const BlockObserver& observer_;
  ModalState state_;
  ProgramFlow flow_;
  ReadResult result_;
  bool resume_pending_ = false;
  bool header_seen_ = false;
};

}  // namespace

ReadResult read_program(std::istream& in, MoveSink& sink, const ReadOptions& options, const BlockObserver& observer) {
  LineSplitter splitter(options.limits.block_length_max_chars + 1);
  ReadLoop loop(sink, options, observer);
  sink.begin(options.start_tip_mm);
  bool go_on = true;
  char buffer[1 << 14];
  while (go_on && in) {
    in.read(buffer, sizeof buffer);
    const std::streamsize got = in.gcount();
    for (std::streamsize i = 0; i < got && go_on; ++i) {
      if (splitter.push(buffer[i])) go_on = loop.line(splitter);
    }
  }
  if (in.bad()) throw common::RuntimeError("read error in the program stream");
  if (go_on && splitter.finish()) loop.line(splitter);
  sink.end();
  return loop.finish(splitter.bytes_seen());
}

ReadResult read_program_file(const std::filesystem::path& path, MoveSink& sink, const ReadOptions& options,
                             const BlockObserver& observer) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw common::InputError(path.string() + ": cannot open the program");
  return read_program(in, sink, options, observer);
}

ReadResult read_program_file_or_throw(const std::filesystem::path& path, MoveSink& sink, const ReadOptions& options) {
  ReadOptions first = options;
  first.stop_at_first_error = true;
  ReadResult result = read_program_file(path, sink, first);
  if (!result.ok()) throw GcodeInputError(path.string(), result.errors.front());
  return result;
}

}  // namespace engine
