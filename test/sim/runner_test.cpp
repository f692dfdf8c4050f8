#include "autodrive/sim/runner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "autodrive/vehicle/params.hpp"

namespace autodrive::sim {
namespace {

const std::string kScenarios = std::string(AUTODRIVE_SOURCE_DIR) + "/config/scenarios";

// Run options whose outcome does not depend on the build's speed: the MPC's
// wall-clock cap out of play.
RunOptions capped() {
  RunOptions o;
  o.controller.mpc_time_cap_s = 2.0;
  return o;
}

std::string read(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// The first event of `type`, or nullptr.
const RunEvent* first_event(const RunSummary& s, const std::string& type) {
  for (const RunEvent& e : s.events) {
    if (e.type == type) return &e;
  }
  return nullptr;
}

// A plan's length and cusps from its event ("solved: 27.1 m, 1 cusps, ...").
struct PlanShape {
  double length_m{-1.0};
  int cusps{-1};
};
PlanShape plan_shape(const RunEvent* e) {
  PlanShape p;
  if (e == nullptr || std::sscanf(e->detail.c_str(), "solved: %lf m, %d cusps", &p.length_m, &p.cusps) != 2) {
    return PlanShape{};
  }
  return p;
}

// The bus's quanta (config/evan.dbc): SteerAngleCmd 0.001 rad, AccelCmd and
// BrakeCmd 0.01 %, WheelAngle (the hand wheel) 0.001 rad. A command arrives
// rounded, off by at most half a quantum.
constexpr double kSteerQuantumRad = 0.001;
constexpr double kPedalQuantumPct = 0.01;

// The paper's sec. 5.2 on an aisle: an obstacle appears in front of the van;
// it is seen, the van stops, re-plans around it and drives on.
TEST(Runner, EmergencyStopAndReplanAroundAnObstacleThatAppears) {
  const Scenario sc = load_scenario(kScenarios + "/aisle_obstacle.yaml");
  RunOptions o = capped();
  const RunSummary s = run_scenario(sc, o);
  EXPECT_EQ(s.collisions, 0) << s.end_reason;
  EXPECT_EQ(s.emergency_stops, 1);
  EXPECT_GE(s.replans, 1);
  EXPECT_GT(s.min_clearance_m, 0.2);  // the plan keeps 0.3 m; the MPC stays within 0.04 m of it (seed 4)
  EXPECT_LT(s.final_position_error_m, 0.3) << s.end_reason;
  EXPECT_TRUE(s.failed_checks(sc.checks).empty());
  // The order of what happened.
  std::vector<std::string> order;
  for (const RunEvent& e : s.events) {
    if (e.type == "obstacle_appeared" || e.type == "obstacle_detected" || e.type == "emergency_stop") {
      order.push_back(e.type);
    }
  }
  EXPECT_EQ(order, (std::vector<std::string>{"obstacle_appeared", "obstacle_detected", "emergency_stop"}));
  EXPECT_EQ(s.planning_time_ms.size(), static_cast<std::size_t>(s.replans) + 1);
  // What the steps cost, in wall time, so only what holds on any machine: they
  // were measured (not the deterministic run's zeros), and a step's time
  // includes its controller's solve, so the longest step is no shorter than
  // the longest solve.
  EXPECT_GT(s.step_median_ms, 0.0);
  EXPECT_GT(s.solve_max_ms, 0.0);
  EXPECT_GE(s.step_max_ms, s.solve_max_ms);
  const std::string json = summary_json(s);
  EXPECT_NE(json.find("\"step_time_ms\""), std::string::npos);
  EXPECT_NE(json.find("\"final_pose\""), std::string::npos);
}

// The soak (apps/soak.cpp) starts each leg where the last one ended: the
// summary's final pose is the van's true pose in the last row of run.csv.
TEST(Runner, TheFinalPoseIsWhereTheVanStands) {
  const Scenario sc = load_scenario(kScenarios + "/reverse_parking.yaml");
  RunOptions o = capped();
  o.out_dir =
      (std::filesystem::temp_directory_path() / ("autodrive_final_pose_" + std::to_string(::getpid()))).string();
  std::filesystem::create_directories(o.out_dir);
  const RunSummary s = run_scenario(sc, o);
  ASSERT_TRUE(s.parked) << s.end_reason;
  std::ifstream csv(o.out_dir + "/run.csv");
  std::string line, last;
  while (std::getline(csv, line)) last = line;
  std::stringstream row(last);
  std::string t, x, y, yaw;
  std::getline(row, t, ',');
  std::getline(row, x, ',');
  std::getline(row, y, ',');
  std::getline(row, yaw, ',');
  // run.csv logs the pose before the step's plant update; parked means stopped.
  EXPECT_NEAR(s.final_pose.x_m, std::stod(x), 0.01);
  EXPECT_NEAR(s.final_pose.y_m, std::stod(y), 0.01);
  EXPECT_NEAR(s.final_pose.yaw_rad, std::stod(yaw), 0.01);
  std::filesystem::remove_all(o.out_dir);
}

// Nothing lost: a run stopped from outside (SIGINT in the CLI) keeps every
// step in run.csv and says why it ended in summary.json.
TEST(Runner, AnInterruptedRunKeepsEveryStepAndSaysWhy) {
  const Scenario sc = load_scenario(kScenarios + "/aisle_obstacle.yaml");
  const auto dir = std::filesystem::temp_directory_path() / "autodrive_runner_interrupt";
  std::filesystem::remove_all(dir);
  RunOptions o = capped();
  o.out_dir = dir.string();
  int asked = 0;
  o.stop_requested = [&asked] { return ++asked > 40; };
  const RunSummary s = run_scenario(sc, o);
  EXPECT_EQ(s.end_reason, "interrupted");
  EXPECT_NEAR(s.sim_time_s, 40 * sc.control_dt_s, 1e-9);
  std::istringstream csv(read((dir / "run.csv").string()));
  std::string line, last;
  int rows = -1;  // the header
  while (std::getline(csv, line)) {
    ++rows;
    last = line;
  }
  EXPECT_EQ(rows, 40);  // steps 0..39, each logged
  EXPECT_NEAR(std::stod(last.substr(0, last.find(','))), 39 * sc.control_dt_s, 1e-6);
  const std::string summary = read((dir / "summary.json").string());
  EXPECT_NE(summary.find("\"end_reason\": \"interrupted\""), std::string::npos) << summary;
  ASSERT_FALSE(s.events.empty());
  EXPECT_EQ(s.events.back().type, "interrupted");

  // An exception inside the loop (here from the progress callback, first
  // called at 1 s) ends the run as "error", with the steps so far kept.
  o.stop_requested = nullptr;
  o.progress = [](double, double) { throw std::runtime_error("injected fault"); };
  const RunSummary e = run_scenario(sc, o);
  EXPECT_EQ(e.end_reason, "error");
  EXPECT_EQ(e.error, "injected fault");
  const std::string text = read((dir / "run.csv").string());
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1 + 10);  // header, steps 0..9
  EXPECT_NE(read((dir / "summary.json").string()).find("\"error\": \"injected fault\""), std::string::npos);
}

// The operator's alternatives are checked before the van moves.
TEST(Runner, AnUnknownAlternativeSpaceIsAnErrorBeforeTheRun) {
  Scenario sc = load_scenario(kScenarios + "/blocked_space.yaml");
  sc.target_alternatives = {"C11", "Z99"};
  try {
    run_scenario(sc, capped());
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("unknown parking space 'Z99'"), std::string::npos) << e.what();
  }
}

TEST(Runner, SameScenarioAndSeedGiveAByteIdenticalRunCsv) {
  Scenario sc = load_scenario(kScenarios + "/aisle_obstacle.yaml");
  sc.duration_s = 8.0;  // through the emergency stop
  const auto dir = std::filesystem::temp_directory_path() / "autodrive_runner_test";
  RunOptions o = capped();
  o.deterministic = true;
  o.out_dir = (dir / "a").string();
  run_scenario(sc, o);
  o.out_dir = (dir / "b").string();
  run_scenario(sc, o);
  const std::string a = read((dir / "a" / "run.csv").string()), b = read((dir / "b" / "run.csv").string());
  EXPECT_GT(a.size(), 1000u);
  EXPECT_EQ(a, b);
  EXPECT_EQ(read((dir / "a" / "paths.csv").string()), read((dir / "b" / "paths.csv").string()));
  // Another seed: other sensor noise, another file.
  sc.seed += 1;
  o.out_dir = (dir / "c").string();
  run_scenario(sc, o);
  EXPECT_NE(read((dir / "c" / "run.csv").string()), a);
  // The documented columns and summary keys are there.
  const std::string header = a.substr(0, a.find('\n'));
  for (const char* col : {"t",
                          "x",
                          "y",
                          "yaw",
                          "v",
                          "steering_rad",
                          "pedal_pct",
                          "brake_pct",
                          "gear",
                          "mode",
                          "ref_x",
                          "ref_y",
                          "ref_yaw",
                          "ref_v",
                          "cross_track_m",
                          "heading_error_rad",
                          "lat_accel_mps2",
                          "yaw_rate_radps",
                          "solve_time_ms",
                          "energy_wh"}) {
    EXPECT_NE(("," + header + ",").find(std::string(",") + col + ","), std::string::npos) << col;
  }
  const std::string summary = read((dir / "a" / "summary.json").string());
  for (const char* key : {"parked", "end_reason", "final_position_error_m", "max_cross_track_m", "min_clearance_m",
                          "collisions", "emergency_stops", "replans", "planning_time_ms", "solve_time_ms",
                          "energy_pedal_q", "energy_wh", "real_time_factor", "events"}) {
    EXPECT_NE(summary.find(std::string("\"") + key + "\""), std::string::npos) << key;
  }
}

}  // namespace
}  // namespace autodrive::sim

