#include "engine/verify/zmap_cutter.h"

#include <algorithm>

#include "common/parallel_for.h"
#include "common/thread_limit.h"
#include "engine/toolpath/tool_path.h"

namespace engine {
namespace {

constexpr std::size_t kFlushMoves = 65536;

}  // namespace

ZMapCutter::ZMapCutter(ZMap& map, const CutterProfile& profile) : map_(map), profile_(profile) {
  pending_.reserve(kFlushMoves);
}

void ZMapCutter::begin(const Vec3& start_tip_mm) {
  at_tip_mm_ = start_tip_mm;
  chain_open_ = false;
  last_was_cut_ = false;
}

void ZMapCutter::move(const Move& m) {
  SweepPrimitive p;
  p.from_tip_mm = at_tip_mm_;
  p.to_tip_mm = m.end_tip_mm;
  p.rapid = m.kind == MoveKind::Rapid;
  p.starts_chain = !chain_open_;
  if (m.kind == MoveKind::ArcCw || m.kind == MoveKind::ArcCcw) {
    p.shape = SweepPrimitive::Shape::Arc;
    p.arc = ArcSweep::from_move(at_tip_mm_, m);
  }
  const double length = move_length_mm(at_tip_mm_, m);
  if (p.rapid) {
    totals_.rapid_length_mm += length;
    if (last_was_cut_ && m.end_tip_mm.z > at_tip_mm_.z) ++totals_.retracts;
    last_was_cut_ = false;
  } else {
    totals_.feed_length_mm += length;
    last_was_cut_ = true;
  }
  ++totals_.moves;
  pending_.push_back(p);
  chain_open_ = true;
  at_tip_mm_ = m.end_tip_mm;
  if (pending_.size() >= kFlushMoves) flush();
}

void ZMapCutter::end() { flush(); }

void ZMapCutter::flush() {
  if (pending_.empty()) return;
  // One band per thread the pool may use: each band replays the whole buffer, so more bands than threads
  // would only repeat the primitives' set-up.
  const int chunks = std::max(1, (map_.grid().cells_y + kRowChunk - 1) / kRowChunk);
  const int count = std::min(static_cast<int>(common::worker_threads()), chunks);
  common::parallel_for(
      static_cast<std::size_t>(count),
      [&](std::size_t index, unsigned) {
        const RowBand band{static_cast<int>(index), count};
        for (std::size_t k = 0; k < pending_.size(); ++k)
          raster_sweep(map_, profile_, pending_[k], k + 1 < pending_.size() ? &pending_[k + 1] : nullptr, band);
      },
      1);
  pending_.clear();
}

}  // namespace engine
