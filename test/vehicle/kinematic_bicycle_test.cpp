#include "autodrive/vehicle/kinematic_bicycle.hpp"

#include <random>

#include <gtest/gtest.h>

#include "autodrive/core/angles.hpp"
#include "autodrive/vehicle/integrator.hpp"

namespace autodrive::vehicle {

using KB = KinematicBicycle;

TEST(KinematicBicycle, JacobiansMatchCentralDifferences) {
  const KB model(2.472);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> yaw(-kPi, kPi), v(-5.0, 15.0), d(-0.6, 0.6);
  auto f = [&](const KB::State& x, const KB::Input& u) { return model.derivative(x, u); };
  for (int i = 0; i < 200; ++i) {
    const KB::State x(3.0, -1.0, yaw(rng));
    const KB::Input u(v(rng), d(rng));
    const auto a = model.linearize(x, u);
    const auto n = numeric_jacobians<3, 2>(f, x, u);
    EXPECT_LT((a.A - n.A).cwiseAbs().maxCoeff(), 1e-6) << "A at " << x.transpose() << " / " << u.transpose();
    EXPECT_LT((a.B - n.B).cwiseAbs().maxCoeff(), 1e-6) << "B at " << x.transpose() << " / " << u.transpose();
  }
  // The paper prints A1(3,3) = 1: the yaw rate does not depend on the yaw.
  EXPECT_EQ(model.linearize(KB::State(0, 0, 0.3), KB::Input(5, 0.1)).A(2, 2), 0.0);
}

TEST(KinematicBicycle, ConstantSteeringDrivesACircleOfRadiusLOverTanDelta) {
  const double L = 2.472, delta = 0.35, v = 2.0;
  const KB model(L);
  const double r = L / std::tan(delta);
  KB::State x(0, 0, 0);
  const double period = kTwoPi * r / v;
  const int n = 20000;
  double max_radius_error = 0.0;
  for (int i = 0; i < n; ++i) {
    x = rk4_step([&](const KB::State& s, const KB::Input& u) { return model.derivative(s, u); }, x, KB::Input(v, delta),
                 period / n);
    // Centre of the circle is (0, r) for a left turn from the origin heading +x.
    max_radius_error = std::max(max_radius_error, std::abs(std::hypot(x(0), x(1) - r) - r));
  }
  EXPECT_LT(max_radius_error, 1e-9);
  EXPECT_NEAR(x(0), 0.0, 1e-9);
  EXPECT_NEAR(x(1), 0.0, 1e-9);
}

TEST(KinematicBicycle, ReversingWithLeftLockTurnsClockwise) {
  const KB model(2.472);
  const KB::State dx = model.derivative(KB::State(0, 0, 0), KB::Input(-1.0, 0.3));
  EXPECT_LT(dx(0), 0.0);
  EXPECT_LT(dx(2), 0.0);
}

TEST(Linearization, ZeroOrderHoldOfTheKinematicModel) {
  // For A = 0 the ZOH model is Ad = I, Bd = B dt; with A nilpotent (A^2 = 0
  // here) it is exactly Ad = I + A dt, Bd = B dt + A B dt^2 / 2.
  const KB model(2.472);
  const auto j = model.linearize(KB::State(0, 0, 0.4), KB::Input(3.0, 0.1));
  const double dt = 0.1;
  const auto d = discretize_zoh(j, dt);
  const Eigen::Matrix3d ad = Eigen::Matrix3d::Identity() + j.A * dt;
  const Eigen::Matrix<double, 3, 2> bd = j.B * dt + j.A * j.B * dt * dt / 2.0;
  EXPECT_LT((d.Ad - ad).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((d.Bd - bd).cwiseAbs().maxCoeff(), 1e-12);
}

}  // namespace autodrive::vehicle
