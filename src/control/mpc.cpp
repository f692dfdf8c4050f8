// The MPC controller: prediction models, the QP of each step solved
// warm-started behind the solver seam (qp_solver.hpp: Ipopt or qpOASES),
// the step's deadline, fallback and controlled stop.

#include "autodrive/control/mpc.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <future>
#include <optional>

#include <unsupported/Eigen/MatrixFunctions>

#include "autodrive/core/angles.hpp"
#include "autodrive/core/error.hpp"
#include "autodrive/core/validate.hpp"
#include "autodrive/vehicle/dynamic_bicycle.hpp"
#include "autodrive/vehicle/kinematic_bicycle.hpp"
#include "autodrive/vehicle/linearization.hpp"
#include "autodrive/vehicle/longitudinal.hpp"
#include "autodrive/vehicle/powertrain.hpp"

#include "mpc_qp.hpp"
#include "qp_solver.hpp"

namespace autodrive::control {

// ---------------------------------------------------------------- config
void MpcWeights::validate() const {
  const double all[] = {w_et, w_epsi, w_p, w_pdot, w_delta, w_ddelta, w_vdelta, w_v};
  const char* names[] = {"w_et", "w_epsi", "w_p", "w_pdot", "w_delta", "w_ddelta", "w_vdelta", "w_v"};
  for (int i = 0; i < 8; ++i) require::non_negative(all[i], std::string("mpc.weights.") + names[i]);
  if (sum() <= 0.0) throw Error("mpc.weights", "at least one weight must be positive");
}

MpcWeights paper_setting_1() noexcept {
  // Table 1, Setting 1 (safety): 85 % on the states.
  return MpcWeights{27.5, 27.5, 5.0, 5.0, 2.5, 2.5, 10.0, 20.0};
}

MpcWeights paper_setting_2() noexcept {
  // Table 1, Setting 2 (comfort): 62.5 % on the states.
  return MpcWeights{17.5, 17.5, 10.0, 10.0, 8.75, 8.75, 15.0, 12.5};
}

void MpcConfig::validate() const {
  weights.validate();
  require::positive(scales.cross_track_m, "mpc.scales.cross_track_m");
  require::positive(scales.heading_rad, "mpc.scales.heading_rad");
  require::positive(scales.pedal_pct, "mpc.scales.pedal_pct");
  require::positive(scales.pedal_step_pct, "mpc.scales.pedal_step_pct");
  require::positive(scales.steering_rad, "mpc.scales.steering_rad");
  require::positive(scales.steering_step_rad, "mpc.scales.steering_step_rad");
  require::positive(scales.speed_steering_mps_rad, "mpc.scales.speed_steering_mps_rad");
  require::positive(scales.speed_mps, "mpc.scales.speed_mps");
  if (horizon < 2 || horizon > 200) throw Error("mpc.horizon", "expected 2..200, got " + std::to_string(horizon));
  require::in_range(dt_s, 0.005, 1.0, "mpc.dt_s");
  require::positive(switch_speed_mps, "mpc.switch_speed_mps");
  require::in_range(max_steering_rad, 0.01, 1.2, "mpc.max_steering_rad");
  require::positive(max_steering_rate_radps, "mpc.max_steering_rate_radps");
  require::positive(max_pedal_rate_pctps, "mpc.max_pedal_rate_pctps");
  require::positive(lane_half_width_m, "mpc.lane_half_width_m");
  require::non_negative(slack_weight, "mpc.slack_weight");
  require::non_negative(slack_linear_weight, "mpc.slack_linear_weight");
  if (solver.max_iterations < 1) throw Error("mpc.solver.max_iterations", "expected >= 1");
  if (solver.max_working_set_changes < 1) throw Error("mpc.solver.max_working_set_changes", "expected >= 1");
  detail::require_backend(solver.backend, "mpc.solver.backend");
  require::positive(solver.max_cpu_time_s, "mpc.solver.max_cpu_time_s");
  require::in_range(solver.deadline_s, 0.0, 10.0, "mpc.solver.deadline_s");
  require::positive(solver.tolerance, "mpc.solver.tolerance");
  require::positive(solver.mu_init, "mpc.solver.mu_init");
  if (solver.mumps_pivot_order < 0 || solver.mumps_pivot_order > 7 || solver.mumps_pivot_order == 1) {
    throw Error("mpc.solver.mumps_pivot_order", "expected 0, 2..7 (1 = a user ordering is not supported), got " +
                                                    std::to_string(solver.mumps_pivot_order));
  }
  if (solver.max_consecutive_failures < 1) throw Error("mpc.solver.max_consecutive_failures", "expected >= 1");
  require::positive(solver.stop_decel_mps2, "mpc.solver.stop_decel_mps2");
}

const char* to_string(MpcStatus s) noexcept {
  switch (s) {
    case MpcStatus::kSolved:
      return "solved";
    case MpcStatus::kMaxIterations:
      return "max_iterations";
    case MpcStatus::kTimeout:
      return "timeout";
    case MpcStatus::kInfeasible:
      return "infeasible";
    case MpcStatus::kFailed:
      return "failed";
  }
  return "?";
}

const char* to_string(QpBackend b) noexcept {
  return b == QpBackend::kQpoases ? "qpoases" : "ipopt";
}

const char* to_string(ControlStatus s) noexcept {
  switch (s) {
    case ControlStatus::kOk:
      return "ok";
    case ControlStatus::kFallback:
      return "fallback";
    case ControlStatus::kStopping:
      return "stopping";
    case ControlStatus::kFinished:
      return "finished";
  }
  return "?";
}

namespace {

using detail::MpcProblem;
using detail::Qp;

}  // namespace

namespace detail {

double accel_gain_per_pct(const vehicle::VehicleParams& vehicle, double v) {
  return vehicle::Powertrain(vehicle).accel_per_pedal_pct(v);
}

double brake_gain_per_pct(const vehicle::VehicleParams& vehicle) {
  return vehicle.brakes.max_decel_mps2 / 100.0;
}

MpcProblem build_problem(const vehicle::VehicleParams& vehicle, const MpcConfig& config, const VehicleState& s,
                         const Command& prev, const std::vector<ReferencePoint>& ref, bool dynamic,
                         const std::vector<double>* plan_pedal, const LateralPlan* lateral_plan) {
  MpcProblem p;
  const int N = static_cast<int>(ref.size());
  const double L = vehicle.geometry.wheelbase_m, m = vehicle.inertia.mass_kg, dt = config.dt_s;
  p.weights = config.weights;
  p.scales = config.scales;
  p.max_steering_rad = std::min(config.max_steering_rad, vehicle.steering.max_angle_rad);
  p.max_steering_step_rad = config.max_steering_rate_radps * dt;
  p.max_pedal_step_pct = config.max_pedal_rate_pctps * dt;
  p.lane_half_width_m = config.lane_half_width_m;
  p.slack_weight = config.slack_weight;
  p.slack_linear_weight = config.slack_linear_weight;
  p.steering_prev_rad = s.steering_rad;
  p.pedal_prev_pct = prev.signed_pedal_pct();
  p.reference = ref;
  // Yaw references unwrapped to be continuous and near the current yaw.
  double yaw = s.pose.yaw_rad;
  for (const ReferencePoint& r : ref) {
    yaw += angle_diff(r.pose.yaw_rad, yaw);
    p.yaw_ref_unwrapped.push_back(yaw);
    p.steering_ref_rad.push_back(std::atan(L * r.steering_curvature_1pm));
  }
  const double x_yaw_unwrapped = s.pose.yaw_rad;

  // The EPS is a first-order lag (steering.time_constant_s): the model
  // carries the actual steering angle as a state and the input is the
  // commanded angle, so the plan accounts for the lag.
  const double tau = vehicle.steering.time_constant_s;
  if (!dynamic) {
    p.layout = {5, 0, 1, 2, 3};
    Eigen::VectorXd x0(5);
    x0 << s.pose.x_m, s.pose.y_m, x_yaw_unwrapped, s.vx_mps, s.steering_rad;
    p.x0 = x0;
  } else {
    using DB = vehicle::DynamicBicycle;
    p.layout = {7, DB::kX, DB::kY, DB::kYaw, DB::kVx};
    Eigen::VectorXd x0(7);
    x0 << s.vy_mps, s.vx_mps, x_yaw_unwrapped, s.yaw_rate_radps, s.pose.y_m, s.pose.x_m, s.steering_rad;
    p.x0 = x0;
  }

  const vehicle::KinematicBicycle kin(L);
  for (int k = 0; k < N; ++k) {
    const ReferencePoint& r = ref[static_cast<std::size_t>(k)];
    const double sigma = direction_sign(r.direction);
    double delta_r = p.steering_ref_rad[static_cast<std::size_t>(k)];
    const double v_r = r.v_mps;
    // The pedal's sign in the last plan picks the gain (accelerator or brake).
    double pedal_guess = 0.0;
    if (plan_pedal != nullptr && static_cast<std::size_t>(k + 1) < plan_pedal->size()) {
      pedal_guess = (*plan_pedal)[static_cast<std::size_t>(k + 1)];
    } else {
      pedal_guess = vehicle::resistance_force_n(vehicle, v_r) * sigma;  // positive: needs the accelerator
    }
    const double gain =
        pedal_guess >= 0.0 ? sigma * accel_gain_per_pct(vehicle, v_r) : sigma * brake_gain_per_pct(vehicle);
    double yaw_r = p.yaw_ref_unwrapped[static_cast<std::size_t>(k)];
    double delta_lin = delta_r;  // steering of the linearisation point
    // Continuous model x' = A x + B_delta delta + B_p p + c, with delta the
    // actual steering (a state below).
    Eigen::MatrixXd A, Bd1, Bp;
    Eigen::VectorXd f, xbar;
    if (!dynamic) {
      // Eq. (14)-(16) plus the speed: v' = gain * p - F_res(v) / m.
      using KB = vehicle::KinematicBicycle;
      const KB::State xr(r.pose.x_m, r.pose.y_m, yaw_r);
      const KB::Input ur(v_r, delta_r);
      const auto j = kin.linearize(xr, ur);
      A = Eigen::MatrixXd::Zero(4, 4);
      A.topLeftCorner<3, 3>() = j.A;
      A.block<3, 1>(0, 3) = j.B.col(KB::kV);
      A(3, 3) = -vehicle::resistance_force_derivative(vehicle, v_r) / m;
      Bd1 = Eigen::VectorXd::Zero(4);
      Bd1.topRows<3>() = j.B.col(KB::kDelta);
      Bp = Eigen::VectorXd::Zero(4);
      Bp(3) = gain;
      f = Eigen::VectorXd(4);
      f << kin.derivative(xr, ur), -vehicle::resistance_force_n(vehicle, v_r) / m;
      xbar = Eigen::Vector4d(r.pose.x_m, r.pose.y_m, yaw_r, v_r);
    } else {
      // Eq. (22)-(29), see DynamicBicycle; a = gain * p. Linearised where the
      // last plan has the van at this stage (a real-time iteration), else at
      // the reference's steady turn (not at the kinematic point v_y = l_r r:
      // at road speed the rear axle slides outwards at slip alpha_r).
      using DB = vehicle::DynamicBicycle;
      const double r_r = v_r * r.steering_curvature_1pm;
      auto model_at = [&](double yaw_rate) {
        if (config.tyres == TyreModel::kLinear) return DB(vehicle);
        const auto axles = vehicle::saturated_axles(vehicle, v_r, 0.0, v_r * yaw_rate);
        return DB(vehicle, axles[0], axles[1]);
      };
      DB dyn = model_at(r_r);
      const vehicle::SteadyTurn turn = vehicle::steady_turn(dyn, v_r, r.steering_curvature_1pm);
      delta_r = turn.steering_rad;
      p.steering_ref_rad[static_cast<std::size_t>(k)] = delta_r;
      // The van must point alpha_r into the turn for its rear axle to move
      // along the path: e_psi (eq. 30) is measured from the tangent plus alpha_r.
      yaw_r += -std::atan((turn.vy_mps - vehicle.geometry.lr_m * r_r) / std::max(v_r, 1.0));
      p.yaw_ref_unwrapped[static_cast<std::size_t>(k)] = yaw_r;
      double vy_lin = turn.vy_mps, r_lin = r_r;
      delta_lin = delta_r;
      const std::size_t planned = lateral_plan != nullptr ? lateral_plan->vy_mps.size() : 0;
      if (planned == static_cast<std::size_t>(N) && planned > 0) {
        const std::size_t j = std::min(static_cast<std::size_t>(k + 1), planned - 1);
        vy_lin = lateral_plan->vy_mps[j];
        r_lin = lateral_plan->yaw_rate_radps[j];
        delta_lin = lateral_plan->steering_rad[j];
        dyn = model_at(r_lin);
      }
      DB::State zr;
      zr << vy_lin, v_r, yaw_r, r_lin, r.pose.y_m, r.pose.x_m;
      const DB::Input ur(delta_lin, 0.0);
      const auto j = dyn.linearize(zr, ur);
      A = j.A;
      Bd1 = j.B.col(DB::kDelta);
      Bp = j.B.col(DB::kAccel) * gain;
      f = dyn.derivative(zr, ur);
      xbar = zr;
    }
    // Augment with the steering lag: delta' = (delta_cmd - delta) / tau.
    const int n = static_cast<int>(A.rows());
    Eigen::MatrixXd Aa = Eigen::MatrixXd::Zero(n + 1, n + 1);
    Aa.topLeftCorner(n, n) = A;
    Aa.block(0, n, n, 1) = Bd1;
    Aa(n, n) = -1.0 / tau;
    Eigen::MatrixXd Ba = Eigen::MatrixXd::Zero(n + 1, 3);  // [delta_cmd, p, 1]
    Ba.block(0, 1, n, 1) = Bp;
    Ba(n, 0) = 1.0 / tau;
    // Affine term of the linearisation at (xbar, delta_lin, p = 0).
    Ba.block(0, 2, n, 1) = f - A * xbar - Bd1 * delta_lin;
    // Exact zero-order hold: exp([[Aa, Ba], [0, 0]] dt).
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + 4, n + 4);
    M.topLeftCorner(n + 1, n + 1) = Aa * dt;
    M.topRightCorner(n + 1, 3) = Ba * dt;
    const Eigen::MatrixXd E = M.exp();
    detail::StageModel st;
    st.Ad = E.topLeftCorner(n + 1, n + 1);
    st.Bd = E.block(0, n + 1, n + 1, 2);
    st.cd = E.block(0, n + 3, n + 1, 1);
    p.stages.push_back(std::move(st));
  }
  return p;
}

}  // namespace detail

