#include "autodrive/vehicle/four_wheel.hpp"

#include <gtest/gtest.h>

#include "autodrive/core/angles.hpp"
#include "autodrive/vehicle/dynamic_bicycle.hpp"
#include "autodrive/vehicle/integrator.hpp"
#include "autodrive/vehicle/longitudinal.hpp"

#include "test_support.hpp"

namespace autodrive::vehicle {
namespace {

using FW = FourWheelModel;

struct Steady {
  FW::State x;
  FW::Input u;
};

// Rear-wheel drive at a held speed with fixed steering until it settles.
Steady steady_circle(const VehicleParams& p, double v, double delta) {
  const FW model(p);
  FW::State x = FW::State::Zero();
  x(FW::kVx) = v;
  FW::Input u;
  u.steering_rad = delta;
  auto f = [&](const FW::State& s, const FW::Input& in) { return model.derivative(s, in); };
  for (int i = 0; i < 20000; ++i) {
    const double drive = resistance_force_n(p, x(FW::kVx)) + p.inertia.mass_kg * 5.0 * (v - x(FW::kVx));
    // Add what the steered front tyres' lateral forces take from the x balance.
    const auto wf = model.wheel_forces(x, u);
    const double front_drag =
        -(wf[0].lateral_n * std::sin(wf[0].steer_rad) + wf[1].lateral_n * std::sin(wf[1].steer_rad));
    const double total = drive - front_drag - p.inertia.mass_kg * x(FW::kVy) * x(FW::kYawRate);
    u.wheel_force_n = {0.0, 0.0, 0.5 * total, 0.5 * total};
    x = rk4_step(f, x, u, 1e-3);
  }
  return {x, u};
}

}  // namespace

TEST(FourWheel, AckermannWheelsRollAboutTheRearAxleCentre) {
  const VehicleParams p;
  const FW model(p);
  const double delta = 0.4;
  const auto a = model.ackermann_angles(delta);
  EXPECT_GT(a[0], delta);  // inner (left) wheel steers more in a left turn
  EXPECT_LT(a[1], delta);
  const double R = p.geometry.wheelbase_m / std::tan(delta);
  EXPECT_NEAR(std::tan(a[0]), p.geometry.wheelbase_m / (R - 0.5 * p.geometry.track_front_m), 1e-12);
  EXPECT_NEAR(std::tan(a[1]), p.geometry.wheelbase_m / (R + 0.5 * p.geometry.track_front_m), 1e-12);
  const auto z = model.ackermann_angles(0.0);
  EXPECT_EQ(z[0], 0.0);
  EXPECT_EQ(z[1], 0.0);
}

TEST(FourWheel, AgreesWithKinematicTurnRadiusAtLowSpeed) {
  const VehicleParams p;
  for (double delta : {0.1, 0.3, -0.55}) {
    const Steady s = steady_circle(p, 3.0, delta);
    const double radius = s.x(FW::kVx) / s.x(FW::kYawRate);
    EXPECT_NEAR(radius / (p.geometry.wheelbase_m / std::tan(delta)), 1.0, 0.01) << "delta " << delta;
  }
}

TEST(FourWheel, SteadyCorneringGivesTheUndersteerGradientAtSmallLateralAcceleration) {
  // In the linear range (a_y ~ 0.4 m/s^2) the four-wheel model must behave as
  // the linear bicycle: delta = L / R + K a_y, within 5 % of K (the tanh
  // saturation and the Ackermann angles add small second-order terms).
  const VehicleParams p = testing::understeering_van();
  const double delta = 0.01;
  const Steady s = steady_circle(p, 10.0, delta);
  const double r = s.x(FW::kYawRate), v = s.x(FW::kVx);
  const double k_measured = (delta - p.geometry.wheelbase_m * r / v) / (v * r);
  EXPECT_NEAR(k_measured, testing::understeer_gradient(p), 0.05 * testing::understeer_gradient(p));
}

TEST(FourWheel, TheSaturatedBicycleRunsOutOfGripWhereTheVanDoes) {
  // What the MPC's dynamic model (TyreModel::kSaturated) rests on: held on the
  // same steering at 60 km/h, the four-wheel van's lateral acceleration levels
  // off near its limit (8.3-8.5 m/s^2 here), and so does the bicycle with
  // saturated_axles: both stay below mu g, since the bicycle's axle limits add
  // up to mu m g (SaturatedAxlesAreLinearAtSmallSlipAndBoundedByTheirLoads) and
  // the van's wheels are bounded by their friction circles. The linear bicycle
  // of eq. (4) does not level off: at 0.12 rad its steady state,
  // a_y = v^2 delta / (L + K v^2) = 13.5 m/s^2, lies beyond mu g.
  //
  // The bicycle levels off higher than the van (measured 8.6 % and 12.4 % at
  // 0.08 and 0.12 rad) because it leaves out two things the van has: the
  // rear drive force's share of each rear tyre's friction circle, and the
  // load that drive force moves to the rear axle (the tyres' longitudinal
  // force, which in the turn also balances m v_y r, not just the resistance).
  // Given both (`completed` below), the bicycle must match the van within what
  // is left: each wheel's own slip angle. Those differ from the axle's by the
  // Ackermann angles (T/2 delta^2 / L = 0.005 rad at 0.12 rad) and by the
  // track's r T/2 in each wheel's speed (2.4 % at r = 0.5 rad/s), against
  // slip angles of about 0.1 rad: at most 5 % of the slip, and a saturating
  // tyre's force F tanh(C alpha / F) changes by at most the same fraction
  // (x sech^2(x) / tanh(x) <= 1). Hence 5 %.
  const VehicleParams p;
  const double v = 60.0 / 3.6, mu_g = p.tyres.friction_coefficient * p.resistance.gravity_mps2;
  for (double delta : {0.03, 0.08, 0.12}) {
    const Steady s = steady_circle(p, v, delta);
    const double ay = s.x(FW::kVx) * s.x(FW::kYawRate);
    auto bicycle_ay = [&](const DynamicBicycle& model) {
      DynamicBicycle::State z = DynamicBicycle::State::Zero();
      z(DynamicBicycle::kVx) = v;
      auto f = [&](const DynamicBicycle::State& x, const DynamicBicycle::Input& u) { return model.derivative(x, u); };
      for (int i = 0; i < 20000; ++i) {
        const DynamicBicycle::State dz = model.derivative(z, DynamicBicycle::Input(delta, 0.0));
        const double hold = 5.0 * (v - z(DynamicBicycle::kVx)) - dz(DynamicBicycle::kVx);
        z = rk4_step(f, z, DynamicBicycle::Input(delta, hold), 1e-3);
      }
      return z(DynamicBicycle::kVx) * z(DynamicBicycle::kYawRate);
    };
    const auto axles = saturated_axles(p, v, 0.0, ay);
    const double saturated = bicycle_ay(DynamicBicycle(p, axles[0], axles[1]));
    const double linear = bicycle_ay(DynamicBicycle(p));
    // The bicycle completed with the van's longitudinal load transfer and the
    // rear wheels' friction circles (their drive force as the van clamps it).
    double fx_sum = 0.0;
    for (double f : s.u.wheel_force_n) fx_sum += f;
    auto completed_axles =
        saturated_axles(p, v, (fx_sum - resistance_force_n(p, s.x(FW::kVx))) / p.inertia.mass_kg, ay);
    auto circle = [](double f_max, double fx) {
      const double used = std::min(std::abs(fx), f_max);
      return std::sqrt(f_max * f_max - used * used);
    };
    completed_axles[1].f_max_left_n = circle(completed_axles[1].f_max_left_n, s.u.wheel_force_n[kRearLeft]);
    completed_axles[1].f_max_right_n = circle(completed_axles[1].f_max_right_n, s.u.wheel_force_n[kRearRight]);
    const double completed = bicycle_ay(DynamicBicycle(p, completed_axles[0], completed_axles[1]));
    SCOPED_TRACE("delta " + std::to_string(delta) + ": four-wheel " + std::to_string(ay) + " m/s^2, saturated " +
                 std::to_string(saturated) + ", completed " + std::to_string(completed) + ", linear " +
                 std::to_string(linear));
    EXPECT_LT(ay, mu_g);
    EXPECT_LT(saturated, mu_g);
    EXPECT_NEAR(completed, ay, 0.05 * ay);
    if (delta > 0.1) {
      EXPECT_GT(linear, mu_g);
    }
  }
}

TEST(FourWheel, NormalLoadsSumToWeightAndShiftOutwardInATurn) {
  const VehicleParams p;
  const FW model(p);
  const Steady s = steady_circle(p, 8.0, 0.15);  // left turn, a_y ~ 2.9 m/s^2
  const auto wf = model.wheel_forces(s.x, s.u);
  double sum = 0.0;
  for (const auto& w : wf) sum += w.normal_n;
  EXPECT_NEAR(sum, p.inertia.mass_kg * p.resistance.gravity_mps2, 1e-6 * sum);
  EXPECT_GT(wf[kFrontRight].normal_n, wf[kFrontLeft].normal_n);
  EXPECT_GT(wf[kRearRight].normal_n, wf[kRearLeft].normal_n);
  // Lateral transfer per axle = half of m a_y h / track.
  const double ay = s.x(FW::kVx) * s.x(FW::kYawRate);
  EXPECT_NEAR(wf[kRearRight].normal_n - wf[kRearLeft].normal_n,
              p.inertia.mass_kg * ay * p.geometry.cg_height_m / p.geometry.track_rear_m, 1e-6);
  // Lateral forces balance the centripetal force.
  double fy = 0.0;
  for (const auto& w : wf) fy += w.lateral_n * std::cos(w.steer_rad) + w.longitudinal_n * std::sin(w.steer_rad);
  EXPECT_NEAR(fy, p.inertia.mass_kg * ay, 0.01 * p.inertia.mass_kg * ay);
}

TEST(FourWheel, TyreForcesNeverExceedTheFrictionCircle) {
  const VehicleParams p;
  const FW model(p);
  FW::State x = FW::State::Zero();
  x(FW::kVx) = 25.0;
  x(FW::kVy) = -3.0;
  x(FW::kYawRate) = 0.8;
  FW::Input u;
  u.steering_rad = 0.5;
  u.wheel_force_n = {0.0, 0.0, 8000.0, 8000.0};
  for (const auto& w : model.wheel_forces(x, u)) {
    const double mu_n = p.tyres.friction_coefficient * w.normal_n;
    EXPECT_LE(std::hypot(w.longitudinal_n, w.lateral_n), mu_n * (1.0 + 1e-9));
  }
}

TEST(FourWheel, MirrorSymmetricAndFiniteAtStandstill) {
  const VehicleParams p;
  const FW model(p);
  FW::State x = FW::State::Zero();
  x(FW::kVx) = 12.0;
  FW::Input left, right;
  left.steering_rad = 0.2;
  right.steering_rad = -0.2;
  const FW::State dl = model.derivative(x, left), dr = model.derivative(x, right);
  EXPECT_NEAR(dl(FW::kYawRate), -dr(FW::kYawRate), 1e-9);
  EXPECT_NEAR(dl(FW::kVy), -dr(FW::kVy), 1e-9);
  EXPECT_NEAR(dl(FW::kVx), dr(FW::kVx), 1e-9);
  for (double vx : {0.0, 1e-12, -0.3}) {
    x(FW::kVx) = vx;
    EXPECT_TRUE(model.derivative(x, left).allFinite()) << vx;
  }
}

}  // namespace autodrive::vehicle