namespace autodrive::sim {
namespace {

// The same parking run with the commands through the gate, the CAN bus and
// the rig emulator gives the same KPIs within the bus's quantisation.
TEST(Runner, ParkingThroughTheCanLoopMatchesTheDirectRun) {
  RunOptions o = capped();
  const Scenario direct = load_scenario(kScenarios + "/reverse_parking.yaml");
  const Scenario via_can = load_scenario(kScenarios + "/reverse_parking_can.yaml");
  ASSERT_FALSE(via_can.can_dbc.empty());
  const RunSummary a = run_scenario(direct, o);
  o.out_dir = (std::filesystem::temp_directory_path() / "autodrive_can_loop_test").string();
  const RunSummary b = run_scenario(via_can, o);
  ASSERT_TRUE(a.parked) << a.end_reason;
  ASSERT_TRUE(b.parked) << b.end_reason;
  EXPECT_EQ(b.collisions, 0);
  // Both runs plan the same path (the plan is made before the bus plays a
  // part) and drive it; the runs are deterministic (bit-identical from run to
  // run), so the bounds below are not for noise but for what the bus can do.
  const RunEvent* plan = first_event(a, "plan");
  ASSERT_NE(plan, nullptr);
  ASSERT_NE(first_event(b, "plan"), nullptr);
  EXPECT_EQ(first_event(b, "plan")->detail, plan->detail);
  const PlanShape shape = plan_shape(plan);
  ASSERT_GT(shape.length_m, 0.0) << plan->detail;
  // The bus adds no delay (the frames are decoded in the step they are sent)
  // and the controller sees the van, not the bus: it only rounds the
  // commands. Without any feedback, a road-wheel angle off by half the
  // steering quantum all along the plan bends the path by (q / 2) / L per
  // metre: S^2 (q / 2) / (2 L) sideways at its end (0.074 m over 27.1 m).
  // Feedback only makes it less; it bounds the change in cross-track error.
  // Along the path the van is held by position (the reference follows it and
  // stops it at the path's end), so the pedals' half quantum, 0.005 % of the
  // 8 m/s^2 brake, only changes the braking into the stop by that share of
  // the 0.8 m/s^2 ramp: that share of its at most 2.5 m (from 2 m/s).
  const vehicle::VehicleParams van = vehicle::load_vehicle_params(direct.vehicle_file);
  const double sideways_m = shape.length_m * shape.length_m * 0.5 * kSteerQuantumRad / (2.0 * van.geometry.wheelbase_m);
  const double brake_quantum_mps2 = 0.5 * kPedalQuantumPct / 100.0 * van.brakes.max_decel_mps2;
  const double v_max = direct.speed.max_speed_mps, decel = direct.speed.max_decel_mps2;
  const double along_m = brake_quantum_mps2 / decel * v_max * v_max / (2.0 * decel);
  EXPECT_NEAR(b.max_cross_track_m, a.max_cross_track_m, sideways_m);
  EXPECT_NEAR(b.final_position_error_m, a.final_position_error_m, sideways_m + along_m);
  // Each stop (the cusps and the end) is reached at the creep speed: the
  // offset above delays it by at most offset / creep speed (0.25 s); the
  // end is seen on the control grid, one step.
  const double stops = shape.cusps + 1.0;
  EXPECT_NEAR(b.sim_time_s, a.sim_time_s,
              stops * (sideways_m + along_m) / direct.speed.min_speed_mps + direct.control_dt_s + 1e-9);
  const std::string log = read(o.out_dir + "/can.log");
  EXPECT_GT(std::count(log.begin(), log.end(), '\n'), 1000);  // 5 frames per control step
  // The gate engaged at the start (AUTO) and never changed: exactly one gate event.
  std::vector<RunEvent> gate;
  for (const RunEvent& e : b.events) {
    if (e.type == "gate") gate.push_back(e);
  }
  ASSERT_EQ(gate.size(), 1u) << "the gate must engage once and never disengage";
  EXPECT_EQ(gate[0].t_s, 0.0);
  EXPECT_EQ(gate[0].detail, "AUTO");
}

// The integral test through the CAN loop (integral_hil.yaml): the driver
// model's wheel and pedals reach the van only as frames on the bus, the gate
// engages at the handover, and the KPIs match the direct run's within bounds.
TEST(Runner, TheIntegralTestThroughTheCanLoopMatchesTheDirectRun) {
  RunOptions o = capped();
  const Scenario direct = load_scenario(kScenarios + "/integral.yaml");
  const Scenario hil = load_scenario(kScenarios + "/integral_hil.yaml");
  const RunSummary a = run_scenario(direct, o);
  o.out_dir = (std::filesystem::temp_directory_path() / "autodrive_integral_hil_test").string();
  const RunSummary b = run_scenario(hil, o);
  ASSERT_TRUE(a.parked) << a.end_reason;
  ASSERT_TRUE(b.parked) << b.end_reason;
  EXPECT_EQ(b.collisions, 0);
  EXPECT_EQ(b.emergency_stops, a.emergency_stops);
  EXPECT_LE(b.final_position_error_m, 0.15);
  EXPECT_LE(b.final_yaw_error_rad, 3.0 * M_PI / 180.0);
  EXPECT_NEAR(b.max_cross_track_m, a.max_cross_track_m, 0.1);
  auto first = [](const RunSummary& s, const char* type) {
    const RunEvent* e = first_event(s, type);
    return e ? e->t_s : -1.0;
  };
  // The same drive up to the box: the hand wheel's quantum is 0.07 mrad at the
  // road wheel (0.001 rad over the steering ratio 15), the pedals' 0.01 %;
  // with no feedback the van would be millimetres apart by the handover
  // (33 m) and by the box (8 m more in AUTO: 0.5 mrad, see the test above),
  // against the 0.2 m it covers in a control step at 2 m/s. The events are
  // seen on the control grid, so they fall on the same step or, at a step's
  // edge, the next: one control period (measured: the same step).
  const double dt = hil.control_dt_s;
  ASSERT_EQ(direct.control_dt_s, dt);
  ASSERT_GT(first(a, "handover"), 0.0);
  EXPECT_NEAR(first(b, "handover"), first(a, "handover"), dt + 1e-9);
  ASSERT_GT(first(a, "emergency_stop"), 0.0);
  EXPECT_NEAR(first(b, "emergency_stop"), first(a, "emergency_stop"), dt + 1e-9);
  // After the stop the re-plan starts from where the van stood, a few
  // centimetres apart, and may find another path (measured: both 22.9 m with
  // 1 cusp, parked at 44.3 s direct and 44.1 s through CAN; both runs are
  // deterministic). Only a
  // stall is a failure. A stall (3 s standing) or a stop off the goal is met
  // by another re-plan, so there are no more re-plans than in the direct run;
  // and the drive may take longer only by what the longer path costs: its
  // extra metres at the 2 m/s cruise, and per extra segment a ramp down and
  // up (v / 2a each way at 0.8 m/s^2), the wheel turned at standstill (at
  // most lock to lock at the EPS rate, config/evan.yaml) and the creep over
  // the stop tolerance. With paths of the same shape, the final creep into
  // the space may take a few control periods more or less (the CAN loop's
  // quantised pedal: measured up to 0.2 s over the 23.5 s after the re-plan).
  EXPECT_EQ(b.replans, a.replans);
  const PlanShape pa = plan_shape(first_event(a, "replan")), pb = plan_shape(first_event(b, "replan"));
  ASSERT_GT(pa.length_m, 0.0);
  ASSERT_GT(pb.length_m, 0.0);
  const control::SpeedProfileConfig& sp = hil.speed;
  const vehicle::VehicleParams van = vehicle::load_vehicle_params(hil.vehicle_file);
  const double per_segment_s =
      sp.max_speed_mps / (2.0 * sp.max_decel_mps2) + sp.max_speed_mps / (2.0 * sp.max_accel_mps2) +
      2.0 * van.steering.max_angle_rad / van.steering.max_rate_radps + sp.stop_tolerance_m / sp.min_speed_mps;
  const double longer_s = (pb.length_m - pa.length_m) / sp.max_speed_mps + (pb.cusps - pa.cusps) * per_segment_s;
  EXPECT_LE(b.sim_time_s - first(b, "replan"), a.sim_time_s - first(a, "replan") + std::max(longer_s, 0.0) + 5.0 * dt)
      << "direct: " << pa.length_m << " m, " << pa.cusps << " cusps; through CAN: " << pb.length_m << " m, " << pb.cusps
      << " cusps";
  // The gate: MANUAL from the start, AUTO at the handover, never disengaged after.
  std::vector<std::pair<double, std::string>> gate;
  for (const RunEvent& e : b.events) {
    if (e.type == "gate") gate.emplace_back(e.t_s, e.detail);
  }
  ASSERT_EQ(gate.size(), 2u);
  EXPECT_EQ(gate[0].second, "MANUAL");
  EXPECT_EQ(gate[1].second.rfind("AUTO", 0), 0u) << gate[1].second;
  EXPECT_NEAR(gate[1].first, first(b, "handover"), 1e-9);
  // The hand wheel is on the bus while the driver drives, and only then.
  std::istringstream log(read(o.out_dir + "/can.log"));
  int wheel_frames = 0;
  double last_wheel_s = -1.0;
  for (std::string line; std::getline(log, line);) {
    if (line.find(" can0 120#") == std::string::npos) continue;
    ++wheel_frames;
    last_wheel_s = std::stod(line.substr(1));
  }
  EXPECT_GT(wheel_frames, 100);
  EXPECT_LT(last_wheel_s, first(b, "handover") + 1e-6);
}

}  // namespace
}  // namespace autodrive::sim

