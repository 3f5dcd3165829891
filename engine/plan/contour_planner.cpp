#include "engine/plan/contour_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>
#include <unordered_map>

#include <spdlog/fmt/fmt.h>

#include "common/error.h"
#include "engine/plan/cl_graph.h"
#include "engine/plan/level_loops.h"

namespace engine {
namespace {

// A point the tool passes: a row point, or a spur's target.
struct RowPoint {
  Vec3 cl;
  Vec3 contact;
  double interval_mm = 0;
  std::int64_t vertex = -1;  // offset vertex it lies at or nearest to (resume bookkeeping)
};

struct Row {
  std::uint32_t level = 0;
  std::vector<RowPoint> points;                   // closed loop
  std::vector<std::vector<RowPoint>> spurs;       // per point: targets visited out and back after it
};

// The point moved onto the exact CL surface at its (x, y), with its exact contact where the probe knows it.
void redrop(RowPoint& p, const TipProbe& probe) {
  const auto d = probe.drop_with_contact(p.cl.x, p.cl.y);
  if (!d) return;
  p.cl.z = d->tip_z_mm + probe.radius_mm();
  if (d->contact_mm) p.contact = *d->contact_mm;
}

// Runs body(i) for i in [0, n) on `threads` workers (interleaved chunks); body must be thread-safe.
template <class Body>
void parallel_for(std::size_t n, unsigned threads, Body&& body) {
  constexpr std::size_t kChunk = 256;
  threads = std::max(1u, threads);
  auto work = [&](unsigned worker) {
    for (std::size_t first = worker * kChunk; first < n; first += static_cast<std::size_t>(threads) * kChunk)
      for (std::size_t i = first; i < std::min(n, first + kChunk); ++i) body(i, worker);
  };
  std::vector<std::thread> pool;
  for (unsigned w = 1; w < threads; ++w) pool.emplace_back(work, w);
  work(0);
  for (auto& t : pool) t.join();
}

Vec3 vec_of(const OpenMesh::Vec3d& p) { return {p[0], p[1], p[2]}; }

// Distance of `s` from the segment a-b, the larger of the CL and the contact distance, in s's intervals.
double point_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = ab.dot(ab);
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return distance(p, a + ab * t);
}
double reach(const RowPoint& s, const RowPoint& a, const RowPoint& b) {
  return point_segment(s.contact, a.contact, b.contact) / s.interval_mm;
}

// The cut segments (row steps and spurs) binned in XY, for the coverage test.
class SegmentBins {
 public:
  explicit SegmentBins(double cell_mm) : cell_(cell_mm) {}
  struct Segment {
    RowPoint a, b;
    std::uint32_t row;
    std::uint32_t anchor;  // row step: its first point; spur: the row point it starts at
    bool spur = false;
  };
  void add(const Segment& s) {
    const auto id = static_cast<std::uint32_t>(segments_.size());
    segments_.push_back(s);
    const long x0 = key(std::min(s.a.cl.x, s.b.cl.x)), x1 = key(std::max(s.a.cl.x, s.b.cl.x));
    const long y0 = key(std::min(s.a.cl.y, s.b.cl.y)), y1 = key(std::max(s.a.cl.y, s.b.cl.y));
    for (long x = x0; x <= x1; ++x)
      for (long y = y0; y <= y1; ++y) bins_[pack(x, y)].push_back(id);
  }
  // True when some segment within `rings` cells around `p` has a reach up to `limit` (stops at the first).
  bool any_within(const RowPoint& p, double limit, long rings) const {
    const long cx = key(p.cl.x), cy = key(p.cl.y);
    for (long x = cx - rings; x <= cx + rings; ++x)
      for (long y = cy - rings; y <= cy + rings; ++y) {
        const auto it = bins_.find(pack(x, y));
        if (it == bins_.end()) continue;
        for (const std::uint32_t id : it->second)
          if (reach(p, segments_[id].a, segments_[id].b) <= limit) return true;
      }
    return false;
  }
  // The nearest segment to `p` within `rings` cells around it (reach in p's intervals), or none.
  std::pair<double, const Segment*> nearest(const RowPoint& p, long rings) const {
    std::pair<double, const Segment*> best{std::numeric_limits<double>::infinity(), nullptr};
    const long cx = key(p.cl.x), cy = key(p.cl.y);
    for (long x = cx - rings; x <= cx + rings; ++x)
      for (long y = cy - rings; y <= cy + rings; ++y) {
        const auto it = bins_.find(pack(x, y));
        if (it == bins_.end()) continue;
        for (const std::uint32_t id : it->second) {
          const double r = reach(p, segments_[id].a, segments_[id].b);
          if (r < best.first) best = {r, &segments_[id]};
        }
      }
    return best;
  }

