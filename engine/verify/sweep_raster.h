#pragma once
// Rasterising one swept move into a ZMap: which cells a move can reach, and the exact envelope at each.
// The Z-map cutter calls it from several threads at once, each thread owning a disjoint set of rows (a band):
//
//   rows  0- 7 thread 0 | 8-15 thread 1 | 16-23 thread 0 | ...   (chunks of kRowChunk rows, interleaved, so any
//                                                                 program spreads its work evenly)
// Ball cutters on straight moves use the closed-form capsule row by row (BallLineSweep): where the capsule's
// lowest point lies on the cylinder (0 <= t <= 1) only the cylinder is evaluated, and the balls are not needed.
// The end ball of move k is the start ball of move k+1, so it is needed only where t_k >= 1 AND t_k+1 <= 0:
//
//      move k        C1       move k+1            on a smooth chain of short moves that is a thin wedge on the
//   ---------------->o---------------->           outside of the turn, not the whole disc (x ranges per row
//        t_k <= 1   /|\   t_k+1 >= 0              from BallLineSweep::t_x_ranges, widened by one cell).
//                  wedge
// Where the skipped ball's lowest point is not on a neighbour's cylinder it is above a neighbour's ball
// that is cut (induction along the chain), so the map is the exact union. A move that starts a chain cuts its
// start ball in full; the last move of a chain (no next line) cuts its end ball wherever t >= 1.
// Other profiles and arcs use the generic envelope of sweep_envelope.h over the move's bounding box.
#include "engine/verify/cutter_profile.h"
#include "engine/verify/sweep_envelope.h"
#include "engine/verify/zmap.h"

namespace engine {

inline constexpr int kRowChunk = 8;

/// One move as the rasteriser sees it: tip from -> to, straight or an XY arc; `rapid` for G0.
struct SweepPrimitive {
  enum class Shape { Line, Arc } shape = Shape::Line;
  Vec3 from_tip_mm, to_tip_mm;
  ArcSweep arc;  // Shape::Arc only
  bool rapid = false;
  bool starts_chain = false;  // the start position was not the end of a cut primitive: cut its start too
};

/// The rows a thread owns: row j is in band `index` of `count` when (j / kRowChunk) % count == index.
struct RowBand {
  int index = 0, count = 1;
  bool owns(int row) const { return (row / kRowChunk) % count == index; }
};

/// Lowers the cells of `band` in `map` by the envelope of `profile` swept along `p`; `next` is the primitive
/// cut right after `p` (nullptr if none is known yet), which lets a ball skip most of p's end ball.
void raster_sweep(ZMap& map, const CutterProfile& profile, const SweepPrimitive& p, const SweepPrimitive* next,
                  const RowBand& band);

}  // namespace engine
