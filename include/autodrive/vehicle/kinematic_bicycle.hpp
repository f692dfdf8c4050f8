#pragma once
// Kinematic bicycle of the seed paper, eq. (5), and its linearisation,
// eq. (14)-(16). Reference point: the rear-axle centre.

#include <Eigen/Core>

#include "autodrive/vehicle/linearization.hpp"

namespace autodrive::vehicle {

class KinematicBicycle {
 public:
  static constexpr int kStates = 3;
  static constexpr int kInputs = 2;
  enum StateIndex { kX = 0, kY = 1, kYaw = 2 };
  enum InputIndex { kV = 0, kDelta = 1 };
  using State = Eigen::Matrix<double, kStates, 1>;  ///< [x_m, y_m, yaw_rad] of the rear axle
  using Input = Eigen::Matrix<double, kInputs, 1>;  ///< [v_mps (signed), delta_rad]

  explicit KinematicBicycle(double wheelbase_m) noexcept : wheelbase_m_(wheelbase_m) {}

  /// Eq. (5): [v cos(psi), v sin(psi), v tan(delta) / L]. (The paper prints
  /// tan(delta / L); the yaw rate of a bicycle is v tan(delta) / L.)
  State derivative(const State& x, const Input& u) const noexcept;

  /// Eq. (14)-(16), derived here: A = df/dx, B = df/du at (x, u).
  /// The paper's print differs in two places: A1(3,3) is 1 there but 0 here
  /// (the yaw rate does not depend on the yaw); B1(3,1) is tan(delta_r)/L at
  /// the reference steering, and B1(3,2) = v_r / (L cos^2 delta_r).
  Jacobians<kStates, kInputs> linearize(const State& x, const Input& u) const noexcept;

  double wheelbase_m() const noexcept { return wheelbase_m_; }

 private:
  double wheelbase_m_;
};

}  // namespace autodrive::vehicle
