#pragma once
// The closed-loop scenario runner: a simulated van (plant, world, sensors,
// faults, driver, optionally the CAN loop to an emulated rig) driven by the
// driving stack (stack::Stack), stepped on a simulated clock; the KPIs from
// the true state, and the run folder (run.csv, paths.csv, summary.json).

#include <functional>
#include <string>
#include <vector>

#include "autodrive/sim/scenario.hpp"
#include "autodrive/stack/stack.hpp"

namespace autodrive::sim {

using stack::Mode;
/// plan, obstacle_appeared, obstacle_detected, emergency_stop, replan, parked, collision, ...
using RunEvent = stack::Event;

struct RunSummary {
  std::string scenario;
  bool parked{false};
  /// parked, finished (a route's end), timeout, collision, no_path, finished_off_target,
  /// blocked (only through other spaces, and no alternative left), gate_refused, interrupted
  /// (RunOptions::stop_requested), error (an exception in the loop: `error`)
  std::string end_reason;
  std::string error;  ///< what the exception said, when end_reason is error
  /// The space parked in or aimed at last (the target, or the alternative the
  /// operator picked when the stack gave up on it); empty on a route or a pose.
  std::string space;
  double final_position_error_m{0.0};
  double final_yaw_error_rad{0.0};
  double max_cross_track_m{0.0};
  double rms_cross_track_m{0.0};
  double rms_speed_error_mps{0.0};  ///< speed minus the reference's, while tracking
  double max_heading_error_rad{0.0};
  double max_lat_accel_mps2{0.0};
  double max_lat_jerk_mps3{0.0};
  double min_clearance_m{0.0};
  int collisions{0};
  int emergency_stops{0};
  int replans{0};
  int faults_injected{0};     ///< scenario faults that became active
  int gps_fixes_rejected{0};  ///< by the localisation gate (safety.gps_gate_m)
  std::vector<double> planning_time_ms;
  double solve_median_ms{0.0}, solve_p99_ms{0.0}, solve_max_ms{0.0};
  int solves_late{0};  ///< MPC steps whose solve missed its deadline (MpcSolverOptions::deadline_s)
  /// Wall time of each control step's work (the simulated sensors, the
  /// stack's step: localisation, obstacle layer, controller, supervisor; the
  /// logging; not the actuators and the plant's integration, and not the
  /// planner, whose times are planning_time_ms: on the van it runs beside
  /// the control loop): median, 99th percentile, maximum, and the steps over
  /// 50 ms (half the control period). Zero when deterministic.
  double step_median_ms{0.0}, step_p99_ms{0.0}, step_max_ms{0.0};
  int steps_over_50ms{0};
  Pose2 final_pose;            ///< true rear-axle pose at the end
  double energy_pedal_q{0.0};  ///< eq. (32) in units of Q: sum of accelerator % at 10 Hz / 3600
  double energy_wh{0.0};       ///< from the battery's power
  double sim_time_s{0.0};
  double wall_time_s{0.0};
  double real_time_factor{0.0};
  std::vector<RunEvent> events;

  /// The scenario's KPI checks that fail, as messages (empty: all pass).
  std::vector<std::string> failed_checks(const KpiChecks& checks) const;
};

struct RunOptions {
  std::string out_dir;        ///< empty: no files
  bool deterministic{false};  ///< write wall-clock columns as 0, so run.csv is byte-identical per seed
  /// The MPC's wall-clock cap (> 0 replaces it, so that a test's outcome does
  /// not depend on the machine's speed) and weights (a sweep over weight sets).
  stack::ControllerOverrides controller;
  /// > 0: each plan is taken this long after it was asked for (the van drives
  /// on meanwhile; stack::StackOptions::plan_latency_s), as on a car computer
  /// whose search takes that long.
  double plan_latency_s{0.0};
  std::function<void(double sim_s, double duration_s)> progress;  ///< called about once per simulated second
  /// Asked once per control step; true ends the run as "interrupted" (e.g. on
  /// SIGINT). Like every other end, run.csv keeps each step up to then and
  /// summary.json is written.
  std::function<bool()> stop_requested;
};

/// Runs a scenario. Throws autodrive::Error when its files cannot be loaded
/// or the run folder cannot be written; everything that happens during the
/// run (no path, collision, timeout, an interruption, an exception thrown
/// inside the loop) is in the summary, and the run's files are written.
RunSummary run_scenario(const Scenario& scenario, const RunOptions& options = {});

/// summary.json's text.
std::string summary_json(const RunSummary& s);

}  // namespace autodrive::sim
