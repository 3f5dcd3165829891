#pragma once
// Controller: the 802D-class control behind the port, as pure logic in simulated time (no I/O, no clock).
// The session (simulator/session) takes bytes off the pty at the line rate and hands them over, calls tick()
// with the simulated time, and writes out the flow characters take_output() returns.
//
//   wire bytes -> noise? -> framing (leader/CR dropped, EOT, '%' starts a program) -> ReceiveBuffer
//        execute: ReceiveBuffer -> BlockInterpreter -> Executor (simulated time) -> trace
//        receive: ReceiveBuffer -> BlockInterpreter (check) -> program file
//   ReceiveBuffer thresholds -> XON/XOFF out;  faults and alarms from FaultPlan / AlarmTable.
//
// After an alarm or a reset the program is gone: input is discarded until a line starting with '%' (a
// resent program's header), which starts a new program with the tool where it stands.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "common/atomic_file.h"
#include "common/machine_profile.h"
#include "common/port_profile.h"
#include "simulator/controller/alarm_table.h"
#include "simulator/controller/block_interpreter.h"
#include "simulator/controller/executor.h"
#include "simulator/controller/hmi_state.h"
#include "simulator/controller/look_ahead.h"
#include "simulator/controller/receive_buffer.h"
#include "simulator/faults/fault_spec.h"

namespace simulator {

struct ControllerConfig {
  SimMode mode = SimMode::Execute;
  common::MachineProfile machine;
  common::PortProfile port;
  FaultPlan faults;
  double speed = 1;           // simulated seconds per real second: hold-xoff-ms and data_timeout_s are real time
  engine::Vec3 start_tip_mm;  // where the tool tip stands at power on (a resumed job: where it stopped)
  double override_pct = 100;  // the feed override switch at power on (0-120 %)
};

class Controller {
 public:
  /// `trace` and `program_out` (receive mode's --receive-to) may be null.
  Controller(const ControllerConfig& config, AlarmTable alarms, TraceWriter* trace,
             common::AtomicFileWriter* program_out);

  /// Power on at simulated time `now_s`: XON is due when the port profile starts with XON.
  void power_on(double now_s);
  /// Bytes that may be taken before the next XOFF must go out (so the sender's kernel can obey it at the
  /// right byte); unlimited while XOFF is in force or input is discarded; 0 once the line is dead.
  std::size_t bytes_until_flow_change() const;
  /// Bytes taken off the wire; the last one arrived at simulated time `now_s` (may be before the last tick).
  void receive(const char* data, std::size_t count, double now_s);
  /// The sender closed the port after sending data: the end of the data.
  void sender_gone(double now_s);
  /// The sender's UART runs at other line settings (`reason` says which): what arrives is framing errors,
  /// so the control raises its line alarm and takes no more of it.
  void line_error(const std::string& reason, double now_s);
  /// The operator turns the feed override to `pct` (0-120 %) at `now_s`: 0 holds the axes where they are.
  void set_override(double pct, double now_s);
  /// The operator's panel at `now_s`: cycle stop (NC Stop: the axes stand, the buffer stops draining, XOFF
  /// holds the sender), cycle start (NC Start: goes on) and reset (the program is aborted and input discarded
  /// until a new '%' header, as after the reset-at-block fault).
  void cycle_stop(double now_s);
  void cycle_start(double now_s);
  void operator_reset(double now_s);
  /// Runs the control up to `now_s`: executes blocks, ends holds, raises timeouts.
  void tick(double now_s);
  /// Flow characters to send to the sender now (XON/XOFF), in order.
  std::string take_output();
  /// Repeats the opening XON (start_with_xon) while nothing has been received yet.
  void repeat_start_xon();

  bool xoff_in_force() const { return buffer_.xoff_in_force(); }
  bool line_dead() const { return line_dead_; }
  bool power_off() const { return state_ == ControlState::Off; }
  /// True when the control has nothing more to do for `--once`: alarm, power off, reset, or program end with
  /// the transmission over (end-of-transmission char seen, sender gone, or no such char in the profile).
  bool finished() const;
  bool program_done() const { return state_ == ControlState::Done; }
  bool any_alarm() const { return !alarms_raised_.empty(); }
  ControlState state() const { return state_; }
  HmiState snapshot(double now_s) const;
  /// Arrival times held for buffered blocks (bounded by the blocks in the buffer; tests check it).
  std::size_t pending_block_times() const { return block_arrivals_s_.size(); }

 private:
  void take_byte(char c, double now_s);
  void store(char c, double now_s);
  void start_program();
  void end_transmission(double now_s);
  void run_blocks(double now_s);
  bool apply_block_faults(std::size_t block, double now_s);
  void check_received_block(const std::string& text, double now_s);
  std::optional<BlockOutcome> interpret_checked(const std::string& text, std::size_t block, double now_s);
  std::optional<BlockOutcome> checked_outcome(BlockOutcome outcome, std::size_t block, double now_s);
  bool start_block(const BlockOutcome& outcome, double arrived_s, double now_s);
  void raise(AlarmKind kind, std::size_t block, const std::string& reason, double now_s);
  void abort_program(double now_s);
  void reset(double now_s);
  void pump_flow();

  ControllerConfig config_;
  AlarmTable alarms_;
  common::AtomicFileWriter* program_out_;
  ReceiveBuffer buffer_;
  BlockInterpreter interpreter_;
  LookAhead look_ahead_;
  Executor executor_;
  NoiseInjector noise_;
  ControlState state_ = ControlState::Idle;
  std::string output_;
  std::vector<RaisedAlarm> alarms_raised_;
  bool line_error_raised_ = false;
  std::uint64_t bytes_received_ = 0;
  std::uint64_t bytes_discarded_ = 0;
  std::size_t overflows_ = 0;
  std::size_t resets_ = 0;
  bool accepting_ = true;  // false after an abort/reset/EOT: discard until a '%' line
  bool at_line_start_ = true;
  bool transmission_ended_ = false;
  bool program_end_seen_ = false;
  bool line_dead_ = false;
  bool reading_stopped_ = false;         // an alarm that stops reading only: buffered blocks still run
  std::size_t received_lines_ = 0;       // LFs stored in this program
  std::size_t executed_lines_ = 0;       // blocks taken from the buffer in this program
  std::deque<double> block_arrivals_s_;  // simulated time each buffered whole block was complete
  std::vector<bool> holds_done_;
  std::optional<double> hold_end_s_;
  double last_data_s_ = 0;
  double now_s_ = 0;
  long n_number_ = -1;
  std::size_t checked_blocks_ = 0;
};

}  // namespace simulator
