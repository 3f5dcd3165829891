#include "engine/verify/cutter_profile.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/error.h"

namespace engine {
namespace {

void require_positive(double value, const char* what) {
  if (!(value > 0) || !std::isfinite(value)) {
    std::ostringstream s;
    s << what << " must be a positive number of mm, got " << value;
    throw common::InputError(s.str());
  }
}

std::string with_radius(const char* kind, double radius_mm) {
  std::ostringstream s;
  s << kind << " r" << radius_mm;
  return s.str();
}

}  // namespace

BallCutter::BallCutter(double radius_mm) : radius_mm_(radius_mm) { require_positive(radius_mm, "ball radius"); }

double BallCutter::height_mm(double d_mm) const {
  const double d = std::min(std::abs(d_mm), radius_mm_);
  return radius_mm_ - std::sqrt(std::max(0.0, radius_mm_ * radius_mm_ - d * d));
}

std::string BallCutter::name() const { return with_radius("ball", radius_mm_); }

FlatCutter::FlatCutter(double radius_mm) : radius_mm_(radius_mm) { require_positive(radius_mm, "flat cutter radius"); }

double FlatCutter::height_mm(double /*d_mm*/) const { return 0; }

std::string FlatCutter::name() const { return with_radius("flat", radius_mm_); }

BullNoseCutter::BullNoseCutter(double radius_mm, double corner_radius_mm)
    : radius_mm_(radius_mm), corner_radius_mm_(corner_radius_mm) {
  require_positive(radius_mm, "bull-nose radius");
  require_positive(corner_radius_mm, "bull-nose corner radius");
  if (corner_radius_mm > radius_mm) {
    std::ostringstream s;
    s << "bull-nose corner radius " << corner_radius_mm << " exceeds the cutter radius " << radius_mm;
    throw common::InputError(s.str());
  }
}

double BullNoseCutter::height_mm(double d_mm) const {
  const double flat_mm = radius_mm_ - corner_radius_mm_;
  const double u = std::min(std::abs(d_mm), radius_mm_) - flat_mm;
  if (u <= 0) return 0;
  return corner_radius_mm_ - std::sqrt(std::max(0.0, corner_radius_mm_ * corner_radius_mm_ - u * u));
}

std::string BullNoseCutter::name() const {
  std::ostringstream s;
  s << "bull-nose r" << radius_mm_ << " rc" << corner_radius_mm_;
  return s.str();
}

std::unique_ptr<CutterProfile> make_cutter(const std::string& kind, double radius_mm, double corner_radius_mm) {
  if (kind == "ball") return std::make_unique<BallCutter>(radius_mm);
  if (kind == "flat") return std::make_unique<FlatCutter>(radius_mm);
  if (kind == "bull") return std::make_unique<BullNoseCutter>(radius_mm, corner_radius_mm);
  throw common::InputError("unknown cutter kind '" + kind + "' (use ball, flat or bull)");
}

}  // namespace engine
