#pragma once
// Rasterising one swept move into a ZMap: which cells a move can reach, and the exact envelope at each.
// The Z-map cutter calls it from several threads at once, each thread owning a disjoint set of rows (a band):
//
//   rows  0- 7 thread 0 | 8-15 thread 1 | 16-23 thread 0 | ...   (chunks of kRowChunk rows, interleaved, so any
//                                                                 program spreads its work evenly)
// Ball cutters on straight moves use the closed-form capsule row by row: the end ball's disc (x range from the
// circle per row) and the cylinder's band (x range from BallLineSweep::cylinder_x_range). The start ball is
// the previous move's end ball, already cut, so it is cut only for a move that starts a chain.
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
  ArcSweep arc;               // Shape::Arc only
  bool rapid = false;
  bool starts_chain = false;  // the start position was not the end of a cut primitive: cut its start too
};

/// The rows a thread owns: row j is in band `index` of `count` when (j / kRowChunk) % count == index.
struct RowBand {
  int index = 0, count = 1;
  bool owns(int row) const { return (row / kRowChunk) % count == index; }
};

/// Lowers the cells of `band` in `map` by the envelope of `profile` swept along `p`.
void raster_sweep(ZMap& map, const CutterProfile& profile, const SweepPrimitive& p, const RowBand& band);

}  // namespace engine
