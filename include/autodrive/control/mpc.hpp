#pragma once
// Time-varying linearised MPC of the seed paper (sec. 4): the 8-weight cost
// of eq. (30), hard input and rate constraints and a soft cross-track
// constraint (eq. 31), solved every control period over the next N reference
// points by Ipopt (the paper's solver) or qpOASES (MpcSolverOptions::backend).
// The solvers stay behind a pimpl (src/control/mpc.cpp, qp_solver.hpp).

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "autodrive/control/controller.hpp"
#include "autodrive/vehicle/params.hpp"

namespace autodrive::control {

/// The eight weights of eq. (30), in percent as the paper gives them (Table 1).
struct MpcWeights {
  double w_et{27.5};      ///< cross-track error
  double w_epsi{27.5};    ///< heading error
  double w_p{5.0};        ///< pedal
  double w_pdot{5.0};     ///< pedal rate
  double w_delta{2.5};    ///< steering angle
  double w_ddelta{2.5};   ///< steering change
  double w_vdelta{10.0};  ///< speed x steering
  double w_v{20.0};       ///< speed error

  /// Throws autodrive::Error if a weight is negative or not finite, or all are zero.
  void validate() const;
  double sum() const noexcept { return w_et + w_epsi + w_p + w_pdot + w_delta + w_ddelta + w_vdelta + w_v; }
};

/// Setting 1 (safety) and 2 (comfort) of the paper's Table 1 as its text
/// describes them; pairs the text does not split are split evenly.
MpcWeights paper_setting_1() noexcept;
MpcWeights paper_setting_2() noexcept;

/// The magnitudes at which each term of eq. (30) costs its full weight, so
/// that the terms are dimensionless and a percentage means what the paper
/// says: J = sum_k sum_i (w_i / 100) (term_i / scale_i)^2.
struct MpcScales {
  /// Chosen by closed-loop trials (straight line, 1 m offset, 2 m/s): 1 m
  /// converges sluggishly (1 m -> 0.15 m in 22 s), 0.25 m overshoots by 18 %,
  /// 0.35 m converges without overshoot (1 m -> 0.03 m in 8 s).
  double cross_track_m{0.35};
  double heading_rad{0.1};
  double pedal_pct{100.0};
  double pedal_step_pct{10.0};     ///< pedal change per step
  double steering_rad{0.6};        ///< about full lock
  double steering_step_rad{0.06};  ///< steering change per step (EPS rate x period)
  double speed_steering_mps_rad{1.0};
  double speed_mps{1.0};
};

enum class PredictionModel {
  kKinematic,  ///< eq. (14)-(16) with a speed state (parking speeds, forward and reverse)
  kDynamic,    ///< eq. (22)-(29) (road speeds, forward)
  kAuto,       ///< kinematic below switch_speed, dynamic above
};

/// Tyres of the dynamic prediction model. Either way the model is
/// linearised where the last plan put the van (a real-time iteration), else at
/// the reference's steady turn (vehicle::steady_turn), and e_psi is measured
/// from the heading of that turn (the path's tangent plus the rear slip).
enum class TyreModel {
  kLinear,  ///< eq. (4): F = C alpha, as in the seed paper
  /// Each tyre saturating at mu times its load (vehicle::saturated_axles), so
  /// the slopes fall where the tyres near their limit. Measured on
  /// dlc_mpc_60, 20 seeds: 20 pass the course, 0 with kLinear.
  kSaturated,
};

/// How Ipopt updates its barrier parameter mu.
enum class MuStrategy {
  kMonotone,  ///< Fiacco-McCormick: mu starts at mu_init and decreases monotonically
  /// Ipopt's adaptive rule with the quality-function oracle: mu follows the
  /// complementarity of the iterate. Measured here (bench mpc --compare-config):
  /// about 40 % fewer iterations than monotone from the shifted warm start.
  kAdaptive,
};

/// The solver of each step's QP.
enum class QpBackend {
  kIpopt,  ///< interior point (the paper's solver), sparse or condensed form
  /// qpOASES's online active-set method on the condensed, dense form,
  /// hot-started from the last working set (when the build has it: qpoases_available()).
  kQpoases,
};
const char* to_string(QpBackend b) noexcept;
/// Whether this build has the qpOASES backend (CMake found qpOASES).
bool qpoases_available() noexcept;

struct MpcSolverOptions {
  QpBackend backend{QpBackend::kIpopt};
  int max_iterations{100};  ///< Ipopt's
  /// qpOASES's working-set changes per solve (its iterations; the wall-clock cap holds too).
  int max_working_set_changes{500};
  double max_cpu_time_s{0.05};  ///< wall-clock cap per solve: half the 100 ms period
  /// The control step's hard deadline (wall clock from the step's start, the
  /// host's when it says (Controller::begin_step), else step()'s; 0:
  /// none, the step waits for its solve, as a deterministic run does). The
  /// cap above is checked between Ipopt's iterations, so one stalled
  /// iteration overruns it; with a deadline the solve runs on its own thread,
  /// and a step whose solve is late drives the shifted previous plan (a
  /// fallback) while the solve finishes; its iterate warm-starts the next.
  double deadline_s{0.0};
  double tolerance{1e-8};
  MuStrategy mu_strategy{MuStrategy::kAdaptive};
  double mu_init{1e-4};  ///< monotone warm starts (measured: about half the time of a cold start)
  bool warm_start{true};
  int max_consecutive_failures{3};  ///< then a controlled stop
  int mumps_mem_percent{10};        ///< MUMPS work-space reserve (Ipopt's default is 1000)
  /// MUMPS fill-reducing ordering (Ipopt's mumps_pivot_order: 0 AMD, 2 AMF,
  /// 3 SCOTCH, 4 PORD, 5 METIS, 6 QAMD, 7 automatic). Measured here: AMD cuts
  /// the closed loop's median solve by about a fifth against 7 (README).
  int mumps_pivot_order{0};
  int print_level{0};    ///< Ipopt's print_level (0 = silent)
  bool mehrotra{false};  ///< Ipopt's mehrotra_algorithm (predictor-corrector for convex QPs)
  /// Solve the condensed QP (states eliminated through the dynamics: 3
  /// variables per stage instead of 7-10, denser) instead of the sparse one.
  bool condensed{false};
  double stop_decel_mps2{2.5};
  /// Any other Ipopt option by its name (https://coin-or.github.io/Ipopt/OPTIONS.html),
  /// applied after the ones above on every solve, so it wins over them. A value
  /// that reads as an integer or a number is passed as one; an option Ipopt does
  /// not know, or a value of the wrong type, throws when the controller is made.
  std::map<std::string, std::string> ipopt;
};

struct MpcConfig {
  MpcWeights weights;
  MpcScales scales;
  PredictionModel model{PredictionModel::kAuto};
  double switch_speed_mps{5.0};
  TyreModel tyres{TyreModel::kSaturated};  ///< of the dynamic model
  int horizon{30};                         ///< N: reference points ahead (the paper uses 20-40)
  double dt_s{0.1};                        ///< control period and prediction step
  double max_steering_rad{0.6};
  double max_steering_rate_radps{0.6};
  double max_pedal_rate_pctps{200.0};
  double lane_half_width_m{1.0};      ///< soft bound on |cross-track error|
  double slack_weight{1000.0};        ///< quadratic penalty on the bound's violation [1/m^2]
  double slack_linear_weight{100.0};  ///< linear penalty [1/m], makes the soft bound exact while feasible
  MpcSolverOptions solver;