 private:
  long key(double v) const { return static_cast<long>(std::floor(v / cell_)); }
  static std::uint64_t pack(long x, long y) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(x)) << 32) | static_cast<std::uint32_t>(y);
  }
  double cell_;
  std::vector<Segment> segments_;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> bins_;
};

// STEPS 1-2: the rows. Level 0 is the boundary loops; level k + 1 is where the distance from level k reaches
// `spacing`, on its inner side. Each level is measured from the one before it as cut (re-dropped, exact
// contacts), so the spacing does not drift as a global distance field's first-order error would.
constexpr double kFar = 1e3;            // field value of vertices outside the band measured
constexpr double kBandIntervals = 2.2;  // vertices within this of the last level are measured

Row row_of_level_loop(const LevelLoop& loop, std::uint32_t level, const TipProbe& probe, unsigned threads) {
  Row row;
  row.level = level;
  for (const LevelPoint& p : loop.points)
    row.points.push_back({p.cl_mm, p.contact_mm, p.interval_mm, static_cast<std::int64_t>(p.near_vertex)});
  parallel_for(row.points.size(), threads, [&](std::size_t i, unsigned) { redrop(row.points[i], probe); });
  return row;
}

RowPoint vertex_point(const RefinedOffset& refined, TriMesh::VertexHandle v) {
  const OffsetVertexData& d = refined.vertex_data[v.idx()];
  return {vec_of(refined.offset_mesh.point(v)), d.contact, d.interval_mm, v.idx()};
}

// The signed distance (in intervals, + on the inner side) from the rows [first, end) over the vertices
// within the band around them, found by growing from the vertices their points lie nearest to.
std::vector<double> distance_from_level(const RefinedOffset& refined, const std::vector<Row>& rows,
                                        std::size_t first, const std::vector<char>& inner, double cell_mm) {
  const TriMesh& mesh = refined.offset_mesh;
  SegmentBins bins(cell_mm);
  std::vector<TriMesh::VertexHandle> queue;
  std::vector<char> seen(mesh.n_vertices(), 0);
  for (std::size_t r = first; r < rows.size(); ++r) {
    const auto& pts = rows[r].points;
    for (std::uint32_t i = 0; i < pts.size(); ++i) {
      bins.add({pts[i], pts[(i + 1) % pts.size()], static_cast<std::uint32_t>(r), i, false});
      const auto v = TriMesh::VertexHandle(static_cast<int>(pts[i].vertex));
      if (!seen[v.idx()]) seen[v.idx()] = 1, queue.push_back(v);
    }
  }
  std::vector<double> field(mesh.n_vertices());
  for (const auto v : mesh.vertices()) field[v.idx()] = inner[v.idx()] ? kFar : -kFar;
  for (std::size_t q = 0; q < queue.size(); ++q) {
    const auto v = queue[q];
    const double d = bins.nearest(vertex_point(refined, v), 2).first;
    if (!(d <= kBandIntervals)) continue;
    field[v.idx()] = inner[v.idx()] ? d : -d;
    for (const auto w : mesh.vv_range(v))
      if (!seen[w.idx()]) seen[w.idx()] = 1, queue.push_back(w);
  }
  return field;
}

std::vector<Row> level_rows(const RefinedOffset& refined, double spacing, const TipProbe& probe, double cell_mm,
                            unsigned threads, std::size_t* areas) {
  const TriMesh& mesh = refined.offset_mesh;
  const CLGraph graph(mesh);
  *areas = graph.area_count();
  for (const auto& loops : graph.loops_of_area())
    if (loops.empty())
      throw common::InputError("the contour strategy needs a boundary on every connected area (a closed surface "
                               "has none): use --strategy spiral");
  std::vector<Row> rows;
  for (const auto& loop : graph.boundary_loops()) {
    Row row;
    for (const VertexId v : loop) row.points.push_back(vertex_point(refined, TriMesh::VertexHandle(static_cast<int>(v))));
    rows.push_back(std::move(row));
  }
  std::vector<char> inner(mesh.n_vertices(), 1);
  std::size_t first = 0;
  for (std::uint32_t level = 1; first < rows.size(); ++level) {
    const std::vector<double> field = distance_from_level(refined, rows, first, inner, cell_mm);
    for (const auto v : mesh.vertices())
      if (field[v.idx()] < spacing) inner[v.idx()] = 0;
    first = rows.size();
    for (const LevelLoop& loop : extract_level_loops(mesh, refined.vertex_data, field, spacing, 1))
      rows.push_back(row_of_level_loop(loop, level, probe, threads));
  }
  for (Row& row : rows) row.spurs.resize(row.points.size());
  return rows;
}