// ---------------------------------------------------------------- controller
struct MpcController::Impl {
  vehicle::VehicleParams vehicle;
  MpcConfig config;
  std::unique_ptr<detail::QpSolver> solver;
  MpcSolution last;
  Tracking tracking;
  // Warm start: the previous solution and its multipliers, shifted one stage.
  std::vector<double> warm_x, warm_zl, warm_zu, warm_lambda;
  bool have_warm{false};
  bool warm_dynamic{false};
  std::vector<double> plan_steering, plan_pedal;  // inputs of the last good plan, for the fallback
  std::vector<double> solved_pedal;               // of the last solution: picks the next linearisation's gains
  detail::LateralPlan lateral_plan;               // of the last solved dynamic plan
  std::size_t plan_cursor{0};
  int failures{0};
  std::atomic<std::uint64_t> solves{0};
  std::optional<std::chrono::steady_clock::time_point> host_step_start;  ///< of the next step (begin_step)
  std::uint64_t late{0};  ///< steps whose solve missed the deadline (or could not start: one was still running)
  int inflight_age{0};    ///< steps since the solve in flight was started
  double waited_ms{0.0};  ///< this step's wait for it (ControlOutput::waited_ms)
  std::chrono::steady_clock::time_point inflight_start;
  Command previous{};
  // A solve that missed its step's deadline, still running (last member: it
  // is waited for before the rest is destroyed).
  std::future<MpcSolution> inflight;

