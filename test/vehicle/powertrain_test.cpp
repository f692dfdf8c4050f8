#include "autodrive/vehicle/powertrain.hpp"

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "autodrive/vehicle/integrator.hpp"
#include "autodrive/vehicle/longitudinal.hpp"

namespace autodrive::vehicle {

TEST(Powertrain, TorqueCurveHasTorqueThenPowerLimit) {
  const VehicleParams p;
  const Powertrain pt(p);
  EXPECT_DOUBLE_EQ(pt.available_torque_nm(0.0), p.powertrain.max_torque_nm);
  const double base = p.powertrain.rated_power_w / p.powertrain.max_torque_nm;
  EXPECT_DOUBLE_EQ(pt.available_torque_nm(0.5 * base), p.powertrain.max_torque_nm);
  EXPECT_NEAR(pt.available_torque_nm(2.0 * base) * 2.0 * base, p.powertrain.rated_power_w, 1e-6);
  EXPECT_EQ(pt.available_torque_nm(p.powertrain.max_motor_speed_radps + 1.0), 0.0);
  for (double v = 0.0; v < 45.0; v += 0.5) {
    const PowertrainOutput o = pt.evaluate(100.0, 0.0, Gear::kDrive, v);
    EXPECT_LE(o.motor_power_w, p.powertrain.rated_power_w * (1 + 1e-12)) << v;
    EXPECT_GE(o.drive_force_n, 0.0);
  }
}

TEST(Powertrain, GearSelectsTheDirection) {
  const Powertrain pt(VehicleParams{});
  EXPECT_GT(pt.evaluate(50.0, 0.0, Gear::kDrive, 1.0).drive_force_n, 0.0);
  EXPECT_LT(pt.evaluate(50.0, 0.0, Gear::kReverse, -1.0).drive_force_n, 0.0);
  EXPECT_EQ(pt.evaluate(50.0, 0.0, Gear::kNeutral, 1.0).drive_force_n, 0.0);
  EXPECT_EQ(pt.evaluate(50.0, 0.0, Gear::kPark, 0.0).drive_force_n, 0.0);
}

TEST(Powertrain, BrakingRegeneratesFirstThenUsesFrictionBrakes) {
  const VehicleParams p;
  const Powertrain pt(p);
  const double m = p.inertia.mass_kg;
  // Light braking at 10 m/s: all by regeneration, the battery charges.
  const PowertrainOutput light = pt.evaluate(0.0, 10.0, Gear::kDrive, 10.0);
  const double demand_light = 0.10 * p.brakes.max_decel_mps2 * m;
  EXPECT_NEAR(-light.drive_force_n, demand_light, 1e-6);
  EXPECT_EQ(light.friction_brake_force_n, 0.0);
  EXPECT_LT(light.motor_power_w, 0.0);
  EXPECT_LT(light.battery_power_w, p.battery.auxiliary_power_w);
  // Hard braking: regeneration up to the blend limit, friction the rest.
  const PowertrainOutput hard = pt.evaluate(0.0, 80.0, Gear::kDrive, 10.0);
  const double demand_hard = 0.80 * p.brakes.max_decel_mps2 * m;
  EXPECT_NEAR(-hard.drive_force_n, p.brakes.regen_blend_max_decel_mps2 * m, 1e-6);
  EXPECT_NEAR(-hard.drive_force_n + hard.friction_brake_force_n, demand_hard, 1e-6);
  // At high speed the battery's charge power caps regeneration.
  const PowertrainOutput fast = pt.evaluate(0.0, 80.0, Gear::kDrive, 35.0);
  EXPECT_NEAR(-fast.motor_power_w * p.powertrain.motor_efficiency, p.powertrain.max_regen_power_w, 1e-6);
  // Reversing: regeneration still opposes the motion.
  EXPECT_GT(pt.evaluate(0.0, 10.0, Gear::kReverse, -3.0).drive_force_n, 0.0);
}

TEST(Powertrain, BatteryEnergyIsTheIntegralOfMotorPowerAndMatchesTheEnergyBalance) {
  // Straight run: 12 s of full accelerator then 10 s of 20 % braking. The
  // battery counter (integrated with the state by RK4) must equal the
  // trapezoidal integral of the electrical power, and while motoring the
  // electrical energy must equal (kinetic energy + work against resistance)
  // / (motor and drivetrain efficiency) + auxiliaries.
  VehicleParams p;
  const Powertrain pt(p);
  const double m = p.inertia.mass_kg, dt = 1e-3;
  using X = Eigen::Vector3d;  // v, energy_wh, resistance work_j
  auto f = [&](const X& x, const Eigen::Vector2d& pedals) {
    const PowertrainOutput o = pt.evaluate(pedals(0), pedals(1), Gear::kDrive, x(0));
    const double force = o.drive_force_n - o.friction_brake_force_n * motion_sign(p, x(0));
    return X(longitudinal_accel_mps2(p, force, x(0)), o.battery_power_w / 3600.0, resistance_force_n(p, x(0)) * x(0));
  };
  X x = X::Zero();
  double trapezoid_wh = 0.0;
  double e_motoring_wh = 0.0, ke_motoring_j = 0.0, work_motoring_j = 0.0;
  for (int k = 0; k < 22000; ++k) {
    const Eigen::Vector2d pedals = k < 12000 ? Eigen::Vector2d(100.0, 0.0) : Eigen::Vector2d(0.0, 20.0);
    const double p0 = pt.evaluate(pedals(0), pedals(1), Gear::kDrive, x(0)).battery_power_w;
    x = rk4_step(f, x, pedals, dt);
    const double p1 = pt.evaluate(pedals(0), pedals(1), Gear::kDrive, x(0)).battery_power_w;
    trapezoid_wh += 0.5 * (p0 + p1) * dt / 3600.0;
    if (k == 11999) {
      e_motoring_wh = x(1);
      ke_motoring_j = 0.5 * m * x(0) * x(0);
      work_motoring_j = x(2);
    }
  }
  EXPECT_NEAR(x(1), trapezoid_wh, 1e-4 * std::abs(trapezoid_wh) + 1e-6);
  const double eta = p.powertrain.motor_efficiency * p.powertrain.drivetrain_efficiency;
  const double expected_wh =
      (ke_motoring_j + work_motoring_j) / eta / 3600.0 + p.battery.auxiliary_power_w * 12.0 / 3600.0;
  EXPECT_NEAR(e_motoring_wh, expected_wh, 1e-3 * expected_wh);
  // Braking recovered energy: the counter went down.
  EXPECT_LT(x(1), e_motoring_wh);
  EXPECT_GT(e_motoring_wh, 50.0);  // ~ 0-80 km/h in a 1.46 t van
}

TEST(Battery, DrawsAndClamps) {
  BatteryParams bp;
  bp.capacity_wh = 100.0;
  bp.initial_soc = 0.5;
  Battery b(bp);
  b.draw(3600.0, 10.0);  // 10 Wh
  EXPECT_NEAR(b.energy_wh(), 40.0, 1e-12);
  EXPECT_NEAR(b.soc(), 0.4, 1e-12);
  b.draw(-3600.0 * 100.0, 3600.0);
  EXPECT_DOUBLE_EQ(b.energy_wh(), 100.0);
  EXPECT_NEAR(b.used_wh(), 10.0 - 100.0 * 3600.0, 1e-6);
}

}  // namespace autodrive::vehicle
