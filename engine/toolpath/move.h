#pragma once
// Move: one motion of the tool tip, the unit every stage after planning exchanges.
// Coordinates are of the tool TIP (what the program says), in mm, absolute, workpiece frame.
// A ball cutter's centre (the CL point of the offset mesh) is the tip + radius along +Z.
#include <cstdint>

#include "engine/core/vec3.h"

namespace engine {

enum class MoveKind : std::uint8_t {
  Rapid,   // G0: positioning at the machine's rapid rate; must never pass through material
  Feed,    // G1: straight cut at feed_mm_per_min
  ArcCw,   // G2 in the XY plane (G17): centre in arc_centre_mm, end in end_tip_mm (helical if Z changes)
  ArcCcw,  // G3
};

struct Move {
  MoveKind kind = MoveKind::Feed;
  Vec3 end_tip_mm;             // tool tip at the end of the move
  double feed_mm_per_min = 0;  // programmed feed; 0 for rapids
  Vec3 arc_centre_mm;          // arcs only: absolute centre (its z is ignored)
  std::int64_t cl_index = -1;  // offset-mesh vertex this end came from; -1 for inserted points
  bool resume_point = false;   // the job may be re-entered safely before this move (row starts etc.)
};

/// A G0 to `end_tip_mm`.
inline Move rapid_to(Vec3 end_tip_mm) {
  Move m;
  m.kind = MoveKind::Rapid;
  m.end_tip_mm = end_tip_mm;
  return m;
}

/// A G1 to `end_tip_mm` at `feed_mm_per_min`.
inline Move feed_to(Vec3 end_tip_mm, double feed_mm_per_min) {
  Move m;
  m.kind = MoveKind::Feed;
  m.end_tip_mm = end_tip_mm;
  m.feed_mm_per_min = feed_mm_per_min;
  return m;
}

/// A G2 (clockwise) or G3 arc in XY about the absolute `centre_mm`, ending at `end_tip_mm`.
inline Move arc_to(bool clockwise, Vec3 end_tip_mm, Vec3 centre_mm, double feed_mm_per_min) {
  Move m;
  m.kind = clockwise ? MoveKind::ArcCw : MoveKind::ArcCcw;
  m.end_tip_mm = end_tip_mm;
  m.arc_centre_mm = centre_mm;
  m.feed_mm_per_min = feed_mm_per_min;
  return m;
}

}  // namespace engine
