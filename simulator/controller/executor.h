#pragma once
// Executor: runs interpreted blocks in simulated time, as the interpolator of the control would.
//   A move accelerates, cruises at its feed (rapids at MachineProfile::rapid_mm_per_min) and brakes with the
//   profile's axis accelerations (engine/toolpath/motion_segment.h): it enters at the speed the block before
//   left with, and leaves at the speed its look-ahead allows, planned when it starts from the blocks already
//   in the buffer (`ahead`), so braking to standstill within them. G60 / G9 end at standstill, G64 / G641
//   blend. G4 dwells; non-motion blocks take no time. The feed override (0-120 %) scales feed moves and caps
//   rapids at 100 %; changed during a move, the rest of the move runs at the new rate (its ramps scaled
//   with it), and at 0 % the axes stand (an operator's hold, not a starvation) until it is raised again.
// Blocks start back to back; when the next block is not there when the last one ends, the axes stand still
// (a starvation): counted, with the position where they stood and how long, from the end of the first
// motion block to the program end. Operator holds are not starvation.
//
//   |--block 7--|--block 8--|.....dry.....|--block 9--|     dry: starvation at block 9, pos = end of 8
//                           free_at       start(9)
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "common/machine_profile.h"
#include "engine/toolpath/move.h"
#include "simulator/controller/block_interpreter.h"
#include "simulator/controller/trace_writer.h"

namespace simulator {

struct Starvation {
  std::size_t block = 0;     // the block that came late
  engine::Vec3 position_mm;  // where the axes stood
  double start_s = 0;        // simulated time it began
  double duration_s = 0;
};

class Executor {
 public:
  /// `trace` may be null (no --trace).
  Executor(const common::MachineProfile& machine, TraceWriter* trace);

  /// Finishes the running block (trace row, position) if it ends at or before `now_s`.
  void complete_until(double now_s);
  /// True when a block or hold is still running at `now_s` (call complete_until first).
  bool busy(double now_s) const;
  /// Simulated time at which the axes became (or become) free for the next block.
  double free_at_s() const { return free_at_s_; }

  /// The axis and value when `move` ends outside the machine's travel; nullopt when inside.
  std::optional<std::string> outside_travel(const engine::Move& move) const;
  /// Starts block `block` at max(free_at, now_s); records a starvation when the axes had to wait. `ahead` are
  /// the moving blocks after it the look-ahead has seen (it brakes to standstill after the last of them).
  void start(std::size_t block, const BlockOutcome& outcome, const std::vector<engine::MotionSegment>& ahead,
             double now_s);
  /// The feed override from `now_s` on, as a fraction (0 .. 1.2).
  void set_override(double fraction, double now_s);
  double override_fraction() const { return override_; }
  /// Cycle stop (NC Stop) from `now_s`: a running move stands where it is and no block starts until
  /// cycle_start(); the axes wait for the operator, which is not a starvation.
  void cycle_stop(double now_s);
  /// Cycle start (NC Start): the stopped move goes on, or the next block may start now.
  void cycle_start(double now_s);
  bool cycle_stopped() const { return stopped_; }
  /// Operator feed hold from max(free_at, now_s) for `duration_s` (hold-xoff-ms fault).
  void hold(double now_s, double duration_s);
  /// Stops at once (alarm, reset, power off): a running move stops where the axes are at `now_s`.
  void abort(double now_s);
  /// Program end: no later wait counts as starvation until the next program's first motion.
  void program_ended() { motion_started_ = false; }

  /// Starvation going on at `now_s` (axes waiting after motion began), in simulated seconds; 0 when none.
  double starved_for_s(double now_s) const;
  /// Position of the tool tip now (the end of the last completed block, or where an abort left it).
  const engine::Vec3& position_mm() const { return position_mm_; }
  /// Where the axes stand before the first block (power on at a given position).
  void set_position(const engine::Vec3& tip_mm) { position_mm_ = tip_mm; }
  double feed_mm_per_min() const { return feed_mm_per_min_; }
  std::size_t current_block() const { return current_block_; }
  std::size_t blocks_executed() const { return blocks_executed_; }
  std::size_t motion_blocks() const { return motion_blocks_; }
  std::size_t starvation_count() const { return starvation_count_; }
  /// Simulated seconds from the first motion block's start to the last block's end (waits included).
  double machining_s() const {
    return motion_began_s_ && std::isfinite(free_at_s_) ? free_at_s_ - *motion_began_s_ : 0;
  }
  double starvation_total_s() const { return starvation_total_s_; }
  /// The first kMaxStarvationEvents starvations (count and total cover all of them).
  const std::vector<Starvation>& starvations() const { return starvations_; }
  static constexpr std::size_t kMaxStarvationEvents = 1000;

 private:
  void record_starvation(std::size_t block, double from_s, double to_s);
  double work_s(const engine::Move& move, const engine::MotionSegment& motion,
                const std::vector<engine::MotionSegment>& ahead);  // at 100 %; sets entry_mm_per_s_
  double rate_of(const engine::Move& move) const;  // the override's factor on this move's time (0: stopped)
  void fold_work(double now_s);                    // work done by now at the rate in force
  void retime(double now_s);                       // end_s_ of the running move from its work left

  common::MachineProfile machine_;
  TraceWriter* trace_;
  engine::Vec3 position_mm_;
  double feed_mm_per_min_ = 0;
  // The block in motion: from start_s_ to end_s_, from start_pos_ to pending_->end_tip_mm.
  std::optional<engine::Move> pending_;
  engine::Vec3 start_pos_mm_;
  double start_s_ = 0;
  double end_s_ = 0;
  // The running move's time at 100 % (work), the part done by work_at_s_, and the override in force.
  double work_s_ = 0;
  double work_done_s_ = 0;
  double work_at_s_ = 0;
  double override_ = 1;
  double entry_mm_per_s_ = 0;  // the speed the next block enters with
  bool stopped_ = false;       // cycle stop in force
  std::optional<double> motion_began_s_;
  double free_at_s_ = 0;
  bool holding_ = false;
  bool motion_started_ = false;
  std::size_t current_block_ = 0;
  std::size_t blocks_executed_ = 0;
  std::size_t motion_blocks_ = 0;
  std::size_t starvation_count_ = 0;
  double starvation_total_s_ = 0;
  std::vector<Starvation> starvations_;
};

}  // namespace simulator