namespace autodrive::sim {
namespace {

// MANUAL first: the driver model drives down the approach road to the lot's
// entrance and stops; AUTO takes over and plans from there.
TEST(Runner, TheDriverModelDrivesToTheEntranceAndHandsOver) {
  Scenario sc = load_scenario(kScenarios + "/integral_manual_park.yaml");
  ASSERT_FALSE(sc.manual_route.empty());
  sc.duration_s = 20.0;
  RunOptions o = capped();
  const RunSummary s = run_scenario(sc, o);
  EXPECT_EQ(s.collisions, 0);
  double handover = -1.0;
  bool planned = false;
  for (const RunEvent& e : s.events) {
    if (e.type == "handover") handover = e.t_s;
    if (e.type == "plan" && handover >= 0.0) planned = e.detail.rfind("solved", 0) == 0;
  }
  EXPECT_GT(handover, 8.0);  // 33 m at up to 3 m/s, with a reaction time
  EXPECT_LT(handover, 20.0);
  EXPECT_TRUE(planned);
  ASSERT_GE(s.planning_time_ms.size(), 1u);
}

}  // namespace
}  // namespace autodrive::sim

namespace autodrive::sim {
namespace {

// The paper's integral test (sec. 5.4): MANUAL to the entrance, AUTO, the box
// appears and is seen, one emergency stop, a re-plan, the van passes the box
// and parks in B05 within tolerance, without a collision, in this order;
// also with each plan taken 0.5 s after it was asked for (a car computer's
// search time: the van drives on, or stands, meanwhile).
class IntegralTest : public ::testing::TestWithParam<double> {};

TEST_P(IntegralTest, RunsItsSequenceOfModesAndEvents) {
  const Scenario sc = load_scenario(kScenarios + "/integral.yaml");
  RunOptions o = capped();
  o.plan_latency_s = GetParam();
  const RunSummary s = run_scenario(sc, o);
  EXPECT_TRUE(s.parked) << s.end_reason;
  EXPECT_EQ(s.collisions, 0);
  EXPECT_EQ(s.emergency_stops, 1);
  EXPECT_GE(s.replans, 1);
  EXPECT_LE(s.final_position_error_m, sc.parked.position_m);
  EXPECT_LE(s.final_yaw_error_rad, sc.parked.yaw_rad);
  std::vector<std::string> order;
  for (const RunEvent& e : s.events) {
    const std::string step = e.type == "mode" ? e.detail : e.type;
    if (step == "plan") order.push_back(step);
    // The re-plan after the stop; later corrections (a stall, a stop off the
    // goal) may add more, which the count above allows.
    if (step == "replan" && std::find(order.begin(), order.end(), "replan") == order.end()) order.push_back(step);
    if (step == "plan" || step == "replan") continue;
    if (step == "obstacle_appeared" || step == "obstacle_detected" || step == "emergency_stop" || step == "handover" ||
        step == "parked" || step == "MANUAL" || step == "AUTO" || step == "EMERGENCY_STOP" || step == "PARKED") {
      order.push_back(step);
    }
  }
  const std::vector<std::string> expected = {"MANUAL",
                                             "handover",
                                             "AUTO",
                                             "plan",
                                             "obstacle_appeared",
                                             "obstacle_detected",
                                             "emergency_stop",
                                             "EMERGENCY_STOP",
                                             "replan",
                                             "AUTO",
                                             "parked",
                                             "PARKED"};
  EXPECT_EQ(order, expected);
}

INSTANTIATE_TEST_SUITE_P(PlanLatency, IntegralTest, ::testing::Values(0.0, 0.5));

// A parallel space by the lot's north wall leaves 3 cm beside a van grown by
// the 0.3 m planning margin: no path keeps it, so the runner plans once more
// with the 0.1 m margin the path ahead is checked with, and the van parks.
TEST(Runner, NoPathWithThePlanningMarginIsRetriedWithTheThinnerOne) {
  Scenario sc = load_scenario(kScenarios + "/forward_parking.yaml");
  sc.target_space = "P4";
  sc.target_direction = planning::ParkingChoice::kReverseIn;
  RunOptions o = capped();
  const RunSummary s = run_scenario(sc, o);
  EXPECT_TRUE(s.parked) << s.end_reason;
  EXPECT_EQ(s.collisions, 0);
  ASSERT_FALSE(s.events.empty());
  bool retried = false;
  for (const RunEvent& e : s.events) {
    if (e.type == "plan") retried = e.detail.find("(margin 0.10 m; with 0.30 m:") != std::string::npos;
  }
  EXPECT_TRUE(retried);
}

// The van stopped within the thin margin of a parked car (as after a
// collision-imminent stop): the way out is planned with the bare body, and
// once a metre out and clear, the rest with the margins.
TEST(Runner, AVanStandingWithinTheThinMarginPlansItsWayOutWithTheBareBody) {
  Scenario sc = load_scenario(kScenarios + "/soak.yaml");
  sc.obstacles.clear();
  sc.start = Pose2{20.339, 38.497, -1.523};  // where soak leg 13 stood still for 165 s before this
  sc.target_space = "A10";
  sc.target_direction = planning::ParkingChoice::kForwardIn;
  const RunSummary s = run_scenario(sc, capped());
  EXPECT_TRUE(s.parked) << s.end_reason;
  EXPECT_EQ(s.collisions, 0);
  ASSERT_GE(s.events.size(), 2u);
  EXPECT_EQ(s.events[1].type, "plan");
  EXPECT_NE(s.events[1].detail.find("(margin 0.00 m; with 0.10 m: start:"), std::string::npos) << s.events[1].detail;
  const auto escaped =
      std::find_if(s.events.begin(), s.events.end(), [](const RunEvent& e) { return e.type == "escaped"; });
  ASSERT_NE(escaped, s.events.end());
  EXPECT_NE(std::next(escaped)->detail.find("solved"), std::string::npos);
}

}  // namespace
}  // namespace autodrive::sim

