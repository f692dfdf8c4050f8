// The MPC's QP backends: qpOASES finds Ipopt's optimum on the same problems,
// hot-started along a closed loop; a build without qpOASES says so.

#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "autodrive/control/config_io.hpp"
#include "autodrive/control/mpc.hpp"
#include "autodrive/core/error.hpp"
#include "autodrive/vehicle/plant.hpp"

namespace autodrive::control {
namespace {

MpcConfig test_config(QpBackend backend) {
  MpcConfig c;
  c.solver.max_cpu_time_s = 2.0;  // the optimum matters here, not the machine's speed
  c.solver.backend = backend;
  return c;
}

// A parking manoeuvre: 12 m forward, a cusp, back along a quarter circle of
// 5 m radius (the shape of bench mpc's). The van starts 0.3 m off it.
ReferenceTrajectory parking() {
  std::vector<Pose2> poses;
  std::vector<Direction> dirs;
  for (double x = 0.0; x <= 12.0 + 1e-9; x += 0.1) {
    poses.push_back({x, 0.0, 0.0});
    dirs.push_back(Direction::kForward);
  }
  for (double a = 0.0; a <= M_PI / 2 + 1e-9; a += 0.02) {
    poses.push_back({12.0 - 5.0 * std::sin(a), -5.0 * (1.0 - std::cos(a)), a});
    dirs.push_back(Direction::kReverse);
  }
  SpeedProfileConfig sp;
  sp.max_speed_mps = 2.0;
  return ReferenceTrajectory(Path::from_poses(poses, dirs), sp);
}

// A lane change at road speed (the dynamic model): 3.5 m over 40 m.
ReferenceTrajectory lane_change() {
  std::vector<Pose2> poses;
  std::vector<Direction> dirs;
  for (double x = 0.0; x <= 150.0; x += 0.2) {
    const double s = std::clamp((x - 20.0) / 40.0, 0.0, 1.0);
    const double y = 3.5 * (s - std::sin(2.0 * M_PI * s) / (2.0 * M_PI));
    const double dy = (x > 20.0 && x < 60.0) ? 3.5 / 40.0 * (1.0 - std::cos(2.0 * M_PI * s)) : 0.0;
    poses.push_back({x, y, std::atan(dy)});
    dirs.push_back(Direction::kForward);
  }
  SpeedProfileConfig sp;
  sp.max_speed_mps = 11.0;
  sp.min_speed_mps = 11.0;
  return ReferenceTrajectory(Path::from_poses(poses, dirs), sp);
}

TEST(QpSolver, QpoasesFindsIpoptsOptimumOnEveryStepOfTheClosedLoops) {
  if (!qpoases_available()) GTEST_SKIP() << "this build has no qpOASES";
  const vehicle::VehicleParams p;
  struct Case {
    const char* what;
    ReferenceTrajectory ref;
    double speed_mps;
    PredictionModel model;
    double lane_half_width_m;  ///< the soft cross-track bound: tight, its slacks are in use
    double cost_rel;           ///< relative cost tolerance
  };
  // In the tight corridor, at the step where the bound engages (a hundred
  // working-set changes), qpOASES ends 1.1e-6 (relative) above Ipopt's cost
  // in the slack's term, with or without the hard-bound first try; the
  // inputs still agree to 1e-5.
  const Case cases[] = {{"parking", parking(), 0.0, PredictionModel::kKinematic, 1.0, 1e-6},
                        {"lane change", lane_change(), 11.0, PredictionModel::kDynamic, 1.0, 1e-6},
                        {"parking in a tight corridor", parking(), 0.0, PredictionModel::kKinematic, 0.2, 2e-6}};
  for (const Case& c : cases) {
    for (int n : {20, 30, 40}) {
      MpcConfig ci = test_config(QpBackend::kIpopt), cq = test_config(QpBackend::kQpoases);
      ci.horizon = cq.horizon = n;
      ci.model = cq.model = c.model;
      ci.lane_half_width_m = cq.lane_half_width_m = c.lane_half_width_m;
      // Ipopt drives; qpOASES solves each of its problems, hot-started from its own last one.
      MpcController ipopt(p, ci), qpoases(p, cq);
      VehicleState start;
      start.pose = {0.0, 0.3, 0.0};
      start.vx_mps = c.speed_mps;
      vehicle::VehiclePlant plant(p, vehicle::BodyModel::kFourWheel, start);
      Command previous{};
      int compared = 0, hot = 0, softened = 0;
      for (int step = 0; step < 60; ++step) {
        const VehicleState s = plant.snapshot().state;
        const std::uint64_t before = ipopt.solve_count();
        const ControlOutput out = ipopt.step(s, c.ref, 0.1 * step);
        if (ipopt.solve_count() != before) {
          const MpcSolution& a = ipopt.last_solution();
          const MpcSolution b = qpoases.solve(s, previous, c.ref.window(out.tracking, n, 0.1));
          ASSERT_EQ(a.status, MpcStatus::kSolved) << c.what << " N " << n << " step " << step;
          ASSERT_EQ(b.status, MpcStatus::kSolved) << c.what << " N " << n << " step " << step;
          ++compared;
          hot += step > 0 && b.iterations < n;  // fewer working-set changes than a cold start's
          softened += b.cost_terms[8] > 0.0;    // a slack in use: the soft QP's own solution
          EXPECT_NEAR(a.cost, b.cost, c.cost_rel * std::max(1.0, std::abs(a.cost)))
              << c.what << " N " << n << " " << step;
          ASSERT_EQ(a.steering_rad.size(), b.steering_rad.size());
          for (std::size_t k = 0; k < a.steering_rad.size(); ++k) {
            EXPECT_NEAR(a.steering_rad[k], b.steering_rad[k], 1e-5) << c.what << " N " << n << " " << step << " " << k;
            EXPECT_NEAR(a.pedal_pct[k], b.pedal_pct[k], 1e-3) << c.what << " N " << n << " " << step << " " << k;
          }
        }
        if (out.status == ControlStatus::kFinished) break;
        previous = out.command;
        for (int i = 0; i < 50; ++i) plant.step(out.command, 0.002);
      }
      EXPECT_GE(compared, 40) << c.what << " N " << n;
      EXPECT_GE(hot, compared / 2) << c.what << " N " << n << ": the hot starts are not warm";
      // Off by 0.3 m in a 0.2 m corridor: the bound is violated first, kept later.
      if (c.lane_half_width_m < 0.3) {
        EXPECT_GE(softened, 3) << c.what << " N " << n;
        EXPECT_GE(compared - softened, 3) << c.what << " N " << n;
      }
    }
  }
}

TEST(QpSolver, TheBackendIsChosenInTheConfigAndByName) {
  EXPECT_EQ(parse_qp_backend("", "--mpc-backend"), std::nullopt);
  EXPECT_EQ(parse_qp_backend("ipopt", "--mpc-backend"), QpBackend::kIpopt);
  try {
    (void)parse_qp_backend("osqp", "--mpc-backend");
    ADD_FAILURE() << "osqp accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("--mpc-backend"), std::string::npos) << e.what();
  }
  MpcConfig c = test_config(QpBackend::kQpoases);
  if (qpoases_available()) {
    EXPECT_EQ(parse_qp_backend("qpoases", "--mpc-backend"), QpBackend::kQpoases);
    EXPECT_NO_THROW(c.validate());
  } else {
    // Absent: a clear error where the backend is asked for, never an Ipopt run in its place.
    EXPECT_THROW((void)parse_qp_backend("qpoases", "--mpc-backend"), Error);
    try {
      c.validate();
      ADD_FAILURE() << "qpoases accepted without qpOASES";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("mpc.solver.backend"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace autodrive::control
