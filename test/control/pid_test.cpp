#include "autodrive/control/pid.hpp"

#include <gtest/gtest.h>

#include "autodrive/core/error.hpp"

#include "closed_loop.hpp"

namespace autodrive::control {
using testing::overshoot_m;
using testing::run_closed_loop;
using testing::run_one_metre_offset;
using testing::straight_path;

TEST(Pid, ConvergesOntoAStraightLineForwardAndInReverse) {
  // The speed-normalised gains place the error dynamics at the same poles in
  // both directions: within 5 cm at the end, overshoot under 20 cm.
  const vehicle::VehicleParams p;
  for (Direction dir : {Direction::kForward, Direction::kReverse}) {
    PidController pid(p, PidConfig{});
    const auto tr = run_one_metre_offset(pid, p, dir);
    EXPECT_TRUE(tr.finished);
    EXPECT_LT(std::abs(tr.final_pose.y_m), 0.05) << static_cast<int>(dir);
    EXPECT_GT(overshoot_m(tr), -0.2) << static_cast<int>(dir);
  }
}

TEST(PurePursuit, ConvergesOntoAStraightLineForwardAndInReverse) {
  // Steering onto the circle through the look-ahead point (2 m here) brings
  // the rear axle onto the line from a 1 m offset in both directions.
  const vehicle::VehicleParams p;
  PidConfig c;
  c.lateral_law = LateralLaw::kPurePursuit;
  for (Direction dir : {Direction::kForward, Direction::kReverse}) {
    PidController pp(p, c);
    EXPECT_EQ(pp.name(), "pure_pursuit");
    const auto tr = run_one_metre_offset(pp, p, dir);
    EXPECT_TRUE(tr.finished) << static_cast<int>(dir);
    EXPECT_LT(std::abs(tr.final_pose.y_m), 0.05) << static_cast<int>(dir);
    EXPECT_GT(overshoot_m(tr), -0.2) << static_cast<int>(dir);
  }
}

TEST(Pid, TracksTheSpeedProfile) {
  const vehicle::VehicleParams p;
  PidController pid(p, PidConfig{});
  const ReferenceTrajectory ref = ReferenceTrajectory::constant_speed(straight_path(120.0, Direction::kForward), 5.0);
  VehicleState s0;
  s0.vx_mps = 5.0;
  const auto tr = run_closed_loop(pid, ref, p, s0, 15.0);
  double max_err = 0.0;
  for (std::size_t i = 20; i < tr.speed.size(); ++i) max_err = std::max(max_err, std::abs(tr.speed[i] - 5.0));
  EXPECT_LT(max_err, 0.1);
}

TEST(Pid, BadGainsAreRejected) {
  PidConfig c;
  c.lateral_kp = -1.0;
  EXPECT_THROW(PidController(vehicle::VehicleParams{}, c), Error);
  c = PidConfig{};
  c.dt_s = 0.0;
  EXPECT_THROW(PidController(vehicle::VehicleParams{}, c), Error);
}

}  // namespace autodrive::control
