#pragma once
// HmiState: what an operator reads off the control's screen, as one snapshot. Served as one JSON line per
// request on --control SOCKET and written as the --report FILE at exit (docs/simulator.md lists the fields).
#include <cstddef>
#include <string>
#include <vector>

#include "engine/core/vec3.h"
#include "simulator/controller/alarm_table.h"
#include "simulator/controller/executor.h"

namespace simulator {

enum class ControlState { Idle, Receiving, Running, Alarm, Done, Off };
enum class SimMode { Execute, Receive };

const char* to_string(ControlState state);
const char* to_string(SimMode mode);

struct HmiState {
  ControlState state = ControlState::Idle;
  SimMode mode = SimMode::Execute;
  std::size_t block = 0;       // block (line) being executed (execute) or last received (receive)
  long n_number = -1;          // its N word, -1 when it has none
  engine::Vec3 position_mm;    // tool tip
  double feed_mm_per_min = 0;  // feed in force
  double override_pct = 100;   // the feed override switch
  bool cycle_stopped = false;  // NC Stop pressed (until NC Start)
  double spindle_rpm = 0;
  std::string spindle = "off";  // off / cw / ccw
  std::size_t buffer_level_bytes = 0;
  std::size_t buffer_capacity_bytes = 0;
  std::size_t buffer_max_level_bytes = 0;
  bool xoff_in_force = false;
  bool sender_held = false;              // the sender's kernel obeyed our XOFF (TIOCPKT / IXON on the slave)
  bool line_dead = false;                // drop-at-byte or power-off closed the line
  std::size_t bytes_received = 0;        // every byte taken off the wire, leader and discarded ones too
  std::size_t bytes_discarded = 0;       // after an abort or reset, until a new program's '%'
  std::size_t bytes_corrupted = 0;       // noise fault
  std::size_t bytes_after_xoff_max = 0;  // longest run of bytes after one XOFF left
  std::size_t bytes_after_xoff_total = 0;
  std::size_t bytes_before_xoff_left_total = 0;  // delivered after an XOFF fell due, before we sent it
  std::size_t xoff_sent = 0;
  std::size_t overflows = 0;
  std::size_t resets = 0;
  std::size_t blocks_executed = 0;  // blocks taken by the interpreter (receive: blocks checked)
  std::size_t motion_blocks = 0;    // executed motion blocks (trace rows)
  std::size_t starvation_count = 0;
  double starvation_total_s = 0;
  double starved_now_s = 0;             // starvation going on now
  double machining_s = 0;               // simulated, from the first move's start to the last block's end
  std::vector<Starvation> starvations;  // the first few (report only)
  bool program_end_seen = false;        // M30/M02 executed (execute) or received (receive)
  bool transmission_ended = false;      // end-of-transmission char seen or sender hung up after data
  std::vector<RaisedAlarm> alarms;
  double simulated_time_s = 0;
  double speed = 1;
};

/// One-line JSON of the snapshot; `with_events` adds the starvation events (the report; the socket omits them).
std::string to_json_line(const HmiState& state, bool with_events);

}  // namespace simulator
