#include "engine/plan/path_writer.h"

#include <algorithm>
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
}

Vec3 PathWriter::tip_of(const Vec3& cl_mm) {
  Vec3 tip{cl_mm.x, cl_mm.y, cl_mm.z - settings_.radius_mm};
  if (settings_.exact) {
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
  const double seconds =
      m.kind == MoveKind::Feed ? distance(at_tip_, m.end_tip_mm) / m.feed_mm_per_min * 60.0 : 0.0;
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

void PathWriter::rapid_at_safe_height_to(const Vec3& tip) {
  const Vec3 to{tip.x, tip.y, settings_.safe_z_mm};
  if (settings_.probe) {
    GougeGuardOptions check = settings_.gouge;
    check.max_sample_spacing_mm = std::max(0.05, settings_.radius_mm / 4);
    if (segment_dips_below(*settings_.probe, at_tip_, to, check, 0))
      throw common::InputError("--safe-z " + mm(settings_.safe_z_mm) + " mm is too low: the rapid from (" +
                               mm(at_tip_.x) + ", " + mm(at_tip_.y) + ") to (" + mm(to.x) + ", " + mm(to.y) +
                               ") would pass through the part");
  }
  push(rapid_to(to), true);  // a job re-entered here starts at the safe height above the next row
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
  Move down = feed_to(tip, settings_.plunge_feed_mm_per_min);
  down.cl_index = cl_index;
  push(down, false);
}

void PathWriter::retract_and_reenter(const Vec3& cl_mm, std::int64_t cl_index) {
  enter_from_safe_height(cl_mm, cl_index);
}

void PathWriter::feed_to_cl(const Vec3& cl_mm, std::int64_t cl_index, bool row_start) {
  const Vec3 tip = tip_of(cl_mm);
  Move m = feed_to(tip, settings_.feed_mm_per_min);
  m.cl_index = cl_index;
  push(m, row_start);
}

ToolPath PathWriter::finish() {
  if (started_ && at_tip_.z < settings_.safe_z_mm) push(rapid_to({at_tip_.x, at_tip_.y, settings_.safe_z_mm}), false);
  if (settings_.exact) {
    const GuardedMovesStats guarded = guard_feed_moves(path_, *settings_.probe, settings_.gouge, settings_.threads);
    stats_.inserted_points = guarded.inserted_points;
    stats_.max_gouge_found_mm = guarded.max_gouge_found_mm;
  }
  return std::move(path_);
}

}  // namespace engine
