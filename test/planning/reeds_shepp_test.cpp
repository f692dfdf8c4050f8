#include "autodrive/planning/reeds_shepp.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "autodrive/core/error.hpp"

namespace autodrive::planning {
namespace {

TEST(DriveArc, StraightQuarterCircleAndReverse) {
  const Pose2 a = drive_arc({1.0, 2.0, 0.0}, 0.0, 3.0);
  EXPECT_NEAR(a.x_m, 4.0, 1e-12);
  EXPECT_NEAR(a.y_m, 2.0, 1e-12);
  // Radius 2 to the left, a quarter turn: ends 2 m ahead and 2 m to the left.
  const Pose2 q = drive_arc({0.0, 0.0, 0.0}, 0.5, M_PI);
  EXPECT_NEAR(q.x_m, 2.0, 1e-12);
  EXPECT_NEAR(q.y_m, 2.0, 1e-12);
  EXPECT_NEAR(q.yaw_rad, M_PI / 2, 1e-12);
  // Reversing with the wheel left: the heading turns right, the axle goes back and left.
  const Pose2 r = drive_arc({0.0, 0.0, 0.0}, 0.5, -M_PI);
  EXPECT_NEAR(r.x_m, -2.0, 1e-12);
  EXPECT_NEAR(r.y_m, 2.0, 1e-12);
  EXPECT_NEAR(r.yaw_rad, -M_PI / 2, 1e-12);
}

TEST(ReedsShepp, KnownDistances) {
  const ReedsShepp rs(4.0);
  EXPECT_NEAR(rs.distance({0, 0, 0}, {10, 0, 0}), 10.0, 1e-9);
  EXPECT_NEAR(rs.distance({0, 0, 0}, {-5, 0, 0}), 5.0, 1e-9);  // straight back
  // A half turn on the circle of radius 4: length pi r.
  EXPECT_NEAR(rs.distance({0, 0, 0}, {0, 8, M_PI}), M_PI * 4.0, 1e-9);
  EXPECT_THROW(ReedsShepp(0.0), Error);
  EXPECT_THROW(ReedsShepp(std::nan("")), Error);
}

TEST(ReedsShepp, PathSegmentsReachTheGoalWithTheReportedLength) {
  const ReedsShepp rs(3.6);
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> xy(-15.0, 15.0), yaw(-M_PI, M_PI);
  for (int i = 0; i < 200; ++i) {
    const Pose2 from{xy(gen), xy(gen), yaw(gen)}, to{xy(gen), xy(gen), yaw(gen)};
    const auto arcs = rs.path(from, to);
    Pose2 p = from;
    double len = 0.0;
    for (const ArcSegment& a : arcs) {
      EXPECT_TRUE(a.steering_curvature_1pm == 0.0 || std::abs(std::abs(a.steering_curvature_1pm) - 1 / 3.6) < 1e-12);
      p = drive_arc(p, a.steering_curvature_1pm, a.length_m);
      len += std::abs(a.length_m);
    }
    EXPECT_NEAR(p.x_m, to.x_m, 1e-6) << i;
    EXPECT_NEAR(p.y_m, to.y_m, 1e-6) << i;
    EXPECT_NEAR(angle_diff(p.yaw_rad, to.yaw_rad), 0.0, 1e-6) << i;
    EXPECT_NEAR(len, rs.distance(from, to), 1e-6) << i;
  }
}

// The heuristic's table stores one quadrant and relies on these symmetries.
TEST(ReedsShepp, DistanceToTheOriginIsSymmetricUnderTheTablesReflections) {
  const ReedsShepp rs(3.3);
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> xy(-12.0, 12.0), yaw(-M_PI, M_PI);
  for (int i = 0; i < 300; ++i) {
    const double x = xy(gen), y = xy(gen), t = yaw(gen);
    const double d = rs.distance({x, y, t}, {});
    EXPECT_NEAR(rs.distance({x, -y, -t}, {}), d, 1e-9);
    EXPECT_NEAR(rs.distance({-x, y, -t}, {}), d, 1e-9);
    EXPECT_GE(d + 1e-9, std::hypot(x, y));  // the straight line is a lower bound
  }
}

}  // namespace
}  // namespace autodrive::planning
