#include "autodrive/vehicle/longitudinal.hpp"

#include <gtest/gtest.h>

#include "autodrive/vehicle/integrator.hpp"

#include "test_support.hpp"

namespace autodrive::vehicle {

TEST(Longitudinal, LoadTransferSumsToWeight) {
  const VehicleParams p;
  const double mg = p.inertia.mass_kg * p.resistance.gravity_mps2;
  for (double v : {0.0, 10.0, 30.0, -5.0}) {
    for (double a : {-8.0, 0.0, 3.0}) {
      const WheelLoads w = wheel_loads(p, v, a);
      EXPECT_NEAR(2.0 * (w.front_n + w.rear_n), mg, 1e-9 * mg) << "v " << v << " a " << a;
    }
  }
  // Static split by the axle distances (eq. 6-7 at rest).
  const WheelLoads s = wheel_loads(p, 0.0, 0.0);
  EXPECT_NEAR(s.front_n / s.rear_n, p.geometry.lr_m / p.geometry.lf_m, 1e-12);
  // Accelerating moves m h a / L from the front axle to the rear one.
  const WheelLoads acc = wheel_loads(p, 0.0, 2.0);
  const double shift = p.inertia.mass_kg * p.geometry.cg_height_m * 2.0 / p.geometry.wheelbase_m;
  EXPECT_NEAR(2.0 * (s.front_n - acc.front_n), shift, 1e-9);
  EXPECT_NEAR(2.0 * (acc.rear_n - s.rear_n), shift, 1e-9);
}

TEST(Longitudinal, GradeReducesTheNormalLoadToMgCosTheta) {
  VehicleParams p;
  p.resistance.grade_rad = 0.1;
  const WheelLoads w = wheel_loads(p, 5.0, 0.0);
  const double mg = p.inertia.mass_kg * p.resistance.gravity_mps2;
  EXPECT_NEAR(2.0 * (w.front_n + w.rear_n), mg * std::cos(0.1), 1e-9 * mg);
  // Uphill the grade's weight component adds to the resistance: m g sin(theta).
  VehicleParams flat;
  EXPECT_NEAR(resistance_force_n(p, 5.0) - resistance_force_n(flat, 5.0),
              mg * std::sin(0.1) - flat.resistance.rolling_coefficient * mg * (1.0 - std::cos(0.1)), 1e-9);
}

TEST(Longitudinal, CoastDownFollowsDragAndRollingResistance) {
  // m dv/dt = -(a + b v^2) with a = C_t m g, b = rho C_d A / 2 has the closed
  // form v(t) = sqrt(a/b) tan(atan(v0 sqrt(b/a)) - sqrt(a b) t / m).
  const VehicleParams p;
  const double m = p.inertia.mass_kg;
  const double a = p.resistance.rolling_coefficient * m * p.resistance.gravity_mps2;
  const double b = 0.5 * p.resistance.air_density_kgpm3 * p.resistance.drag_coefficient * p.resistance.frontal_area_m2;
  const double v0 = 25.0;
  using V = Eigen::Matrix<double, 1, 1>;
  V v(v0);
  const double dt = 0.01;
  for (int k = 1; k <= 3000; ++k) {
    v = rk4_step([&](const V& x, double) { return V(longitudinal_accel_mps2(p, 0.0, x(0))); }, v, 0.0, dt);
    const double t = k * dt;
    const double exact = std::sqrt(a / b) * std::tan(std::atan(v0 * std::sqrt(b / a)) - std::sqrt(a * b) * t / m);
    ASSERT_NEAR(v(0), exact, 1e-7 * v0) << "t = " << t;
  }
  // 30 s of coasting from 90 km/h loses about a third of the speed for a van.
  EXPECT_GT(v(0), 12.0);
  EXPECT_LT(v(0), 20.0);
}

TEST(Longitudinal, RollingResistanceVanishesAtStandstill) {
  const VehicleParams p;
  EXPECT_EQ(resistance_force_n(p, 0.0), 0.0);
  EXPECT_EQ(longitudinal_accel_mps2(p, 0.0, 0.0), 0.0);
  EXPECT_GT(resistance_force_n(p, 0.05), 0.0);
  EXPECT_LT(resistance_force_n(p, -0.05), 0.0);
}

TEST(Longitudinal, ResistanceDerivativeMatchesFiniteDifference) {
  const VehicleParams p;
  for (double v : {-12.0, -0.05, 0.03, 0.5, 7.0, 30.0}) {
    const double h = 1e-6;
    const double fd = (resistance_force_n(p, v + h) - resistance_force_n(p, v - h)) / (2 * h);
    EXPECT_NEAR(resistance_force_derivative(p, v), fd, 1e-4 * (1.0 + std::abs(fd))) << "v " << v;
  }
}

}  // namespace autodrive::vehicle
