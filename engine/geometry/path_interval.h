#pragma once
// Path interval L(h, r, R): the largest spacing of cutter-contact (CC) points on a surface of signed radius
// R (R > 0 convex, R < 0 concave, +inf flat) at which a ball of radius r leaves a scallop no higher than h
// (the paper, Sec. 2.2). L is the CHORD between the two contact points (docs/design.md).
//
//        ball 1   ball 2          Eq. 2  exact, written in the cancellation-free form
//         (O1)     (O2)             L = |R| sqrt(h (2r - h) (4R^2 + 4R (r + h) + 2 r h + h^2)) / ((r + R)(h + R))
//           \  /\  /              Eq. 3  flat  (|R| >> r):  L = 2 sqrt((2r - h) h)
//   ---------CC--CC---------      Eq. 4  small h (r >> h):  L = sqrt(8 h r R / (r + R))
//            |<L>|
#include <string>

namespace engine {

enum class IntervalModel { exact_eq2, flat_eq3, small_scallop_eq4 };

/// Parses "eq2" | "eq3" | "eq4" (also "exact", "flat", "small-scallop"); InputError naming the value otherwise.
IntervalModel parse_interval_model(const std::string& name);

/// The model's name as parse_interval_model accepts it ("eq2", "eq3", "eq4").
std::string interval_model_name(IntervalModel model);

/// Throws InputError unless 0 < scallop_mm < radius_mm and both are finite (one line naming the value).
void validate_interval_inputs(double radius_mm, double scallop_mm);

/// L in mm for ball radius r, scallop h and signed surface radius R (infinite R = flat) under `model`.
/// Where the ball cannot follow a concave surface (|R| <= r, see ball_fits_concave) the formulas diverge; the
/// flat value Eq. 3 is returned there (smaller than any concave value, so conservative) and callers flag it.
/// Eq. 2 for concave r < |R| < r + h/2 has no real root (no spacing leaves h): 2|R| is returned there.
/// Inputs must satisfy validate_interval_inputs.
double path_interval_mm(double radius_mm, double scallop_mm, double surface_radius_mm, IntervalModel model);

/// False for a concave region the ball cannot follow: R < 0 and |R| <= r.
bool ball_fits_concave(double radius_mm, double surface_radius_mm);

}  // namespace engine
