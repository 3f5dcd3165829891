#include "engine/gcode/gcode_writer.h"

#include <cmath>

#include "common/error.h"
#include "engine/gcode/block_motion.h"
#include "engine/gcode/number_format.h"
#include "engine/gcode/parser.h"
#include "engine/gcode/program_name.h"
#include "engine/toolpath/tool_path.h"

namespace engine {
namespace {

void require_ascii(const std::string& text, const char* what) {
  for (char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u >= 0x7F) {
      throw common::InputError(std::string(what) + " '" + text + "' has a byte (" + std::to_string(u) +
                               ") outside printable 7-bit ASCII");
    }
  }
}

const char* motion_code(MoveKind kind) {
  switch (kind) {
    case MoveKind::Rapid:
      return "G0";
    case MoveKind::Feed:
      return "G1";
    case MoveKind::ArcCw:
      return "G2";
    case MoveKind::ArcCcw:
      return "G3";
  }
  return "G1";
}

MotionMode motion_of(MoveKind kind) { return static_cast<MotionMode>(static_cast<int>(kind)); }

}  // namespace

PostSettings post_settings_for(const common::MachineProfile& machine, const common::ToolProfile& tool,
                               const std::string& program_name) {
  PostSettings s;
  s.program_name = program_name;
  s.program_name_max_chars = machine.program_name_max_chars;
  s.block_length_max_chars = machine.block_length_max_chars;
  s.block_numbers = machine.block_numbers;
  s.block_number_start = machine.block_number_start;
  s.block_number_step = machine.block_number_step;
  s.decimals = machine.decimals;
  s.safe_start_block = machine.safe_start_block;
  s.cancel_offsets_block = machine.cancel_offsets_block;
  // Group 10 and 21 for the thousands of short blocks of a finishing path: under G60 (the usual reset value)
  // each would end at standstill, marking the surface and multiplying the machining time.
  std::vector<std::string> mode;
  if (machine.path_mode == "G64" || machine.path_mode == "G60") mode.push_back(machine.path_mode);
  if (machine.path_mode == "G641") {
    const std::string adis =
        format_decimal(machine.smoothing_mm > 0 ? machine.smoothing_mm : machine.chord_tolerance_mm, 4);
    mode.push_back("G641 ADIS=" + adis + " ADISPOS=" + adis);
  }
  if (machine.soft_acceleration) mode.push_back("SOFT");
  s.path_mode_block.clear();
  for (const std::string& w : mode) s.path_mode_block += (s.path_mode_block.empty() ? "" : " ") + w;
  s.tool_number = tool.tool_number;
  s.offset_number = tool.offset_number;
  s.spindle_rpm = machine.spindle_rpm;
  s.safe_z_mm = machine.safe_z_mm;
  s.plunge_feed_mm_per_min = machine.plunge_feed_mm_per_min;
  s.rapid_mm_per_min = machine.rapid_mm_per_min;
  s.dynamics = machine.dynamics;
  return s;
}

GcodeWriter::GcodeWriter(PostSettings settings, std::ostream& out)
    : settings_(std::move(settings)),
      out_(out),
      timer_(settings_.dynamics, [this](std::size_t serial, double s) { move_seconds_[serial] = s; }) {
  if (const std::string problem = program_name_problem(settings_.program_name, settings_.program_name_max_chars);
      !problem.empty()) {
    throw common::InputError(problem);
  }
  if (settings_.decimals < 0 || settings_.decimals > 6) {
    throw common::InputError("decimals " + std::to_string(settings_.decimals) + " is out of range 0..6");
  }
  if (settings_.block_numbers && (settings_.block_number_start < 0 || settings_.block_number_step < 1)) {
    throw common::InputError("block numbers need start >= 0 and step >= 1");
  }
  if (!(settings_.safe_z_mm > -1e5 && settings_.safe_z_mm < 1e5)) throw common::InputError("safe Z is not a number");
  if (!(settings_.plunge_feed_mm_per_min > 0)) throw common::InputError("plunge feed must be above 0 mm/min");
  require_ascii(settings_.safe_start_block, "safe start block");
  require_ascii(settings_.cancel_offsets_block, "cancel offsets block");
  require_ascii(settings_.path_mode_block, "path mode block");
  for (const auto& c : settings_.header_comments) require_ascii(c, "header comment");
  limits_.block_length_max_chars = settings_.block_length_max_chars;
  limits_.program_name_max_chars = settings_.program_name_max_chars;
  next_block_number_ = settings_.block_number_start;
}

