#include "engine/gcode/path_merger.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/parallel_for.h"

namespace engine {
namespace {

constexpr double kPi = std::numbers::pi;

// Signed sweep from angle a0 to a1 in the given direction, in (0, 2 pi) for ccw and (-2 pi, 0) for cw.
double sweep_between(double a0, double a1, bool clockwise) {
  double s = a1 - a0;
  if (clockwise) {
    while (s >= 0) s -= 2 * kPi;
    while (s < -2 * kPi) s += 2 * kPi;
  } else {
    while (s <= 0) s += 2 * kPi;
    while (s > 2 * kPi) s -= 2 * kPi;
  }
  return s;
}

bool same_feed(double a, double b) { return std::fabs(a - b) <= 1e-9 * std::max(1.0, std::fabs(a)); }

}  // namespace

double distance_to_segment_mm(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = ab.dot(ab);
  if (len2 <= 0) return distance(p, a);
  const double t = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return distance(p, a + ab * t);
}

namespace {

// The merge of one run, apart from the merger's state so that runs can be merged on several threads.
class RunMerger {
 public:
  RunMerger(const std::vector<Move>& run, const MergeOptions& options, std::vector<Move>& out, MergeStats& stats)
      : run_(run), options_(options), out_(out), stats_(stats) {}
  /// Appends the run's merged moves to `out` (nothing for a run of fewer than two moves); counts guard calls.
  void merge();

 private:
  struct ArcFit {
    Vec3 centre;
    bool clockwise = false;
  };
  std::size_t longest_line_end(std::size_t first) const;
  bool fits_line(std::size_t first, std::size_t last) const;
  std::size_t longest_arc_end(std::size_t first, ArcFit& fit) const;
  bool fit_arc(std::size_t first, std::size_t last, ArcFit& fit) const;
  void emit_from_run(std::size_t first, std::size_t last, const ArcFit* arc);

  const std::vector<Move>& run_;
  const MergeOptions& options_;
  std::vector<Move>& out_;
  MergeStats& stats_;
};

bool RunMerger::fits_line(std::size_t first, std::size_t last) const {
  const Vec3& a = run_[first].end_tip_mm;
  const Vec3& b = run_[last].end_tip_mm;
  for (std::size_t k = first + 1; k < last; ++k) {
    if (distance_to_segment_mm(run_[k].end_tip_mm, a, b) > options_.chord_tolerance_mm) return false;
  }
  return true;
}

std::size_t RunMerger::longest_line_end(std::size_t first) const {
  std::size_t last = first + 1;
  const std::size_t limit = std::min(run_.size() - 1, first + options_.max_span_points);
  while (last < limit && fits_line(first, last + 1)) ++last;
  return last;
}

// Circle through the first, middle and last point in XY; every point within tolerance in XY radius and in Z
// (linear in angle: a helix), points progressing one way, and each original chord's sagitta within tolerance.
bool RunMerger::fit_arc(std::size_t first, std::size_t last, ArcFit& fit) const {
  const Vec3& p0 = run_[first].end_tip_mm;
  const Vec3& p1 = run_[(first + last) / 2].end_tip_mm;
  const Vec3& p2 = run_[last].end_tip_mm;
  const double ax = p1.x - p0.x, ay = p1.y - p0.y, bx = p2.x - p0.x, by = p2.y - p0.y;
  const double det = 2 * (ax * by - ay * bx);
  if (std::fabs(det) < 1e-12) return false;
  const double a2 = ax * ax + ay * ay, b2 = bx * bx + by * by;
  const Vec3 c{p0.x + (by * a2 - ay * b2) / det, p0.y + (ax * b2 - bx * a2) / det, p0.z};
  const double r = std::hypot(p0.x - c.x, p0.y - c.y);
  if (r < options_.arc_radius_min_mm || r > options_.arc_radius_max_mm) return false;
  const bool cw = det < 0;
  const double a0 = std::atan2(p0.y - c.y, p0.x - c.x);
  const double total = sweep_between(a0, std::atan2(p2.y - c.y, p2.x - c.x), cw);
  if (std::fabs(total) > kPi) return false;
  const double tol = options_.chord_tolerance_mm;
  double previous = 0;
  for (std::size_t k = first + 1; k <= last; ++k) {
    const Vec3& p = run_[k].end_tip_mm;
    const double s = k == last ? total : sweep_between(a0, std::atan2(p.y - c.y, p.x - c.x), cw);
    if (std::fabs(s) < std::fabs(previous) - 1e-12 || std::fabs(s) > std::fabs(total) + 1e-12) return false;
    const double dr = std::hypot(p.x - c.x, p.y - c.y) - r;
    const double dz = p.z - (p0.z + (p2.z - p0.z) * s / total);
    if (std::hypot(dr, dz) > tol) return false;
    const double half = std::fabs(s - previous) / 2;
    if (r * (1 - std::cos(half)) > tol) return false;
    previous = s;
  }
  fit.centre = c;
  fit.clockwise = cw;
  return true;
}

// Galloping search: spans of 3, 6, 12 ... points until one fails, then bisection between the last fit and
// the first failure: O(span log span) point checks instead of O(span^2). Fits are nearly monotonic in the
// span; the arc returned is always one that fit_arc() accepted.
std::size_t RunMerger::longest_arc_end(std::size_t first, ArcFit& fit) const {
  const std::size_t limit = std::min(run_.size() - 1, first + options_.max_span_points);
  if (first + 3 > limit) return first;
  ArcFit candidate;
  std::size_t good = first;
  std::size_t span = 3;
  std::size_t bad = limit + 1;
  while (first + span <= limit) {
    if (!fit_arc(first, first + span, candidate)) {
      bad = first + span;
      break;
    }
    good = first + span;
    fit = candidate;
    span *= 2;
  }
  if (good == first) return first;
  if (bad == limit + 1 && good < limit && fit_arc(first, limit, candidate)) {
    fit = candidate;
    return limit;
  }
  std::size_t lo = good, hi = std::min(bad, limit + 1);  // lo fits, hi does not (or is past the limit)
  while (hi - lo > 1) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (fit_arc(first, mid, candidate)) {
      lo = mid;
      fit = candidate;
    } else {
      hi = mid;
    }
  }
  return lo;
}

void RunMerger::emit_from_run(std::size_t first, std::size_t last, const ArcFit* arc) {
  const Move& end = run_[last];
  Move m = arc ? arc_to(arc->clockwise, end.end_tip_mm, arc->centre, end.feed_mm_per_min)
               : feed_to(end.end_tip_mm, end.feed_mm_per_min);
  m.cl_index = end.cl_index;
  m.resume_point = run_[first + 1].resume_point;
  out_.push_back(m);
}

void RunMerger::merge() {
  if (run_.size() < 2) return;
  const double tol = options_.chord_tolerance_mm;
  std::size_t first = 0;
  while (first + 1 < run_.size()) {
    std::size_t last = longest_line_end(first);
    if (options_.fit_arcs) {
      ArcFit fit;
      const std::size_t arc_last = longest_arc_end(first, fit);
      if (arc_last > last) {
        ++stats_.guard_checks;
        const bool clear =
            !options_.guard || options_.guard->arc_clear(run_[first].end_tip_mm, run_[arc_last].end_tip_mm, fit.centre,
                                                         fit.clockwise, tol);
        if (clear) {
          emit_from_run(first, arc_last, &fit);
          first = arc_last;
          continue;
        }
        ++stats_.guard_refusals;
      }
    }
    // Re-check the merged line; halve it until the guard accepts it (one original segment is trusted).
    while (last > first + 1 && options_.guard) {
      ++stats_.guard_checks;
      if (options_.guard->segment_clear(run_[first].end_tip_mm, run_[last].end_tip_mm)) break;
      ++stats_.guard_refusals;
      last = first + (last - first) / 2;
      while (last > first + 1 && !fits_line(first, last)) --last;  // the shorter span keeps the tolerance
    }
    emit_from_run(first, last, nullptr);
    first = last;
  }
}

}  // namespace

