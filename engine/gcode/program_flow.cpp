#include "engine/gcode/program_flow.h"

#include <cctype>
#include <utility>

namespace engine {
namespace {

GcodeError flow_error(std::size_t line, std::size_t column, GcodeErrorKind kind, std::string reason) {
  return GcodeError{line, column, kind, std::move(reason)};
}

// M17, M2, M30 or RET: the end of a subprogram (M2 and M30 return as M17 do inside a subprogram).
bool ends_subprogram(const Block& b) {
  const Word<int>& stop = b.m_word(MGroup::Stop);
  return b.subprogram_return || (stop && (*stop == 17 || *stop == 2 || *stop == 30));
}

std::string upper_case(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

void SubprogramLibrary::store(Subprogram program) {
  program.name = upper_case(std::move(program.name));
  std::string name = program.name;
  programs_[name] = std::make_shared<const Subprogram>(std::move(program));
}

std::shared_ptr<const Subprogram> SubprogramLibrary::find(const std::string& name) const {
  const auto it = programs_.find(upper_case(name));
  return it == programs_.end() ? nullptr : it->second;
}

std::optional<GcodeError> ProgramFlow::take(const Block& block, ModalState& state) {
  pending_ = false;
  frames_.clear();  // a call not run to its end was stopped by an error in it
  if (block.kind == BlockKind::Header) return header(block, state);
  if (phase_ == Phase::InSubprogram) return store_line(block);
  if (block.kind != BlockKind::Normal || !block.has_words()) {
    current_ = block;  // comments and ;$PATH lines pass (resume comments matter to readers)
    pending_ = true;
    return std::nullopt;
  }
  if (phase_ == Phase::AfterSubprogram) {
    return flow_error(block.line_number, 1, GcodeErrorKind::BadHeader,
                      "block after the end of a subprogram: the next program starts with its header "
                      "(%_N_NAME_MPF or %_N_NAME_SPF)");
  }
  if (block.subprogram_return) {
    return flow_error(block.line_number, block.subprogram_return.column, GcodeErrorKind::StateError,
                      "RET ends a subprogram; a main program ends with M2 or M30");
  }
  phase_ = Phase::InMain;
  current_ = block;
  pending_ = true;
  return std::nullopt;
}

// %_N_NAME_SPF starts a subprogram to store, %_N_NAME_MPF the main program; both only between programs.
std::optional<GcodeError> ProgramFlow::header(const Block& block, ModalState& state) {
  if (phase_ == Phase::InSubprogram) {
    return flow_error(block.line_number, 1, GcodeErrorKind::BadHeader,
                      "header line inside subprogram " + storing_->name + ": it has no end (M17 or RET)");
  }
  if (phase_ == Phase::InMain && !state.program_ended) {
    return flow_error(block.line_number, 1, GcodeErrorKind::BadHeader, "header line after the start of the program");
  }
  if (block.program_suffix == "SPF") {
    storing_ = Subprogram{block.program_name, block.line_number, {}};
    phase_ = Phase::InSubprogram;
    return std::nullopt;
  }
  if (phase_ == Phase::InMain) {  // the next main program starts from the control's reset state
    ModalState fresh;
    fresh.position_tip_mm = state.position_tip_mm;
    fresh.r = state.r;
    state = fresh;
  }
  phase_ = Phase::InMain;
  main_name_ = block.program_name;
  current_ = block;
  pending_ = true;
  return std::nullopt;
}

std::optional<GcodeError> ProgramFlow::store_line(const Block& block) {
  if (block.kind != BlockKind::Normal || !block.has_words()) return std::nullopt;
  if (!ends_subprogram(block)) {
    storing_->blocks.push_back(block);
    return std::nullopt;
  }
  Block last = block;
  last.m_word(MGroup::Stop) = {};
  last.subprogram_return = {};
  if (last.has_words()) storing_->blocks.push_back(std::move(last));
  library_.store(std::move(*storing_));
  storing_.reset();
  phase_ = Phase::AfterSubprogram;
  return std::nullopt;
}

void ProgramFlow::restart() {
  phase_ = Phase::BeforeProgram;
  storing_.reset();
  current_.reset();
  pending_ = false;
  frames_.clear();
}

std::optional<GcodeError> ProgramFlow::open_call(const Block& call) {
  const SubprogramCall& c = *call.call;
  std::shared_ptr<const Subprogram> program = library_.find(c.name);
  if (!program) {
    return flow_error(
        call.line_number, c.column, GcodeErrorKind::StateError,
        "subprogram " + c.name + " is not stored: send %_N_" + c.name + "_SPF before the program that calls it");
  }
  if (frames_.size() + 1 >= kMaxProgramLevels) {
    return flow_error(call.line_number, c.column, GcodeErrorKind::StateError,
                      "call of " + c.name + " nests deeper than " + std::to_string(kMaxProgramLevels) +
                          " program levels (the main program included)");
  }
  const std::size_t call_line = frames_.empty() ? call.line_number : frames_.front().call_line;
  if (!program->blocks.empty()) frames_.push_back(Frame{std::move(program), 0, call.p ? *call.p : 1, call_line});
  return std::nullopt;
}

std::optional<FlowStep> ProgramFlow::next() {
  FlowStep step;
  if (pending_) {
    pending_ = false;
    step.block = &*current_;
  } else {
    while (!frames_.empty()) {
      Frame& f = frames_.back();
      if (f.next_index < f.program->blocks.size()) break;
      if (--f.passes_left > 0) {
        f.next_index = 0;
      } else {
        frames_.pop_back();
      }
    }
    if (frames_.empty()) return std::nullopt;
    Frame& f = frames_.back();
    step.block = &f.program->blocks[f.next_index++];
    step.depth = frames_.size();
    step.subprogram = f.program->name;
    step.call_line = f.call_line;
  }
  if (step.block->call) {
    if (std::optional<GcodeError> e = open_call(*step.block)) {
      step.error = step.depth > 0 ? in_context(std::move(*e), step) : std::move(*e);
      step.block = nullptr;
    }
  }
  return step;
}

GcodeError ProgramFlow::in_context(GcodeError error, const FlowStep& step) {
  if (step.depth > 0 && error.reason.find(" (in subprogram ") == std::string::npos) {
    error.reason += " (in subprogram " + step.subprogram + ", called at line " + std::to_string(step.call_line) + ")";
  }
  return error;
}

}  // namespace engine