namespace autodrive::sim {
namespace {

// A weak steering actuator (fault steering_rate_limit) limits the road wheel
// however the command reaches it: through the CAN loop's rig too. The plant's
// wheel (run.csv's steering_rad) then turns no faster than the fault's rate,
// once the EPS's lag has caught up with the command it had when the fault
// began (1 s: many times its time constant).
TEST(Runner, AWeakSteeringActuatorLimitsTheWheelThroughTheCanLoopToo) {
  Scenario sc = load_scenario(kScenarios + "/reverse_parking_can.yaml");
  ASSERT_FALSE(sc.can_dbc.empty());
  Fault weak;
  weak.type = FaultType::kSteeringRateLimit;
  weak.start_s = 3.0;
  weak.duration_s = 8.0;
  weak.magnitude = 0.05;  // rad/s
  sc.faults = {weak};
  RunOptions o = capped();
  o.out_dir = (std::filesystem::temp_directory_path() / "autodrive_weak_eps_can_test").string();
  const RunSummary s = run_scenario(sc, o);
  EXPECT_EQ(s.collisions, 0);
  std::ifstream csv(o.out_dir + "/run.csv");
  std::string line;
  std::getline(csv, line);
  double prev_t = -1.0, prev_steer = 0.0, max_rate = 0.0, moved = 0.0;
  while (std::getline(csv, line)) {
    std::stringstream row(line);
    std::string cell;
    std::vector<std::string> cells;
    while (std::getline(row, cell, ',')) cells.push_back(cell);
    ASSERT_GT(cells.size(), 6u);
    const double t = std::stod(cells[0]), steer = std::stod(cells[5]);  // t, ..., steering_rad
    if (prev_t >= weak.start_s + 1.0 && t < weak.start_s + weak.duration_s) {
      max_rate = std::max(max_rate, std::abs(steer - prev_steer) / (t - prev_t));
      moved += std::abs(steer - prev_steer);
    }
    prev_t = t;
    prev_steer = steer;
  }
  EXPECT_GT(moved, 0.05) << "the wheel must turn during the fault for the check to mean something";
  EXPECT_LE(max_rate, weak.magnitude * 1.001);
}

}  // namespace
}  // namespace autodrive::sim