std::string GcodeWriter::format_number(double value, int decimals) { return format_decimal(value, decimals); }

void GcodeWriter::write_line(const std::string& text) {
  if (text.size() > settings_.block_length_max_chars) {
    throw common::InputError("line '" + text.substr(0, 40) + "...' has " + std::to_string(text.size()) +
                             " characters: the control accepts at most " +
                             std::to_string(settings_.block_length_max_chars));
  }
  out_ << text << '\n';
  if (!out_) throw common::RuntimeError("cannot write the program");
  report_.bytes += text.size() + 1;
  ++report_.lines;
  report_.longest_block_chars = std::max(report_.longest_block_chars, text.size());
}

std::size_t GcodeWriter::write_block(const std::string& words, const char* what) {
  std::string text;
  if (settings_.block_numbers) {
    text = join({"N", std::to_string(next_block_number_)}) + " ";
    next_block_number_ += settings_.block_number_step;
  }
  text += words;
  const std::size_t line = report_.lines + 1;
  ParseResult parsed = parse_block(text, line, limits_);
  if (!parsed.ok()) throw common::InputError(std::string(what) + " '" + words + "': " + parsed.error().reason);
  const Vec3 from = state_.position_tip_mm;
  ModalState::Effect effect = state_.apply(parsed.block(), limits_);
  if (!effect.ok()) throw common::InputError(std::string(what) + " '" + words + "': " + effect.error->reason);
  // The estimate reads the block as the control will: the same state, the same rounding.
  if (effect.move) {
    motion_serial_ = next_motion_serial_++;
    timer_.add(
        block_motion(from, *effect.move, effect.exact_stop, state_, settings_.rapid_mm_per_min, settings_.dynamics),
        *motion_serial_);
  }
  if (effect.dwell_s > 0 || effect.stop || effect.program_end) timer_.stop();
  dwell_s_ += effect.dwell_s;
  report_.machining_time_s = timer_.total_s() + dwell_s_;
  write_line(text);
  ++report_.blocks;
  if (effect.move) ++report_.motion_blocks;
  return text.size() + 1;
}

void GcodeWriter::account(double programmed_s, std::size_t bytes, bool cutting) {
  report_.programmed_time_s += programmed_s;
  rate_pending_.push_back({bytes, cutting, motion_serial_});
  motion_serial_.reset();
  drain_rate_pending();
}

// Blocks reach the rate window in order, each once the look-ahead has timed its move (a block without one
// takes no time). So the bytes per second are the ones the machine draws, accelerations included.
void GcodeWriter::drain_rate_pending() {
  while (!rate_pending_.empty()) {
    const RatePending& p = rate_pending_.front();
    double seconds = 0;
    if (p.motion) {
      const auto timed = move_seconds_.find(*p.motion);
      if (timed == move_seconds_.end()) return;
      seconds = timed->second;
      move_seconds_.erase(timed);
    }
    rate_window(seconds, p.bytes, p.cutting);
    rate_pending_.pop_front();
  }
}

