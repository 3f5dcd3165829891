#pragma once
// ProgramFlow: which blocks of a transfer run, and in what order, beyond one block's words. A transfer holds
// programs one after another, each after its header line; the main program calls the subprograms stored
// before it:
//
//   %_N_POCKET_SPF            stored, not run: the control keeps it in its program memory
//   N10 G91 G1 X10 F800
//   N20 M17                   the subprogram's end (M17, M2, M30 or RET)
//   %_N_PART_MPF              the main program: runs
//   N10 G0 X0 Y0 Z5
//   N20 POCKET P3             a call: POCKET's blocks run three times (L12 P3 runs %_N_L12_SPF)
//   N30 M30
//
// take() gets each parsed line in order; next() then hands out the blocks to run one at a time: the line
// itself, then for a call the called blocks (a nested call opens as it comes), up to eight program levels
// with the main [808D P&O, subroutines; the 802D family's rule]. The reader, the resume scan, the streamer's
// check and the simulator all take their blocks from here, so they agree on what runs.
//
// Known limits: a call runs a program stored earlier in the transfer (or earlier in the control's session);
// no jumps (GOTOF/GOTOB), so blocks after a subprogram's end could never run: they are refused, and the next
// program starts with its header.
#include <cstddef>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/gcode/block.h"
#include "engine/gcode/gcode_error.h"
#include "engine/gcode/modal_state.h"

namespace engine {

/// A stored subprogram: its blocks with words, the end block's M17 / M2 / M30 / RET taken out.
struct Subprogram {
  std::string name;             // NAME of %_N_NAME_SPF, upper case
  std::size_t header_line = 0;  // line of its header in the transfer
  std::vector<Block> blocks;
};

/// The subprograms a control holds, by name (case does not matter: names are kept upper case).
class SubprogramLibrary {
 public:
  /// Stores `program`, replacing one of the same name (the control overwrites it too).
  void store(Subprogram program);
  /// The program called `name`, or null.
  std::shared_ptr<const Subprogram> find(const std::string& name) const;
  std::size_t size() const { return programs_.size(); }

 private:
  std::map<std::string, std::shared_ptr<const Subprogram>> programs_;
};

/// One block to run, as next() hands it out.
struct FlowStep {
  const Block* block = nullptr;     // the block to apply to the modal state (null when `error` is set)
  std::size_t depth = 0;            // 0: a line of the main program; n: inside n nested calls
  std::optional<GcodeError> error;  // a call that cannot run (not stored, nested too deep)
  std::string subprogram;           // depth > 0: the program the block is in
  std::size_t call_line = 0;        // depth > 0: the main-program line whose call led here
};

class ProgramFlow {
 public:
  static constexpr std::size_t kMaxProgramLevels = 8;  // the main program included

  /// Takes the transfer's next parsed line. An error when the line does not fit the flow (a header inside
  /// a program, words after a subprogram's end, RET in a main program): nothing of the line runs then.
  /// When a main program's header follows a program end, `state` goes back to power-on (position and R
  /// parameters kept), as a control starts its next program.
  std::optional<GcodeError> take(const Block& block, ModalState& state);
  /// The next block to run; nothing once the line taken last and all it called have been handed out.
  std::optional<FlowStep> next();

  /// A control reset: the program being read or run is dropped; the stored subprograms stay (program memory).
  void restart();

  /// Runs every block next() hands out through `run`; stops at the first error, which it returns (one in a
  /// called block names the subprogram and the line that called it).
  template <class Run>
  std::optional<GcodeError> run_all(Run&& run) {
    while (std::optional<FlowStep> step = next()) {
      if (step->error) return step->error;
      if (std::optional<GcodeError> e = run(*step)) return in_context(std::move(*e), *step);
    }
    return std::nullopt;
  }
  /// `error` of a block next() handed out, with the subprogram and calling line when it was a called block.
  static GcodeError in_context(GcodeError error, const FlowStep& step);

  /// True while called blocks are left to hand out (the simulator runs them before its next buffered line).
  bool calls_open() const { return !frames_.empty(); }
  bool storing() const { return storing_.has_value(); }
  const SubprogramLibrary& library() const { return library_; }
  SubprogramLibrary& library() { return library_; }
  /// NAME of the main program's header (the last one taken), empty before one.
  const std::string& main_name() const { return main_name_; }

 private:
  struct Frame {
    std::shared_ptr<const Subprogram> program;
    std::size_t next_index = 0;
    long passes_left = 1;
    std::size_t call_line = 0;
  };
  enum class Phase { BeforeProgram, InMain, InSubprogram, AfterSubprogram };

  std::optional<GcodeError> header(const Block& block, ModalState& state);
  std::optional<GcodeError> store_line(const Block& block);
  std::optional<GcodeError> open_call(const Block& call);

  SubprogramLibrary library_;
  Phase phase_ = Phase::BeforeProgram;
  std::optional<Subprogram> storing_;  // the subprogram being read
  std::optional<Block> current_;       // the line taken last (handed out by next() once)
  bool pending_ = false;               // current_ not handed out yet
  std::vector<Frame> frames_;          // open calls, innermost last
  std::string main_name_;
};

}  // namespace engine
