// Controller, execution side: blocks taken from the buffer in simulated time, faults due at a block, the
// receive mode's check, timeouts, and the HMI snapshot. The wire side is in controller.cpp.
#include "simulator/controller/controller.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace simulator {

void Controller::tick(double now_s) {
  now_s_ = std::max(now_s_, now_s);
  if (state_ == ControlState::Off) return;
  if (config_.mode == SimMode::Execute) {
    run_blocks(now_s_);
  } else if (state_ == ControlState::Receiving && accepting_ && !transmission_ended_ &&
             (now_s_ - last_data_s_) / config_.speed > config_.machine.data_timeout_s) {
    raise(AlarmKind::DataTimeout, received_lines_, "no data for " + std::to_string(now_s_ - last_data_s_) + " s",
          now_s_);
  }
  pump_flow();
}

void Controller::run_blocks(double now_s) {
  for (;;) {
    executor_.complete_until(now_s);
    if (hold_end_s_ && *hold_end_s_ <= now_s) {
      hold_end_s_.reset();
      buffer_.set_hold(false);
    }
    if (executor_.busy(now_s)) return;
    if (state_ != ControlState::Receiving && state_ != ControlState::Running) return;
    if (interpreter_.calls_open()) {  // a called block runs before the next buffered line, without a wait:
      // the control holds the subprogram in its memory
      const std::optional<BlockOutcome> checked =
          checked_outcome(interpreter_.interpret_called(), executed_lines_, now_s);
      if (!checked || !start_block(*checked, executor_.free_at_s(), now_s)) return;
      continue;
    }
    if (!buffer_.has_block()) {
      if (reading_stopped_) {
        abort_program(now_s);
        state_ = ControlState::Alarm;
      } else if (transmission_ended_ && !program_end_seen_) {
        raise(AlarmKind::EndOfFile, executed_lines_, "end of data before M30/M02", now_s);
      } else if (executor_.starved_for_s(now_s) / config_.speed > config_.machine.data_timeout_s) {
        // The timeout watches the line, so it runs in real time like the wire (simulated / speed).
        raise(AlarmKind::DataTimeout, executed_lines_ + 1,
              "buffer empty for " + std::to_string(executor_.starved_for_s(now_s)) + " s", now_s);
      }
      return;
    }
    const std::size_t block = executed_lines_ + 1;
    if (apply_block_faults(block, now_s)) continue;
    if (state_ != ControlState::Receiving && state_ != ControlState::Running) return;  // reset, power off
    const std::string text = *buffer_.take_block();
    // The block could start when it was complete in the buffer, not when this tick saw it.
    const double arrived_s = block_arrivals_s_.empty() ? now_s : block_arrivals_s_.front();
    if (!block_arrivals_s_.empty()) block_arrivals_s_.pop_front();
    executed_lines_ = block;
    state_ = ControlState::Running;
    const std::optional<BlockOutcome> checked = interpret_checked(text, block, now_s);
    if (!checked || !start_block(*checked, arrived_s, now_s)) return;
  }
}

// Hands a decoded block to the executor with the look-ahead's window. False when it ended the program.
bool Controller::start_block(const BlockOutcome& outcome, double arrived_s, double now_s) {
  n_number_ = outcome.n_number.value_or(-1);
  const double begins_s = std::max(executor_.free_at_s(), arrived_s);
  executor_.start(executed_lines_, outcome,
                  look_ahead_.window(outcome.key, executed_lines_, interpreter_, buffer_, block_arrivals_s_, begins_s),
                  arrived_s);
  if (!outcome.program_end) return true;
  executor_.complete_until(std::max(now_s, executor_.free_at_s()));
  executor_.program_ended();
  program_end_seen_ = true;
  state_ = ControlState::Done;
  buffer_.clear();
  look_ahead_.clear();
  block_arrivals_s_.clear();
  accepting_ = false;  // what follows M30 (trailer, EOT) is not program
  return false;
}

// Faults due when `block` is about to be taken. True when one acted and the loop should look again.
bool Controller::apply_block_faults(std::size_t block, double now_s) {
  const FaultPlan& f = config_.faults;
  if (f.power_off_at_block && *f.power_off_at_block == block) {
    executor_.abort(now_s);
    buffer_.clear();
    look_ahead_.clear();
    state_ = ControlState::Off;
    line_dead_ = true;
    accepting_ = false;
    return false;
  }
  if (f.reset_at_block && *f.reset_at_block == block && resets_ == 0) {
    reset(now_s);
    return false;
  }
  for (std::size_t i = 0; i < f.holds.size(); ++i) {
    if (holds_done_[i] || f.holds[i].block != block) continue;
    holds_done_[i] = true;
    const double duration_s = f.holds[i].duration_ms / 1000.0 * config_.speed;
    executor_.hold(now_s, duration_s);
    hold_end_s_ = executor_.free_at_s();
    buffer_.set_hold(true);
    pump_flow();
    return true;
  }
  return false;
}

