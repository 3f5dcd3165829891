#include "simulator/controller/executor.h"

#include <algorithm>
#include <limits>

#include "engine/toolpath/tool_path.h"

namespace simulator {

Executor::Executor(const common::MachineProfile& machine, TraceWriter* trace) : machine_(machine), trace_(trace) {}

double Executor::work_s(const engine::Move& move, const engine::MotionSegment& motion,
                        const std::vector<engine::MotionSegment>& ahead) {
  // Planned at the override in force, as the control's look-ahead would, and stored as work at 100 %.
  const bool rapid = move.kind == engine::MoveKind::Rapid;
  const double rate = rate_of(move) > 0 ? rate_of(move) : 1.0;
  const engine::MotionSegment here = engine::at_override(motion, rate, rapid);
  std::vector<engine::MotionSegment> seen;
  seen.reserve(ahead.size());
  for (const auto& s : ahead) seen.push_back(engine::at_override(s, rate, false));
  const double exit = engine::exit_speed_mm_per_s(here, entry_mm_per_s_, seen, machine_.dynamics);
  const double t = engine::segment_time_s(here, entry_mm_per_s_, exit);
  entry_mm_per_s_ = exit;
  return t * rate;
}

double Executor::rate_of(const engine::Move& move) const {
  if (stopped_) return 0;
  return move.kind == engine::MoveKind::Rapid ? std::min(override_, 1.0) : override_;
}

void Executor::fold_work(double now_s) {
  if (!pending_) return;
  work_done_s_ = std::min(work_s_, work_done_s_ + std::max(0.0, now_s - work_at_s_) * rate_of(*pending_));
  work_at_s_ = std::max(now_s, work_at_s_);
}

void Executor::cycle_stop(double now_s) {
  if (stopped_) return;
  complete_until(now_s);
  fold_work(now_s);
  stopped_ = true;
  entry_mm_per_s_ = 0;
  if (pending_) {
    retime(std::max(now_s, work_at_s_));
  } else {
    // Between blocks: stand until the start, without counting the wait as one for data.
    holding_ = true;
    start_s_ = std::max(now_s, free_at_s_);
    end_s_ = free_at_s_ = std::numeric_limits<double>::infinity();
  }
}

void Executor::cycle_start(double now_s) {
  if (!stopped_) return;
  stopped_ = false;
  if (pending_) {
    work_at_s_ = std::max(now_s, work_at_s_);
    retime(work_at_s_);
  } else {
    holding_ = false;
    end_s_ = free_at_s_ = std::max(now_s, start_s_);
  }
}

void Executor::retime(double now_s) {
  if (!pending_) return;
  const double rate = rate_of(*pending_);
  const double left_s = std::max(0.0, work_s_ - work_done_s_);
  end_s_ = rate > 0 ? now_s + left_s / rate : std::numeric_limits<double>::infinity();
  free_at_s_ = end_s_;
}

void Executor::set_override(double fraction, double now_s) {
  fraction = std::clamp(fraction, 0.0, 1.2);
  complete_until(now_s);
  fold_work(now_s);  // the work done so far at the old rate, then the rest at the new one
  override_ = fraction;
  if (fraction == 0) entry_mm_per_s_ = 0;  // the axes come to a stand
  retime(std::max(now_s, work_at_s_));
}

void Executor::complete_until(double now_s) {
  if (holding_ && end_s_ <= now_s) holding_ = false;
  if (!pending_ || end_s_ > now_s) return;
  position_mm_ = pending_->end_tip_mm;
  if (trace_) trace_->row(current_block_, position_mm_, pending_->feed_mm_per_min);
  ++motion_blocks_;
  motion_started_ = true;
  pending_.reset();
}

bool Executor::busy(double now_s) const { return (pending_ || holding_) && end_s_ > now_s; }

std::optional<std::string> Executor::outside_travel(const engine::Move& move) const {
  const auto check = [](const char* axis, double v, const common::AxisLimits& lim) -> std::optional<std::string> {
    if (v < lim.min_mm || v > lim.max_mm)
      return std::string(axis) + "=" + std::to_string(v) + " outside travel [" + std::to_string(lim.min_mm) + ", " +
             std::to_string(lim.max_mm) + "]";
    return std::nullopt;
  };
  if (auto e = check("X", move.end_tip_mm.x, machine_.x)) return e;
  if (auto e = check("Y", move.end_tip_mm.y, machine_.y)) return e;
  return check("Z", move.end_tip_mm.z, machine_.z);
}

void Executor::record_starvation(std::size_t block, double from_s, double to_s) {
  const double d = to_s - from_s;
  if (d <= 0) return;
  ++starvation_count_;
  starvation_total_s_ += d;
  if (starvations_.size() < kMaxStarvationEvents) starvations_.push_back({block, position_mm_, from_s, d});
}

void Executor::start(std::size_t block, const BlockOutcome& outcome, const std::vector<engine::MotionSegment>& ahead,
                     double now_s) {
  const double begin_s = std::max(free_at_s_, now_s);
  complete_until(begin_s);  // the previous block has ended by then
  if (motion_started_ && begin_s > free_at_s_) record_starvation(block, free_at_s_, begin_s);
  if (begin_s > free_at_s_ || outcome.dwell_s > 0) entry_mm_per_s_ = 0;  // the axes stood
  current_block_ = block;
  ++blocks_executed_;
  start_s_ = begin_s;
  end_s_ = begin_s + outcome.dwell_s;
  if (outcome.move) {
    start_pos_mm_ = position_mm_;
    if (outcome.move->kind != engine::MoveKind::Rapid) feed_mm_per_min_ = outcome.move->feed_mm_per_min;
    pending_ = outcome.move;
    if (!motion_began_s_) motion_began_s_ = end_s_;
    const engine::MotionSegment motion =
        outcome.motion
            ? *outcome.motion
            : engine::motion_segment(position_mm_, *outcome.move,
                                     outcome.move->kind == engine::MoveKind::Rapid ? machine_.rapid_mm_per_min
                                                                                   : outcome.move->feed_mm_per_min,
                                     outcome.exact_stop, 0, machine_.dynamics);
    work_s_ = work_s(*outcome.move, motion, ahead);
    work_done_s_ = 0;
    work_at_s_ = end_s_;  // after the block's dwell
    retime(work_at_s_);
  }
  if (outcome.stop || outcome.program_end) entry_mm_per_s_ = 0;
  holding_ = outcome.dwell_s > 0;
  free_at_s_ = end_s_;
}

void Executor::hold(double now_s, double duration_s) {
  const double begin_s = std::max(free_at_s_, now_s);
  if (motion_started_ && begin_s > free_at_s_) record_starvation(current_block_ + 1, free_at_s_, begin_s);
  holding_ = true;
  entry_mm_per_s_ = 0;
  start_s_ = begin_s;
  end_s_ = begin_s + duration_s;
  free_at_s_ = end_s_;
}

void Executor::abort(double now_s) {
  complete_until(now_s);
  if (pending_) {
    // The axes stop on the way: linear interpolation of the move (exact for G0/G1, a chord for arcs), by the
    // share of its work done (the override may have changed on the way).
    fold_work(now_s);
    const double f = work_s_ > 0 ? std::clamp(work_done_s_ / work_s_, 0.0, 1.0) : 1.0;
    position_mm_ = start_pos_mm_ + (pending_->end_tip_mm - start_pos_mm_) * f;
    pending_.reset();
  }
  if (motion_started_ && now_s > free_at_s_) record_starvation(current_block_ + 1, free_at_s_, now_s);
  holding_ = false;
  motion_started_ = false;
  stopped_ = false;  // the program is gone, and the stop with it
  entry_mm_per_s_ = 0;
  free_at_s_ = std::max(now_s, start_s_);
  end_s_ = free_at_s_;
}

double Executor::starved_for_s(double now_s) const {
  if (!motion_started_ || busy(now_s)) return 0;
  return std::max(0.0, now_s - free_at_s_);
}

}  // namespace simulator
