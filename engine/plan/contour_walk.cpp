#include "engine/plan/contour_walk.h"

#include "engine/plan/contour_writer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace engine {
namespace {

// Rows in cutting order: of the rows one feed step away (with an overrun, contour_walk.h) the lowest level,
// then the shortest overrun; when none is, the nearest row of the lowest level left, by a retract. So an area
// is finished before the next is entered, and a second loop of a level (around a hole) waits until the
// first's levels run out instead of costing a retract each level.
// The XY box of a row's CL points, and how far a point lies outside it.
struct XyBox {
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  double distance_mm(const Vec3& p) const {
    return std::hypot(std::max({0.0, x0 - p.x, p.x - x1}), std::max({0.0, y0 - p.y, p.y - y1}));
  }
};

void walk_rows(const std::vector<ContourRow>& rows, ContourWriter& w) {
  std::vector<char> done(rows.size(), 0);
  std::vector<XyBox> boxes(rows.size());
  double largest_interval_mm = 0;
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (const ContourPoint& p : rows[r].points) {
      boxes[r] = {std::min(boxes[r].x0, p.cl.x), std::max(boxes[r].x1, p.cl.x), std::min(boxes[r].y0, p.cl.y),
                  std::max(boxes[r].y1, p.cl.y)};
      largest_interval_mm = std::max(largest_interval_mm, p.interval_mm);
    }
  for (std::size_t left = rows.size(); left > 0; --left) {
    std::size_t pick = rows.size(), start = 0;
    std::optional<ContourWriter::Entry> entry;
    // Rows whose box lies beyond any entry are not asked (feed_entry walks every point of every row).
    const double reach_mm = w.started() ? w.entry_reach_mm(largest_interval_mm) : 0;
    for (std::size_t r = 0; r < rows.size() && w.started(); ++r) {
      if (done[r] || boxes[r].distance_mm(w.at().cl) > reach_mm) continue;
      const auto e = w.feed_entry(rows[r]);
      if (e && (!entry || rows[r].level < rows[pick].level ||
                (rows[r].level == rows[pick].level && e->overrun < entry->overrun)))
        entry = e, pick = r;
    }
    if (entry) {
      w.overrun(*entry);
      start = entry->start;
    } else {
      std::uint32_t low = std::numeric_limits<std::uint32_t>::max();
      for (std::size_t r = 0; r < rows.size(); ++r)
        if (!done[r]) low = std::min(low, rows[r].level);
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t r = 0; r < rows.size(); ++r) {
        if (done[r] || rows[r].level != low) continue;
        const std::size_t s = w.started() ? nearest_point(rows[r], w.at().cl) : 0;
        const double d = w.started() ? distance(rows[r].points[s].cl, w.at().cl) : static_cast<double>(r);
        if (d < best) best = d, pick = r, start = s;
      }
    }
    done[pick] = 1;
    w.walk(rows[pick], start);
  }
}

}  // namespace

void walk_contour_rows(const std::vector<ContourRow>& rows, const PathSettings& settings, ContourToolPath& out) {
  ContourWriter writer(settings, out);
  walk_rows(rows, writer);
  out.path = writer.finish();
}

}  // namespace engine
