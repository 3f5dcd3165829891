// `spiraldnc bench post`: the post-processor on a dense spiral (a dome finished with a ball, sampled every
// 0.1 mm, the planner's kind of path): blocks and bytes before and after merging at the chord tolerance, with
// the gouge re-check of every merged segment against the exact dome. One JSON line on stdout.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "app/commands/bench/bench_report.h"
#include "app/commands/bench/bench_table.h"
#include "common/error.h"
#include "engine/gcode/post_program.h"

namespace app {
namespace {

struct PostBenchOptions {
  double dome_radius_mm = 50;
  double ball_radius_mm = 4;
  double max_radius_mm = 30;
  double step_over_mm = 0.3;
  double step_mm = 0.1;
  double tolerance_mm = 0.002;
  double feed_mm_per_min = 2000;
  bool arcs = false;
};

// The dome z = sqrt(R^2 - x^2 - y^2) - R; the ball centre rides on the sphere of radius R + r about (0,0,-R).
class DomeGuard : public engine::SegmentGuard {
 public:
  DomeGuard(double dome_radius_mm, double ball_radius_mm, double tolerance_mm)
      : r_dome_(dome_radius_mm), r_ball_(ball_radius_mm), tolerance_mm_(tolerance_mm) {}
  double tip_z(double x, double y) const {
    const double rr = r_dome_ + r_ball_;
    return -r_dome_ + std::sqrt(rr * rr - x * x - y * y) - r_ball_;
  }
  // Depth of the ball below the dome along the straight tip move a->b (closest approach of the centre).
  double gouge_mm(const engine::Vec3& a, const engine::Vec3& b) const {
    const engine::Vec3 lift{0, 0, r_ball_}, c{0, 0, -r_dome_};
    const engine::Vec3 p = a + lift, d = b - a;
    const double len2 = d.dot(d);
    const double t = len2 > 0 ? std::clamp((c - p).dot(d) / len2, 0.0, 1.0) : 0.0;
    return std::max(0.0, r_dome_ + r_ball_ - engine::distance(c, p + d * t));
  }
  bool segment_clear(const engine::Vec3& from_tip, const engine::Vec3& to_tip) const override {
    return gouge_mm(from_tip, to_tip) <= tolerance_mm_;
  }

