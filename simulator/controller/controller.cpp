// Controller, wire side: bytes in, framing, the receive buffer and its flow characters, alarms and aborts.
// The execution side (blocks, faults at blocks, the HMI snapshot) is in controller_execution.cpp.
#include "simulator/controller/controller.h"

#include <algorithm>

namespace simulator {

namespace {

ReceiveBufferConfig buffer_config(const common::MachineProfile& m) {
  return {m.buffer_size_bytes, m.xoff_free_below_bytes, m.xon_free_above_bytes};
}

}  // namespace

Controller::Controller(const ControllerConfig& config, AlarmTable alarms, TraceWriter* trace,
                       common::AtomicFileWriter* program_out)
    : config_(config),
      alarms_(std::move(alarms)),
      program_out_(program_out),
      buffer_(buffer_config(config.machine)),
      interpreter_(config.machine),
      look_ahead_(config.machine.dynamics.look_ahead_blocks),
      executor_(config.machine, trace),
      noise_(config.faults.noise_probability, config.faults.noise_seed),
      holds_done_(config.faults.holds.size(), false) {
  interpreter_.set_position(config.start_tip_mm);
  executor_.set_position(config.start_tip_mm);
}

void Controller::power_on(double now_s) {
  now_s_ = now_s;
  executor_.set_override(config_.override_pct / 100, now_s);
  if (config_.port.start_with_xon) output_.push_back(static_cast<char>(config_.port.xon_char));
}

void Controller::line_error(const std::string& reason, double now_s) {
  if (line_error_raised_) return;
  line_error_raised_ = true;
  raise(AlarmKind::LineError, executed_lines_, reason, now_s);
}

void Controller::set_override(double pct, double now_s) { executor_.set_override(pct / 100, now_s); }

void Controller::cycle_stop(double now_s) {
  if (state_ == ControlState::Off) return;
  executor_.cycle_stop(std::max(now_s_, now_s));
}

void Controller::cycle_start(double now_s) {
  if (state_ == ControlState::Off) return;
  executor_.cycle_start(std::max(now_s_, now_s));
  tick(now_s);
}

void Controller::operator_reset(double now_s) {
  if (state_ == ControlState::Off) return;
  now_s_ = std::max(now_s_, now_s);
  reset(now_s_);
  pump_flow();
}

void Controller::repeat_start_xon() {
  if (config_.port.start_with_xon && bytes_received_ == 0 && !line_dead_)
    output_.push_back(static_cast<char>(config_.port.xon_char));
}

std::size_t Controller::bytes_until_flow_change() const {
  if (line_dead_) return 0;
  std::size_t limit = std::numeric_limits<std::size_t>::max();
  if (config_.faults.drop_at_byte) limit = static_cast<std::size_t>(*config_.faults.drop_at_byte - bytes_received_);
  if (!accepting_ || config_.mode == SimMode::Receive || buffer_.xoff_in_force()) return limit;
  return std::min(limit, std::max<std::size_t>(1, buffer_.bytes_until_xoff()));
}

void Controller::receive(const char* data, std::size_t count, double now_s) {
  const double arrived_s = now_s;  // may lie before now_s_ (the session read late): blocks may start then
  now_s_ = std::max(now_s_, now_s);
  for (std::size_t i = 0; i < count && !line_dead_; ++i) {
    const char byte = noise_.apply(data[i]);
    // A bit flipped on a line with parity is a parity error the UART reports: the control raises its line
    // alarm and takes nothing more. Without parity the flipped character is taken as it came.
    if (byte != data[i] && config_.port.parity != common::Parity::None) {
      line_error("parity error in received byte " + std::to_string(bytes_received_ + 1), arrived_s);
      break;
    }
    take_byte(byte, arrived_s);
    if (config_.faults.drop_at_byte && bytes_received_ >= *config_.faults.drop_at_byte) line_dead_ = true;
    if (config_.mode == SimMode::Execute) run_blocks(now_s_);
  }
  pump_flow();
}

void Controller::take_byte(char c, double now_s) {
  ++bytes_received_;
  last_data_s_ = now_s;
  const auto u = static_cast<unsigned char>(c);
  const bool eot = config_.port.end_of_transmission_char && u == *config_.port.end_of_transmission_char;
  if (eot && !accepting_) {
    transmission_ended_ = true;  // after M30 or an abort: the sender has finished
    ++bytes_discarded_;
    return;
  }
  if (!accepting_) {
    // The program is gone (alarm, reset, end): only a new program's header line brings the control back.
    if (c == '%' && at_line_start_ && state_ != ControlState::Off && !reading_stopped_) {
      start_program();
    } else {
      ++bytes_discarded_;
      if (c == '\n')
        at_line_start_ = true;
      else if (u >= 0x20)
        at_line_start_ = false;
      return;
    }
  }
  if (eot) {
    end_transmission(now_s);
    return;
  }
  if (u < 0x20 && c != '\n') return;  // leader/trailer, CR of CR LF, stray DC1/DC3: ignored by the control
  at_line_start_ = c == '\n';
  if (state_ == ControlState::Idle) state_ = ControlState::Receiving;
  store(c, now_s);
}

void Controller::store(char c, double now_s) {
  if (!buffer_.push(c, now_s)) {
    ++overflows_;
    raise(AlarmKind::BufferOverflow, received_lines_ + 1,
          "byte " + std::to_string(bytes_received_) + " arrived with the " + std::to_string(buffer_.capacity_bytes()) +
              "-byte buffer full",
          now_s);
    return;
  }
  if (c == '\n') {
    ++received_lines_;
    if (config_.mode == SimMode::Execute) block_arrivals_s_.push_back(now_s);  // popped as blocks are taken
  }
  if (config_.mode == SimMode::Receive) {
    while (accepting_ && buffer_.has_block()) check_received_block(*buffer_.take_block(), now_s);
  } else if (!buffer_.has_block() && buffer_.level_bytes() > interpreter_.limits().block_length_max_chars) {
    raise(AlarmKind::SyntaxError, received_lines_ + 1,
          interpreter_.too_long_reason(received_lines_ + 1, buffer_.level_bytes()), now_s);
  }
}

void Controller::start_program() {
  buffer_.clear();
  look_ahead_.clear();
  block_arrivals_s_.clear();
  interpreter_.reset_keep_position();
  executor_.program_ended();
  accepting_ = true;
  transmission_ended_ = false;
  program_end_seen_ = false;
  received_lines_ = 0;
  executed_lines_ = 0;
  std::fill(holds_done_.begin(), holds_done_.end(), false);
  state_ = ControlState::Receiving;
}

void Controller::end_transmission(double now_s) {
  transmission_ended_ = true;
  accepting_ = false;
  at_line_start_ = true;
  // An unterminated last line is still a block: the end of transmission ends it.
  if (buffer_.level_bytes() > 0 && !buffer_.has_block()) store('\n', now_s);
  if (config_.mode == SimMode::Receive && state_ == ControlState::Receiving && !program_end_seen_)
    raise(AlarmKind::EndOfFile, received_lines_, "transmission ended before M30/M02", now_s);
}

void Controller::sender_gone(double now_s) {
  if (bytes_received_ == 0 || transmission_ended_ || !accepting_) return;
  end_transmission(now_s);
}

void Controller::raise(AlarmKind kind, std::size_t block, const std::string& reason, double now_s) {
  const AlarmDefinition& def = alarms_.at(kind);
  alarms_raised_.push_back({kind, def.number, def.text, block, reason, now_s});
  if (def.stops == AlarmStops::Reading && config_.mode == SimMode::Execute && buffer_.has_block()) {
    accepting_ = false;  // reloading stops; what is buffered still runs (run_blocks ends it)
    reading_stopped_ = true;
    return;
  }
  abort_program(now_s);
  state_ = ControlState::Alarm;
}

void Controller::abort_program(double now_s) {
  executor_.abort(now_s);
  buffer_.clear();
  look_ahead_.clear();
  block_arrivals_s_.clear();
  buffer_.set_hold(false);
  hold_end_s_.reset();
  reading_stopped_ = false;
  accepting_ = false;
  at_line_start_ = false;
}

void Controller::reset(double now_s) {
  ++resets_;
  abort_program(now_s);
  interpreter_.reset_keep_position();
  state_ = ControlState::Idle;
}

void Controller::pump_flow() {
  for (;;) {
    const FlowRequest r = buffer_.flow_request(now_s_);  // what we send leaves now
    if (r == FlowRequest::None) break;
    if (line_dead_) continue;
    output_.push_back(static_cast<char>(r == FlowRequest::SendXoff ? config_.port.xoff_char : config_.port.xon_char));
  }
}

std::string Controller::take_output() {
  std::string out;
  out.swap(output_);
  return out;
}

bool Controller::finished() const {
  if (state_ == ControlState::Alarm || state_ == ControlState::Off || resets_ > 0) return true;
  if (state_ != ControlState::Done) return false;
  return transmission_ended_ || !config_.port.end_of_transmission_char;
}

}  // namespace simulator
