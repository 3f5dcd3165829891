#include "engine/gcode/modal_state.h"

#include <cmath>

#include "engine/gcode/number_format.h"

namespace engine {
namespace {

constexpr double kMmPerInch = 25.4;

using Effect = ModalState::Effect;

Effect fail(std::size_t line, std::size_t column, GcodeErrorKind kind, std::string reason) {
  Effect e;
  e.error = GcodeError{line, column, kind, std::move(reason)};
  return e;
}

// STEP 2: the block's modal G words into the copy.
void import_g_words(const Block& b, ModalState& s) {
  if (const auto& w = b.g_word(GGroup::Motion)) s.motion = static_cast<MotionMode>(*w);
  if (const auto& w = b.g_word(GGroup::Plane)) s.plane = *w == 17 ? Plane::XY : (*w == 18 ? Plane::ZX : Plane::YZ);
  if (const auto& w = b.g_word(GGroup::Distance))
    s.distance = *w == 90 ? DistanceMode::Absolute : DistanceMode::Incremental;
  if (const auto& w = b.g_word(GGroup::Units)) {
    s.units = *w == 70    ? UnitsMode::Inch
              : *w == 71  ? UnitsMode::Metric
              : *w == 700 ? UnitsMode::InchAll
                          : UnitsMode::MetricAll;
  }
  if (const auto& w = b.g_word(GGroup::FeedMode))
    s.feed_mode = *w == 94 ? FeedMode::PerMinute : FeedMode::PerRevolution;
  if (const auto& w = b.g_word(GGroup::WorkOffset)) s.work_offset = *w;
  if (const auto& w = b.g_word(GGroup::PathMode))
    s.path_mode = *w == 60 ? PathMode::ExactStop : *w == 64 ? PathMode::Continuous : PathMode::Smoothed;
  if (const auto& w = b.g_word(GGroup::StopWindow)) s.fine_stop_window = *w == 601;
  if (const auto& w = b.g_word(GGroup::RadiusComp))
    s.radius_comp = *w == 40 ? RadiusComp::Off : *w == 41 ? RadiusComp::Left : RadiusComp::Right;
  if (const auto& w = b.g_word(GGroup::CornerMode)) s.corner_arc = *w == 450;
  if (b.acceleration) s.acceleration = *b.acceleration;
  if (b.adis) s.adis_mm = *b.adis;
  if (b.adispos) s.adispos_mm = *b.adispos;
  if (b.message) s.message = *b.message;
}

void import_m_words(const Block& b, ModalState& s, Effect& effect) {
  if (const auto& w = b.m_word(MGroup::Spindle)) {
    s.spindle = *w == 3 ? SpindleState::Cw : *w == 4 ? SpindleState::Ccw : SpindleState::Off;
  }
  if (const auto& w = b.m_word(MGroup::Coolant)) s.coolant = *w != 9;
  if (const auto& w = b.m_word(MGroup::Stop)) {
    if (*w == 2 || *w == 30 || *w == 17) {
      s.program_ended = true;
      effect.program_end = true;
    } else {
      effect.stop = true;
    }
  }
}

double geometry_scale(UnitsMode u) { return (u == UnitsMode::Inch || u == UnitsMode::InchAll) ? kMmPerInch : 1.0; }

// Target tip position of the block's axis words under the copy's distance mode and units.
Vec3 target_of(const Block& b, const ModalState& s) {
  const double k = geometry_scale(s.units);
  const bool inc = s.distance == DistanceMode::Incremental;
  Vec3 p = s.position_tip_mm;
  if (b.x) p.x = (inc ? p.x : 0) + *b.x * k;
  if (b.y) p.y = (inc ? p.y : 0) + *b.y * k;
  if (b.z) p.z = (inc ? p.z : 0) + *b.z * k;
  return p;
}

// STEP 3 for G2/G3: the arc's absolute centre, or an error.
Effect arc_move(const Block& b, const ModalState& s, const Vec3& from, const Vec3& to, const DialectLimits& limits) {
  const std::size_t line = b.line_number;
  const std::size_t col = b.g_word(GGroup::Motion).column ? b.g_word(GGroup::Motion).column : 1;
  if (s.plane != Plane::XY) return fail(line, col, GcodeErrorKind::BadArc, "arcs are supported in G17 (XY) only");
  if (b.k) return fail(line, b.k.column, GcodeErrorKind::BadArc, "K is not an arc centre word in G17");
  const bool ij = b.i || b.j;
  if (ij && b.cr) return fail(line, b.cr.column, GcodeErrorKind::BadArc, "arc with both I/J and CR=");
  if (!ij && !b.cr) return fail(line, col, GcodeErrorKind::BadArc, "arc needs a centre (I, J) or a radius (CR=)");
  const bool cw = s.motion == MotionMode::ArcCw;
  const double k = geometry_scale(s.units);
  Vec3 centre;
  if (ij) {
    centre = {from.x + (b.i ? *b.i * k : 0), from.y + (b.j ? *b.j * k : 0), from.z};
    const double r0 = std::hypot(from.x - centre.x, from.y - centre.y);
    const double r1 = std::hypot(to.x - centre.x, to.y - centre.y);
    if (r0 < 1e-6) return fail(line, b.i ? b.i.column : b.j.column, GcodeErrorKind::BadArc, "arc radius is zero");
    if (std::fabs(r0 - r1) > limits.arc_end_tolerance_mm) {
      return fail(line, b.i ? b.i.column : b.j.column, GcodeErrorKind::BadArc,
                  "arc end point is not on the circle: radius " + format_decimal(r0, 4) + " at the start, " +
                      format_decimal(r1, 4) + " at the end");
    }
  } else {
    const double r = std::fabs(*b.cr) * k;
    const double dx = to.x - from.x, dy = to.y - from.y;
    const double chord = std::hypot(dx, dy);
    if (chord < 1e-9) return fail(line, b.cr.column, GcodeErrorKind::BadArc, "CR= cannot program a full circle");
    if (r < 1e-6 || chord > 2 * r + limits.arc_end_tolerance_mm) {
      return fail(line, b.cr.column, GcodeErrorKind::BadArc,
                  "CR=" + format_decimal(*b.cr, 4) + " is too small for a chord of " + format_decimal(chord, 4));
    }
    const double h = std::sqrt(std::max(0.0, r * r - chord * chord / 4));
    // Centre left of the chord for a CCW minor arc (and a CW major arc), right otherwise.
    const bool major = *b.cr < 0;
    const double side = (cw != major) ? -1.0 : 1.0;
    centre = {from.x + dx / 2 - side * dy / chord * h, from.y + dy / 2 + side * dx / chord * h, from.z};
  }
  Effect e;
  e.move = arc_to(cw, to, centre, s.feed_mm_per_min());
  return e;
}

// STEP 2 for R parameters: the block's assignments in the order written (each sees those before it), then
// the addresses given by expressions, into a copy of the block with plain values. Ranges as the parser's.
std::optional<GcodeError> evaluate_r_words(const Block& b, ModalState& s, Block& resolved,
                                           const DialectLimits& limits) {
  std::string why;
  for (const RAssignment& a : b.r_assignments) {
    const auto v = evaluate_r_expression(a.expression, s.r, &why);
    if (!v) {
      std::string reason(1, 'R');
      reason += std::to_string(a.index);
      reason += '=';
      reason += a.expression;
      reason += ": ";
      reason += why;
      return GcodeError{b.line_number, a.column, GcodeErrorKind::StateError, reason};
    }
    s.r[a.index] = *v;
  }
  if (b.expressions.empty()) return std::nullopt;
  resolved = b;
  resolved.expressions.clear();
  for (const auto& [address, word] : b.expressions) {
    const auto v = evaluate_r_expression(word.expression, s.r, &why);
    if (!v) return GcodeError{b.line_number, word.column, GcodeErrorKind::StateError, word.expression + ": " + why};
    if (!value_in_range(address, *v, limits))
      return GcodeError{b.line_number, word.column, GcodeErrorKind::OutOfRange,
                        "value out of range: " + word.expression + " = " + format_decimal(*v, 4)};
    Word<double>& w = resolved.real_word(address);
    w.value = *v;
    w.column = word.column;
  }
  return std::nullopt;
}

}  // namespace

double ModalState::feed_mm_per_min() const {
  const double unit = units == UnitsMode::InchAll ? kMmPerInch : 1.0;
  if (feed_mode == FeedMode::PerMinute) return feed * unit;
  return feed * unit * spindle_rpm;
}

ModalState::Effect ModalState::apply(const Block& block, const DialectLimits& limits) {
  if (!block.has_words()) return {};
  const std::size_t line = block.line_number;
  if (program_ended) return fail(line, 1, GcodeErrorKind::StateError, "block after the end of the program (M2/M30)");
  // STEP 1: work on a copy; STEP 2: R parameters, then the words.
  ModalState next = *this;
  Effect effect;
  Block resolved;
  if (auto error = evaluate_r_words(block, next, resolved, limits)) {
    effect.error = std::move(error);
    return effect;
  }
  const Block& b = block.expressions.empty() ? block : resolved;
  import_g_words(b, next);
  import_m_words(b, next, effect);
  const bool dwell = b.non_modal && *b.non_modal == NonModal::Dwell;
  if (b.f && !dwell) next.feed = *b.f;
  if (b.s && !dwell) next.spindle_rpm = *b.s;
  if (b.t) next.tool = *b.t;
  if (b.d) next.offset = *b.d;
  if (b.n) next.last_block_number = *b.n;

  // STEP 3: check the copy.
  if (b.f && !dwell && next.feed_mode == FeedMode::PerMinute && *b.f > limits.feed_max) {
    return fail(line, b.f.column, GcodeErrorKind::OutOfRange, "value out of range: F" + format_decimal(*b.f, 3));
  }
  if (dwell) {
    if (b.has_axis_words() || b.g_word(GGroup::Motion)) {
      return fail(line, b.non_modal.column, GcodeErrorKind::StateError, "G4 must be programmed in a block of its own");
    }
    if (b.s && b.f)
      return fail(line, b.s.column, GcodeErrorKind::StateError, "G4 with both F (seconds) and S (revolutions)");
    if (!b.f && !b.s)
      return fail(line, b.non_modal.column, GcodeErrorKind::MissingValue, "G4 needs F<seconds> or S<revolutions>");
    if (b.s) {
      // G4 S: a dwell of that many revolutions of the running spindle (802D Programming, G4).
      if (next.spindle == SpindleState::Off || next.spindle_rpm <= 0)
        return fail(line, b.s.column, GcodeErrorKind::StateError, "G4 S (revolutions) with the spindle stopped");
      effect.dwell_s = *b.s * 60 / next.spindle_rpm;
    } else {
      effect.dwell_s = *b.f;
    }
    if (effect.dwell_s > limits.dwell_max_s)
      return fail(line, b.f ? b.f.column : b.s.column, GcodeErrorKind::OutOfRange,
                  "value out of range: dwell of " + format_decimal(effect.dwell_s, 3) + " s");
  }
  if (b.adis && *b.adis < 0)
    return fail(line, b.adis.column, GcodeErrorKind::OutOfRange, "value out of range: ADIS= below 0");
  if (b.adispos && *b.adispos < 0)
    return fail(line, b.adispos.column, GcodeErrorKind::OutOfRange, "value out of range: ADISPOS= below 0");
  const auto& comp = b.g_word(GGroup::RadiusComp);
  effect.compensation = comp && *comp != 40;
  const bool machine_frame = b.non_modal && (*b.non_modal == NonModal::MachineCoords || *b.non_modal == NonModal::Supa);
  if (machine_frame && b.has_axis_words() && next.work_offset != 500) {
    return fail(line, b.non_modal.column, GcodeErrorKind::StateError,
                "G53/SUPA motion with work offset G" + std::to_string(next.work_offset) +
                    " active: the machine position is unknown here (program G500 first)");
  }
  const bool arc_mode = next.motion == MotionMode::ArcCw || next.motion == MotionMode::ArcCcw;
  if ((b.i || b.j || b.k || b.cr) && !arc_mode) {
    const std::size_t col = b.i ? b.i.column : b.j ? b.j.column : b.k ? b.k.column : b.cr.column;
    return fail(line, col, GcodeErrorKind::StateError, "I/J/K/CR= without G2 or G3");
  }
  if (b.cr && !b.has_axis_words()) {
    return fail(line, b.cr.column, GcodeErrorKind::StateError, "CR= needs an end point (X, Y)");
  }
  // An arc with a centre but no end point is a full circle (end = start), as on the control.
  const bool full_circle = arc_mode && !b.has_axis_words() && (b.i || b.j) && !b.cr;
  if (b.has_axis_words() || full_circle) {
    const Vec3 to = target_of(b, next);
    const std::size_t col = b.x ? b.x.column : b.y ? b.y.column : b.z ? b.z.column : b.i ? b.i.column : b.j.column;
    for (double v : {to.x, to.y, to.z}) {
      if (std::fabs(v) > limits.coordinate_max_abs_mm) {
        return fail(line, col, GcodeErrorKind::OutOfRange, "value out of range: position " + format_decimal(v, 3));
      }
    }
    if (next.motion != MotionMode::Rapid) {
      if (next.feed_mode == FeedMode::PerRevolution && (next.spindle_rpm <= 0 || next.spindle == SpindleState::Off)) {
        return fail(line, col, GcodeErrorKind::StateError, "G95 feed per revolution with the spindle stopped");
      }
      if (next.feed_mm_per_min() <= 0) {
        return fail(line, col, GcodeErrorKind::StateError, "feed move with no feed programmed (F0)");
      }
    }
    if (arc_mode) {
      Effect arc = arc_move(b, next, position_tip_mm, to, limits);
      if (!arc.ok()) return arc;
      effect.move = arc.move;
    } else if (next.motion == MotionMode::Rapid) {
      effect.move = rapid_to(to);
    } else {
      effect.move = feed_to(to, next.feed_mm_per_min());
    }
    next.position_tip_mm = to;
    effect.exact_stop = next.path_mode == PathMode::ExactStop || b.exact_stop_once;
  }
  // STEP 4: commit.
  *this = next;
  return effect;
}

std::vector<std::string> ModalState::r_parameter_blocks(std::size_t max_chars) const {
  std::vector<std::string> blocks;
  std::string block;
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (r[i] == 0) continue;
    // Nine decimals: the assignment restores the value the program computed, not a rounding of it.
    std::string word(1, 'R');
    word += std::to_string(i);
    word += '=';
    word += format_decimal(r[i], 9);
    if (!block.empty() && block.size() + 1 + word.size() > max_chars) blocks.push_back(std::move(block)), block.clear();
    if (!block.empty()) block += ' ';
    block += word;
  }
  if (!block.empty()) blocks.push_back(std::move(block));
  return blocks;
}