void GcodeWriter::rate_window(double seconds, std::size_t bytes, bool cutting) {
  clock_s_ += seconds;
  if (cutting) {
    report_.feed_time_s += seconds;
    cutting_bytes_ += static_cast<double>(bytes);
    if (report_.feed_time_s > 0) report_.mean_bytes_per_s = cutting_bytes_ / report_.feed_time_s;
  }
  window_.push_back({clock_s_, bytes});
  window_bytes_ += bytes;
  while (window_head_ < window_.size() && window_[window_head_].t_end_s <= clock_s_ - settings_.rate_window_s) {
    window_bytes_ -= window_[window_head_++].bytes;
  }
  if (window_head_ > 4096) {
    window_.erase(window_.begin(), window_.begin() + static_cast<std::ptrdiff_t>(window_head_));
    window_head_ = 0;
  }
  if (clock_s_ >= settings_.rate_window_s) {
    report_.peak_bytes_per_s = std::max(report_.peak_bytes_per_s, window_bytes_ / settings_.rate_window_s);
  }
}

void GcodeWriter::begin(const Vec3& start_tip_mm) {
  if (began_) throw common::RuntimeError("internal: GcodeWriter::begin() called twice");
  began_ = true;
  write_line(program_header_line(settings_.program_name));
  write_line(kMpfPathLine);
  for (const auto& c : settings_.header_comments) write_line(";" + c);
  const std::size_t start_bytes = report_.bytes;
  write_block(settings_.safe_start_block, "safe start block");
  if (!settings_.cancel_offsets_block.empty()) write_block(settings_.cancel_offsets_block, "cancel offsets block");
  if (!settings_.path_mode_block.empty()) write_block(settings_.path_mode_block, "path mode block");
  write_block(
      join({"T", std::to_string(settings_.tool_number)}) + join({" D", std::to_string(settings_.offset_number)}),
      "tool call");
  write_block(join({"S", format_decimal(settings_.spindle_rpm, 0)}) + (settings_.spindle_cw ? " M3" : " M4"),
              "spindle");
  account(0, report_.bytes - start_bytes, false);
  // Approach: up to safe Z first (the control's position is unknown), then XY, then down at the plunge feed.
  // A start above the safe height is approached at its own height (never a move down to safe Z and back up).
  const int dec = settings_.decimals;
  const Vec3 from = state_.position_tip_mm;
  const double approach_z = std::max(settings_.safe_z_mm, start_tip_mm.z);
  std::size_t b = write_block(join({"G0 Z", format_decimal(approach_z, dec)}), "approach");
  account(std::fabs(approach_z - from.z) / settings_.rapid_mm_per_min * 60, b, false);
  b = write_block(join({"X", format_decimal(start_tip_mm.x, dec), " Y", format_decimal(start_tip_mm.y, dec)}),
                  "approach");
  account(std::hypot(start_tip_mm.x - from.x, start_tip_mm.y - from.y) / settings_.rapid_mm_per_min * 60, b, false);
  report_.prologue_moves = 2;
  motion_known_ = true;
  xyz_known_[0] = xyz_known_[1] = xyz_known_[2] = true;
  if (format_decimal(start_tip_mm.z, dec) != format_decimal(approach_z, dec)) {
    b = write_block(join({"G1 Z", format_decimal(start_tip_mm.z, dec), " F",
                          format_decimal(settings_.plunge_feed_mm_per_min, dec)}),
                    "approach");
    account((approach_z - start_tip_mm.z) / settings_.plunge_feed_mm_per_min * 60, b, true);
    report_.prologue_moves = 3;
  }
}