// STEP 3: coverage. Every face is sampled on a coarse barycentric grid; a face with a sample near the limit
// is sampled again finely, since the patches left at the corners of the levels are about a tenth of an
// interval across. Each point beyond the limit is judged by its exact contact (re-dropped).
constexpr int kCoarseSamplesPerEdge = 6;
constexpr int kFineSamplesPerEdge = 16;
constexpr double kFineMargin = 0.04;  // intervals below the limit at which a face is sampled finely
constexpr double kSpurAim = 0.7;       // a spur ends this fraction of the limit short of its point

struct FaceCorners {
  RowPoint corner[3];
  double interval_mm = 0;  // the smallest of the three
};

template <class Visit>
void for_face_samples(const FaceCorners& f, int n, Visit&& visit) {
  for (int i = 0; i <= n; ++i)
    for (int j = 0; i + j <= n; ++j) {
      const double u = static_cast<double>(i) / n, v = static_cast<double>(j) / n, w = 1 - u - v;
      const RowPoint& a = f.corner[0];
      const RowPoint& b = f.corner[1];
      const RowPoint& c = f.corner[2];
      const RowPoint p{a.cl * w + b.cl * u + c.cl * v, a.contact * w + b.contact * u + c.contact * v,
                       f.interval_mm, w >= u && w >= v ? a.vertex : (u >= v ? b.vertex : c.vertex)};
      if (!visit(p)) return;
    }
}

// The row steps in bins of half the largest interval: one ring around a point holds every step within the
// limit of it.
SegmentBins row_step_bins(const std::vector<Row>& rows, double max_interval_mm) {
  SegmentBins bins(max_interval_mm / 2);
  for (std::uint32_t r = 0; r < rows.size(); ++r) {
    const auto& pts = rows[r].points;
    for (std::uint32_t i = 0; i < pts.size(); ++i)
      bins.add({pts[i], pts[(i + 1) % pts.size()], r, i, false});
  }
  return bins;
}

// The sample points farther than `limit` (intervals) from every row step, with that distance, farthest first.
std::vector<std::pair<double, RowPoint>> uncovered_points(const RefinedOffset& refined, const SegmentBins& bins,
                                                          double limit, unsigned threads) {
  const TriMesh& mesh = refined.offset_mesh;
  std::vector<std::vector<std::pair<double, RowPoint>>> found(std::max(1u, threads));
  parallel_for(mesh.n_faces(), threads, [&](std::size_t face, unsigned worker) {
    const TriMesh::FaceHandle f(static_cast<int>(face));
    if (mesh.status(f).deleted()) return;
    FaceCorners corners;
    int k = 0;
    for (const auto v : mesh.fv_range(f))
      if (k < 3) corners.corner[k++] = vertex_point(refined, v);
    if (k != 3) return;
    corners.interval_mm = std::min({corners.corner[0].interval_mm, corners.corner[1].interval_mm,
                                    corners.corner[2].interval_mm});
    bool near_limit = false;
    for_face_samples(corners, kCoarseSamplesPerEdge, [&](const RowPoint& p) {
      near_limit = !bins.any_within(p, limit - kFineMargin, 1);
      return !near_limit;
    });
    if (!near_limit) return;
    for_face_samples(corners, kFineSamplesPerEdge, [&](const RowPoint& p) {
      if (!bins.any_within(p, limit, 1)) found[worker].push_back({bins.nearest(p, 4).first, p});
      return true;
    });
  });
  std::vector<std::pair<double, RowPoint>> open;
  for (auto& part : found) open.insert(open.end(), part.begin(), part.end());
  // Farthest first; ties by position, so the plan does not depend on how the faces were shared out.
  std::sort(open.begin(), open.end(), [](const auto& a, const auto& b) {
    if (a.first != b.first) return a.first > b.first;
    if (a.second.cl.x != b.second.cl.x) return a.second.cl.x < b.second.cl.x;
    return a.second.cl.y < b.second.cl.y;
  });
  return open;
}

