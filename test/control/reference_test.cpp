#include "autodrive/control/reference.hpp"

#include <cmath>
#include <vector>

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

TEST(Reference, AVehicleDrivingThroughTheEndOfARouteHasFinishedIt) {
  // At 60 km/h a 0.1 s control step covers 1.67 m, far more than the stop
  // tolerance: the step after the end is past it, and that is the finish (the
  // lane change at 60 km/h ran on to the map's edge before this).
  std::vector<Pose2> poses;
  for (int i = 0; i <= 100; ++i) poses.push_back({0.25 * i, 0.0, 0.0});
  const ReferenceTrajectory ref = ReferenceTrajectory::constant_speed(
      Path::from_poses(poses, std::vector<Direction>(poses.size(), Direction::kForward)), 16.7);
  VehicleState s;
  s.vx_mps = 16.7;
  Tracking t;
  for (double x : {20.0, 23.9}) {
    s.pose = {x, 0.05, 0.0};
    t = ref.track(s, t);
    EXPECT_FALSE(t.finished) << "x " << x;
  }
  s.pose = {25.0 + 1.2, 0.05, 0.0};
  EXPECT_TRUE(ref.track(s, t).finished);
  // Beside the end, not through it: not finished.
  s.pose = {25.0 + 1.2, 3.0, 0.0};
  EXPECT_FALSE(ref.track(s, t).finished);
  // Where it must stop, driving through is not arriving.
  SpeedProfileConfig stop;
  const ReferenceTrajectory stopping(Path::from_poses(poses, std::vector<Direction>(poses.size(), Direction::kForward)),
                                     stop);
  s.pose = {25.0 + 1.2, 0.05, 0.0};
  EXPECT_FALSE(stopping.track(s, Tracking{}).finished);
}

TEST(Reference, AStoppedVehicleTurnsTheWheelBeforeMovingOffOntoAnArc) {
  // A left arc at 0.2 1/m: the path's steering is atan(L 0.2).
  std::vector<Pose2> poses;
  std::vector<Direction> dirs;
  for (int i = 0; i <= 50; ++i) {
    const double a = 0.02 * i;  // 0.1 m steps on a radius of 5 m
    poses.push_back({5.0 * std::sin(a), 5.0 * (1.0 - std::cos(a)), a});
    dirs.push_back(Direction::kForward);
  }
  SpeedProfileConfig c;
  c.standstill_steering_tolerance_rad = 0.05;
  const ReferenceTrajectory ref(Path::from_poses(poses, dirs), c);
  const double delta = std::atan(c.wheelbase_m * 0.2);
  VehicleState s;  // at the start, stopped, wheel straight
  Tracking t = ref.track(s, Tracking{});
  ASSERT_TRUE(ref.steer_before_moving(t, s).has_value());
  EXPECT_NEAR(*ref.steer_before_moving(t, s), delta, 1e-3);
  s.steering_rad = delta - 0.04;  // within the tolerance: drive
  EXPECT_FALSE(ref.steer_before_moving(t, s).has_value());
  // From then on the controller steers, even if it turns the wheel away at
  // standstill: holding the van to turn back on every other step kept it on
  // the brake for good (the MPC wanted 0.46 rad, the path 0.54: B07 in the
  // all-spaces sweep stood through three corrections to its timeout).
  s.steering_rad = delta - 0.08;
  EXPECT_FALSE(ref.steer_before_moving(t, s).has_value());
  Tracking fresh = ref.track(s, Tracking{});  // a new path: its start is held again
  EXPECT_TRUE(ref.steer_before_moving(fresh, s).has_value());
  s.steering_rad = 0.0;
  s.vx_mps = 0.5;  // already rolling: the controller steers
  EXPECT_FALSE(ref.steer_before_moving(t, s).has_value());
  s.vx_mps = 0.0;
  s.pose = poses[20];  // stopped half-way along the segment: not a start
  t = ref.track(s, t);
  EXPECT_FALSE(ref.steer_before_moving(t, s).has_value());
  SpeedProfileConfig off;  // the default: off
  const ReferenceTrajectory ref_off(Path::from_poses(poses, dirs), off);
  Tracking t_off = ref_off.track(VehicleState{}, Tracking{});
  EXPECT_FALSE(ref_off.steer_before_moving(t_off, VehicleState{}).has_value());
}

