#include "autodrive/core/path.hpp"

#include <gtest/gtest.h>

#include "autodrive/core/error.hpp"

namespace autodrive {
namespace {

// An arc of radius r driven forward, then the same arc back in reverse.
Path forward_then_reverse(double r, int n) {
  std::vector<Pose2> poses;
  std::vector<Direction> dirs;
  for (int i = 0; i <= n; ++i) {
    const double a = 0.5 * i / n;  // 0.5 rad of arc
    poses.push_back({r * std::sin(a), r * (1 - std::cos(a)), a});
    dirs.push_back(Direction::kForward);
  }
  for (int i = n - 1; i >= 0; --i) {
    poses.push_back(poses[static_cast<std::size_t>(i)]);
    dirs.push_back(Direction::kReverse);
  }
  return Path::from_poses(poses, dirs);
}

}  // namespace

TEST(Path, ArcLengthAndCurvatureOfAnArc) {
  const Path p = forward_then_reverse(10.0, 50);
  EXPECT_NEAR(p.length_m(), 2 * 10.0 * 0.5, 0.01);  // chords slightly shorter than the arc
  // Forward left arc: curvature +1/r. Driving it back in reverse the heading
  // decreases with s: driven curvature -1/r, steering curvature still +1/r.
  EXPECT_NEAR(p[10].curvature_1pm, 0.1, 1e-3);
  EXPECT_NEAR(p[80].curvature_1pm, -0.1, 1e-3);
  EXPECT_NEAR(p[10].steering_curvature_1pm(), 0.1, 1e-3);
  EXPECT_NEAR(p[80].steering_curvature_1pm(), 0.1, 1e-3);
}

TEST(Path, SplitsAtTheCusp) {
  const Path p = forward_then_reverse(10.0, 20);
  EXPECT_EQ(p.cusp_count(), 1u);
  const auto segs = p.split_at_cusps();
  ASSERT_EQ(segs.size(), 2u);
  EXPECT_EQ(segs[0].size(), 21u);
  EXPECT_EQ(segs[1].size(), 21u);  // starts at the cusp point
  EXPECT_EQ(segs[1].front().direction, Direction::kReverse);
  EXPECT_DOUBLE_EQ(segs[1].front().s_m, 0.0);
  EXPECT_NEAR(segs[0].length_m() + segs[1].length_m(), p.length_m(), 1e-9);
}

TEST(Path, InterpolateAndNearest) {
  const Path p = Path::from_poses({{0, 0, 0}, {1, 0, 0}, {2, 0, 0.2}},
                                  {Direction::kForward, Direction::kForward, Direction::kForward});
  const PathPoint q = p.interpolate(1.5);
  EXPECT_NEAR(q.pose.x_m, 1.5, 1e-12);
  EXPECT_NEAR(q.pose.yaw_rad, 0.1, 1e-12);
  EXPECT_EQ(p.interpolate(-3).pose.x_m, 0.0);
  EXPECT_EQ(p.interpolate(30).pose.x_m, 2.0);
  EXPECT_EQ(p.nearest_index({1.2, 0.5}), 1u);
}

TEST(Path, RejectsMismatchedAndNonFiniteInput) {
  EXPECT_THROW(Path::from_poses({{0, 0, 0}}, {}), Error);
  try {
    Path::from_poses({{0, 0, 0}, {std::nan(""), 0, 0}}, {Direction::kForward, Direction::kForward});
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("pose 1"), std::string::npos) << e.what();
  }
}

}  // namespace autodrive
