#include "engine/geometry/path_interval.h"

#include <cmath>
#include <sstream>

#include "common/error.h"

namespace engine {

IntervalModel parse_interval_model(const std::string& name) {
  if (name == "eq2" || name == "exact") return IntervalModel::exact_eq2;
  if (name == "eq3" || name == "flat") return IntervalModel::flat_eq3;
  if (name == "eq4" || name == "small-scallop") return IntervalModel::small_scallop_eq4;
  throw common::InputError("unknown interval model '" + name + "' (expected eq2, eq3 or eq4)");
}

std::string interval_model_name(IntervalModel model) {
  switch (model) {
    case IntervalModel::exact_eq2:
      return "eq2";
    case IntervalModel::flat_eq3:
      return "eq3";
    case IntervalModel::small_scallop_eq4:
      return "eq4";
  }
  return "eq2";
}

void validate_interval_inputs(double radius_mm, double scallop_mm) {
  if (!std::isfinite(radius_mm) || radius_mm <= 0) {
    std::ostringstream message;
    message << "ball radius must be a positive number of mm, got " << radius_mm;
    throw common::InputError(message.str());
  }
  if (!std::isfinite(scallop_mm) || scallop_mm <= 0 || scallop_mm >= radius_mm) {
    std::ostringstream message;
    message << "scallop height must be greater than 0 and less than the ball radius (" << radius_mm << " mm), got "
            << scallop_mm;
    throw common::InputError(message.str());
  }
}

bool ball_fits_concave(double radius_mm, double surface_radius_mm) {
  return !(surface_radius_mm < 0 && -surface_radius_mm <= radius_mm);
}

namespace {

double flat_interval_mm(double r, double h) { return 2 * std::sqrt((2 * r - h) * h); }

// Eq. 2 as printed subtracts two numbers of order R^4 whose difference is of order R^2: at R = 1e6 mm it loses
// four digits. The difference factors exactly: 4(r+R)^2(h+R)^2 - [R^2+2rR+(h+R)^2]^2
//   = [2(r+R)(h+R) - B][2(r+R)(h+R) + B] = h (2r - h) (4R^2 + 4R(r + h) + 2rh + h^2),  B = R^2+2rR+(h+R)^2.
double exact_interval_mm(double r, double h, double big_r) {
  const double radicand = h * (2 * r - h) * (4 * big_r * big_r + 4 * big_r * (r + h) + 2 * r * h + h * h);
  // Negative only for concave r < |R| < r + h/2: the centres' circle is so small that no spacing leaves h.
  if (radicand <= 0) return 2 * std::abs(big_r);
  return std::abs(big_r) * std::sqrt(radicand) / ((r + big_r) * (h + big_r));
}

}  // namespace

double path_interval_mm(double radius_mm, double scallop_mm, double surface_radius_mm, IntervalModel model) {
  const double r = radius_mm, h = scallop_mm, big_r = surface_radius_mm;
  if (model == IntervalModel::flat_eq3 || std::isinf(big_r) || !ball_fits_concave(r, big_r)) {
    return flat_interval_mm(r, h);
  }
  if (model == IntervalModel::small_scallop_eq4) return std::sqrt(8 * h * r * big_r / (r + big_r));
  return exact_interval_mm(r, h, big_r);
}

}  // namespace engine