PathMerger::PathMerger(MoveSink& downstream, MergeOptions options) : downstream_(downstream), options_(options) {
  options_.max_run_points = std::max<std::size_t>(options_.max_run_points, 3);
  options_.max_span_points = std::max<std::size_t>(options_.max_span_points, 2);
}

void PathMerger::begin(const Vec3& start_tip_mm) {
  position_ = start_tip_mm;
  run_.clear();
  batch_.clear();
  batch_points_ = 0;
  downstream_.begin(start_tip_mm);
}

void PathMerger::emit(const Move& m) {
  ++stats_.moves_out;
  if (m.kind == MoveKind::ArcCw || m.kind == MoveKind::ArcCcw) ++stats_.arcs_out;
  downstream_.move(m);
}

void PathMerger::move(const Move& m) {
  ++stats_.moves_in;
  const bool joins = !run_.empty() && m.kind == MoveKind::Feed && !m.resume_point &&
                     same_feed(m.feed_mm_per_min, run_.back().feed_mm_per_min) && run_.size() < options_.max_run_points;
  if (joins) {
    run_.push_back(m);
  } else {
    close_run();
    if (m.kind == MoveKind::Feed) {
      Move anchor = feed_to(position_, m.feed_mm_per_min);
      run_.push_back(anchor);
      run_.push_back(m);
    } else {
      batch_.push_back({{}, m});
    }
  }
  position_ = m.end_tip_mm;
}

void PathMerger::end() {
  close_run();
  flush_batch();
  downstream_.end();
}

void PathMerger::close_run() {
  if (run_.empty()) return;
  batch_points_ += run_.size();
  batch_.push_back({std::move(run_), Move{}});
  run_.clear();
  if (batch_points_ >= options_.max_batch_points) flush_batch();
}

// Every held run merged on the task pool, each into its own list, and written in the order received: the
// writer takes run i while the runs after it are still being merged.
void PathMerger::flush_batch() {
  struct Merged {
    std::vector<Move> moves;
    MergeStats counts;
  };
  common::parallel_compute_ordered_apply<Merged>(
      batch_.size(),
      [&](std::size_t i) {
        Merged out;
        if (!batch_[i].run.empty()) RunMerger(batch_[i].run, options_, out.moves, out.counts).merge();
        return out;
      },
      [&](std::size_t i, const Merged& merged) {
        stats_.guard_checks += merged.counts.guard_checks;
        stats_.guard_refusals += merged.counts.guard_refusals;
        if (batch_[i].run.empty()) {
          emit(batch_[i].passed);
        } else {
          for (const Move& m : merged.moves) emit(m);
        }
      },
      1);
  batch_.clear();
  batch_points_ = 0;
}

}  // namespace engine
