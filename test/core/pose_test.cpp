#include "autodrive/core/pose.hpp"

#include <gtest/gtest.h>

namespace autodrive {

TEST(Pose2, TransformAndInverseRoundTrip) {
  const Pose2 p{3.0, -2.0, 0.7};
  const Point2 body{1.5, 0.25};
  const Point2 world = p.transform(body);
  const Point2 back = p.inverse_transform(world);
  EXPECT_NEAR(back.x_m, body.x_m, 1e-12);
  EXPECT_NEAR(back.y_m, body.y_m, 1e-12);
}

TEST(Pose2, QuarterTurnMovesForwardToLeft) {
  const Pose2 p{0.0, 0.0, kPi / 2};
  const Point2 w = p.transform({1.0, 0.0});
  EXPECT_NEAR(w.x_m, 0.0, 1e-12);
  EXPECT_NEAR(w.y_m, 1.0, 1e-12);
}

TEST(Pose2, ComposeThenRelativeRecoversTheStep) {
  const Pose2 a{1.0, 2.0, 3.0};
  const Pose2 step{0.5, -0.2, -2.5};
  const Pose2 b = a.compose(step);
  const Pose2 r = a.relative(b);
  EXPECT_NEAR(r.x_m, step.x_m, 1e-12);
  EXPECT_NEAR(r.y_m, step.y_m, 1e-12);
  EXPECT_NEAR(r.yaw_rad, step.yaw_rad, 1e-12);
  EXPECT_GE(b.yaw_rad, -kPi);
  EXPECT_LT(b.yaw_rad, kPi);
}

TEST(Pose2, FinitenessCheck) {
  EXPECT_TRUE((Pose2{1, 2, 3}.is_finite()));
  EXPECT_FALSE((Pose2{1, std::nan(""), 3}.is_finite()));
}

}  // namespace autodrive
