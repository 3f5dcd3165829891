#include "engine/geometry/path_interval.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/error.h"

namespace {

using engine::IntervalModel;
using engine::path_interval_mm;

constexpr double kR = 4, kH = 0.05;

TEST(PathInterval, MatchesTheNotesTable) {
  struct Row {
    double surface_radius, eq2, eq3, eq4;
  };
  const Row rows[] = {{1e6, 1.2610, 1.2610, 1.2649}, {100, 1.2362, 1.2610, 1.2403}, {20, 1.1495, 1.2610, 1.1547},
                      {8, 1.0258, 1.2610, 1.0328},   {-20, 1.4113, 1.2610, 1.4142}, {-8, 1.7861, 1.2610, 1.7889}};
  for (const Row& row : rows) {
    SCOPED_TRACE(row.surface_radius);
    EXPECT_NEAR(path_interval_mm(kR, kH, row.surface_radius, IntervalModel::exact_eq2), row.eq2, 1e-4);
    EXPECT_NEAR(path_interval_mm(kR, kH, row.surface_radius, IntervalModel::flat_eq3), row.eq3, 1e-4);
    EXPECT_NEAR(path_interval_mm(kR, kH, row.surface_radius, IntervalModel::small_scallop_eq4), row.eq4, 1e-4);
  }
}

TEST(PathInterval, Eq2TendsToEq3ForLargeRadius) {
  const double flat = path_interval_mm(kR, kH, 1, IntervalModel::flat_eq3);
  EXPECT_DOUBLE_EQ(flat, 2 * std::sqrt((2 * kR - kH) * kH));
  for (const double big : {1e5, 1e7, 1e9, -1e5, -1e7, -1e9}) {
    EXPECT_NEAR(path_interval_mm(kR, kH, big, IntervalModel::exact_eq2) / flat, 1, 1e-4 * 1e5 / std::abs(big) + 1e-12)
        << big;
  }
  EXPECT_DOUBLE_EQ(path_interval_mm(kR, kH, std::numeric_limits<double>::infinity(), IntervalModel::exact_eq2), flat);
}

TEST(PathInterval, Eq2TendsToEq4ForSmallScallop) {
  for (const double surface_radius : {8.0, 20.0, 100.0, -8.0, -20.0, -100.0}) {
    for (const double h : {1e-3, 1e-5, 1e-7}) {
      const double eq2 = path_interval_mm(kR, h, surface_radius, IntervalModel::exact_eq2);
      const double eq4 = path_interval_mm(kR, h, surface_radius, IntervalModel::small_scallop_eq4);
      EXPECT_NEAR(eq2 / eq4, 1, 2 * h / kR + 1e-9) << surface_radius << " " << h;
    }
  }
}

// Independent construction: two ball centres at angle theta on a circle of radius R + r (convex) or |R| - r
// (concave); the scallop is where the two balls' circles meet nearest the surface. Eq. 2 must give back the
// chord between the two contact points for that scallop.
double scallop_of_angle(double r, double surface_radius, double theta) {
  const double c = std::abs(surface_radius + r);
  const double half_chord = std::sqrt(r * r - c * c * std::sin(theta / 2) * std::sin(theta / 2));
  if (surface_radius > 0) return c * std::cos(theta / 2) - half_chord - surface_radius;
  return -surface_radius - (c * std::cos(theta / 2) + half_chord);
}

TEST(PathInterval, Eq2IsTheContactChordOfTwoBallsOnACircle) {
  for (const double surface_radius : {5.0, 8.0, 30.0, 500.0, -5.0, -8.0, -30.0, -500.0}) {
    for (const double theta : {0.01, 0.05, 0.2}) {
      const double h = scallop_of_angle(kR, surface_radius, theta);
      if (!(h > 0 && h < kR)) continue;
      const double chord = 2 * std::abs(surface_radius) * std::sin(theta / 2);
      EXPECT_NEAR(path_interval_mm(kR, h, surface_radius, IntervalModel::exact_eq2), chord, 1e-9 * (1 + chord))
          << "R " << surface_radius << " theta " << theta;
    }
  }
}

TEST(PathInterval, ConcaveTighterThanBallIsFlaggedAndConservative) {
  EXPECT_TRUE(engine::ball_fits_concave(kR, -4.001));
  EXPECT_FALSE(engine::ball_fits_concave(kR, -4));
  EXPECT_FALSE(engine::ball_fits_concave(kR, -1));
  EXPECT_TRUE(engine::ball_fits_concave(kR, 1));
  const double flat = path_interval_mm(kR, kH, 1e300, IntervalModel::flat_eq3);
  for (const auto model : {IntervalModel::exact_eq2, IntervalModel::small_scallop_eq4}) {
    EXPECT_DOUBLE_EQ(path_interval_mm(kR, kH, -3, model), flat);
    EXPECT_TRUE(std::isfinite(path_interval_mm(kR, kH, -4.0001, model)));
  }
}

TEST(PathInterval, RejectsBadRadiusAndScallop) {
  EXPECT_THROW(engine::validate_interval_inputs(0, 0.01), common::InputError);
  EXPECT_THROW(engine::validate_interval_inputs(-3, 0.01), common::InputError);
  EXPECT_THROW(engine::validate_interval_inputs(std::nan(""), 0.01), common::InputError);
  EXPECT_THROW(engine::validate_interval_inputs(4, 0), common::InputError);
  EXPECT_THROW(engine::validate_interval_inputs(4, -0.01), common::InputError);
  EXPECT_THROW(engine::validate_interval_inputs(4, 4), common::InputError);
  EXPECT_THROW(engine::validate_interval_inputs(4, std::numeric_limits<double>::infinity()), common::InputError);
  EXPECT_NO_THROW(engine::validate_interval_inputs(4, 0.01));
  try {
    engine::validate_interval_inputs(4, 5);
    FAIL();
  } catch (const common::InputError& error) {
    EXPECT_NE(std::string(error.what()).find("scallop"), std::string::npos);
  }
}

TEST(PathInterval, ParsesModelNames) {
  EXPECT_EQ(engine::parse_interval_model("eq2"), IntervalModel::exact_eq2);
  EXPECT_EQ(engine::parse_interval_model("flat"), IntervalModel::flat_eq3);
  EXPECT_EQ(engine::parse_interval_model("eq4"), IntervalModel::small_scallop_eq4);
  EXPECT_EQ(engine::interval_model_name(IntervalModel::flat_eq3), "eq3");
  EXPECT_THROW(engine::parse_interval_model("eq5"), common::InputError);
}

}  // namespace
