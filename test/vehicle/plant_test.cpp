#include "autodrive/vehicle/plant.hpp"

#include <gtest/gtest.h>

#include "autodrive/core/angles.hpp"
#include "autodrive/vehicle/longitudinal.hpp"

namespace autodrive::vehicle {

TEST(VehiclePlant, SteeringFollowsTheEpsRateLimitAndLock) {
  const VehicleParams p;
  VehiclePlant plant(p, BodyModel::kFourWheel, VehicleState{});
  const double dt = 0.001;
  double prev = 0.0, max_rate = 0.0;
  for (int i = 0; i < 3000; ++i) {
    plant.step(Command{2.0, 0.0, 0.0, Gear::kDrive}, dt);  // beyond the lock
    const double s = plant.snapshot().state.steering_rad;
    max_rate = std::max(max_rate, (s - prev) / dt);
    prev = s;
  }
  EXPECT_LE(max_rate, p.steering.max_rate_radps * (1 + 1e-9));
  EXPECT_GT(max_rate, 0.99 * p.steering.max_rate_radps);  // the limit is what binds
  EXPECT_NEAR(prev, p.steering.max_angle_rad, 1e-3);
}

TEST(VehiclePlant, NeutralCoastDownOfEveryBodyModelFollowsEq8) {
  // The full plant in neutral on a straight: every body model reduces to
  // m dv/dt = -resistance (the four-wheel model through its tyres).
  const VehicleParams p;
  const double v0 = 20.0;
  VehicleState s0;
  s0.vx_mps = v0;
  // Reference: the closed form of the coast-down (see longitudinal_test).
  const double m = p.inertia.mass_kg;
  const double a = p.resistance.rolling_coefficient * m * p.resistance.gravity_mps2;
  const double b = 0.5 * p.resistance.air_density_kgpm3 * p.resistance.drag_coefficient * p.resistance.frontal_area_m2;
  const double t = 20.0;
  const double exact = std::sqrt(a / b) * std::tan(std::atan(v0 * std::sqrt(b / a)) - std::sqrt(a * b) * t / m);
  for (BodyModel model : {BodyModel::kFourWheel, BodyModel::kDynamicBicycle, BodyModel::kKinematic}) {
    VehiclePlant plant(p, model, s0);
    for (int i = 0; i < 10000; ++i) plant.step(Command{0.0, 0.0, 0.0, Gear::kNeutral}, 0.002);
    const auto snap = plant.snapshot();
    EXPECT_NEAR(snap.state.vx_mps, exact, 1e-6) << static_cast<int>(model);
    EXPECT_NEAR(snap.state.pose.y_m, 0.0, 1e-9);
    // Only the auxiliaries drew energy.
    EXPECT_NEAR(snap.energy_used_wh, p.battery.auxiliary_power_w * t / 3600.0, 1e-9);
  }
}

TEST(VehiclePlant, AllBodyModelsDriveTheSameLowSpeedCircle) {
  const VehicleParams p;
  const double delta = 0.3;
  const double r_kin = p.geometry.wheelbase_m / std::tan(delta);
  for (BodyModel model : {BodyModel::kFourWheel, BodyModel::kDynamicBicycle, BodyModel::kKinematic}) {
    VehicleState s0;
    s0.vx_mps = 3.0;
    s0.steering_rad = delta;
    VehiclePlant plant(p, model, s0);
    double max_dev = 0.0;
    for (int i = 0; i < 15000; ++i) {
      const auto s = plant.snapshot().state;
      const double pedal = 4.5 + 60.0 * (3.0 - s.vx_mps);  // feed-forward for ~180 N of resistance
      plant.step(Command::from_signed_pedal(delta, pedal, Gear::kDrive), 0.002);
      if (i > 5000) {
        // Circle centred on (0, r_kin) from a start at the origin heading +x.
        const auto q = plant.snapshot().state.pose;
        max_dev = std::max(max_dev, std::abs(std::hypot(q.x_m, q.y_m - r_kin) - r_kin));
      }
    }
    EXPECT_LT(max_dev, 0.03 * r_kin) << static_cast<int>(model);
    EXPECT_NEAR(plant.snapshot().state.vx_mps, 3.0, 0.1);
  }
}

TEST(VehiclePlant, BrakesToAStandstillAndStaysThere) {
  const VehicleParams p;
  VehicleState s0;
  s0.vx_mps = 8.0;
  VehiclePlant plant(p, BodyModel::kFourWheel, s0);
  for (int i = 0; i < 5000; ++i) plant.step(Command{0.0, 0.0, 60.0, Gear::kDrive}, 0.002);
  const auto s = plant.snapshot();
  EXPECT_NEAR(s.state.vx_mps, 0.0, 0.02);
  EXPECT_GT(s.brake_pct, 59.0);
  // 8 m/s at ~ 4.8 m/s^2 stops within about 7 m.
  EXPECT_LT(s.state.pose.x_m, 8.0);
  EXPECT_GT(s.state.pose.x_m, 5.0);
}

TEST(VehiclePlant, ReverseGearDrivesBackwards) {
  VehiclePlant plant(VehicleParams{}, BodyModel::kFourWheel, VehicleState{});
  for (int i = 0; i < 2000; ++i) plant.step(Command{0.0, 20.0, 0.0, Gear::kReverse}, 0.002);
  EXPECT_LT(plant.snapshot().state.vx_mps, -0.5);
  EXPECT_LT(plant.snapshot().state.pose.x_m, 0.0);
}

TEST(VehiclePlant, SameInputsGiveBitIdenticalStates) {
  auto run = [] {
    VehiclePlant plant(VehicleParams{}, BodyModel::kFourWheel, VehicleState{});
    for (int i = 0; i < 5000; ++i) {
      plant.step(Command{0.3 * std::sin(i * 0.002), 60.0, 0.0, Gear::kDrive}, 0.002);
    }
    return plant.vector();
  };
  const auto a = run(), b = run();
  for (int i = 0; i < VehiclePlant::kSize; ++i) EXPECT_EQ(a(i), b(i)) << i;
}

}  // namespace autodrive::vehicle
