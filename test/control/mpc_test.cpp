#include "autodrive/control/mpc.hpp"

#include <algorithm>
#include <tuple>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "autodrive/core/error.hpp"
#include "autodrive/map/route.hpp"

#include "closed_loop.hpp"
#include "control/mpc_qp.hpp"

namespace autodrive::control {
using testing::run_closed_loop;
using testing::straight_path;

namespace {
// Tests do not depend on the machine's speed: a generous per-solve cap (the
// 50 ms default is the benchmark's business, not a unit test's).
MpcConfig test_config() {
  MpcConfig c;
  c.solver.max_cpu_time_s = 2.0;
  return c;
}

// A gentle S-bend at 2 m/s with the van 0.4 m off the path: a small problem
// in which the soft corridor and the input bounds stay inactive.
struct SmallCase {
  vehicle::VehicleParams vehicle;
  MpcConfig config;
  VehicleState state;
  std::vector<ReferencePoint> window;
};

SmallCase small_case(int horizon) {
  SmallCase c;
  c.config = test_config();
  c.config.horizon = horizon;
  c.config.model = PredictionModel::kKinematic;
  std::vector<Pose2> poses;
  std::vector<Direction> dirs;
  for (double x = 0.0; x <= 30.0; x += 0.1) {
    const double y = 0.5 * std::sin(x / 5.0);
    poses.push_back({x, y, std::atan(0.1 * std::cos(x / 5.0))});
    dirs.push_back(Direction::kForward);
  }
  SpeedProfileConfig sp;
  sp.max_speed_mps = 2.0;
  sp.min_speed_mps = 2.0;
  const ReferenceTrajectory ref(Path::from_poses(poses, dirs), sp);
  c.state.pose = {1.0, 0.5, 0.05};
  c.state.vx_mps = 2.0;
  c.window = ref.window(ref.track(c.state, Tracking{}), horizon, c.config.dt_s);
  return c;
}

// Independent solution of the equality-constrained QP (all inequalities
// dropped): the KKT system [H A'; A 0] [z; nu] = [-g; b], solved densely.
Eigen::VectorXd kkt_solution(const detail::Qp& q) {
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(q.n, q.n);
  for (std::size_t k = 0; k < q.hess_val.size(); ++k) {
    H(q.hess_row[k], q.hess_col[k]) += q.hess_val[k];
    if (q.hess_row[k] != q.hess_col[k]) H(q.hess_col[k], q.hess_row[k]) += q.hess_val[k];
  }
  Eigen::VectorXd g(q.n);
  std::vector<double> zero(static_cast<std::size_t>(q.n), 0.0);
  q.gradient(zero.data(), g.data());
  std::vector<int> eq_rows;
  for (int i = 0; i < q.m; ++i) {
    if (q.g_l[static_cast<std::size_t>(i)] == q.g_u[static_cast<std::size_t>(i)]) eq_rows.push_back(i);
  }
  // Equality rows, plus slack = 0 (the slacks appear only in the dropped inequalities).
  const int stages = q.n / (q.nu + q.nx + 1);
  const int me = static_cast<int>(eq_rows.size()) + stages;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(me, q.n);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(me);
  for (std::size_t r = 0; r < eq_rows.size(); ++r) b(static_cast<int>(r)) = q.g_l[static_cast<std::size_t>(eq_rows[r])];
  for (int k = 1; k <= stages; ++k) A(static_cast<int>(eq_rows.size()) + k - 1, q.s_index(k)) = 1.0;
  for (std::size_t k = 0; k < q.jac_val.size(); ++k) {
    const auto it = std::find(eq_rows.begin(), eq_rows.end(), q.jac_row[k]);
    if (it != eq_rows.end()) A(static_cast<int>(it - eq_rows.begin()), q.jac_col[k]) += q.jac_val[k];
  }
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(q.n + me, q.n + me);
  K.topLeftCorner(q.n, q.n) = H;
  K.topRightCorner(q.n, me) = A.transpose();
  K.bottomLeftCorner(me, q.n) = A;
  Eigen::VectorXd rhs(q.n + me);
  rhs << -g, b;
  return K.fullPivLu().solve(rhs).head(q.n);
}
}  // namespace

TEST(Mpc, IpoptMatchesAnIndependentKktSolutionAndMeetsItsConstraints) {
  for (int horizon : {5, 20}) {
    SmallCase c = small_case(horizon);
    MpcController mpc(c.vehicle, c.config);
    const MpcSolution sol = mpc.solve(c.state, Command{c.state.steering_rad, 5.0, 0.0, Gear::kDrive}, c.window);
    ASSERT_EQ(sol.status, MpcStatus::kSolved);
    const detail::MpcProblem problem = detail::build_problem(
        c.vehicle, c.config, c.state, Command{c.state.steering_rad, 5.0, 0.0, Gear::kDrive}, c.window, false, nullptr);
    const detail::Qp qp = detail::assemble(problem);
    const Eigen::VectorXd z = kkt_solution(qp);
    // The independent optimum: same inputs and the same cost.
    for (int k = 0; k < horizon; ++k) {
      EXPECT_NEAR(sol.steering_rad[static_cast<std::size_t>(k)], z(qp.u_index(k, 0)), 1e-5)
          << "N " << horizon << " k " << k;
      EXPECT_NEAR(sol.pedal_pct[static_cast<std::size_t>(k)], z(qp.u_index(k, 1)), 1e-3)
          << "N " << horizon << " k " << k;
    }
    EXPECT_NEAR(sol.cost, qp.objective(z.data()), 1e-6 * std::max(1.0, std::abs(sol.cost)));
    // Constraints of eq. (31) hold for the Ipopt solution.
    double prev_d = c.state.steering_rad, prev_p = 5.0;
    for (int k = 0; k < horizon; ++k) {
      const double d = sol.steering_rad[static_cast<std::size_t>(k)], p = sol.pedal_pct[static_cast<std::size_t>(k)];
      EXPECT_LE(std::abs(d), c.config.max_steering_rad + 1e-7);
      EXPECT_LE(std::abs(p), 100.0 + 1e-6);
      EXPECT_LE(std::abs(d - prev_d), c.config.max_steering_rate_radps * c.config.dt_s + 1e-7);
      EXPECT_LE(std::abs(p - prev_p), c.config.max_pedal_rate_pctps * c.config.dt_s + 1e-6);
      prev_d = d;
      prev_p = p;
    }
  }
}

TEST(Mpc, ActiveBoundsAreRespectedWhenTheReferenceAsksForMore) {
  // A sharp turn demands more than full lock and the EPS rate: the hard
  // constraints must bind, not be violated.
  const vehicle::VehicleParams p;
  MpcConfig cfg = test_config();
  cfg.model = PredictionModel::kKinematic;
  MpcController mpc(p, cfg);
  std::vector<Pose2> poses;
  std::vector<Direction> dirs;
  for (double a = 0.0; a < 3.0; a += 0.02) {  // radius 2 m, tighter than the van can turn
    poses.push_back({2.0 * std::sin(a), 2.0 * (1 - std::cos(a)), a});
    dirs.push_back(Direction::kForward);
  }
  SpeedProfileConfig sp;
  sp.max_speed_mps = 1.0;
  const ReferenceTrajectory ref(Path::from_poses(poses, dirs), sp);
  VehicleState s;
  s.vx_mps = 1.0;
  const MpcSolution sol = mpc.solve(s, Command{}, ref.window(ref.track(s, Tracking{}), 30, 0.1));
  ASSERT_EQ(sol.status, MpcStatus::kSolved);
  double prev = 0.0, max_delta = 0.0;
  for (double d : sol.steering_rad) {
    EXPECT_LE(std::abs(d), cfg.max_steering_rad + 1e-7);
    EXPECT_LE(std::abs(d - prev), cfg.max_steering_rate_radps * cfg.dt_s + 1e-7);
    max_delta = std::max(max_delta, std::abs(d));
    prev = d;
  }
  EXPECT_GT(max_delta, cfg.max_steering_rad - 1e-3);  // the lock binds
}

TEST(Mpc, TheCondensedFormSolvesTheSameProblem) {
  // solver.condensed eliminates the states: the same optimum, cold and warm
  // (the second solve starts from the first's shifted solution), with the
  // kinematic model (bounds binding in a turn tighter than the lock) and
  // the dynamic model at road speed.
  const vehicle::VehicleParams p;
  std::vector<Pose2> poses;
  std::vector<Direction> dirs;
  for (double a = 0.0; a < 3.0; a += 0.02) {
    poses.push_back({2.0 * std::sin(a), 2.0 * (1 - std::cos(a)), a});
    dirs.push_back(Direction::kForward);
  }
  SpeedProfileConfig sp;
  sp.max_speed_mps = 1.0;
  const ReferenceTrajectory tight(Path::from_poses(poses, dirs), sp);
  poses.clear();
  dirs.clear();
  for (double x = 0.0; x <= 200.0; x += 0.2) {
    poses.push_back({x, 2.0 * std::sin(x / 30.0), std::atan(2.0 / 30.0 * std::cos(x / 30.0))});
    dirs.push_back(Direction::kForward);
  }
  sp.max_speed_mps = 12.0;
  sp.min_speed_mps = 12.0;
  const ReferenceTrajectory road(Path::from_poses(poses, dirs), sp);
  for (bool dynamic : {false, true}) {
    MpcConfig cfg = test_config();
    cfg.model = dynamic ? PredictionModel::kDynamic : PredictionModel::kKinematic;
    MpcConfig ccfg = cfg;
    ccfg.solver.condensed = true;
    MpcController sparse(p, cfg), condensed(p, ccfg);
    const ReferenceTrajectory& ref = dynamic ? road : tight;
    VehicleState s;
    s.vx_mps = dynamic ? 12.0 : 1.0;
    s.pose.y_m = 0.3;
    for (int step = 0; step < 2; ++step) {
      const auto window = ref.window(ref.track(s, Tracking{}), 30, 0.1);
      const MpcSolution a = sparse.solve(s, Command{}, window), b = condensed.solve(s, Command{}, window);
      ASSERT_EQ(a.status, MpcStatus::kSolved);
      ASSERT_EQ(b.status, MpcStatus::kSolved);
      EXPECT_NEAR(a.cost, b.cost, 1e-6 * std::max(1.0, std::abs(a.cost))) << dynamic << " step " << step;
      ASSERT_EQ(a.steering_rad.size(), b.steering_rad.size());
      for (std::size_t k = 0; k < a.steering_rad.size(); ++k) {
        EXPECT_NEAR(a.steering_rad[k], b.steering_rad[k], 1e-5) << dynamic << " k " << k;
        EXPECT_NEAR(a.pedal_pct[k], b.pedal_pct[k], 1e-3) << dynamic << " k " << k;
        EXPECT_NEAR(a.predicted_poses[k].x_m, b.predicted_poses[k].x_m, 1e-5) << dynamic << " k " << k;
        EXPECT_NEAR(a.predicted_poses[k].y_m, b.predicted_poses[k].y_m, 1e-5) << dynamic << " k " << k;
      }
      s.pose.x_m += 0.1 * s.vx_mps;  // one period on
    }
  }
}

TEST(Mpc, ClosedLoopConvergesOntoAStraightLineForwardAndInReverse) {
  // From 1 m beside a straight path at 2 m/s, against the four-wheel plant
  // (not the MPC's model). Bounds: within 5 cm after 30 s of the 40 m path
  // and no overshoot to the other side beyond 5 cm (5 % of the offset).
  const vehicle::VehicleParams p;
  for (Direction dir : {Direction::kForward, Direction::kReverse}) {
    MpcConfig cfg = test_config();
    cfg.model = PredictionModel::kKinematic;
    MpcController mpc(p, cfg);
    const auto tr = testing::run_one_metre_offset(mpc, p, dir);
    EXPECT_TRUE(tr.finished) << static_cast<int>(dir);
    EXPECT_LT(std::abs(tr.final_pose.y_m), 0.05);
    EXPECT_LT(std::abs(tr.final_pose.x_m - direction_sign(dir) * 40.0), 0.3);
    EXPECT_GT(testing::overshoot_m(tr), -0.05) << "overshoot, direction " << static_cast<int>(dir);
    EXPECT_LT(std::abs(tr.final_speed), 0.1);
    for (ControlStatus st : tr.status) EXPECT_NE(st, ControlStatus::kStopping);
  }
}

TEST(Mpc, SettingOneTracksTighterAndSettingTwoIsSmootherOnTheRouteLoop) {
  // The paper's Figs. 11-13 on the first 60 s of the route loop at 10 km/h:
  // Setting 1 (safety) has the lower RMS cross-track error, Setting 2
  // (comfort) the lower peak lateral acceleration.
  const vehicle::VehicleParams p;
  const map::Route route = map::load_route(std::string(AUTODRIVE_SOURCE_DIR) + "/maps/route_loop.route.yaml");
  const ReferenceTrajectory ref = ReferenceTrajectory::constant_speed(route.to_path(), route.reference_speed_mps);
  VehicleState s0;
  s0.pose = {route.points[0].x_m, route.points[0].y_m, 0.0};
  s0.vx_mps = route.reference_speed_mps;
  double rms[2], peak_ay[2];
  for (int i = 0; i < 2; ++i) {
    MpcConfig cfg = test_config();
    cfg.weights = i == 0 ? paper_setting_1() : paper_setting_2();
    MpcController mpc(p, cfg);
    const auto tr = run_closed_loop(mpc, ref, p, s0, 60.0);
    rms[i] = tr.rms(tr.cross_track);
    peak_ay[i] = tr.max_abs(tr.lat_accel);
    std::printf("setting %d: rms cross-track %.3f m, max %.3f m, peak lateral acceleration %.3f m/s^2\n", i + 1, rms[i],
                tr.max_abs(tr.cross_track), peak_ay[i]);
  }
  EXPECT_LT(rms[0], rms[1]);
  EXPECT_LT(peak_ay[1], peak_ay[0]);
}

// The kinematic MPC closing the loop on the four-wheel plant along a straight
// line at 2 m/s, starting 0.5 m off it; step(k) is control step k.
struct StraightLoop {
  vehicle::VehicleParams p;
  MpcConfig cfg = [] {
    MpcConfig c = test_config();
    c.model = PredictionModel::kKinematic;
    return c;
  }();
  MpcController mpc{p, cfg};
  ReferenceTrajectory ref{straight_path(60.0, Direction::kForward), [] {
                            SpeedProfileConfig sp;
                            sp.max_speed_mps = 2.0;
                            return sp;
                          }()};
  vehicle::VehiclePlant plant{p, vehicle::BodyModel::kFourWheel, [] {
                                VehicleState s0;
                                s0.pose = {0.0, 0.5, 0.0};
                                return s0;
                              }()};
  ControlOutput step(int k) {
    const ControlOutput out = mpc.step(plant.snapshot().state, ref, 0.1 * k);
    for (int i = 0; i < 50; ++i) plant.step(out.command, 0.002);
    return out;
  }
};

TEST(Mpc, ForcedNonConvergenceFallsBackToThePlanThenStops) {
  StraightLoop loop;
  MpcController& mpc = loop.mpc;
  std::vector<ControlStatus> statuses;
  for (int k = 0; k < 120; ++k) {
    if (k == 40) {  // the solver stops converging
      MpcSolverOptions o = loop.cfg.solver;
      o.max_iterations = 1;
      mpc.set_solver_options(o);
    }
    const ControlOutput out = loop.step(k);
    ASSERT_TRUE(out.command.is_finite());
    statuses.push_back(out.status);
  }
  for (int k = 0; k < 40; ++k) EXPECT_EQ(statuses[static_cast<std::size_t>(k)], ControlStatus::kOk) << k;
  for (int k = 40; k < 43; ++k) EXPECT_EQ(statuses[static_cast<std::size_t>(k)], ControlStatus::kFallback) << k;
  for (int k = 43; k < 120; ++k) EXPECT_EQ(statuses[static_cast<std::size_t>(k)], ControlStatus::kStopping) << k;
  EXPECT_NE(mpc.last_solution().status, MpcStatus::kSolved);
  EXPECT_LT(std::abs(loop.plant.snapshot().state.vx_mps), 0.05);  // a controlled stop
}

// A step whose solve misses the deadline drives the shifted previous plan
// and does not wait: the solve goes on beside the steps, and when it is done
// (at the latest a control period after it started: a simulation waits that
// long) its solution, one step old, is the plan the next late step follows.
// A van whose every solve is late still tracks; with the deadline off, steps
// solve again.
TEST(Mpc, AStepWhoseSolveIsLateDrivesTheShiftedPlanAndTheSolveGoesOnBesideIt) {
  StraightLoop loop;
  MpcController& mpc = loop.mpc;
  const MpcConfig& cfg = loop.cfg;
  vehicle::VehiclePlant& plant = loop.plant;
  auto step = [&loop](int k) { return loop.step(k); };
  for (int k = 0; k < 20; ++k) ASSERT_EQ(step(k).status, ControlStatus::kOk) << k;
  MpcSolverOptions o = cfg.solver;
  o.deadline_s = 1e-6;  // shorter than any solve (a thread takes longer to start)
  mpc.set_solver_options(o);
  int fallbacks = 0;
  for (int k = 20; k < 60; ++k) {
    const ControlOutput late = step(k);
    EXPECT_NE(late.status, ControlStatus::kOk) << k;
    ASSERT_TRUE(late.command.is_finite());
    fallbacks += late.status == ControlStatus::kFallback;
  }
  EXPECT_EQ(mpc.late_solves(), 40u);
  // A solve longer than a control period (a loaded machine) is not adopted;
  // a few of those in a row are a controlled stop: most steps still drive.
  EXPECT_GE(fallbacks, 30);
  const VehicleState s = plant.snapshot().state;
  EXPECT_GT(s.vx_mps, 1.0);               // driving on, not stopping
  EXPECT_LT(std::abs(s.pose.y_m), 0.15);  // on the path (it started 0.5 m off)
  o.deadline_s = 0.0;
  mpc.set_solver_options(o);  // waits for the solve in flight
  int ok = 0;
  for (int k = 60; k < 80; ++k) ok += step(k).status == ControlStatus::kOk;
  EXPECT_EQ(ok, 20);
}

TEST(Mpc, BadConfigurationIsRejected) {
  const vehicle::VehicleParams p;
  MpcConfig cfg = test_config();
  cfg.weights.w_v = -1.0;
  try {
    MpcController m(p, cfg);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("mpc.weights.w_v"), std::string::npos);
  }
  cfg = MpcConfig{};
  cfg.horizon = 1;
  EXPECT_THROW(MpcController(p, cfg), Error);
  cfg = MpcConfig{};
  cfg.dt_s = std::nan("");
  EXPECT_THROW(MpcController(p, cfg), Error);
  cfg = MpcConfig{};
  cfg.solver.mumps_pivot_order = 1;  // a user-given ordering: we never give one
  try {
    MpcController m(p, cfg);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("mpc.solver.mumps_pivot_order"), std::string::npos);
  }
  MpcController ok(p, MpcConfig{});
  MpcWeights w;
  w.w_et = std::nan("");
  EXPECT_THROW(ok.set_weights(w), Error);
}

