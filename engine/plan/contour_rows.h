#pragma once
// The contour strategy's shared pieces (contour_planner.h): the points and rows it cuts, the re-drop onto the
// design, and the cut steps binned in XY for its distance questions. Internal to engine/plan.
#include <algorithm>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <utility>
#include <vector>

#include "engine/core/vec3.h"
#include "engine/core/tri_mesh.h"
#include "engine/offset/refine_offset.h"
#include "engine/plan/tip_probe.h"

namespace engine {

/// A point the tool passes: a row point or a spur's end, with its contact and required interval.
struct ContourPoint {
  Vec3 cl;
  Vec3 contact;
  double interval_mm = 0;
  std::int64_t vertex = -1;  // offset vertex it lies at or nearest to (resume bookkeeping)
  bool dropped = false;      // cl is the drop-cutter's own (redrop hit it): the writer does not drop it again
};

/// A coverage spur: the points from its row point (excluded) out to its tip, cut out and back.
using SpurPath = std::vector<ContourPoint>;

/// One closed loop of a level (or, with closed false, an open path through its points, as a spiral is cut),
/// and the coverage spurs visited out and back after each of its points.
struct ContourRow {
  std::uint32_t level = 0;
  std::vector<ContourPoint> points;
  std::vector<std::vector<SpurPath>> spurs;  // parallel to points
  bool closed = true;                        // the last point joins the first by a cut step
};

/// The middle of the step a-b: CL point and contact halfway (on the chords, not dropped), the smaller
/// interval, a's vertex.
inline ContourPoint step_middle(const ContourPoint& a, const ContourPoint& b) {
  return ContourPoint{(a.cl + b.cl) * 0.5, (a.contact + b.contact) * 0.5, std::min(a.interval_mm, b.interval_mm),
                      a.vertex};
}

/// Moves `p` onto the exact CL surface at its (x, y), with its exact contact where the probe knows it.
void redrop(ContourPoint& p, const TipProbe& probe);
/// The same for a point interpolated between exact ones (a level's crossing of an offset edge, the morph of
/// two rings): its height is then a guess good to about the chord's sag, which the shortfall of its
/// interpolated normal tells, so the drop first searches only just below it (faster; exact either way).
void redrop_interpolated(ContourPoint& p, const TipProbe& probe);

/// How far the straight step a-b may run below the CL surface between them: an arc turning the angle between
/// the surface normals at its ends (exact: (CL - contact) / r) over the step's length sags length x angle / 8.
/// The gouge guard lifts a convex chord that far onto the surface, so coverage judged on the chord would be
/// short by it where the surface bends tightly (the ball rolling over a crease: radius r).
double chord_sag_mm(const ContourPoint& a, const ContourPoint& b, double radius_mm);

/// Appends to `out` the points between `from` and `to` (neither included) that halve the step, re-dropped,
/// until no piece is longer than `max_step_intervals` (contact and CL distance, of the smaller interval) or
/// sags more than `sag_mm` (at most 6 halvings).
void append_split(std::vector<ContourPoint>& out, const ContourPoint& from, const ContourPoint& to, double radius_mm,
                  double sag_mm, double max_step_intervals, const TipProbe& probe);

/// Splits the steps of `row` (a loop's closing step too) at re-dropped midpoints until no chord sags more
/// than `sag_mm` (at most 6 halvings a step); spurs are cleared (rows are split before any is added).
void split_bent_steps(ContourRow& row, double radius_mm, double sag_mm, const TipProbe& probe);

/// How far a thinned path may stand off the points it drops (thin_path).
struct PathThinning {
  double rise_mm = 0;             // vertically: a chord between exact CL points dips below the surface
  double side_mm = 0;             // sideways
  double max_step_intervals = 0;  // no step longer than this many of the smaller interval of its ends
};

/// Drops the points of `row` (open or closed; a closed row keeps its first point) that the chord between
/// their kept neighbours passes within the thinning's tolerances of, keeping every step within its length. A
/// level's points lie at every crossing of an offset edge, half an edge apart; thinned, the morph, coverage,
/// the gouge guard and the post handle a third as many. Spurs must not be added yet.
void thin_path(ContourRow& row, const PathThinning& thinning);
/// The indices of the points thin_path keeps, in order.
std::vector<std::size_t> thinned_indices(const std::vector<ContourPoint>& points, bool closed,
                                         const PathThinning& thinning);

/// The offset vertex `v` as a point (its CL point, contact and interval).
ContourPoint vertex_point(const RefinedOffset& refined, TriMesh::VertexHandle v);

/// The point of segment a-b nearest `p`.
Vec3 closest_on_segment(const Vec3& p, const Vec3& a, const Vec3& b);

/// Contact distance of `s` from the step a-b, in s's intervals, at most kContactJumpRatio x its CL distance:
/// where the contact jumps (the ball wedged in a hollow narrower than itself, or at the foot of a wall) the
/// contacts lie far apart while the ball hardly moves, and the material there is the hollow's, which no
/// spacing of the rows changes. A smooth concave surface of radius R spreads the contacts R / (R - r) times
/// the CL distance, so the cap reaches only hollows tighter than 1.5 r.
double reach(const ContourPoint& s, const ContourPoint& a, const ContourPoint& b);

/// The cap of reach(): contact distance / CL distance beyond which the contact is taken to jump.
inline constexpr double kContactJumpRatio = 3;

/// Material a ball of `radius_mm` whose centre runs from a to b leaves at the surface point `on_design`: its
/// distance from the segment less the radius (the swept ball is a capsule; < 0 inside it).
double residue_mm(const Vec3& on_design, const ContourPoint& a, const ContourPoint& b, double radius_mm);

/// Indices binned by XY cells of `cell_mm`; an entry spans the cells of its box. A query `rings` cells around
/// a point sees every entry within rings x cell_mm of it in XY.
class XyCellIndex {
 public:
  explicit XyCellIndex(double cell_mm) : cell_(cell_mm) {}
  void add(std::uint32_t id, double x0_mm, double x1_mm, double y0_mm, double y1_mm);
  /// Calls visit(id) for the entries within `rings` cells of (x, y) until it returns false (an entry spanning
  /// several cells may come more than once).
  template <class Visit>
  void for_each_near(double x_mm, double y_mm, long rings, Visit&& visit) const {
    const long cx = key(x_mm), cy = key(y_mm);
    for (long x = cx - rings; x <= cx + rings; ++x)
      for (long y = cy - rings; y <= cy + rings; ++y) {
        const auto it = bins_.find(pack(x, y));
        if (it == bins_.end()) continue;
        for (const std::uint32_t id : it->second)
          if (!visit(id)) return;
      }
  }
  double cell_mm() const { return cell_; }

