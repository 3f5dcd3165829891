#pragma once
// ModalState: what stays in force from block to block (grbl's gc_state), kept apart from one Block's words.
// apply() runs in phases after grbl's gc_execute_line:
//   STEP 1 copy the state, STEP 2 import the block's modal words into the copy, STEP 3 check the copy
//   (arcs, feed, units, ranges), STEP 4 commit the copy and yield the block's Move (absolute tip, mm).
// A block that fails in STEP 3 leaves the state untouched.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/gcode/block.h"
#include "engine/gcode/dialect.h"
#include "engine/gcode/gcode_error.h"
#include "engine/gcode/r_expression.h"
#include "engine/toolpath/move.h"

namespace engine {

enum class MotionMode : std::uint8_t { Rapid /*G0*/, Linear /*G1*/, ArcCw /*G2*/, ArcCcw /*G3*/ };
enum class Plane : std::uint8_t { XY /*G17*/, ZX /*G18*/, YZ /*G19*/ };
enum class DistanceMode : std::uint8_t { Absolute /*G90*/, Incremental /*G91*/ };
// G70/G71 set the unit of geometry (X Y Z I J K CR=); G700/G710 set geometry AND feed (F).
enum class UnitsMode : std::uint8_t { Inch /*G70*/, Metric /*G71*/, InchAll /*G700*/, MetricAll /*G710*/ };
enum class FeedMode : std::uint8_t { PerMinute /*G94*/, PerRevolution /*G95*/ };
enum class SpindleState : std::uint8_t { Off /*M5*/, Cw /*M3*/, Ccw /*M4*/ };
// Group 10: how a block ends. The reset value is a machine datum; G60 is the usual one (and the simulator's).
enum class PathMode : std::uint8_t { ExactStop /*G60*/, Continuous /*G64*/, Smoothed /*G641*/ };
enum class RadiusComp : std::uint8_t { Off /*G40*/, Left /*G41*/, Right /*G42*/ };

struct ModalState {
  MotionMode motion = MotionMode::Rapid;            // {G0,G1,G2,G3}, power-on G0
  Plane plane = Plane::XY;                          // {G17,G18,G19}
  DistanceMode distance = DistanceMode::Absolute;   // {G90,G91}
  UnitsMode units = UnitsMode::Metric;              // {G70,G71,G700,G710}
  FeedMode feed_mode = FeedMode::PerMinute;         // {G94,G95}
  int work_offset = 500;                            // {G500,G54,G55,G56,G57}
  PathMode path_mode = PathMode::ExactStop;         // {G60,G64,G641}, group 10
  double adis_mm = 0;                               // ADIS=: G641's smoothing distance for feed moves
  double adispos_mm = 0;                            // ADISPOS=: the same for rapids
  bool fine_stop_window = true;                     // G601 (fine) / G602 (coarse), group 12
  Acceleration acceleration = Acceleration::Brisk;  // BRISK / SOFT, group 21
  RadiusComp radius_comp = RadiusComp::Off;         // {G40,G41,G42}: recorded, the path is not compensated
  bool corner_arc = true;                           // G450 (arc) / G451 (intersection), group 18
  std::string message;                              // the last MSG("...") text; MSG() clears it
  RParameters r{};                                  // R0..R299 (the control keeps them through a reset)
  double feed = 0;                                  // F as programmed, in the unit of feed_mode (and G700: inch)
  double spindle_rpm = 0;                           // S
  SpindleState spindle = SpindleState::Off;
  long tool = 0;                // T (0: none selected)
  long offset = 0;              // D
  bool coolant = false;         // M7/M8 on, M9 off
  Vec3 position_tip_mm;         // tool tip after the last block, absolute mm
  long last_block_number = -1;  // last N word seen (-1: none yet)
  bool program_ended = false;   // M2/M30 seen; further motion blocks are refused

  /// Feed in mm/min in force now (G94: F converted from inch under G700; G95: F * S). 0 when undefined.
  double feed_mm_per_min() const;

  /// The block's effect. `error` set: nothing changed. Else `move` (when it moves the tool), `dwell_s`,
  /// `program_end` (M2/M30), `stop` (M0/M1). Header, path and comment-only blocks change nothing.
  struct Effect {
    std::optional<GcodeError> error;
    std::optional<Move> move;
    double dwell_s = 0;
    bool program_end = false;
    bool stop = false;
    bool exact_stop = false;    // the block's move ends at standstill (G60 in force, or G9)
    bool compensation = false;  // the block selects G41/G42, which the path ignores (readers say so)
    bool ok() const { return !error.has_value(); }
  };
  Effect apply(const Block& block, const DialectLimits& limits = {});

  /// Words that re-establish this state in a fresh control: e.g. "G90 G17 G71 G94 G500 G64 SOFT T1 D1 S12000
  /// M3 G1 F1500" (the preamble a resume sends before the first resent block). Position is not included.
  std::string modal_words() const;

  /// Blocks that set the R parameters in force ("R1=5 R7=-2.5", each within `max_chars`), none when all
  /// are 0: a resume sends them with the modal words, so X=R1 after the restart means what it meant.
  std::vector<std::string> r_parameter_blocks(std::size_t max_chars) const;

  friend bool operator==(const ModalState&, const ModalState&) = default;
};

}  // namespace engine
