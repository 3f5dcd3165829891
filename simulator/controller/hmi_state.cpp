#include "simulator/controller/hmi_state.h"

#include <nlohmann/json.hpp>

namespace simulator {

const char* to_string(ControlState state) {
  switch (state) {
    case ControlState::Idle:
      return "idle";
    case ControlState::Receiving:
      return "receiving";
    case ControlState::Running:
      return "running";
    case ControlState::Alarm:
      return "alarm";
    case ControlState::Done:
      return "done";
    case ControlState::Off:
      return "off";
  }
  return "?";
}

const char* to_string(SimMode mode) { return mode == SimMode::Execute ? "execute" : "receive"; }

namespace {

nlohmann::json point(const engine::Vec3& p) { return {{"x", p.x}, {"y", p.y}, {"z", p.z}}; }

}  // namespace

std::string to_json_line(const HmiState& s, bool with_events) {
  nlohmann::json j;
  j["state"] = to_string(s.state);
  j["mode"] = to_string(s.mode);
  j["block"] = s.block;
  j["n_number"] = s.n_number;
  j["position_mm"] = point(s.position_mm);
  j["feed_mm_per_min"] = s.feed_mm_per_min;
  j["override_pct"] = s.override_pct;
  j["cycle_stopped"] = s.cycle_stopped;
  j["spindle"] = {{"rpm", s.spindle_rpm}, {"direction", s.spindle}};
  j["buffer"] = {{"level_bytes", s.buffer_level_bytes},
                 {"capacity_bytes", s.buffer_capacity_bytes},
                 {"max_level_bytes", s.buffer_max_level_bytes},
                 {"xoff_in_force", s.xoff_in_force},
                 {"sender_held", s.sender_held}};
  j["line_dead"] = s.line_dead;
  j["bytes_received"] = s.bytes_received;
  j["bytes_discarded"] = s.bytes_discarded;
  j["bytes_corrupted"] = s.bytes_corrupted;
  j["bytes_after_xoff_max"] = s.bytes_after_xoff_max;
  j["bytes_after_xoff_total"] = s.bytes_after_xoff_total;
  j["bytes_before_xoff_left_total"] = s.bytes_before_xoff_left_total;
  j["xoff_sent"] = s.xoff_sent;
  j["overflows"] = s.overflows;
  j["resets"] = s.resets;
  j["blocks_executed"] = s.blocks_executed;
  j["motion_blocks"] = s.motion_blocks;
  j["machining_s"] = s.machining_s;
  nlohmann::json starvation = {
      {"count", s.starvation_count}, {"total_dwell_s", s.starvation_total_s}, {"now_s", s.starved_now_s}};
  if (with_events) {
    nlohmann::json events = nlohmann::json::array();
    for (const auto& e : s.starvations)
      events.push_back({{"block", e.block},
                        {"position_mm", point(e.position_mm)},
                        {"start_s", e.start_s},
                        {"duration_s", e.duration_s}});
    starvation["events"] = events;
  }
  j["starvation"] = starvation;
  j["program_end_seen"] = s.program_end_seen;
  j["transmission_ended"] = s.transmission_ended;
  nlohmann::json alarms = nlohmann::json::array();
  for (const auto& a : s.alarms)
    alarms.push_back({{"number", a.number},
                      {"kind", to_string(a.kind)},
                      {"text", a.text},
                      {"block", a.block},
                      {"reason", a.reason},
                      {"simulated_time_s", a.simulated_time_s}});
  j["alarms"] = alarms;
  j["simulated_time_s"] = s.simulated_time_s;
  j["speed"] = s.speed;
  // Reasons may quote corrupted bytes (noise fault): replace invalid UTF-8 rather than throw.
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace simulator