 private:
  static std::uint64_t pack(long x, long y) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(x)) << 32) | static_cast<std::uint32_t>(y);
  }
  long key(double v) const;
  double cell_;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> bins_;
};

class CutStepBins;

/// Adds the steps of rows[first, end) (a loop's closing step too) to `bins`.
void add_loop_steps(CutStepBins& bins, const std::vector<ContourRow>& rows, std::size_t first = 0);

/// Cut steps (row steps and spurs) binned by the XY of their CL points (XyCellIndex).
class CutStepBins {
 public:
  struct Step {
    ContourPoint a, b;
    std::uint32_t row;
    std::uint32_t anchor;  // row step: its first point; spur: the row point it starts at
    bool spur = false;
  };
  explicit CutStepBins(double cell_mm) : index_(cell_mm) {}
  void add(const Step& s);
  /// True when a step within `rings` cells of `p` has a reach up to `limit` (stops at the first).
  bool any_within(const ContourPoint& p, double limit, long rings) const;
  /// The nearest step within `rings` cells of `p` and its reach; {inf, nullptr} when none.
  std::pair<double, const Step*> nearest(const ContourPoint& p, long rings) const;
  /// True when a step within `rings` cells of `p` leaves at most `allowed_mm` at p.contact (a point on the
  /// design, residue_mm) for a ball of `radius_mm` (stops at the first).
  bool any_leaving_at_most(const ContourPoint& p, double radius_mm, double allowed_mm, long rings) const {
    return first_leaving_at_most(p, radius_mm, allowed_mm, rings) != nullptr;
  }
  /// The first such step found; nullptr when none.
  const Step* first_leaving_at_most(const ContourPoint& p, double radius_mm, double allowed_mm, long rings) const;
  /// The least residue_mm at p.contact over the steps within `rings` cells of `p`; inf when none.
  double least_residue_mm(const ContourPoint& p, double radius_mm, long rings) const;
  /// Calls visit(step) for the steps binned within `rings` cells of `p` until it returns false.
  template <class Visit>
  void for_each_near(const ContourPoint& p, long rings, Visit&& visit) const {
    index_.for_each_near(p.cl.x, p.cl.y, rings, [&](std::uint32_t id) { return visit(steps_[id]); });
  }
  double cell_mm() const { return index_.cell_mm(); }

 private:
  XyCellIndex index_;
  std::vector<Step> steps_;
};

}  // namespace engine
