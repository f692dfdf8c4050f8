#include "autodrive/vehicle/dynamic_bicycle.hpp"

#include <random>

#include <gtest/gtest.h>

#include "autodrive/core/angles.hpp"
#include "autodrive/vehicle/integrator.hpp"
#include "autodrive/vehicle/longitudinal.hpp"

#include "test_support.hpp"

namespace autodrive::vehicle {
namespace {

using DB = DynamicBicycle;

struct SteadyState {
  double radius_m;
  double lat_accel_mps2;
  double vy_rear_axle_mps;
};

// Drives the model at a held speed and fixed steering until it settles.
SteadyState steady_circle(const DB& model, double v, double delta) {
  const VehicleParams& p = model.params();
  DB::State z = DB::State::Zero();
  z(DB::kVx) = v;
  auto f = [&](const DB::State& s, const DB::Input& u) { return model.derivative(s, u); };
  for (int i = 0; i < 20000; ++i) {  // 20 s at 1 ms
    // Speed hold: cancel resistance and the lateral force's drag, plus a P term.
    const double hold = resistance_force_n(p, z(DB::kVx)) / p.inertia.mass_kg + 5.0 * (v - z(DB::kVx));
    const DB::State dz0 = model.derivative(z, DB::Input(delta, 0.0));
    const double a = hold - (dz0(DB::kVx) + resistance_force_n(p, z(DB::kVx)) / p.inertia.mass_kg);
    z = rk4_step(f, z, DB::Input(delta, a), 1e-3);
  }
  const double r = z(DB::kYawRate);
  return {z(DB::kVx) / r, z(DB::kVx) * r, z(DB::kVy) - p.geometry.lr_m * r};
}

SteadyState steady_circle(const VehicleParams& p, double v, double delta) {
  return steady_circle(DB(p), v, delta);
}

}  // namespace

TEST(DynamicBicycle, JacobiansMatchCentralDifferences) {
  const VehicleParams p;
  const auto axles = saturated_axles(p, 15.0, 0.0, 6.0);
  for (const DB& model : {DB(p), DB(p, axles[0], axles[1])}) {
    SCOPED_TRACE(model.front_tyres().linear ? "linear tyres" : "saturated tyres");
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    auto f = [&](const DB::State& z, const DB::Input& u) { return model.derivative(z, u); };
    int n_checked = 0;
    // Forward at road speed, in the low-speed blend, and in reverse.
    for (double vx_lo : {5.0, 1.1, -8.0}) {
      for (int i = 0; i < 100; ++i) {
        DB::State z;
        z << 0.4 * (u01(rng) - 0.5), vx_lo + (vx_lo == 1.1 ? 1.3 : 10.0) * u01(rng), kPi * (2 * u01(rng) - 1),
            0.6 * (u01(rng) - 0.5), 10.0 * u01(rng), -5.0 * u01(rng);
        const DB::Input u(0.6 * (2 * u01(rng) - 1), 3.0 * (u01(rng) - 0.5));
        const auto a = model.linearize(z, u);
        const auto num = numeric_jacobians<6, 2>(f, z, u, 1e-7);
        const double scale_a = 1.0 + num.A.cwiseAbs().maxCoeff();
        const double scale_b = 1.0 + num.B.cwiseAbs().maxCoeff();
        EXPECT_LT((a.A - num.A).cwiseAbs().maxCoeff(), 1e-6 * scale_a)
            << "z " << z.transpose() << " u " << u.transpose() << "\nA\n"
            << a.A << "\nnum\n"
            << num.A;
        EXPECT_LT((a.B - num.B).cwiseAbs().maxCoeff(), 1e-6 * scale_b) << "z " << z.transpose();
        ++n_checked;
      }
    }
    EXPECT_EQ(n_checked, 300);
  }
}

TEST(DynamicBicycle, PaperLinearisationOnAStraightReference) {
  // On a straight, unsteered reference our Jacobian reduces to the paper's
  // eq. (23)-(29) (small angles, X, Y moved to the rear axle) except for the
  // two misprints noted in the header.
  const VehicleParams p;
  const DB model(p);
  const double vx = 15.0, m = p.inertia.mass_kg, iz = p.inertia.yaw_inertia_kgm2;
  const double cf = p.tyres.cornering_stiffness_front_npr, cr = p.tyres.cornering_stiffness_rear_npr;
  const double lf = p.geometry.lf_m, lr = p.geometry.lr_m;
  DB::State z = DB::State::Zero();
  z(DB::kVx) = vx;
  const auto j = model.linearize(z, DB::Input(0.0, 0.0));
  EXPECT_NEAR(j.A(DB::kVy, DB::kVy), -(cf + cr) / (m * vx), 1e-9);                                 // A11
  EXPECT_NEAR(j.A(DB::kVy, DB::kYawRate), -vx + (lr * cr - lf * cf) / (m * vx), 1e-9);             // A14
  EXPECT_NEAR(j.A(DB::kYawRate, DB::kVy), (lr * cr - lf * cf) / (iz * vx), 1e-9);                  // A41
  EXPECT_NEAR(j.A(DB::kYawRate, DB::kYawRate), -(lf * lf * cf + lr * lr * cr) / (iz * vx), 1e-9);  // A44
  EXPECT_NEAR(j.B(DB::kVy, DB::kDelta), cf / m, 1e-9);                                             // B2(1,1)
  EXPECT_NEAR(j.B(DB::kYawRate, DB::kDelta), lf * cf / iz, 1e-9);                                  // B2(4,1)
  EXPECT_NEAR(j.B(DB::kVx, DB::kDelta), 0.0, 1e-12);  // the paper prints 2 C_af / m
  EXPECT_NEAR(j.B(DB::kVx, DB::kAccel), 1.0, 1e-12);  // B2(2,2)
}

TEST(DynamicBicycle, AgreesWithKinematicTurnRadiusAtLowSpeed) {
  // At 3 m/s (above the blend, so the tyre model alone decides) lateral
  // accelerations are small and the slip angles tiny: R = L / tan(delta).
  const VehicleParams p;
  for (double delta : {0.1, 0.3, -0.5}) {
    const SteadyState s = steady_circle(p, 3.0, delta);
    const double r_kin = p.geometry.wheelbase_m / std::tan(delta);
    EXPECT_NEAR(s.radius_m / r_kin, 1.0, 0.01) << "delta " << delta;
    // The rear axle slides just enough to carry its share of the centripetal
    // force: alpha_r = m a_y l_f / (L C_r), a few milliradians here.
    const double alpha_r = -std::atan(s.vy_rear_axle_mps / 3.0);
    const double expected = p.inertia.mass_kg * s.lat_accel_mps2 * p.geometry.lf_m /
                            (p.geometry.wheelbase_m * p.tyres.cornering_stiffness_rear_npr);
    EXPECT_NEAR(alpha_r, expected, 0.05 * std::abs(expected)) << "delta " << delta;
  }
}

TEST(DynamicBicycle, SteadyCorneringGivesTheUndersteerGradient) {
  // delta = L / R + K a_y for a linear bicycle. Checked on a van with a clear
  // understeer (K ~ 4.4e-3) and on the e-van itself (nearly neutral, K ~
  // -1.2e-5: K a_y is only 2e-5 rad of the 0.02 rad steering here).
  //
  // The model's tyre kinematics are exact, so K a_y is not all of
  // delta - L/R. With linear tyres, R = v_x / r and a_y = v_x r, the steady
  // state gives exactly F_f cos(delta) = m a_y l_r / L and F_r = m a_y l_f / L,
  // alpha_f = delta - atan(a) with a = (v_y + l_f r) / v_x, alpha_r =
  // -atan(b) with b = (v_y - l_r r) / v_x, and L / R = a - b. So
  //   delta - L/R = alpha_f - alpha_r + (atan(a) - a) - (atan(b) - b)
  //               = K a_y + m a_y l_r / (L C_f) (1 / cos(delta) - 1)
  //                 - (a^3 - b^3) / 3 + O(angle^5),
  // second-order terms of 1e-6 rad/(m/s^2) here: 4 % of the e-van's K,
  // not negligible. They are added to K; what is left is fifth order in
  // angles below 0.012 rad (a^5 / 5 / a_y < 1e-10) plus the first-order error
  // of a and b taken from the linear slip angles (about 2e-10); the transient
  // has decayed (the slowest mode, the speed hold, has 0.2 s against 20 s).
  // Hence 1e-9 rad/(m/s^2), 1e-4 of the e-van's |K|: a kinematic response
  // (K = 0) or a sign error fails by 10^4 times that.
  for (const VehicleParams& p : {testing::understeering_van(), VehicleParams{}}) {
    const double delta = 0.02, v = 15.0;
    const SteadyState s = steady_circle(p, v, delta);
    const double k_measured = (delta - p.geometry.wheelbase_m / s.radius_m) / s.lat_accel_mps2;
    const double k = testing::understeer_gradient(p);
    const double m = p.inertia.mass_kg, wb = p.geometry.wheelbase_m, ay = s.lat_accel_mps2;
    const double alpha_f = m * ay * p.geometry.lr_m / (wb * p.tyres.cornering_stiffness_front_npr);
    const double alpha_r = m * ay * p.geometry.lf_m / (wb * p.tyres.cornering_stiffness_rear_npr);
    const double a = delta - alpha_f, b = -alpha_r;
    const double second_order = alpha_f / ay * (1.0 / std::cos(delta) - 1.0) - (a * a * a - b * b * b) / (3.0 * ay);
    EXPECT_NEAR(k_measured, k + second_order, 1e-9) << "K " << k << ", second-order terms " << second_order;
  }
}

TEST(DynamicBicycle, SaturatedAxlesAreLinearAtSmallSlipAndBoundedByTheirLoads) {
  const VehicleParams p;
  const double m = p.inertia.mass_kg, g = p.resistance.gravity_mps2, mu = p.tyres.friction_coefficient;
  const auto straight = saturated_axles(p, 15.0, 0.0, 0.0);
  const auto turning = saturated_axles(p, 15.0, 0.0, 7.0);
  for (int a = 0; a < 2; ++a) {
    const double c = a == 0 ? p.tyres.cornering_stiffness_front_npr : p.tyres.cornering_stiffness_rear_npr;
    EXPECT_NEAR(straight[a].slope_npr(0.0), c, 1e-9 * c);
    EXPECT_NEAR(straight[a].force_n(1e-4), c * 1e-4, 1e-6 * c);
    // The turn moves load outwards: the slope falls sooner, the limit stays
    // mu times the axle load; and the force never passes the limit.
    EXPECT_LT(turning[a].force_n(0.05), straight[a].force_n(0.05));
    EXPECT_NEAR(turning[a].capacity_n(), straight[a].capacity_n(), 1e-9 * straight[a].capacity_n());
    EXPECT_LT(turning[a].force_n(1.0), turning[a].capacity_n());
    for (double f : {-0.9, -0.3, 0.2, 0.7}) {
      const double force = f * turning[a].capacity_n();
      EXPECT_NEAR(turning[a].force_n(turning[a].slip_for_force_rad(force)), force, 1e-6 * std::abs(force));
    }
  }
  EXPECT_NEAR(straight[0].capacity_n() + straight[1].capacity_n(), mu * m * g * std::cos(p.resistance.grade_rad),
              1e-6 * m * g);
  EXPECT_TRUE(std::isinf(AxleTyres::linear_axle(1e5).capacity_n()));
}

TEST(DynamicBicycle, SteadyTurnIsWhereTheModelSettles) {
  // steady_turn's steering, held on the model, gives the requested circle,
  // within 1 %, with the predicted rear-axle slip: linear tyres (the
  // understeering van) and the saturated e-van up to 7.5 m/s^2 at 60 km/h.
  const VehicleParams p;
  const double v = 60.0 / 3.6;
  for (double ay : {2.0, 5.0, 7.5}) {
    const double kappa = ay / (v * v);
    const auto axles = saturated_axles(p, v, 0.0, ay);
    for (const DB& model : {DB(testing::understeering_van()), DB(p, axles[0], axles[1])}) {
      SCOPED_TRACE(std::string(model.front_tyres().linear ? "linear" : "saturated") + " a_y " + std::to_string(ay));
      const SteadyTurn turn = steady_turn(model, v, kappa);
      const SteadyState s = steady_circle(model, v, turn.steering_rad);
      EXPECT_NEAR(s.radius_m * kappa, 1.0, 0.01);
      // Within 2 % (steady_turn neglects the front force's cos(delta) and its
      // share of the longitudinal balance).
      const double vy_rear = turn.vy_mps - model.params().geometry.lr_m * v * kappa;
      EXPECT_NEAR(s.vy_rear_axle_mps, vy_rear, 0.02 * std::abs(vy_rear) + 1e-3);
    }
  }
  // Below 1 m/s: the kinematic values.
  const SteadyTurn slow = steady_turn(DB(p), 0.5, 0.1);
  EXPECT_NEAR(slow.steering_rad, std::atan(p.geometry.wheelbase_m * 0.1), 1e-12);
}

TEST(DynamicBicycle, WellDefinedAtStandstillAndInReverse) {
  const VehicleParams p;
  const DB model(p);
  for (double vx : {0.0, 1e-9, -1e-9, 0.5, -0.5}) {
    DB::State z = DB::State::Zero();
    z(DB::kVx) = vx;
    z(DB::kYawRate) = 0.05;
    const DB::State dz = model.derivative(z, DB::Input(0.5, 1.0));
    EXPECT_TRUE(dz.allFinite()) << "vx " << vx;
    EXPECT_TRUE(model.linearize(z, DB::Input(0.5, 1.0)).A.allFinite());
  }
  // Reversing straight at 4 m/s with a lateral disturbance: the tyres damp it.
  DB::State z = DB::State::Zero();
  z(DB::kVx) = -4.0;
  z(DB::kVy) = 0.3;
  auto f = [&](const DB::State& s, const DB::Input& u) { return model.derivative(s, u); };
  for (int i = 0; i < 3000; ++i) {
    const double hold = resistance_force_n(p, z(DB::kVx)) / p.inertia.mass_kg;
    z = rk4_step(f, z, DB::Input(0.0, hold), 1e-3);
  }
  EXPECT_LT(std::abs(z(DB::kVy)), 1e-3);
  EXPECT_LT(std::abs(z(DB::kYawRate)), 1e-3);
  EXPECT_NEAR(z(DB::kVx), -4.0, 0.05);
}

}  // namespace autodrive::vehicle