  /// Throws autodrive::Error naming the field.
  void validate() const;
};

enum class MpcStatus { kSolved, kMaxIterations, kTimeout, kInfeasible, kFailed };
const char* to_string(MpcStatus s) noexcept;

/// One solve, for logging and display.
struct MpcSolution {
  MpcStatus status{MpcStatus::kFailed};
  int iterations{0};
  double solve_time_ms{0.0};
  double cost{0.0};
  /// Cost by term in the order of eq. (30): et, epsi, p, pdot, delta, ddelta, vdelta, v; then slack.
  std::array<double, 9> cost_terms{};
  std::vector<Pose2> predicted_poses;  ///< x_1 .. x_N, rear axle
  std::vector<double> predicted_speed_mps;
  std::vector<double> steering_rad;  ///< u_0 .. u_{N-1}
  std::vector<double> pedal_pct;     ///< signed: + accelerator, - brake
  bool used_dynamic_model{false};
};

class MpcController final : public Controller {
 public:
  /// Throws autodrive::Error for an invalid config or vehicle.
  MpcController(const vehicle::VehicleParams& vehicle, const MpcConfig& config);
  ~MpcController() override;
  MpcController(const MpcController&) = delete;
  MpcController& operator=(const MpcController&) = delete;

  ControlOutput step(const VehicleState& state, const ReferenceTrajectory& reference, double t_s) noexcept override;
  void reset() noexcept override;
  void new_reference() noexcept override;
  void begin_step(std::chrono::steady_clock::time_point started) noexcept override;
  std::string name() const override { return "mpc"; }

  /// The last solve (also when it failed).
  const MpcSolution& last_solution() const noexcept;
  /// Solves since construction: step() does not solve while the van is held
  /// on the brake (the wheel turning before a segment, the end reached).
  std::uint64_t solve_count() const noexcept;
  /// Steps whose solve missed MpcSolverOptions::deadline_s.
  std::uint64_t late_solves() const noexcept;
  const MpcConfig& config() const noexcept;
  /// Weights may change at run time (e.g. dynamic_reconfigure); validated.
  void set_weights(const MpcWeights& w);
  /// Solver options may change at run time too (fault injection, tuning); validated.
  void set_solver_options(const MpcSolverOptions& o);

  /// Solves once for a given state, previous command and reference window,
  /// without touching the controller's tracking state (tests, benchmarks).
  MpcSolution solve(const VehicleState& state, const Command& previous, const std::vector<ReferencePoint>& window);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace autodrive::control