// Adds spurs until every open point is covered (farthest first); returns how many. A spur starts at the row
// point nearest the open point and ends kSpurAim x limit short of it.
std::size_t add_coverage_spurs(std::vector<Row>& rows, SegmentBins& bins,
                               const std::vector<std::pair<double, RowPoint>>& open, double limit,
                               const TipProbe& probe) {
  std::size_t spurs = 0;
  for (const auto& entry : open) {
    RowPoint u = entry.second;
    if (bins.any_within(u, limit, 1)) continue;  // covered by a spur added since
    redrop(u, probe);  // the interpolated contact is an estimate: judge by the exact one
    const auto [r, seg] = bins.nearest(u, 4);
    if (r <= limit || seg == nullptr) continue;
    Row& row = rows[seg->row];
    std::uint32_t anchor = seg->anchor;
    const std::uint32_t next = (anchor + 1) % static_cast<std::uint32_t>(row.points.size());
    if (!seg->spur && distance(u.cl, row.points[next].cl) < distance(u.cl, row.points[anchor].cl)) anchor = next;
    const RowPoint& from = row.points[anchor];
    const double gap = distance(from.contact, u.contact) / u.interval_mm;
    if (gap > kSpurAim * limit) {
      const double t = 1 - kSpurAim * limit / gap;
      u = RowPoint{from.cl + (u.cl - from.cl) * t, from.contact + (u.contact - from.contact) * t,
                   std::min(from.interval_mm, u.interval_mm), u.vertex};
      redrop(u, probe);
    }
    row.spurs[anchor].push_back(u);
    bins.add({from, u, seg->row, anchor, true});
    ++spurs;
  }
  return spurs;
}

// STEP 4: the tool's walk.
constexpr double kOverrunIntervals = 4;  // the longest re-cut along a row to reach the next one

std::size_t nearest_point(const Row& row, const Vec3& from) {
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
  ContourWriter(const PathSettings& settings, const TipProbe& probe, ContourToolPath& out)
      : writer_(settings), probe_(probe), out_(out) {}

  void walk(const Row& row, std::size_t start) {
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
  /// Where `next` is entered: its point nearest the tool when one feed step away; else the tool first goes on
  /// along the row just cut (cutting it again) for at most kOverrunIntervals until such a point comes in reach.
  std::size_t entry_into(const Row& next) {
    std::size_t s = nearest_point(next, at_.cl);
    if (!last_row_ || within_step(at_, next.points[s])) return s;
    const std::size_t n = last_row_->points.size();
    double run = 0;
    RowPoint from = at_;
    for (std::size_t k = 1; k < n && run <= kOverrunIntervals * at_.interval_mm; ++k) {
      const RowPoint& q = last_row_->points[(last_index_ + k) % n];
      run += distance(from.cl, q.cl);
      from = q;
      const std::size_t t = nearest_point(next, q.cl);
      if (!within_step(q, next.points[t])) continue;
      for (std::size_t j = 1; j <= k; ++j) feed(last_row_->points[(last_index_ + j) % n], false);
      return t;
    }
    return s;
  }
  bool started() const { return writer_.started(); }
  const RowPoint& at() const { return at_; }
  ToolPath finish() {
    ToolPath path = writer_.finish();
    out_.stats = writer_.stats();
    return path;
  }

 private:
  void enter(const RowPoint& p) {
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
  void visit_spurs(const Row& row, std::size_t i) {
    for (const RowPoint& target : row.spurs[i]) {
      const RowPoint home = row.points[i];
      // Split so that no step exceeds 0.9 of the smaller interval.
      const double len = std::max(step_over_interval(home, target), step_cl_over_interval(home, target));
      const int parts = std::max(1, static_cast<int>(std::ceil(len / 0.9)));
      for (int k = 1; k <= parts; ++k) feed(blend(home, target, static_cast<double>(k) / parts), false);
      for (int k = parts - 1; k >= 0; --k) feed(blend(home, target, static_cast<double>(k) / parts), false);
      ++out_.spurs;
    }
  }
  RowPoint blend(const RowPoint& a, const RowPoint& b, double t) const {
    if (t <= 0) return a;
    if (t >= 1) return b;
    RowPoint p{a.cl + (b.cl - a.cl) * t, a.contact + (b.contact - a.contact) * t,
               std::min(a.interval_mm, b.interval_mm), t < 0.5 ? a.vertex : b.vertex};
    redrop(p, probe_);
    return p;
  }
  static bool within_step(const RowPoint& a, const RowPoint& b) {
    return step_over_interval(a, b) <= 1 && step_cl_over_interval(a, b) <= 1;
  }
  static double step_over_interval(const RowPoint& a, const RowPoint& b) {
    return distance(a.contact, b.contact) / std::min(a.interval_mm, b.interval_mm);
  }
  static double step_cl_over_interval(const RowPoint& a, const RowPoint& b) {
    return distance(a.cl, b.cl) / std::min(a.interval_mm, b.interval_mm);
  }
  void feed(const RowPoint& p, bool row_start) {
    out_.max_step_over_interval = std::max(out_.max_step_over_interval, step_over_interval(at_, p));
    writer_.feed_to_cl(p.cl, p.vertex, row_start);
    at_ = p;
    ++out_.cl_points;
  }
  PathWriter writer_;
  const TipProbe& probe_;
  ContourToolPath& out_;
  RowPoint at_;
  const Row* last_row_ = nullptr;
  std::size_t last_index_ = 0;
};

// Rows in cutting order: the lowest level first; of the rows one feed step away the lowest level, else the
// nearest row of the lowest level left.
void walk_rows(const std::vector<Row>& rows, ContourWriter& w) {
  std::vector<char> done(rows.size(), 0);
  for (std::size_t left = rows.size(); left > 0; --left) {
    std::size_t pick = rows.size(), pick_start = 0;
    if (w.started()) {
      double best = std::numeric_limits<double>::infinity();
      std::uint32_t best_level = std::numeric_limits<std::uint32_t>::max();
      for (std::size_t r = 0; r < rows.size(); ++r) {
        if (done[r]) continue;
        const std::size_t s = nearest_point(rows[r], w.at().cl);
        const RowPoint& p = rows[r].points[s];
        const double d = std::max(distance(p.cl, w.at().cl), distance(p.contact, w.at().contact)) /
                         std::min(p.interval_mm, w.at().interval_mm);
        if (d <= 1 && (rows[r].level < best_level || (rows[r].level == best_level && d < best)))
          best = d, best_level = rows[r].level, pick = r, pick_start = s;
      }
    }
    if (pick == rows.size()) {
      std::uint32_t low = std::numeric_limits<std::uint32_t>::max();
      for (std::size_t r = 0; r < rows.size(); ++r)
        if (!done[r]) low = std::min(low, rows[r].level);
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t r = 0; r < rows.size(); ++r) {
        if (done[r] || rows[r].level != low) continue;
        const std::size_t s = w.started() ? nearest_point(rows[r], w.at().cl) : 0;
        const double d = w.started() ? distance(rows[r].points[s].cl, w.at().cl) : static_cast<double>(r);
        if (d < best) best = d, pick = r, pick_start = s;
      }
    }
    done[pick] = 1;
    if (w.started()) pick_start = w.entry_into(rows[pick]);
    w.walk(rows[pick], pick_start);
  }
}

}  // namespace