  Impl(const vehicle::VehicleParams& v, const MpcConfig& c)
      : vehicle(v), config(c), solver(detail::make_qp_solver(c.solver)) {}

  double brake_gain() const { return detail::brake_gain_per_pct(vehicle); }

  /// Waits for a late solve (before anything it reads or writes changes).
  void settle() {
    if (inflight.valid()) inflight.wait();
    if (inflight.valid()) (void)inflight.get();
  }

  /// A late solve's solution, `age` steps after the step it was made for:
  /// the plan of the fallback (shifted previous plan) from now on, `age`
  /// stages in (the fallback advances the cursor before it reads).
  void adopt(const MpcSolution& solution, int age) {
    if (solution.status != MpcStatus::kSolved || solution.pedal_pct.empty()) return;
    last = solution;
    plan_steering = solution.steering_rad;
    plan_pedal = solution.pedal_pct;
    plan_cursor = static_cast<std::size_t>(std::max(0, age - 1));
    failures = 0;
  }

  /// This step's solve within the deadline from `step_start`; none when it is
  /// late, or when an earlier step's late solve is still running (a single
  /// solver: one solve at a time).
  std::optional<MpcSolution> timed_solve(const VehicleState& s, const Command& prev,
                                         const std::vector<ReferencePoint>& ref,
                                         std::chrono::steady_clock::time_point step_start) {
    if (inflight.valid()) {
      // At most a control period after it started: on a host on a real clock
      // that has passed (no wait); a simulation stepping faster than real
      // time waits as long as a real step would have.
      const auto period =
          std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(config.dt_s));
      const auto wait_start = std::chrono::steady_clock::now();
      const bool done = inflight.wait_until(inflight_start + period) == std::future_status::ready;
      waited_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wait_start).count();
      if (!done) {
        ++late;
        ++inflight_age;
        return std::nullopt;
      }
      // Too late for its step; its iterate warm-starts this one, and a
      // solution is the plan the fallback follows, shifted by its age.
      adopt(inflight.get(), inflight_age + 1);
    }
    if (config.solver.deadline_s <= 0.0) return solve(s, prev, ref);
    inflight = std::async(std::launch::async, [this, s, prev, ref] { return solve(s, prev, ref); });
    inflight_start = std::chrono::steady_clock::now();
    inflight_age = 0;
    // After a wait for a late solve the step starts later (a simulation's stand-in for real time).
    const auto waited = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double, std::milli>(waited_ms));
    const auto until = step_start + waited +
                       std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                           std::chrono::duration<double>(config.solver.deadline_s));
    if (inflight.wait_until(until) != std::future_status::ready) {
      ++late;
      return std::nullopt;
    }
    return inflight.get();
  }

  bool use_dynamic(double speed) const {
    switch (config.model) {
      case PredictionModel::kKinematic:
        return false;
      case PredictionModel::kDynamic:
        return true;
      case PredictionModel::kAuto:
        return std::abs(speed) >= config.switch_speed_mps;
    }
    return false;
  }

  void shift_warm_start(const Qp& q) {
    const int stride = q.nu + q.nx + 1, n = q.n;
    auto shift = [&](std::vector<double>& v, int block, int total) {
      if (static_cast<int>(v.size()) != total) return;
      std::rotate(v.begin(), v.begin() + block, v.end());
      std::copy(v.end() - 2 * block, v.end() - block, v.end() - block);  // repeat the last block
    };
    shift(warm_x, stride, n);
    shift(warm_zl, stride, n);
    shift(warm_zu, stride, n);
    // Multipliers: dynamics (nx per stage), rates (nu per stage, N-1 of them), lateral (2 per stage).
    const int N = n / stride;
    if (static_cast<int>(warm_lambda.size()) == q.m) {
      std::vector<double> l = warm_lambda;
      auto shift_range = [&](int offset, int block, int count) {
        std::rotate(l.begin() + offset, l.begin() + offset + block, l.begin() + offset + block * count);
        std::copy(l.begin() + offset + block * (count - 2), l.begin() + offset + block * (count - 1),
                  l.begin() + offset + block * (count - 1));
      };
      shift_range(0, q.nx, N);
      if (N > 2) shift_range(q.nx * N, q.nu, N - 1);
      shift_range(q.nx * N + q.nu * (N - 1), 2, N);
      warm_lambda = l;
    }
  }

  MpcSolution solve(const VehicleState& s, const Command& prev, const std::vector<ReferencePoint>& ref) {
    MpcSolution out;
    ++solves;
    const bool dynamic = use_dynamic(s.vx_mps);
    out.used_dynamic_model = dynamic;
    const MpcProblem problem =
        detail::build_problem(vehicle, config, s, prev, ref, dynamic, have_warm ? &solved_pedal : nullptr,
                              have_warm && warm_dynamic && dynamic ? &lateral_plan : nullptr);
    // The condensed form solves over the inputs and slacks only (qpOASES
    // solves no other); starts and results stay in the full problem's variables.
    const bool condensed = config.solver.condensed || solver->dense_only();
    const Qp qp = detail::assemble(problem, !condensed);
    if (dynamic != warm_dynamic) have_warm = false;
    const bool warm = config.solver.warm_start && have_warm && static_cast<int>(warm_x.size()) == qp.n;
    if (warm) shift_warm_start(qp);
    // Without a previous solution, start from the reference itself: states on
    // it, the steering that follows its curvature, no pedal.
    std::vector<double> guess;
    if (!warm) {
      guess.assign(static_cast<std::size_t>(qp.n), 0.0);
      const int N = static_cast<int>(ref.size());
      for (int k = 0; k < N; ++k) {
        const ReferencePoint& r = ref[static_cast<std::size_t>(k)];
        guess[static_cast<std::size_t>(qp.u_index(k, 0))] = problem.steering_ref_rad[static_cast<std::size_t>(k)];
        const auto& L = problem.layout;
        guess[static_cast<std::size_t>(qp.x_index(k + 1, L.x))] = r.pose.x_m;
        guess[static_cast<std::size_t>(qp.x_index(k + 1, L.y))] = r.pose.y_m;
        guess[static_cast<std::size_t>(qp.x_index(k + 1, L.yaw))] =
            problem.yaw_ref_unwrapped[static_cast<std::size_t>(k)];
        guess[static_cast<std::size_t>(qp.x_index(k + 1, L.v))] = r.v_mps;
      }
    }

    detail::CondensedQp cq;
    std::vector<double> cstart, czl, czu, clambda;
    if (condensed) {
      cq = detail::condense(qp, problem);
      cstart = cq.reduce(warm ? warm_x : guess);
      if (warm) {
        czl = cq.reduce(warm_zl);
        czu = cq.reduce(warm_zu);
        if (static_cast<int>(warm_lambda.size()) == qp.m) {
          clambda.assign(warm_lambda.begin() + cq.dynamics_rows, warm_lambda.end());
        }
      }
    }
    const Qp& solved = condensed ? cq.qp : qp;
    detail::QpStart start;
    if (condensed) {
      start.x = &cstart;
      if (warm) {
        start.zl = &czl;
        start.zu = &czu;
        start.lambda = static_cast<int>(clambda.size()) == solved.m ? &clambda : nullptr;
      }
    } else {
      start.x = warm ? &warm_x : &guess;
      if (warm) {
        start.zl = &warm_zl;
        start.zu = &warm_zu;
        start.lambda = &warm_lambda;
      }
    }
    const auto t0 = std::chrono::steady_clock::now();
    detail::QpResult result = solver->solve(solved, start,
                                            std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                std::chrono::duration<double>(config.solver.max_cpu_time_s)));
    out.solve_time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    out.iterations = result.iterations;
    out.status = result.status;
    // The solution in the full problem's variables.
    std::vector<double> z, zl, zu, lambda;
    if (static_cast<int>(result.x.size()) == solved.n) {
      if (condensed) {
        z = cq.expand(result.x);
        zl.assign(static_cast<std::size_t>(qp.n), 0.0);
        zu.assign(static_cast<std::size_t>(qp.n), 0.0);
        for (std::size_t j = 0; j < cq.kept.size(); ++j) {
          zl[static_cast<std::size_t>(cq.kept[j])] = result.zl[j];
          zu[static_cast<std::size_t>(cq.kept[j])] = result.zu[j];
        }
        lambda.assign(static_cast<std::size_t>(cq.dynamics_rows), 0.0);
        lambda.insert(lambda.end(), result.lambda.begin(), result.lambda.end());
      } else {
        z = std::move(result.x);
        zl = std::move(result.zl);
        zu = std::move(result.zu);
        lambda = std::move(result.lambda);
      }
    }
    if (static_cast<int>(z.size()) != qp.n) out.status = MpcStatus::kFailed;
    if (out.status == MpcStatus::kSolved) {
      out.cost = qp.objective(z.data());
      out.cost_terms = qp.terms(z.data());
      const int N = static_cast<int>(ref.size());
      for (int k = 0; k < N; ++k) {
        out.steering_rad.push_back(z[qp.u_index(k, 0)]);
        out.pedal_pct.push_back(z[qp.u_index(k, 1)]);
        out.predicted_poses.push_back({z[qp.x_index(k + 1, problem.layout.x)], z[qp.x_index(k + 1, problem.layout.y)],
                                       wrap_angle(z[qp.x_index(k + 1, problem.layout.yaw)])});
        out.predicted_speed_mps.push_back(z[qp.x_index(k + 1, problem.layout.v)]);
      }
    }
    if (out.status == MpcStatus::kSolved) solved_pedal = out.pedal_pct;
    lateral_plan = {};
    if (out.status == MpcStatus::kSolved && dynamic) {
      const int N = static_cast<int>(ref.size());
      for (int k = 0; k < N; ++k) {
        lateral_plan.vy_mps.push_back(z[qp.x_index(k + 1, vehicle::DynamicBicycle::kVy)]);
        lateral_plan.yaw_rate_radps.push_back(z[qp.x_index(k + 1, vehicle::DynamicBicycle::kYawRate)]);
        lateral_plan.steering_rad.push_back(z[qp.x_index(k + 1, qp.nx - 1)]);  // the EPS-lag state
      }
    }
    // The next solve starts from this one's iterate: after a solution, and
    // also after a solve the time cap cut short, which still moved towards the
    // optimum (the solve continues across control steps; from scratch it would
    // time out again, as it did at standstill after a reset).
    const bool unfinished = out.status == MpcStatus::kTimeout || out.status == MpcStatus::kMaxIterations;
    const bool usable = static_cast<int>(z.size()) == qp.n &&
                        std::all_of(z.begin(), z.end(), [](double v) { return std::isfinite(v); });
    have_warm = (out.status == MpcStatus::kSolved || unfinished) && usable;
    if (have_warm) {
      warm_x = std::move(z);
      warm_zl = std::move(zl);
      warm_zu = std::move(zu);
      warm_lambda = std::move(lambda);
      warm_dynamic = dynamic;
    }
    return out;
  }
};