TEST(Mpc, AnyIpoptOptionCanBeGivenByNameAndWinsOverTheFixedOnes) {
  SmallCase c = small_case(20);
  const Command prev{c.state.steering_rad, 5.0, 0.0, Gear::kDrive};
  c.config.solver.ipopt = {{"mu_oracle", "loqo"}, {"quality_function_max_section_steps", "4"}};
  MpcController loqo(c.vehicle, c.config);
  EXPECT_EQ(loqo.solve(c.state, prev, c.window).status, MpcStatus::kSolved);
  // max_iter is set from solver.max_iterations on every solve; the named one wins.
  c.config.solver.ipopt = {{"max_iter", "1"}};
  MpcController capped(c.vehicle, c.config);
  EXPECT_EQ(capped.solve(c.state, prev, c.window).status, MpcStatus::kMaxIterations);
  for (const auto& [name, value, what] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"no_such_option", "1", "mpc.solver.ipopt.no_such_option"},
           {"max_iter", "many", "mpc.solver.ipopt.max_iter"},
           {"mu_oracle", "psychic", "mpc.solver.ipopt.mu_oracle"}}) {
    c.config.solver.ipopt = {{name, value}};
    try {
      MpcController bad(c.vehicle, c.config);
      ADD_FAILURE() << name;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  }
  // Refused at run time too, and the controller keeps solving with what it had.
  MpcSolverOptions o = c.config.solver;
  o.ipopt = {{"no_such_option", "1"}};
  EXPECT_THROW(loqo.set_solver_options(o), Error);
  EXPECT_EQ(loqo.solve(c.state, prev, c.window).status, MpcStatus::kSolved);
}

TEST(Mpc, PaperSettingsSumToOneHundredPercent) {
  EXPECT_NEAR(paper_setting_1().sum(), 100.0, 1e-12);
  EXPECT_NEAR(paper_setting_2().sum(), 100.0, 1e-12);
  // Setting 1 puts 85 % on the states, Setting 2 62.5 % (paper sec. 5.1).
  const auto states = [](const MpcWeights& w) { return w.w_et + w.w_epsi + w.w_v + w.w_vdelta; };
  EXPECT_NEAR(states(paper_setting_1()), 85.0, 1e-12);
  EXPECT_NEAR(states(paper_setting_2()), 62.5, 1e-12);
}

}  // namespace autodrive::control
