#pragma once
// The MPC's quadratic program (private to the control module; tests include
// it to compare with independent solutions). Built anew every step from the
// linearised, discretised prediction model along the reference window.

#include <array>
#include <vector>

#include <Eigen/Core>

#include "autodrive/control/mpc.hpp"

namespace autodrive::control::detail {

/// x_{k+1} = Ad x_k + Bd u_k + cd, u = [delta, signed pedal %].
struct StageModel {
  Eigen::MatrixXd Ad;
  Eigen::MatrixXd Bd;
  Eigen::VectorXd cd;
};

/// Index of quantities in the prediction model's state.
struct StateLayout {
  int nx{4};
  int x{0}, y{1}, yaw{2}, v{3};
};

/// Everything that defines one MPC problem, before assembly.
struct MpcProblem {
  StateLayout layout;
  Eigen::VectorXd x0;             ///< current state in the model's coordinates
  double steering_prev_rad{0.0};  ///< the input applied in the last period
  double pedal_prev_pct{0.0};
  std::vector<StageModel> stages;         ///< N stages
  std::vector<ReferencePoint> reference;  ///< N points; reference[k] belongs to x_{k+1}
  std::vector<double> yaw_ref_unwrapped;
  std::vector<double> steering_ref_rad;  ///< atan(L kappa), for the linearised v*delta term
  MpcWeights weights;
  MpcScales scales;
  double max_steering_rad{0.6};
  double max_steering_step_rad{0.06};
  double max_pedal_step_pct{20.0};
  double lane_half_width_m{1.0};
  double slack_weight{1000.0};
  double slack_linear_weight{100.0};
};

/// One squared term of the objective: weight * (a . z - b)^2.
struct Residual {
  std::vector<std::pair<int, double>> a;
  double b{0.0};
  double weight{0.0};
  int term{0};  ///< 0..7 in the order of eq. (30), 8 = slack
};

/// The assembled QP: min sum residuals + linear' z s.t. g_l <= J z <= g_u,
/// x_l <= z <= x_u. Variables per stage k: [u_k (2), x_{k+1} (nx), s_{k+1}].
struct Qp {
  int n{0};
  int m{0};
  int nu{2};
  int nx{4};
  std::vector<double> x_l, x_u, g_l, g_u;
  std::vector<int> jac_row, jac_col;
  std::vector<double> jac_val;
  std::vector<int> hess_row, hess_col;  ///< lower triangle
  std::vector<double> hess_val;
  std::vector<double> linear;
  std::vector<Residual> residuals;
  /// The soft bounds' slack variables: each >= 0 (no upper bound), in the
  /// objective only as linear[i] s + its own square, in rows only with a
  /// negative coefficient (a row's bound loosened by it).
  std::vector<int> slacks;

  int stage_base(int k) const noexcept { return k * (nu + nx + 1); }
  int u_index(int k, int i) const noexcept { return stage_base(k) + i; }
  int x_index(int k1, int i) const noexcept { return stage_base(k1 - 1) + nu + i; }  ///< state x_{k1}, k1 >= 1
  int s_index(int k1) const noexcept { return stage_base(k1 - 1) + nu + nx; }

  double objective(const double* z) const noexcept;
  void gradient(const double* z, double* grad) const noexcept;
  std::array<double, 9> terms(const double* z) const noexcept;
};

/// `hessian`: also fill the Hessian (not needed for a QP that is condensed).
Qp assemble(const MpcProblem& p, bool hessian = true);
/// Fills q's Hessian (2 sum w a a', lower triangle) from its residuals.
void hessian_from_residuals(Qp& q);

/// The same QP with the states eliminated through the dynamics (x = M u + m,
/// the condensed form): variables [u_k (nu), s_{k+1}] per stage, the
/// dynamics rows dropped (the full QP's first nx N rows), the other rows and
/// every residual rewritten over them; the objective at y equals the full
/// one at z = expand(y). Smaller (3 instead of nu + nx + 1 variables per
/// stage) but denser: a state depends on every earlier input.
struct CondensedQp {
  Qp qp;
  int dynamics_rows{0};
  Eigen::MatrixXd T;  ///< z = T y + t
  Eigen::VectorXd t;
  std::vector<int> kept;  ///< full index of each y variable

  std::vector<double> expand(const std::vector<double>& y) const;
  /// The y entries of a full vector (u and s; states dropped).
  std::vector<double> reduce(const std::vector<double>& z) const;
};

CondensedQp condense(const Qp& full, const MpcProblem& p);

/// The lateral states x_1 .. x_N of the last plan of the dynamic model.
struct LateralPlan {
  std::vector<double> vy_mps, yaw_rate_radps, steering_rad;
};

/// Linearises and discretises the prediction model along the reference
/// window (exact zero-order hold of the affine model, with the EPS lag as a
/// state). `plan_pedal` (the last plan's pedal, may be null) picks the
/// accelerator or brake gain per stage. With saturating tyres the dynamic
/// model is linearised where `lateral_plan` (may be null) predicted the van
/// one step later, else at the reference's steady turn.
MpcProblem build_problem(const vehicle::VehicleParams& vehicle, const MpcConfig& config, const VehicleState& state,
                         const Command& previous, const std::vector<ReferencePoint>& window, bool dynamic,
                         const std::vector<double>* plan_pedal, const LateralPlan* lateral_plan = nullptr);

/// Accelerator gain [m/s^2 per %] at a speed (from the torque curve) and brake gain.
double accel_gain_per_pct(const vehicle::VehicleParams& vehicle, double speed_mps);
double brake_gain_per_pct(const vehicle::VehicleParams& vehicle);

}  // namespace autodrive::control::detail