TEST(Reference, SpeedCapsSlowThePathWhereTheyAreWithRampsAroundThem) {
  SpeedProfileConfig c;
  c.max_speed_mps = 2.0;
  c.max_accel_mps2 = 0.5;
  c.max_decel_mps2 = 0.5;
  const Path path = there_and_back();
  std::vector<double> caps(path.size(), 10.0);
  const ReferenceTrajectory free(path, c, caps);         // caps above the cruise speed change nothing
  for (std::size_t i = 45; i <= 55; ++i) caps[i] = 0.6;  // 1 m of the forward leg passes close by
  const ReferenceTrajectory capped(path, c, caps);
  for (std::size_t i = 45; i <= 55; ++i) EXPECT_LE(capped.speed_at(i), 0.6 + 1e-12) << i;
  EXPECT_GT(free.speed_at(50), 1.5);
  // Braking into the cap and accelerating out of it at the profile's rates.
  EXPECT_NEAR(capped.speed_at(40), std::sqrt(0.6 * 0.6 + 2.0 * 0.5 * 0.5), 1e-9);
  EXPECT_NEAR(capped.speed_at(60), std::sqrt(0.6 * 0.6 + 2.0 * 0.5 * 0.5), 1e-9);
  // The reverse leg is untouched.
  for (std::size_t i = 101; i < path.size(); ++i) EXPECT_DOUBLE_EQ(capped.speed_at(i), free.speed_at(i)) << i;
}

TEST(Reference, APathPlannedOnTheMoveStartsAtTheVehiclesSpeed) {
  SpeedProfileConfig c;
  c.max_speed_mps = 2.0;
  c.max_accel_mps2 = 0.5;
  c.max_decel_mps2 = 0.5;
  const ReferenceTrajectory still(there_and_back(), c);
  const ReferenceTrajectory moving(there_and_back(), c, {}, 1.5);
  EXPECT_NEAR(still.speed_at(0), c.min_speed_mps, 1e-9);
  EXPECT_NEAR(moving.speed_at(0), 1.5, 1e-9);
  EXPECT_NEAR(moving.speed_at(10), std::sqrt(1.5 * 1.5 + 2.0 * 0.5 * 1.0), 1e-9);
  EXPECT_NEAR(moving.speed_at(100), 0.0, 1e-12);                  // still stops at the cusp
  EXPECT_NEAR(moving.speed_at(101), still.speed_at(101), 1e-12);  // the reverse leg starts from standstill
  EXPECT_THROW(ReferenceTrajectory(there_and_back(), c, {}, std::nan("")), Error);
  EXPECT_THROW(ReferenceTrajectory(there_and_back(), c, {}, -1.0), Error);
}

TEST(Reference, RejectsSpeedCapsThatDoNotFitThePath) {
  const Path path = there_and_back();
  EXPECT_THROW(ReferenceTrajectory(path, SpeedProfileConfig{}, std::vector<double>(3, 1.0)), Error);
  std::vector<double> caps(path.size(), 1.0);
  caps[7] = std::nan("");
  EXPECT_THROW(ReferenceTrajectory(path, SpeedProfileConfig{}, caps), Error);
  caps[7] = 0.0;
  EXPECT_THROW(ReferenceTrajectory(path, SpeedProfileConfig{}, caps), Error);
}

TEST(Reference, RejectsEmptyPathsAndBadProfiles) {
  EXPECT_THROW(ReferenceTrajectory(Path{}, SpeedProfileConfig{}), Error);
  SpeedProfileConfig c;
  c.max_speed_mps = -1.0;
  EXPECT_THROW(ReferenceTrajectory(there_and_back(), c), Error);
  c = SpeedProfileConfig{};
  c.standstill_steering_tolerance_rad = -0.1;
  EXPECT_THROW(ReferenceTrajectory(there_and_back(), c), Error);
}

}  // namespace autodrive::control