 private:
  double r_dome_, r_ball_, tolerance_mm_;
};

engine::ToolPath dense_spiral(const PostBenchOptions& o, const DomeGuard& dome) {
  engine::ToolPath path(engine::Vec3{0, 0, 10});
  engine::Move first = engine::feed_to({0, 0, dome.tip_z(0, 0)}, o.feed_mm_per_min / 4);
  first.resume_point = true;
  path.move(first);
  const double a = o.step_over_mm / (2 * std::numbers::pi);
  for (double theta = 0; a * theta < o.max_radius_mm;) {
    theta += o.step_mm / std::hypot(std::max(a * theta, 1e-9), a);
    const double x = a * theta * std::cos(theta), y = a * theta * std::sin(theta);
    path.move(engine::feed_to({x, y, dome.tip_z(x, y)}, o.feed_mm_per_min));
  }
  const engine::Vec3 last = path.moves().back().end_tip_mm;
  path.move(engine::rapid_to({last.x, last.y, 10}));
  return path;
}

int run_post_bench(const PostBenchOptions& o) {
  if (!(o.step_mm > 0 && o.step_over_mm > 0 && o.max_radius_mm > 0 && o.max_radius_mm < o.dome_radius_mm)) {
    throw common::InputError("bench post: step, step-over and radius must be above 0 and the radius below the dome's");
  }
  const DomeGuard dome(o.dome_radius_mm, o.ball_radius_mm, o.tolerance_mm);
  const engine::ToolPath path = dense_spiral(o, dome);
  engine::PostSettings settings;
  settings.program_name = "BENCH_SPIRAL";
  engine::PostResult before, after;
  const std::string plain =
      engine::post_to_string(path, settings, engine::MergeOptions{.chord_tolerance_mm = 0}, &before);
  engine::MergeOptions merge;
  merge.chord_tolerance_mm = o.tolerance_mm;
  merge.fit_arcs = o.arcs;
  merge.guard = &dome;
  const BenchClock timer;
  engine::ToolPath merged;
  engine::MergeStats stats;
  {
    engine::PathMerger merger(merged, merge);
    path.replay(merger);
    stats = merger.stats();
  }
  const std::string compact =
      engine::post_to_string(merged, settings, engine::MergeOptions{.chord_tolerance_mm = 0}, &after);
  const double seconds = timer.wall_s();
  // Independent check of the result: the deepest cut of any written move (arcs: 256 sub-chords each).
  double max_gouge_mm = 0;
  engine::Vec3 from = merged.start_tip_mm();
  for (const engine::Move& m : merged.moves()) {
    if (m.kind == engine::MoveKind::ArcCw || m.kind == engine::MoveKind::ArcCcw) {
      const engine::Vec3 c = m.arc_centre_mm;
      const double r = std::hypot(from.x - c.x, from.y - c.y);
      const double a0 = std::atan2(from.y - c.y, from.x - c.x);
      double sweep = std::atan2(m.end_tip_mm.y - c.y, m.end_tip_mm.x - c.x) - a0;
      if (m.kind == engine::MoveKind::ArcCw && sweep > 0) sweep -= 2 * std::numbers::pi;
      if (m.kind == engine::MoveKind::ArcCcw && sweep < 0) sweep += 2 * std::numbers::pi;
      engine::Vec3 prev = from;
      for (int i = 1; i <= 256; ++i) {
        const double t = i / 256.0, a = a0 + sweep * t;
        const engine::Vec3 p{c.x + r * std::cos(a), c.y + r * std::sin(a), from.z + (m.end_tip_mm.z - from.z) * t};
        max_gouge_mm = std::max(max_gouge_mm, dome.gouge_mm(prev, p));
        prev = p;
      }
    } else {
      max_gouge_mm = std::max(max_gouge_mm, dome.gouge_mm(from, m.end_tip_mm));
    }
    from = m.end_tip_mm;
  }
  const nlohmann::json j{
      {"bench", "post"},
      {"path", "spiral on a dome R50, ball R4, 0.1 mm samples"},
      {"moves_in", path.moves().size()},
      {"tolerance_mm", o.tolerance_mm},
      {"arcs", o.arcs},
      {"blocks_before", before.report.blocks},
      {"blocks_after", after.report.blocks},
      {"motion_blocks_before", before.report.motion_blocks},
      {"motion_blocks_after", after.report.motion_blocks},
      {"merge_factor", static_cast<double>(before.report.motion_blocks) / after.report.motion_blocks},
      {"bytes_before", plain.size()},
      {"bytes_after", compact.size()},
      {"arcs_out", stats.arcs_out},
      {"guard_checks", stats.guard_checks},
      {"guard_refusals", stats.guard_refusals},
      {"max_gouge_mm", max_gouge_mm},
      {"gouge_free", max_gouge_mm <= o.tolerance_mm + 1e-12},
      {"feed_mm_per_min", o.feed_mm_per_min},
      {"machining_time_s", after.report.machining_time_s},
      {"mean_bytes_per_s_before", before.report.mean_bytes_per_s},
      {"mean_bytes_per_s_after", after.report.mean_bytes_per_s},
      {"peak_bytes_per_s_before", before.report.peak_bytes_per_s},
      {"peak_bytes_per_s_after", after.report.peak_bytes_per_s},
      {"merge_and_write_s", seconds}};
  print_bench_line(j);
  return max_gouge_mm <= o.tolerance_mm + 1e-12 ? common::kExitOk : common::kExitRuntime;
}

}  // namespace

void add_post_bench(CLI::App& bench, CommandTable& table) {
  register_bench<PostBenchOptions>(
      bench, table, "post", "Post-process a dense path: blocks, bytes and merge factor",
      [](CLI::App& c, PostBenchOptions& o) {
        c.add_option("--radius", o.max_radius_mm, "Outer radius of the spiral, mm")->capture_default_str();
        c.add_option("--step-over", o.step_over_mm, "Distance between turns, mm")->capture_default_str();
        c.add_option("--step", o.step_mm, "Sampling step along the path, mm")->capture_default_str();
        c.add_option("--tolerance", o.tolerance_mm, "Chord and gouge tolerance, mm")->capture_default_str();
        c.add_option("--feed", o.feed_mm_per_min, "Programmed feed, mm/min")->capture_default_str();
        c.add_flag("--arcs", o.arcs, "Fit G2/G3 arcs too");
      },
      run_post_bench);
}

}  // namespace app
