#pragma once
// Dynamic bicycle, eq. (17)-(21) of the seed paper, and its linearisation,
// eq. (22)-(29): linear tyres (eq. 4) by default, or saturating axles
// (saturated_axles) for the MPC's road-speed model.

#include <array>

#include <Eigen/Core>

#include "autodrive/vehicle/linearization.hpp"
#include "autodrive/vehicle/params.hpp"
#include "autodrive/vehicle/tyre.hpp"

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

  /// Linear tyres, eq. (4), with the params' cornering stiffnesses.
  explicit DynamicBicycle(const VehicleParams& params) noexcept
      : p_(params),
        front_(AxleTyres::linear_axle(params.tyres.cornering_stiffness_front_npr)),
        rear_(AxleTyres::linear_axle(params.tyres.cornering_stiffness_rear_npr)) {}
  /// Given axle tyres (e.g. saturated_axles), in place of eq. (4).
  DynamicBicycle(const VehicleParams& params, const AxleTyres& front, const AxleTyres& rear) noexcept
      : p_(params), front_(front), rear_(rear) {}

  State derivative(const State& z, const Input& u) const noexcept;

  /// Analytic A = df/dz, B = df/du (eq. 22-29 generalised as described above).
  Jacobians<kStates, kInputs> linearize(const State& z, const Input& u) const noexcept;

  const VehicleParams& params() const noexcept { return p_; }
  const AxleTyres& front_tyres() const noexcept { return front_; }
  const AxleTyres& rear_tyres() const noexcept { return rear_; }

 private:
  VehicleParams p_;
  AxleTyres front_, rear_;
};

/// The axles of FourWheelModel lumped for the bicycle at speed `vx_mps`,
/// longitudinal acceleration `ax_mps2` and lateral acceleration `ay_mps2`:
/// each tyre saturates (tanh) at mu times its load after the longitudinal
/// (eq. 6-7) and lateral load transfer, so the axle's slope falls as a turn
/// tightens and its capacity is less than mu times the axle load.
std::array<AxleTyres, 2> saturated_axles(const VehicleParams& p, double vx_mps, double ax_mps2,
                                         double ay_mps2) noexcept;

/// Steady cornering of the bicycle driving forward at `vx_mps` on a path of
/// curvature `curvature_1pm` (yaw rate v kappa): the lateral velocity of the
/// centre of mass and the road-wheel angle at which both axles give the
/// lateral force the turn needs (moments about the centre of mass balanced;
/// demands beyond an axle's capacity are clamped, see slip_for_force_rad).
/// With linear tyres this is the textbook understeer relation; below 1 m/s
/// it returns the kinematic values (l_r psi_dot, atan(L kappa)).
struct SteadyTurn {
  double vy_mps{0.0};
  double steering_rad{0.0};
};
SteadyTurn steady_turn(const DynamicBicycle& model, double vx_mps, double curvature_1pm) noexcept;

}  // namespace autodrive::vehicle