MpcController::MpcController(const vehicle::VehicleParams& vehicle, const MpcConfig& config) {
  vehicle.validate();
  config.validate();
  impl_ = std::make_unique<Impl>(vehicle, config);
}

MpcController::~MpcController() = default;

std::uint64_t MpcController::late_solves() const noexcept {
  return impl_->late;
}

std::uint64_t MpcController::solve_count() const noexcept {
  return impl_->solves.load();
}

const MpcSolution& MpcController::last_solution() const noexcept {
  return impl_->last;
}
const MpcConfig& MpcController::config() const noexcept {
  return impl_->config;
}

void MpcController::set_weights(const MpcWeights& w) {
  w.validate();
  impl_->settle();
  impl_->config.weights = w;
}

void MpcController::set_solver_options(const MpcSolverOptions& o) {
  MpcConfig c = impl_->config;
  c.solver = o;
  c.validate();
  impl_->settle();
  if (o.backend != impl_->config.solver.backend) {
    impl_->solver = detail::make_qp_solver(o);  // a refusal leaves the one in use
    impl_->have_warm = false;
  } else {
    impl_->solver->configure(o);
  }
  impl_->config = c;
}

void MpcController::reset() noexcept {
  try {
    impl_->settle();
  } catch (...) {  // a late solve's exception: nothing of it is kept
  }
  impl_->have_warm = false;
  impl_->tracking = Tracking{};
  impl_->plan_steering.clear();
  impl_->plan_pedal.clear();
  impl_->solved_pedal.clear();
  impl_->lateral_plan = {};
  impl_->failures = 0;
  impl_->previous = Command{};
}