ContourToolPath plan_contour(const RefinedOffset& refined, const TipProbe& probe, const ContourOptions& options,
                             const PathSettings& settings) {
  if (!(options.level_spacing > 0 && options.level_spacing <= 1))
    throw common::InputError(fmt::format("contour level spacing {:g}: must lie in (0, 1] intervals",
                                         options.level_spacing));
  if (!(options.coverage_ratio > 0 && options.coverage_ratio <= 1))
    throw common::InputError(fmt::format("contour coverage ratio {:g}: must lie in (0, 1]", options.coverage_ratio));
  // Coverage is judged by contact distance, which stops measuring the scallop where the contact jumps: a
  // hollow narrower than the ball, or edges the refinement left whole for that reason.
  if (refined.stats.concave_flags > 0 || refined.stats.contact_jump_edges > 0)
    throw common::InputError(fmt::format(
        "--strategy contour: the ball cannot follow the surface ({} design vertices in a hollow narrower than the "
        "ball, {} edges where its contact jumps), so its coverage test does not hold there: use --strategy spiral",
        refined.stats.concave_flags, refined.stats.contact_jump_edges));
  ContourToolPath out;
  double max_interval = 0;
  for (const OffsetVertexData& d : refined.vertex_data) max_interval = std::max(max_interval, d.interval_mm);
  std::vector<Row> rows = level_rows(refined, options.level_spacing, probe, max_interval, settings.threads, &out.areas);
  for (const Row& r : rows) out.levels = std::max<std::size_t>(out.levels, r.level + 1);
  const double limit = options.coverage_ratio * 0.5;
  SegmentBins bins = row_step_bins(rows, max_interval);
  const auto open = uncovered_points(refined, bins, limit, settings.threads);
  add_coverage_spurs(rows, bins, open, limit, probe);
  ContourWriter writer(settings, probe, out);
  walk_rows(rows, writer);
  out.path = writer.finish();
  return out;
}

}  // namespace engine
