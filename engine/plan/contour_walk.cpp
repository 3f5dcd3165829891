#include "engine/plan/contour_walk.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace engine {
namespace {

constexpr double kOverrunIntervals = 4;  // the longest re-cut along a row to reach the next one

std::size_t nearest_point(const ContourRow& row, const Vec3& from) {
  std::size_t best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < row.points.size(); ++i) {
    const double d = distance(row.points[i].cl, from);
    if (d < best_d) best_d = d, best = i;
  }
  return best;
}

class ContourWriter {
 public:
  ContourWriter(const PathSettings& settings, ContourToolPath& out)
      : writer_(settings), settings_(settings), out_(out) {}

  void walk(const ContourRow& row, std::size_t start) {
    const std::size_t n = row.points.size();
    enter(row.points[start]);
    visit_spurs(row, start);
    for (std::size_t s = 1; s <= n; ++s) {
      const std::size_t i = (start + s) % n;
      feed(row.points[i], false);
      if (s < n) visit_spurs(row, i);
    }
    last_row_ = &row;
    last_index_ = start;
    ++out_.rows;
  }
  struct Entry {
    std::size_t overrun = 0;  // points cut again along the last row first (0: from where the tool is)
    std::size_t start = 0;    // the point of the next row entered
  };
  /// How `next` is reached by one feed step: from the tool, or after cutting on along the row just cut for at
  /// most kOverrunIntervals, or as far as the plunge a retract would need (no longer path, and faster at
  /// the plunge feed); none when neither reaches it.
  std::optional<Entry> feed_entry(const ContourRow& next) const {
    const std::size_t s = nearest_point(next, at_.cl);
    if (within_step(at_, next.points[s])) return Entry{0, s};
    if (!last_row_) return std::nullopt;
    const std::size_t n = last_row_->points.size();
    double run = 0;
    ContourPoint from = at_;
    const double longest = longest_overrun_mm();
    for (std::size_t k = 1; k < n && run <= longest; ++k) {
      const ContourPoint& q = last_row_->points[(last_index_ + k) % n];
      run += distance(from.cl, q.cl);
      from = q;
      const std::size_t t = nearest_point(next, q.cl);
      if (within_step(q, next.points[t])) return Entry{k, t};
    }
    return std::nullopt;
  }
  /// No entry feed_entry() finds lies farther from the tool than this (the overrun, its last step and the
  /// entry step, none longer than `largest_interval_mm`).
  double entry_reach_mm(double largest_interval_mm) const {
    return longest_overrun_mm() + 2 * largest_interval_mm;
  }
  /// Cuts on along the last row as `e` says.
  void overrun(const Entry& e) {
    for (std::size_t j = 1; j <= e.overrun; ++j)
      feed(last_row_->points[(last_index_ + j) % last_row_->points.size()], false);
  }
  bool started() const { return writer_.started(); }
  const ContourPoint& at() const { return at_; }
  ToolPath finish() {
    ToolPath path = writer_.finish();
    out_.stats = writer_.stats();
    return path;
  }

 private:
  double longest_overrun_mm() const {
    const double plunge_mm =
        settings_.approach_z_mm().value_or(settings_.safe_z_mm) - (at_.cl.z - settings_.radius_mm);
    return std::max(kOverrunIntervals * at_.interval_mm, plunge_mm);
  }
  void enter(const ContourPoint& p) {
    if (!writer_.started()) {
      writer_.enter_from_safe_height(p.cl, p.vertex);
    } else if (within_step(at_, p)) {
      feed(p, true);
      return;
    } else {
      writer_.retract_and_reenter(p.cl, p.vertex);
    }
    at_ = p;
    ++out_.cl_points;
  }
  // Out along the spur's points (split when it was planned) and back the same way.
  void visit_spurs(const ContourRow& row, std::size_t i) {
    for (const SpurPath& spur : row.spurs[i]) {
      for (const ContourPoint& p : spur) feed(p, false);
      for (std::size_t k = spur.size() - 1; k-- > 0;) feed(spur[k], false);
      feed(row.points[i], false);
      ++out_.spurs;
    }
  }
  static bool within_step(const ContourPoint& a, const ContourPoint& b) {
    return step_over_interval(a, b) <= 1 && step_cl_over_interval(a, b) <= 1;
  }
  static double step_over_interval(const ContourPoint& a, const ContourPoint& b) {
    return distance(a.contact, b.contact) / std::min(a.interval_mm, b.interval_mm);
  }
  static double step_cl_over_interval(const ContourPoint& a, const ContourPoint& b) {
    return distance(a.cl, b.cl) / std::min(a.interval_mm, b.interval_mm);
  }
  void feed(const ContourPoint& p, bool row_start) {
    out_.max_step_over_interval = std::max(out_.max_step_over_interval, step_over_interval(at_, p));
    writer_.feed_to_cl(p.cl, p.vertex, row_start);
    at_ = p;
    ++out_.cl_points;
  }
  PathWriter writer_;
  PathSettings settings_;
  ContourToolPath& out_;
  ContourPoint at_;
  const ContourRow* last_row_ = nullptr;
  std::size_t last_index_ = 0;
};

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
