#include "engine/plan/contour_writer.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace engine {
namespace {

constexpr double kOverrunIntervals = 4;  // the longest re-cut along a row to reach the next one

// Contact distance as reach() measures it: capped where the contact jumps (contour_rows.h).
double step_over_interval(const ContourPoint& a, const ContourPoint& b) {
  return std::min(distance(a.contact, b.contact), kContactJumpRatio * distance(a.cl, b.cl)) /
         std::min(a.interval_mm, b.interval_mm);
}

double step_cl_over_interval(const ContourPoint& a, const ContourPoint& b) {
  return distance(a.cl, b.cl) / std::min(a.interval_mm, b.interval_mm);
}

}  // namespace

std::size_t nearest_point(const ContourRow& row, const Vec3& from) {
  std::size_t best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < row.points.size(); ++i) {
    const double d = distance(row.points[i].cl, from);
    if (d < best_d) best_d = d, best = i;
  }
  return best;
}

ContourWriter::ContourWriter(const PathSettings& settings, ContourToolPath& out)
    : writer_(settings), settings_(settings), out_(out) {}

void ContourWriter::walk(const ContourRow& row, std::size_t start) {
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

void ContourWriter::walk_open(const ContourRow& row) {
  if (row.points.empty()) return;
  enter(row.points.front());
  visit_spurs(row, 0);
  for (std::size_t i = 1; i < row.points.size(); ++i) {
    feed(row.points[i], false);
    visit_spurs(row, i);
  }
  last_row_ = nullptr;  // no overrun along an open row: its end is not its start
  ++out_.rows;
}

std::optional<ContourWriter::Entry> ContourWriter::feed_entry(const ContourRow& next) const {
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

double ContourWriter::entry_reach_mm(double largest_interval_mm) const {
  return longest_overrun_mm() + 2 * largest_interval_mm;
}

void ContourWriter::overrun(const Entry& e) {
  for (std::size_t j = 1; j <= e.overrun; ++j)
    feed(last_row_->points[(last_index_ + j) % last_row_->points.size()], false);
}

void ContourWriter::link(const std::vector<ContourPoint>& chain) {
  if (chain.empty()) return;
  std::vector<Vec3> cl;
  std::vector<std::int64_t> indices;
  for (const ContourPoint& p : chain) {
    out_.max_step_over_interval = std::max(out_.max_step_over_interval, step_over_interval(at_, p));
    cl.push_back(p.cl);
    indices.push_back(p.vertex);
    at_ = p;
    ++out_.cl_points;
  }
  writer_.link_over_surface(cl, indices);
}

ToolPath ContourWriter::finish() {
  ToolPath path = writer_.finish();
  out_.stats = writer_.stats();
  return path;
}

double ContourWriter::longest_overrun_mm() const {
  const double plunge_mm = settings_.approach_z_mm().value_or(settings_.safe_z_mm) - (at_.cl.z - settings_.radius_mm);
  return std::max(kOverrunIntervals * at_.interval_mm, plunge_mm);
}

void ContourWriter::enter(const ContourPoint& p) {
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
void ContourWriter::visit_spurs(const ContourRow& row, std::size_t i) {
  for (const SpurPath& spur : row.spurs[i]) {
    for (const ContourPoint& p : spur) feed(p, false);
    for (std::size_t k = spur.size() - 1; k-- > 0;) feed(spur[k], false);
    feed(row.points[i], false);
    ++out_.spurs;
  }
}

bool ContourWriter::within_step(const ContourPoint& a, const ContourPoint& b) {
  return step_over_interval(a, b) <= 1 && step_cl_over_interval(a, b) <= 1;
}

void ContourWriter::feed(const ContourPoint& p, bool row_start) {
  out_.max_step_over_interval = std::max(out_.max_step_over_interval, step_over_interval(at_, p));
  writer_.feed_to_cl(p.cl, p.vertex, row_start, p.dropped ? TipSource::dropped : TipSource::to_drop);
  at_ = p;
  ++out_.cl_points;
}

}  // namespace engine
