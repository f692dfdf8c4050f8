#pragma once
// Dynamic bicycle with linear tyres, eq. (17)-(21) of the seed paper, and its
// linearisation, eq. (22)-(29).

#include <Eigen/Core>

#include "autodrive/vehicle/linearization.hpp"
#include "autodrive/vehicle/params.hpp"

namespace autodrive::vehicle {

/// State z = [v_y, v_x, psi, psi_dot, Y, X] in the paper's order (eq. 22):
/// lateral velocity of the centre of mass and longitudinal velocity (body
/// frame), yaw, yaw rate, and the map position. Unlike eq. (20)-(21), which
/// place X, Y at the centre of mass, our X, Y are the rear-axle centre, the
/// reference point of the planner and the kinematic model; so the rear axle's
/// lateral velocity v_y - l_r psi_dot enters eq. (20)-(21).
/// Input u = [delta, a]: road-wheel steering angle, and the traction (or, when
/// negative, braking) force per unit mass a = F_x / m, the paper's
/// p = 2 C_t (N_f + N_r) / m.
///
/// The model keeps the exact kinematics the paper linearises away: slip angles
/// alpha = -atan(v_lat / |v_long|) in each tyre's frame (valid in reverse),
/// lateral forces C alpha projected through cos(delta) and sin(delta), and the
/// resistances of eq. (8). Differences from the paper's print: eq. (17) has
/// -m v_x psi where the yaw *rate* belongs; eq. (18) adds the front lateral
/// force C_af(...) to the longitudinal balance unprojected, where physics has
/// -F_yf sin(delta); so A2(2,1) of eq. (23) should read psi_dot - ..., and
/// B2(2,1) is -(F_yf cos(delta) + sin(delta) dF_yf/ddelta) / m, zero on a
/// straight reference, not 2 C_af / m.
///
/// Below low_speed the lateral states relax to the kinematic values (see
/// LowSpeedBlendParams), so the model is well defined at v_x = 0.
class DynamicBicycle {
 public:
  static constexpr int kStates = 6;
  static constexpr int kInputs = 2;
  enum StateIndex { kVy = 0, kVx = 1, kYaw = 2, kYawRate = 3, kY = 4, kX = 5 };
  enum InputIndex { kDelta = 0, kAccel = 1 };
  using State = Eigen::Matrix<double, kStates, 1>;
  using Input = Eigen::Matrix<double, kInputs, 1>;

  explicit DynamicBicycle(const VehicleParams& params) noexcept : p_(params) {}

  State derivative(const State& z, const Input& u) const noexcept;

  /// Analytic A = df/dz, B = df/du (eq. 22-29 generalised as described above).
  Jacobians<kStates, kInputs> linearize(const State& z, const Input& u) const noexcept;

  const VehicleParams& params() const noexcept { return p_; }

 private:
  VehicleParams p_;
};

}  // namespace autodrive::vehicle