std::string ModalState::modal_words() const {
  static const char* kMotion[] = {"G0", "G1", "G2", "G3"};
  static const char* kPlane[] = {"G17", "G18", "G19"};
  static const char* kUnits[] = {"G70", "G71", "G700", "G710"};
  std::string out = distance == DistanceMode::Absolute ? "G90" : "G91";
  out += std::string(" ") + kPlane[static_cast<int>(plane)];
  out += std::string(" ") + kUnits[static_cast<int>(units)];
  out += feed_mode == FeedMode::PerMinute ? " G94" : " G95";
  out += " G" + std::to_string(work_offset);
  out += path_mode == PathMode::ExactStop ? " G60" : path_mode == PathMode::Continuous ? " G64" : " G641";
  if (path_mode == PathMode::Smoothed)
    out += " ADIS=" + format_decimal(adis_mm, 3) + " ADISPOS=" + format_decimal(adispos_mm, 3);
  if (!fine_stop_window) out += " G602";
  out += acceleration == Acceleration::Soft ? " SOFT" : " BRISK";
  if (tool > 0) out += " T" + std::to_string(tool);
  if (offset > 0) out += " D" + std::to_string(offset);
  out += " S" + format_decimal(spindle_rpm, 1);
  out += spindle == SpindleState::Cw ? " M3" : spindle == SpindleState::Ccw ? " M4" : " M5";
  if (coolant) out += " M8";
  out += std::string(" ") + kMotion[static_cast<int>(motion)];
  if (feed > 0) out += " F" + format_decimal(feed, 3);
  return out;
}

}  // namespace engine
