#include "autodrive/control/reference.hpp"

#include <gtest/gtest.h>

#include "autodrive/core/error.hpp"

namespace autodrive::control {
namespace {
// 10 m forward along x, then 10 m back in reverse along the same line.
Path there_and_back() {
  std::vector<Pose2> poses;
  std::vector<Direction> dirs;
  for (int i = 0; i <= 100; ++i) {
    poses.push_back({0.1 * i, 0.0, 0.0});
    dirs.push_back(Direction::kForward);
  }
  for (int i = 99; i >= 0; --i) {
    poses.push_back({0.1 * i, 0.0, 0.0});
    dirs.push_back(Direction::kReverse);
  }
  return Path::from_poses(poses, dirs);
}
}  // namespace

TEST(Reference, SpeedProfileStopsAtCuspsAndRespectsItsLimits) {
  SpeedProfileConfig c;
  c.max_speed_mps = 2.0;
  c.max_decel_mps2 = 0.5;
  const ReferenceTrajectory ref(there_and_back(), c);
  EXPECT_EQ(ref.segment_count(), 2u);
  EXPECT_NEAR(ref.speed_at(100), 0.0, 1e-12);  // the cusp
  EXPECT_NEAR(ref.speed_at(200), 0.0, 1e-12);  // the end
  EXPECT_NEAR(ref.speed_at(50), std::min(2.0, std::sqrt(2 * 0.5 * 5.0)), 1e-9);
  for (std::size_t i = 0; i < ref.path().size(); ++i) EXPECT_LE(ref.speed_at(i), 2.0 + 1e-12);
}

TEST(Reference, WindowIsResampledInTimeAndStopsAtTheCusp) {
  SpeedProfileConfig c;
  c.max_speed_mps = 2.0;
  const ReferenceTrajectory ref(there_and_back(), c);
  VehicleState s;
  s.pose = {5.0, 0.2, 0.0};
  s.vx_mps = 1.5;
  const Tracking t = ref.track(s, Tracking{});
  EXPECT_EQ(t.segment, 0u);
  EXPECT_NEAR(t.s_m, 5.0, 0.05);
  EXPECT_NEAR(t.cross_track_m, 0.2, 1e-9);  // left of the path is positive
  const auto w = ref.window(t, 40, 0.1);
  ASSERT_EQ(w.size(), 40u);
  for (std::size_t k = 1; k < w.size(); ++k) {
    EXPECT_GE(w[k].s_m, w[k - 1].s_m);
    EXPECT_LE(w[k].s_m - w[k - 1].s_m, 2.0 * 0.1 + 1e-9);  // never faster than the profile
    EXPECT_LE(w[k].pose.x_m, 10.0 + 1e-9);                 // never beyond the cusp
    EXPECT_EQ(w[k].direction, Direction::kForward);
  }
  EXPECT_EQ(w.back().v_mps, 0.0);
}

TEST(Reference, TrackerSwitchesDirectionOnlyWhenStoppedAtTheCusp) {
  const ReferenceTrajectory ref(there_and_back(), SpeedProfileConfig{});
  VehicleState s;
  s.pose = {9.9, 0.0, 0.0};
  s.vx_mps = 0.5;  // still rolling
  Tracking t = ref.track(s, Tracking{});
  EXPECT_EQ(t.segment, 0u);
  s.vx_mps = 0.0;
  t = ref.track(s, t);
  EXPECT_EQ(t.segment, 1u);
  const auto w = ref.window(t, 5, 0.1);
  EXPECT_EQ(w.front().direction, Direction::kReverse);
  EXPECT_LT(w.back().v_mps, 0.0);  // reversing: negative speed
  EXPECT_LT(w.back().pose.x_m, 9.9);
  s.pose = {0.05, 0.0, 0.0};
  t = ref.track(s, t);
  EXPECT_TRUE(t.finished);
}

TEST(Reference, RejectsEmptyPathsAndBadProfiles) {
  EXPECT_THROW(ReferenceTrajectory(Path{}, SpeedProfileConfig{}), Error);
  SpeedProfileConfig c;
  c.max_speed_mps = -1.0;
  EXPECT_THROW(ReferenceTrajectory(there_and_back(), c), Error);
}

}  // namespace autodrive::control
