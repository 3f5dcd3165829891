#pragma once
// ZMapCutter: a MoveSink that cuts every move it receives into a ZMap (paper Sec. 4 machining simulation).
// Rapids cut too: a G0 through material removes it like any move and is flagged in ZMap::rapid_cut().
//
//   program/tool path --move()--> buffer of SweepPrimitive --flush (every 65536 moves, and at end())-->
//        band 0: rows of band 0  \   one band per thread --threads allows; each replays the whole buffer
//        band 1: rows of band 1  /   in order on its own rows, so no two threads write the same cell (no locks)
//
// Known limits: the tool tip must stay inside the program's coordinates (no tool length compensation);
// arcs are in the XY plane (G17).
#include <cstddef>
#include <vector>

#include "engine/toolpath/move_sink.h"
#include "engine/verify/cutter_profile.h"
#include "engine/verify/sweep_raster.h"
#include "engine/verify/zmap.h"

namespace engine {

struct ZMapCutTotals {
  double feed_length_mm = 0;   // G1 and G2/G3, along the arc
  double rapid_length_mm = 0;  // G0
  std::size_t moves = 0;
  std::size_t retracts = 0;  // rapids that rise right after cutting moves (the tool leaves the surface)
};

class ZMapCutter : public MoveSink {
 public:
  /// Cuts into `map` (kept by reference) with `profile` (kept by reference), in parallel.
  ZMapCutter(ZMap& map, const CutterProfile& profile);

  // From MoveSink
  void begin(const Vec3& start_tip_mm) override;
  void move(const Move& m) override;
  void end() override;

  /// Lengths and counts of the moves received so far.
  const ZMapCutTotals& totals() const { return totals_; }

 private:
  void flush();
  ZMap& map_;
  const CutterProfile& profile_;
  Vec3 at_tip_mm_;
  bool chain_open_ = false;  // the next primitive starts where a cut primitive ended
  bool last_was_cut_ = false;
  ZMapCutTotals totals_;
  std::vector<SweepPrimitive> pending_;
};

}  // namespace engine
