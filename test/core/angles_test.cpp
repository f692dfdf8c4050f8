#include "autodrive/core/angles.hpp"

#include <gtest/gtest.h>

namespace autodrive {

TEST(Angles, WrapIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(wrap_angle(0.0), 0.0);
  EXPECT_NEAR(wrap_angle(3.0 * kPi), -kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(-3.0 * kPi), -kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(kPi), -kPi, 1e-12);  // [-pi, pi)
  for (double a = -50.0; a < 50.0; a += 0.37) {
    const double w = wrap_angle(a);
    EXPECT_GE(w, -kPi);
    EXPECT_LT(w, kPi);
    EXPECT_NEAR(std::sin(w), std::sin(a), 1e-9);
    EXPECT_NEAR(std::cos(w), std::cos(a), 1e-9);
  }
}

TEST(Angles, DiffTakesTheShortWayAcrossPi) {
  EXPECT_NEAR(angle_diff(kPi - 0.1, -kPi + 0.1), -0.2, 1e-12);
  EXPECT_NEAR(angle_diff(-kPi + 0.1, kPi - 0.1), 0.2, 1e-12);
  EXPECT_NEAR(angle_lerp(kPi - 0.1, -kPi + 0.1, 0.5), -kPi, 1e-12);
}

TEST(Angles, UnitConversions) {
  EXPECT_NEAR(deg_to_rad(180.0), kPi, 1e-15);
  EXPECT_NEAR(rad_to_deg(kPi / 2), 90.0, 1e-12);
  EXPECT_NEAR(kph_to_mps(36.0), 10.0, 1e-12);
  EXPECT_NEAR(mps_to_kph(10.0), 36.0, 1e-12);
}

}  // namespace autodrive
