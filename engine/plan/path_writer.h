#pragma once
// PathWriter: turns cutter locations into tool-tip moves for both planners, so the rules live in one place:
//   - tip = CL - r z (ball end), moves in program order into an engine::ToolPath;
//   - entering from the safe height: G0 above the point, G1 down at the plunge feed;
//   - retract / re-entry (the paper's two extra CL positions): G0 up to the safe height above the last point,
//     G0 across above the new start (checked against the part), G1 down at the plunge feed;
//   - with a known stock top, every entry rapids down to the approach height (stock top + approach clearance,
//     SINUMERIK's reference plane + safety distance) and plunges only from there: uncut stock may stand
//     anywhere up to its top, so without it the plunge starts at the safe height;
//   - exact mode: every CL tip below the probe is lifted onto it, and when the path is finished every feed
//     segment passes the gouge guard (drop points inserted, guard_feed_moves.h, in parallel);
//   - surface links (spiral, optional): a corner escape fed along cut CL points at the cutting feed, its end
//     (the new row start) a resume point;
//   - resume marks at every row start and after at most `resume_interval_s` of machining.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/plan/gouge_guard.h"
#include "engine/plan/tip_probe.h"
#include "engine/toolpath/tool_path.h"

namespace engine {

/// A surface link's default longest length, in ball radii (two tool diameters).
inline constexpr double kDefaultLinkMaxRadii = 4;

struct PathSettings {
  double radius_mm = 4;
  double safe_z_mm = 10;  // tip height of retracts and of the rapids between rows
  double feed_mm_per_min = 1500;
  double plunge_feed_mm_per_min = 300;
  std::optional<double> stock_top_z_mm;  // tip Z of the stock's top (at or above the part); unset: unknown
  double approach_clearance_mm = 1;      // entries rapid down to stock top + this, then plunge
  double resume_interval_s = 5;          // at most this much feed time between resume marks
  bool exact = true;                     // gouge guard on feed moves (needs `probe`)
  GougeGuardOptions gouge;
  const TipProbe* probe = nullptr;    // exact mode; also checks the rapids at the safe height when given
  bool surface_links = false;         // spiral: corner escapes feed over the cut surface where a short chain
                                      // of cut vertices reaches the new row (surface_link.h), else retract
  std::optional<double> link_max_mm;  // longest such link (CL length); none: kDefaultLinkMaxRadii x radius_mm.
                                      // Also no longer than the feed covers while the plunge it saves would
                                      // take (link_length_limit_mm)

  /// Sets the stock top `stock_mm` above the part's highest point `part_top_z_mm` (verify's --stock convention)
  /// and the clearance entries keep above it.
  void set_stock(double part_top_z_mm, double stock_mm, double clearance_mm) {
    stock_top_z_mm = part_top_z_mm + stock_mm;
    approach_clearance_mm = clearance_mm;
  }

  /// The tip Z entries rapid down to before they plunge: stock top + clearance; none while the stock is unknown.
  std::optional<double> approach_z_mm() const {
    return stock_top_z_mm ? std::optional<double>(*stock_top_z_mm + approach_clearance_mm) : std::nullopt;
  }
};

struct PathStats {
  std::size_t retracts = 0;         // climbs to the safe height inside the job (not the final one)
  std::size_t surface_links = 0;    // corner escapes joined over the cut surface instead (no retract)
  double surface_link_mm = 0;       // their feed length
  std::size_t inserted_points = 0;  // exact mode: drop points added inside segments
  std::size_t lifted_points = 0;    // exact mode: CL tips raised onto the probe by more than the tolerance
  double max_gouge_found_mm = 0;    // deepest chord dip past half the tolerance, before refinement
};

/// Where a CL point handed to the writer comes from: a drop-cutter result (its tip is exact as it is) or
/// anything else (a mesh vertex, an interpolation: dropped again in exact mode).
enum class TipSource { to_drop, dropped };

class PathWriter {
 public:
  /// Throws InputError when exact mode has no probe, the settings are not positive, or the approach height
  /// (stock top + clearance) is not below the safe height.
  explicit PathWriter(const PathSettings& settings);

  /// A new row start reached from the safe height (first point of the job or of a new area / pass).
  void enter_from_safe_height(const Vec3& cl_mm, std::int64_t cl_index);
  /// Retract above the current point, rapid above `cl_mm`, re-enter (counts one retract).
  void retract_and_reenter(const Vec3& cl_mm, std::int64_t cl_index);
  /// One cutting step to `cl_mm`; `row_start` marks a resume point. In exact mode the tip is dropped onto the
  /// design (lifted where it would gouge) unless `source` says the drop-cutter already put `cl_mm` there.
  void feed_to_cl(const Vec3& cl_mm, std::int64_t cl_index, bool row_start, TipSource source = TipSource::to_drop);
  /// Feeds along `link_cl_mm` (CL points of cut vertices, `indices` parallel; the last is the new row's start,
  /// marked for resume) instead of a retract: counts one surface link.
  void link_over_surface(const std::vector<Vec3>& link_cl_mm, const std::vector<std::int64_t>& indices);
  /// The longest surface link worth taking to the row start `cl_mm` from the current point: settings'
  /// link_max_mm, and no longer than the feed covers in the time the plunge to it takes (0 before the start).
  double link_length_limit_mm(const Vec3& cl_mm) const;
  /// Final retract to the safe height; returns the finished path.
  ToolPath finish();

  const PathStats& stats() const { return stats_; }
  bool started() const { return started_; }

 private:
  Vec3 tip_of(const Vec3& cl_mm, TipSource source = TipSource::to_drop);
  void push(Move m, bool resume_here);
  void rapid_at_safe_height_to(const Vec3& tip);
  void check_rapid(const Vec3& from, const Vec3& to, const std::string& blame) const;
  void descend_to(const Vec3& tip, std::int64_t cl_index);
  PathSettings settings_;
  PathStats stats_;
  ToolPath path_;
  Vec3 at_tip_;
  bool started_ = false;
  double feed_s_since_resume_ = 0;
};

}  // namespace engine