void MpcController::begin_step(std::chrono::steady_clock::time_point started) noexcept {
  impl_->host_step_start = started;
}

void MpcController::new_reference() noexcept {
  // The vehicle's motion goes on: the last solution (states and inputs over
  // the horizon) is a better start than the reference of a cold solve, and
  // its shifted plan a fallback for the first steps.
  impl_->tracking = Tracking{};
}

MpcSolution MpcController::solve(const VehicleState& state, const Command& previous,
                                 const std::vector<ReferencePoint>& window) {
  impl_->settle();
  return impl_->solve(state, previous, window);
}

ControlOutput MpcController::step(const VehicleState& state, const ReferenceTrajectory& reference, double) noexcept {
  Impl& m = *impl_;
  ControlOutput out;
  const auto t0 = std::chrono::steady_clock::now();
  m.waited_ms = 0.0;
  try {
    m.tracking = reference.track(state, m.tracking);
    out.tracking = m.tracking;
    const std::vector<ReferencePoint> window = reference.window(m.tracking, m.config.horizon, m.config.dt_s);
    const Gear gear = window.front().direction == Direction::kForward ? Gear::kDrive : Gear::kReverse;
    if (m.tracking.finished) {
      out.status = ControlStatus::kFinished;
      out.command = Command{state.steering_rad, 0.0, 30.0, gear};
    } else if (const auto delta = reference.steer_before_moving(m.tracking, state)) {
      out.command = Command{*delta, 0.0, 30.0, gear};  // held on the brake; the EPS turns the wheel
    } else {
      const std::optional<MpcSolution> solved =
          m.timed_solve(state, m.previous, window, m.host_step_start.value_or(t0));
      if (solved) m.last = *solved;
      if (solved && m.last.status == MpcStatus::kSolved) {
        m.failures = 0;
        m.plan_steering = m.last.steering_rad;
        m.plan_pedal = m.last.pedal_pct;
        m.plan_cursor = 0;
        out.command = Command::from_signed_pedal(m.last.steering_rad.front(), m.last.pedal_pct.front(), gear);
      } else if (++m.failures <= m.config.solver.max_consecutive_failures && m.plan_cursor + 1 < m.plan_pedal.size()) {
        // The shifted previous plan.
        ++m.plan_cursor;
        out.status = ControlStatus::kFallback;
        out.command = Command::from_signed_pedal(m.plan_steering[m.plan_cursor], m.plan_pedal[m.plan_cursor], gear);
      } else {
        out.status = ControlStatus::kStopping;
        const double brake = std::min(100.0, m.config.solver.stop_decel_mps2 / m.brake_gain());
        out.command = Command{state.steering_rad, 0.0, std::abs(state.vx_mps) > 0.05 ? brake : 30.0, gear};
      }
    }
  } catch (...) {
    out.status = ControlStatus::kStopping;
    out.command = Command{state.steering_rad, 0.0, 30.0, m.previous.gear};
  }
  if (!out.command.is_finite()) out.command = Command{0.0, 0.0, 30.0, m.previous.gear};
  m.host_step_start.reset();
  m.previous = out.command;
  out.waited_ms = m.waited_ms;
  out.compute_time_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() - m.waited_ms;
  return out;
}

}  // namespace autodrive::control
