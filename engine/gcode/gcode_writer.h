#pragma once
// GcodeWriter: the post-processor. A MoveSink that writes an 802D main program (7-bit ASCII, LF ends):
//
//   %_N_NAME_MPF                     header and path lines (the program name is checked)
//   ;$PATH=/_N_MPF_DIR
//   ;comments                        settings, tool, tolerance (optional)
//   N10 G90 G17 G71 G94              safe start block (MachineProfile [post])
//   N20 G500                         cancel offsets, when the profile has a block for it
//   N30 G64 SOFT                     continuous path (or G641 ADIS=..), jerk-limited: no stop at block ends
//   N40 T1 D1                        tool call
//   N50 S12000 M3                    spindle
//   N60 G0 Z10                       to safe height first, then XY, then the moves from the tool path
//   ;RESUME 0                        before every move flagged resume_point
//   N70 G1 X.. Y.. Z.. F1500 ...     moves: modal G and F omitted, unchanged coordinates omitted
//   N.. G0 Z10                       retract to safe height
//   N.. M5 / N.. M30
//
// Numbers: fixed `decimals`, trailing zeros and a leading "0" dropped ("X-.5", "Z10"), "-0" written as "0".
// Compaction (merging, arcs) is PathMerger's job; GcodeWriter writes every move it is given.
#include <cstddef>
#include <deque>
#include <optional>
#include <unordered_map>
#include <ostream>
#include <string>
#include <vector>

#include "common/machine_profile.h"
#include "common/tool_profile.h"
#include "engine/gcode/dialect.h"
#include "engine/gcode/modal_state.h"
#include "engine/toolpath/motion_timer.h"
#include "engine/toolpath/move_sink.h"

namespace engine {

struct PostSettings {
  std::string program_name = "SPIRAL";  // checked by program_name_problem()
  std::size_t program_name_max_chars = 16;
  std::size_t block_length_max_chars = 200;
  bool block_numbers = true;
  long block_number_start = 10;
  long block_number_step = 10;
  int decimals = 3;  // X Y Z I J K F (0..6, trailing zeros trimmed); S is whole rpm
  std::string safe_start_block = "G90 G17 G71 G94";
  std::string cancel_offsets_block;          // e.g. "G500"; empty: none
  std::string path_mode_block = "G64 SOFT";  // continuous path and jerk-limited acceleration; empty: none
  long tool_number = 1;
  long offset_number = 1;
  double spindle_rpm = 12000;
  bool spindle_cw = true;                    // M3, else M4
  double safe_z_mm = 10;                     // approach from and retract to this program Z
  double plunge_feed_mm_per_min = 300;       // approach from safe Z down to a start point below it
  bool resume_comments = true;               // ";RESUME k" lines
  std::vector<std::string> header_comments;  // written after the path line as ";text" (7-bit checked)
  double rapid_mm_per_min = 8000;            // time estimate of G0 moves
  common::MachineDynamics dynamics;          // accelerations and look-ahead of the time estimate
  double rate_window_s = 1.0;                // window of the peak bytes/s figure
};

/// Settings from the machine profile ([post], safe_z, rapid) and the tool (T, D); spindle from [job].
PostSettings post_settings_for(const common::MachineProfile& machine, const common::ToolProfile& tool,
                               const std::string& program_name);

struct PostReport {
  std::size_t bytes = 0;
  std::size_t lines = 0;
  std::size_t blocks = 0;  // lines with words
  std::size_t motion_blocks = 0;
  std::size_t resume_points = 0;
  double machining_time_s = 0;   // estimate: the axes' accelerations under the program's group 10 (MotionTimer)
  double programmed_time_s = 0;  // at the programmed feeds, rapids at rapid_mm_per_min, no acceleration
  double feed_time_s = 0;
  double mean_bytes_per_s = 0;  // bytes of the cutting blocks / their time as the machine runs them
  double peak_bytes_per_s = 0;  // highest over any rate_window_s of that machining time
  std::size_t longest_block_chars = 0;
  std::size_t prologue_moves = 0;  // moves of the approach written by begin() (before the tool path)
  std::size_t epilogue_moves = 0;  // moves of the retract written by end()
  std::size_t skipped_moves = 0;   // moves that did not change the position at `decimals` (not written)
};

class GcodeWriter : public MoveSink {
 public:
  /// Throws common::InputError when the settings are invalid (program name, decimals, N start/step,
  /// non-ASCII comments). `out` must outlive the writer.
  GcodeWriter(PostSettings settings, std::ostream& out);

  void begin(const Vec3& start_tip_mm) override;  // header, safe start, tool, spindle, approach
  void move(const Move& m) override;              // one block (two when a resume comment precedes it)
  void end() override;                            // retract, M5, M30

  const PostReport& report() const { return report_; }

  /// "X1.5" style number formatting at `decimals`, exposed for tests and the resume preamble.
  static std::string format_number(double value, int decimals);

 private:
  void write_line(const std::string& text);  // adds LF, counts bytes and lines
  // Prefixes N when numbering, writes, and applies the block to state_ through the parser and ModalState
  // (so the writer tracks the control exactly as a reader will). Returns the bytes written.
  std::size_t write_block(const std::string& words, const char* what);
  std::string motion_words(const Move& m) const;  // empty: nothing would change at `decimals`
  // The block(s) just written: `programmed_s` at the programmed feed, `bytes`, cutting or not. Their bytes
  // reach the rate window once the look-ahead has timed their move.
  void account(double programmed_s, std::size_t bytes, bool cutting);
  void drain_rate_pending();
  void rate_window(double seconds, std::size_t bytes, bool cutting);

  PostSettings settings_;
  std::ostream& out_;
  PostReport report_;
  ModalState state_;  // what the control will have after the last block
  DialectLimits limits_;
  bool motion_known_ = false;                  // no motion word written yet: first G must be written
  bool xyz_known_[3] = {false, false, false};  // axis written once: its position is the control's
  bool resume_pending_ = false;                // a resume point waits for the next written move
  long next_block_number_ = 0;
  long next_resume_index_ = 0;
  bool began_ = false;
  bool ended_ = false;
  struct WindowEntry {
    double t_end_s;
    std::size_t bytes;
  };
  std::vector<WindowEntry> window_;  // blocks inside the current rate window
  std::size_t window_head_ = 0;
  std::size_t window_bytes_ = 0;
  double clock_s_ = 0;  // machine time of the blocks in the rate window so far
  double cutting_bytes_ = 0;
  MotionTimer timer_;  // the machining-time estimate
  double dwell_s_ = 0;
  // Written blocks waiting for their move's time (the look-ahead settles it a few blocks later).
  struct RatePending {
    std::size_t bytes;
    bool cutting;
    std::optional<std::size_t> motion;
  };
  std::deque<RatePending> rate_pending_;
  std::unordered_map<std::size_t, double> move_seconds_;  // timed moves not yet drained, by serial
  std::optional<std::size_t> motion_serial_;              // the move written since the last account()
  std::size_t next_motion_serial_ = 0;
};

}  // namespace engine