std::string GcodeWriter::motion_words(const Move& m) const {
  const int dec = settings_.decimals;
  const Vec3& at = state_.position_tip_mm;
  const bool arc = m.kind == MoveKind::ArcCw || m.kind == MoveKind::ArcCcw;
  std::string words;
  auto add = [&words](const std::string& w) {
    if (!words.empty()) words += ' ';
    words += w;
  };
  const double end[3] = {m.end_tip_mm.x, m.end_tip_mm.y, m.end_tip_mm.z};
  const double now[3] = {at.x, at.y, at.z};
  static const char* kAxis[3] = {"X", "Y", "Z"};
  std::string axes;
  for (int a = 0; a < 3; ++a) {
    const std::string v = format_decimal(end[a], dec);
    if (!xyz_known_[a] || v != format_decimal(now[a], dec)) axes += std::string(axes.empty() ? "" : " ") + kAxis[a] + v;
  }
  if (axes.empty() && !arc) return {};
  if (!motion_known_ || state_.motion != motion_of(m.kind)) add(motion_code(m.kind));
  if (!axes.empty()) add(axes);
  if (arc) {
    // I J from the control's (rounded) start point, so the end lies on the circle within the rounding.
    // A zero I or J is left out (the control takes a missing centre word as 0); never both.
    const std::string i = format_decimal(m.arc_centre_mm.x - at.x, dec);
    const std::string j = format_decimal(m.arc_centre_mm.y - at.y, dec);
    if (i != "0" || j == "0") add(join({"I", i}));
    if (j != "0") add(join({"J", j}));
  }
  if (m.kind != MoveKind::Rapid && format_decimal(m.feed_mm_per_min, dec) != format_decimal(state_.feed, dec)) {
    add(join({"F", format_decimal(m.feed_mm_per_min, dec)}));
  }
  return words;
}

void GcodeWriter::move(const Move& m) {
  if (!began_ || ended_) throw common::RuntimeError("internal: GcodeWriter::move() outside begin()/end()");
  const Vec3& e = m.end_tip_mm;
  if (!std::isfinite(e.x) || !std::isfinite(e.y) || !std::isfinite(e.z)) {
    throw common::InputError("tool path move " + std::to_string(report_.motion_blocks) +
                             " has a non-finite coordinate");
  }
  if (m.kind != MoveKind::Rapid && !(m.feed_mm_per_min > 0)) {
    throw common::InputError("tool path feed move to (" + format_decimal(e.x, 3) + ", " + format_decimal(e.y, 3) +
                             ", " + format_decimal(e.z, 3) + ") has no feed");
  }
  resume_pending_ = resume_pending_ || m.resume_point;
  const std::string words = motion_words(m);
  if (words.empty()) {
    ++report_.skipped_moves;
    return;
  }
  const Vec3 from = state_.position_tip_mm;
  std::size_t bytes = 0;
  if (resume_pending_ && settings_.resume_comments) {
    const std::string comment = join({";RESUME ", std::to_string(next_resume_index_++)});
    write_line(comment);
    bytes += comment.size() + 1;
    ++report_.resume_points;
  }
  resume_pending_ = false;
  bytes += write_block(words, "tool path move");
  motion_known_ = true;
  const double length = move_length_mm(from, m);
  const double rate = m.kind == MoveKind::Rapid ? settings_.rapid_mm_per_min : m.feed_mm_per_min;
  account(length / rate * 60, bytes, m.kind != MoveKind::Rapid);
}

void GcodeWriter::end() {
  if (!began_ || ended_) throw common::RuntimeError("internal: GcodeWriter::end() outside begin()");
  ended_ = true;
  // Retract straight up to the safe height when the path ends below it (never down to it).
  const Vec3 at = state_.position_tip_mm;
  const std::string safe = format_decimal(settings_.safe_z_mm, settings_.decimals);
  if (at.z < settings_.safe_z_mm && format_decimal(at.z, settings_.decimals) != safe) {
    const std::string g0 = state_.motion == MotionMode::Rapid ? "" : "G0 ";
    const std::size_t b = write_block(join({g0, "Z", safe}), "retract");
    account((settings_.safe_z_mm - at.z) / settings_.rapid_mm_per_min * 60, b, false);
    report_.epilogue_moves = 1;
  }
  std::size_t b = write_block("M5", "spindle stop");
  b += write_block("M30", "program end");
  account(0, b, false);
  timer_.stop();
  drain_rate_pending();
  if (report_.peak_bytes_per_s == 0 && clock_s_ > 0) report_.peak_bytes_per_s = report_.bytes / clock_s_;
  out_.flush();
}

}  // namespace engine
