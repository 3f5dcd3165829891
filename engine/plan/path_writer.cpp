#include "engine/plan/path_writer.h"

#include <chrono>

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "common/error.h"
#include "engine/plan/guard_feed_moves.h"

namespace engine {
namespace {

std::string mm(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

}  // namespace

PathWriter::PathWriter(const PathSettings& settings) : settings_(settings) {
  if (settings_.exact && settings_.probe == nullptr)
    throw common::InputError("exact mode needs the design surface's drop-cutter (no probe given)");
  if (!(settings_.feed_mm_per_min > 0) || !(settings_.plunge_feed_mm_per_min > 0))
    throw common::InputError("feed and plunge feed must be > 0 mm/min");
  if (!(settings_.radius_mm > 0)) throw common::InputError("--radius must be > 0 mm");
  if (const auto approach_z = settings_.approach_z_mm()) {
    if (!std::isfinite(*settings_.stock_top_z_mm)) throw common::InputError("the stock top must be a number");
    if (!(settings_.approach_clearance_mm > 0))
      throw common::InputError("approach_clearance_mm must be > 0 mm (the profile's [job] table)");
    if (!(*approach_z < settings_.safe_z_mm))
      throw common::InputError("--stock: the approach height Z " + mm(*approach_z) + " (stock top " +
                               mm(*settings_.stock_top_z_mm) + " + clearance " + mm(settings_.approach_clearance_mm) +
                               ") is not below --safe-z " + mm(settings_.safe_z_mm));
  }
}

Vec3 PathWriter::tip_of(const Vec3& cl_mm, TipSource source) {
  Vec3 tip{cl_mm.x, cl_mm.y, cl_mm.z - settings_.radius_mm};
  if (settings_.exact && source == TipSource::to_drop) {
    if (const auto z = settings_.probe->tip_z_above_mm(tip.x, tip.y, tip.z)) {
      if (*z - tip.z > settings_.gouge.tolerance_mm) ++stats_.lifted_points;
      tip.z = *z;
    }
  }
  if (tip.z >= settings_.safe_z_mm)
    throw common::InputError("--safe-z " + mm(settings_.safe_z_mm) + " mm is not above the part: a tool position at (" +
                             mm(tip.x) + ", " + mm(tip.y) + ") has its tip at Z " + mm(tip.z));
  return tip;
}

void PathWriter::push(Move m, bool resume_here) {
  // Feed time since the last mark, this move included: a mark goes on the first vertex reached after the
  // interval, so no stretch between marks is longer than the interval plus one step.
  const double seconds = m.kind == MoveKind::Feed ? distance(at_tip_, m.end_tip_mm) / m.feed_mm_per_min * 60.0 : 0.0;
  if (m.kind == MoveKind::Feed && m.cl_index >= 0 && feed_s_since_resume_ + seconds > settings_.resume_interval_s)
    resume_here = true;
  if (resume_here) {
    m.resume_point = true;
    feed_s_since_resume_ = 0;
  }
  feed_s_since_resume_ += seconds;
  at_tip_ = m.end_tip_mm;
  path_.move(m);
}

void PathWriter::check_rapid(const Vec3& from, const Vec3& to, const std::string& blame) const {
  if (!settings_.probe) return;
  GougeGuardOptions check = settings_.gouge;
  check.max_sample_spacing_mm = std::max(0.05, settings_.radius_mm / 4);
  if (segment_dips_below(*settings_.probe, from, to, check, 0))
    throw common::InputError(blame + ": the rapid from (" + mm(from.x) + ", " + mm(from.y) + ", " + mm(from.z) +
                             ") to (" + mm(to.x) + ", " + mm(to.y) + ", " + mm(to.z) + ") would pass through the part");
}

void PathWriter::rapid_at_safe_height_to(const Vec3& tip) {
  const Vec3 to{tip.x, tip.y, settings_.safe_z_mm};
  check_rapid(at_tip_, to, "--safe-z " + mm(settings_.safe_z_mm) + " mm is too low");
  push(rapid_to(to), true);  // a job re-entered here starts at the safe height above the next row
}

// From the safe height above `tip`: G0 to the approach height when the stock top is known, G1 the rest.
void PathWriter::descend_to(const Vec3& tip, std::int64_t cl_index) {
  const auto approach_z = settings_.approach_z_mm();
  if (approach_z && *approach_z > tip.z) {
    const Vec3 above{tip.x, tip.y, *approach_z};
    check_rapid(at_tip_, above, "--stock: the approach height Z " + mm(*approach_z) + " is inside the part");
    push(rapid_to(above), false);
  }
  Move down = feed_to(tip, settings_.plunge_feed_mm_per_min);
  down.cl_index = cl_index;
  push(down, false);
}

void PathWriter::enter_from_safe_height(const Vec3& cl_mm, std::int64_t cl_index) {
  const Vec3 tip = tip_of(cl_mm);
  if (!started_) {
    path_.begin({tip.x, tip.y, settings_.safe_z_mm});
    at_tip_ = {tip.x, tip.y, settings_.safe_z_mm};
    started_ = true;
    push(rapid_to(at_tip_), true);
  } else {
    if (at_tip_.z < settings_.safe_z_mm) {
      push(rapid_to({at_tip_.x, at_tip_.y, settings_.safe_z_mm}), false);
      ++stats_.retracts;
    }
    rapid_at_safe_height_to(tip);
  }
  descend_to(tip, cl_index);
}

void PathWriter::retract_and_reenter(const Vec3& cl_mm, std::int64_t cl_index) {
  enter_from_safe_height(cl_mm, cl_index);
}

void PathWriter::feed_to_cl(const Vec3& cl_mm, std::int64_t cl_index, bool row_start, TipSource source) {
  const Vec3 tip = tip_of(cl_mm, source);
  Move m = feed_to(tip, settings_.feed_mm_per_min);
  m.cl_index = cl_index;
  push(m, row_start);
}

void PathWriter::link_over_surface(const std::vector<Vec3>& link_cl_mm, const std::vector<std::int64_t>& indices) {
  for (std::size_t k = 0; k < link_cl_mm.size(); ++k) {
    const Vec3 from = at_tip_;
    feed_to_cl(link_cl_mm[k], indices[k], k + 1 == link_cl_mm.size());
    stats_.surface_link_mm += distance(from, at_tip_);
  }
  ++stats_.surface_links;
}

double PathWriter::link_length_limit_mm(const Vec3& cl_mm) const {
  if (!started_) return 0;
  // The CL point's own tip height: the probe's lift (tip_of) is a few um at most and would count twice.
  const double tip_z_mm = cl_mm.z - settings_.radius_mm;
  const double plunge_from_z = settings_.approach_z_mm().value_or(settings_.safe_z_mm);
  const double plunge_mm = std::max(0.0, plunge_from_z - tip_z_mm);
  const double link_max_mm = settings_.link_max_mm.value_or(kDefaultLinkMaxRadii * settings_.radius_mm);
  return std::min(link_max_mm, plunge_mm * settings_.feed_mm_per_min / settings_.plunge_feed_mm_per_min);
}

ToolPath PathWriter::finish() {
  if (started_ && at_tip_.z < settings_.safe_z_mm) push(rapid_to({at_tip_.x, at_tip_.y, settings_.safe_z_mm}), false);
  if (settings_.exact) {
    const auto start = std::chrono::steady_clock::now();
    const GuardedMovesStats guarded = guard_feed_moves(path_, *settings_.probe, settings_.gouge);
    spdlog::debug("gouge guard: {} moves, {} points inserted, {:.3f} s", path_.moves().size(), guarded.inserted_points,
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    stats_.inserted_points = guarded.inserted_points;
    stats_.max_gouge_found_mm = guarded.max_gouge_found_mm;
  }
  return std::move(path_);
}

}  // namespace engine