// A block interpreted and checked against the travel, for both modes; nothing (after raising the alarm) when it
// does not parse or would leave the travel.
std::optional<BlockOutcome> Controller::interpret_checked(const std::string& text, std::size_t block, double now_s) {
  return checked_outcome(interpreter_.interpret(text, block), block, now_s);
}

std::optional<BlockOutcome> Controller::checked_outcome(BlockOutcome outcome, std::size_t block, double now_s) {
  if (outcome.error) {
    raise(AlarmKind::SyntaxError, block, *outcome.error, now_s);
    return std::nullopt;
  }
  if (outcome.move) {
    if (auto outside = executor_.outside_travel(*outcome.move)) {
      raise(AlarmKind::AxisLimit, block, *outside, now_s);
      return std::nullopt;
    }
  }
  return outcome;
}

void Controller::check_received_block(const std::string& text, double now_s) {
  const std::size_t block = ++executed_lines_;
  const std::optional<BlockOutcome> checked = interpret_checked(text, block, now_s);
  if (!checked) return;
  const BlockOutcome& outcome = *checked;
  while (interpreter_.calls_open()) {  // a call's blocks are checked as the control would run them
    if (!checked_outcome(interpreter_.interpret_called(), block, now_s)) return;
  }
  ++checked_blocks_;
  if (outcome.n_number) n_number_ = *outcome.n_number;
  if (program_out_) {
    program_out_->write(text);
    program_out_->write("\n");
  }
  if (outcome.program_end) {
    program_end_seen_ = true;
    state_ = ControlState::Done;
    accepting_ = false;
  }
}

HmiState Controller::snapshot(double now_s) const {
  HmiState s;
  s.state = state_;
  s.mode = config_.mode;
  s.block = config_.mode == SimMode::Execute ? executor_.current_block() : executed_lines_;
  s.n_number = n_number_;
  s.position_mm = executor_.position_mm();
  const engine::ModalState& modal = interpreter_.state();
  s.feed_mm_per_min = config_.mode == SimMode::Execute ? executor_.feed_mm_per_min() : modal.feed_mm_per_min();
  s.cycle_stopped = executor_.cycle_stopped();
  s.override_pct = std::round(executor_.override_fraction() * 1000) / 10;  // the switch in 0.1 % steps
  s.spindle_rpm = modal.spindle_rpm;
  s.spindle = modal.spindle == engine::SpindleState::Cw    ? "cw"
              : modal.spindle == engine::SpindleState::Ccw ? "ccw"
                                                           : "off";
  s.buffer_level_bytes = buffer_.level_bytes();
  s.buffer_capacity_bytes = buffer_.capacity_bytes();
  s.buffer_max_level_bytes = buffer_.max_level_bytes();
  s.xoff_in_force = buffer_.xoff_in_force();
  s.line_dead = line_dead_;
  s.bytes_received = bytes_received_;
  s.bytes_discarded = bytes_discarded_;
  s.bytes_corrupted = noise_.corrupted();
  s.bytes_after_xoff_max = buffer_.bytes_after_xoff_max();
  s.bytes_after_xoff_total = buffer_.bytes_after_xoff_total();
  s.bytes_before_xoff_left_total = buffer_.bytes_before_xoff_left_total();
  s.xoff_sent = buffer_.xoff_count();
  s.overflows = overflows_;
  s.resets = resets_;
  s.blocks_executed = config_.mode == SimMode::Execute ? executor_.blocks_executed() : checked_blocks_;
  s.motion_blocks = executor_.motion_blocks();
  s.starvation_count = executor_.starvation_count();
  s.starvation_total_s = executor_.starvation_total_s();
  s.starved_now_s = executor_.starved_for_s(now_s);
  s.machining_s = executor_.machining_s();
  s.starvations = executor_.starvations();
  s.program_end_seen = program_end_seen_;
  s.transmission_ended = transmission_ended_;
  s.alarms = alarms_raised_;
  s.simulated_time_s = now_s;
  s.speed = config_.speed;
  return s;
}

}  // namespace simulator
