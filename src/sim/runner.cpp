#include "autodrive/sim/runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <optional>
#include <system_error>
#include <tuple>

#include <nlohmann/json.hpp>

#include "autodrive/collision/distance_field.hpp"
#include "autodrive/core/error.hpp"
#include "autodrive/core/stats.hpp"
#include "autodrive/hil/can_loop.hpp"
#include "autodrive/map/map_io.hpp"
#include "autodrive/map/parking_lot.hpp"
#include "autodrive/map/route.hpp"
#include "autodrive/planning/reeds_shepp.hpp"
#include "autodrive/sim/localizer.hpp"
#include "autodrive/sim/perception.hpp"
#include "autodrive/sim/stack.hpp"
#include "autodrive/vehicle/params.hpp"

namespace autodrive::sim {

const char* to_string(Mode m) noexcept {
  switch (m) {
    case Mode::kManual:
      return "MANUAL";
    case Mode::kAuto:
      return "AUTO";
    case Mode::kEmergencyStop:
      return "EMERGENCY_STOP";
    case Mode::kParked:
      return "PARKED";
  }
  return "?";
}

std::vector<std::string> RunSummary::failed_checks(const KpiChecks& c) const {
  std::vector<std::string> out;
  char buf[200];
  if (c.parked && *c.parked != parked) {
    std::snprintf(buf, sizeof buf, "parked is %s, expected %s (end: %s)", parked ? "true" : "false",
                  *c.parked ? "true" : "false", end_reason.c_str());
    out.emplace_back(buf);
  }
  auto count = [&](const std::optional<int>& want, int got, const char* what) {
    if (want && *want != got) {
      std::snprintf(buf, sizeof buf, "%s is %d, expected %d", what, got, *want);
      out.emplace_back(buf);
    }
  };
  count(c.emergency_stops, emergency_stops, "emergency_stops");
  count(c.replans, replans, "replans");
  count(c.collisions, collisions, "collisions");
  if (c.max_cross_track_m && max_cross_track_m > *c.max_cross_track_m) {
    std::snprintf(buf, sizeof buf, "max_cross_track_m is %.3f, allowed %.3f", max_cross_track_m, *c.max_cross_track_m);
    out.emplace_back(buf);
  }
  if (c.min_clearance_m && min_clearance_m < *c.min_clearance_m) {
    std::snprintf(buf, sizeof buf, "min_clearance_m is %.3f, required %.3f", min_clearance_m, *c.min_clearance_m);
    out.emplace_back(buf);
  }
  if (c.end_reason && *c.end_reason != end_reason) {
    out.push_back("end_reason is " + end_reason + ", expected " + *c.end_reason);
  }
  return out;
}

namespace {

using Clock = std::chrono::steady_clock;

}  // namespace

std::string summary_json(const RunSummary& s) {
  nlohmann::json events = nlohmann::json::array();
  for (const RunEvent& e : s.events) events.push_back({{"t", e.t_s}, {"type", e.type}, {"detail", e.detail}});
  const nlohmann::json j = {
      {"scenario", s.scenario},
      {"parked", s.parked},
      {"end_reason", s.end_reason},
      {"error", s.error},
      {"faults_injected", s.faults_injected},
      {"gps_fixes_rejected", s.gps_fixes_rejected},
      {"final_position_error_m", s.final_position_error_m},
      {"final_yaw_error_rad", s.final_yaw_error_rad},
      {"max_cross_track_m", s.max_cross_track_m},
      {"rms_cross_track_m", s.rms_cross_track_m},
      {"rms_speed_error_mps", s.rms_speed_error_mps},
      {"max_heading_error_rad", s.max_heading_error_rad},
      {"max_lat_accel_mps2", s.max_lat_accel_mps2},
      {"max_lat_jerk_mps3", s.max_lat_jerk_mps3},
      {"min_clearance_m", s.min_clearance_m},
      {"collisions", s.collisions},
      {"emergency_stops", s.emergency_stops},
      {"replans", s.replans},
      {"planning_time_ms", s.planning_time_ms},
      {"solve_time_ms", {{"median", s.solve_median_ms}, {"p99", s.solve_p99_ms}, {"max", s.solve_max_ms}}},
      {"step_time_ms",
       {{"median", s.step_median_ms}, {"p99", s.step_p99_ms}, {"max", s.step_max_ms}, {"over_50", s.steps_over_50ms}}},
      {"final_pose", {s.final_pose.x_m, s.final_pose.y_m, s.final_pose.yaw_rad}},
      {"energy_pedal_q", s.energy_pedal_q},
      {"energy_wh", s.energy_wh},
      {"sim_time_s", s.sim_time_s},
      {"wall_time_s", s.wall_time_s},
      {"real_time_factor", s.real_time_factor},
      {"events", events}};
  return j.dump(1) + "\n";
}

RunSummary run_scenario(const Scenario& sc, const RunOptions& opt) {
  const auto wall0 = Clock::now();
  sc.validate();
  // A lot (plan to a space and park) or a route (follow it to its end).
  const bool on_route = !sc.route_file.empty();
  std::optional<map::ParkingLot> lot;
  std::optional<map::Route> route;
  if (on_route) {
    route = map::load_route(sc.route_file);
  } else {
    lot = map::load_parking_lot(sc.lot_file);
  }
  const map::OccupancyGrid static_map = map::load_map(on_route ? route->map_file : lot->map_file);
  const vehicle::VehicleParams params = vehicle::load_vehicle_params(sc.vehicle_file);
  const auto& geo = params.geometry;
  const collision::Footprint footprint = van_footprint(params);
  std::optional<MarginPlanner> planner;
  if (!on_route) planner.emplace(sc, params, static_map, MarginPlannerOptions{/*bare_body_escape=*/true, false});
  const std::unique_ptr<control::Controller> controller = make_controller(sc, params, opt.controller);

  const Path route_path = on_route ? route->to_path() : Path{};
  const std::vector<Pose2> goals =
      on_route ? std::vector<Pose2>{route_path.back().pose} : target_goals(sc, *lot, params);
  const control::SpeedProfileConfig speed = speed_profile(sc, params);
  Pose2 start = sc.start ? *sc.start : (on_route ? route_path.front().pose : lot->entrance);
  const Scenario drawn = randomized(sc, &start);  // Monte Carlo offsets from the seed (if any)
  VehicleState init;
  init.pose = start;
  init.vx_mps = sc.start_speed_mps;
  vehicle::VehiclePlant plant(params, sc.plant, init);
  World world(static_map, drawn.obstacles);
  const RangeSensorConfig radar = radar_config(sc, params);
  Sensors sensors(sc.gps, sc.odometry, radar, sc.lidar, sc.seed);
  Perception perception(static_map, sc.safety, std::max(sc.lidar.range_noise_m, radar.range_noise_m));
  // The path ahead is checked with a thinner margin than it was planned with:
  // a cell the perception adds beside the path does not stop the van unless
  // it comes within blocked_margin_m of the body.
  // The collision-imminent check (below) uses the bare body: it is about
  // contact, and paths may pass within the thin margin.
  std::optional<collision::FclCollisionChecker> blocked_checker, body_checker;
  if (planner) {
    collision::Footprint f = footprint;
    f.margin_m = sc.safety.blocked_margin_m;
    blocked_checker.emplace(f, static_map, std::vector<map::Polygon>{});
    f.margin_m = 0.0;
    body_checker.emplace(f, static_map, std::vector<map::Polygon>{});
  }

  std::ofstream csv, paths;
  if (!opt.out_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(opt.out_dir, ec);
    if (ec) throw Error(opt.out_dir, "cannot create the run folder: " + ec.message());
    csv.open(opt.out_dir + "/run.csv");
    paths.open(opt.out_dir + "/paths.csv");
    if (!csv || !paths) throw Error(opt.out_dir, "cannot write the run folder");
    csv << "t,x,y,yaw,v,steering_rad,steering_cmd_rad,pedal_pct,brake_pct,gear,mode,ref_x,ref_y,ref_yaw,ref_v,"
           "cross_track_m,heading_error_rad,lat_accel_mps2,yaw_rate_radps,solve_time_ms,energy_wh,clearance_m,"
           "controller_status,mpc_iterations\n";
    paths << "plan,i,x,y,yaw,direction\n";
  }

  RunSummary sum;
  sum.scenario = sc.name;
  auto event = [&](double t, std::string type, std::string detail) {
    sum.events.push_back({t, std::move(type), std::move(detail)});
  };

  // Planning: from the current estimate to the goals; the path goes into paths.csv.
  control::ReferenceTrajectory reference;
  // Where the vehicle really is relative to the reference (the controller
  // sees the estimate): the tracking KPIs and run.csv use this.
  control::Tracking truth_tracking;
  int plan_count = 0;
  double planning_in_step_ms = 0.0;  // the planner's share of this control step (not in step_ms)
  double plan_margin_m = 0.0;        // the margin the current plan was made with
  double moving_mps = 0.0;           // the odometry's speed this step (signed), for plans made on the move
  auto plan_from = [&](const Pose2& from, double t, double final_straight_m = 0.0) {
    if (on_route) {
      truth_tracking = control::Tracking{};
      reference = control::ReferenceTrajectory(route_path, speed);
      event(t, "plan", "route " + route->name + ": " + std::to_string(route_path.length_m()) + " m");
      return true;
    }
    planning::PlanRequest req;
    req.start = from;
    req.goals = goals;
    req.final_straight_m = final_straight_m;
    if (std::abs(moving_mps) > 0.2) req.moving = moving_mps > 0.0 ? Direction::kForward : Direction::kReverse;
    const MarginPlanner::Outcome planned = planner->plan(req);
    const planning::PlanResult& r = planned.result;
    sum.planning_time_ms.push_back(opt.deterministic ? 0.0 : planned.time_ms);
    planning_in_step_ms += planned.time_ms;
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s: %.1f m, %zu cusps, %lld expansions", planning::to_string(r.status),
                  r.path.length_m(), r.path.cusp_count(), static_cast<long long>(r.stats.expansions));
    event(t, plan_count == 0 ? "plan" : "replan",
          std::string(buf) + (r.solved() ? "" : ": " + r.message) + planned.note);
    if (!r.solved()) return false;
    truth_tracking = control::Tracking{};
    plan_margin_m = planned.margin_m;
    if (paths.is_open()) {
      for (std::size_t i = 0; i < r.path.size(); ++i) {
        const PathPoint& p = r.path[i];
        paths << plan_count << ',' << i << ',' << p.pose.x_m << ',' << p.pose.y_m << ',' << p.pose.yaw_rad << ','
              << (p.direction == Direction::kForward ? 1 : -1) << '\n';
      }
    }
    ++plan_count;
    // The speed caps near obstacles are part of making the plan (timed with it).
    const auto caps_start = Clock::now();
    const std::vector<double> caps = close_speed_caps(r.path, *body_checker, sc.safety, speed.max_speed_mps);
    const double caps_ms = std::chrono::duration<double, std::milli>(Clock::now() - caps_start).count();
    planning_in_step_ms += caps_ms;
    if (!opt.deterministic) sum.planning_time_ms.back() += caps_ms;
    // On the move in the path's first direction: its profile starts at the van's speed.
    const bool same_way = (moving_mps > 0.0) == (r.path.front().direction == Direction::kForward);
    reference = control::ReferenceTrajectory(r.path, speed, caps, same_way ? std::abs(moving_mps) : 0.0);
    controller->new_reference();
    return true;
  };

  // Position and heading error to the nearest of the candidate goals.
  auto goal_error = [&goals](const Pose2& p) {
    std::pair<double, double> best{std::numeric_limits<double>::infinity(), 0.0};
    for (const Pose2& g : goals) {
      const double d = distance(p, g);
      if (d < best.first) best = {d, std::abs(angle_diff(p.yaw_rad, g.yaw_rad))};
    }
    return best;
  };

  Localizer est(start, sc.gps, sc.safety);
  // MANUAL first when the scenario has a route for the driver, else AUTO.
  std::unique_ptr<DriverModel> driver;
  if (!sc.manual_route.empty()) {
    driver = std::make_unique<DriverModel>(sc.manual_route, geo.wheelbase_m, params.steering.max_angle_rad, sc.driver);
  }
  Mode mode = driver ? Mode::kManual : Mode::kAuto;
  event(0.0, "mode", to_string(mode));
  bool have_plan = driver ? false : plan_from(start, 0.0);
  if (!driver && !have_plan) sum.end_reason = "no_path";

  const double dt = sc.control_dt_s;
  const int substeps = static_cast<int>(std::lround(dt / sc.plant_dt_s));
  std::vector<double> cross, solve_ms, speed_error, step_ms;
  double stalled_since = -1.0;  // AUTO, not finished, standing still
  int corrections = 0;          // re-plans from where the van stands (stalled, stopped off the goal): at most three
  // A correction: a new plan from where the van stands, counted as a re-plan
  // (off the goal at the end of a path: with a straight final approach).
  auto correct = [&](double t, const char* type, const std::string& why, double final_straight_m = 0.0) {
    ++corrections;
    ++sum.replans;
    event(t, type, why);
    have_plan = plan_from(est.pose(), t, final_straight_m);
    return have_plan;
  };
  double prev_lat = 0.0, stopped_since = -1.0, next_retry = 0.0, last_progress = 0.0;
  sum.min_clearance_m = std::numeric_limits<double>::infinity();
  Command cmd;
  cmd.gear = Gear::kDrive;

  // Optionally through CAN: controller -> gate -> bus -> rig emulator -> plant.
  std::unique_ptr<hil::CanLoop> can;
  hil::GateMode gate_mode = hil::GateMode::kManual;
  if (!sc.can_dbc.empty()) {
    can = std::make_unique<hil::CanLoop>(hil::DbcDatabase::load(sc.can_dbc), gate_config(sc, params),
                                         opt.out_dir.empty() ? "" : opt.out_dir + "/can.log", 0.25,
                                         params.steering.ratio);
    // With a driver the gate stays in MANUAL (the driver drives through the
    // rig's wheel and pedals) until the handover engages it.
    if (mode != Mode::kManual) {
      hil::RigState rig;
      rig.steering_rad = plant.snapshot().state.steering_rad;
      if (!can->engage(rig, 0.0)) {
        event(0.0, "gate", can->gate().reason());
        sum.end_reason = "gate_refused";
        have_plan = false;
      }
    }
    gate_mode = can->gate().mode();
    event(0.0, "gate", hil::to_string(gate_mode));
  }
  bool detected_reported = false;
  std::size_t step = 0;
  // Injected faults (scenario `faults`) and the localisation monitor.
  std::vector<bool> fault_was_active(sc.faults.size(), false);
  auto fault = [&sc](FaultType type, double t) -> const Fault* {
    for (const Fault& f : sc.faults) {
      if (f.type == type && f.active(t)) return &f;
    }
    return nullptr;
  };
  auto* mpc = dynamic_cast<control::MpcController*>(controller.get());
  const control::MpcSolverOptions mpc_solver = mpc ? mpc->config().solver : control::MpcSolverOptions{};
  bool mpc_forced = false;
  std::uint64_t solves_logged = 0;
  double applied_steering = plant.snapshot().state.steering_rad;
  bool localized = true, rejecting = false;
  double steering_deviating_since = -1.0;
  control::ControlStatus last_status = control::ControlStatus::kOk;
  bool full_brake = false;  // this emergency stop brakes with all the brakes have (a collision is imminent)
  auto emergency_stop = [&](double t, const std::string& why, bool full = false) {
    full_brake = full;
    mode = Mode::kEmergencyStop;
    ++sum.emergency_stops;
    event(t, "emergency_stop", why);
    event(t, "mode", to_string(mode));
    stopped_since = -1.0;
  };

  // An exception inside the loop ends the run as "error": what was logged
  // until then is kept and the summary says why (nothing is lost).
  try {
    for (; have_plan || mode == Mode::kEmergencyStop || mode == Mode::kManual; ++step) {
      const auto step_t0 = Clock::now();
      planning_in_step_ms = 0.0;
      const double t = static_cast<double>(step) * dt;
      if (t > sc.duration_s + 1e-9) {
        sum.end_reason = "timeout";
        break;
      }
      if (opt.stop_requested && opt.stop_requested()) {
        sum.end_reason = "interrupted";
        event(t, "interrupted", "stop requested");
        break;
      }
      for (std::size_t i = 0; i < sc.faults.size(); ++i) {
        const bool on = sc.faults[i].active(t);
        if (on != fault_was_active[i]) {
          event(t, on ? "fault_start" : "fault_end", to_string(sc.faults[i].type));
          if (on) ++sum.faults_injected;
          fault_was_active[i] = on;
        }
      }
      if (mpc && (fault(FaultType::kMpcTimeout, t) != nullptr) != mpc_forced) {
        mpc_forced = !mpc_forced;
        control::MpcSolverOptions o = mpc_solver;
        if (mpc_forced) o.max_cpu_time_s = 1e-9;  // every solve times out: the fallback, then a controlled stop
        mpc->set_solver_options(o);
      }
      if (opt.progress && t - last_progress >= 1.0) {
        opt.progress(t, sc.duration_s);
        last_progress = t;
      }
      const vehicle::PlantSnapshot snap = plant.snapshot();
      const VehicleState& truth = snap.state;

      // World and sensors.
      for (const std::string& id : world.update(t, truth.pose.position())) event(t, "obstacle_appeared", id);
      Pose2 fix;
      double odo_v = 0.0, odo_r = 0.0;
      sensors.odometry(truth, odo_v, odo_r);
      moving_mps = odo_v;
      if (step > 0) est.predict(odo_v, truth.vy_mps - params.geometry.lr_m * truth.yaw_rate_radps, odo_r, dt);
      // Every sensor is sampled even when a fault drops its output, so that
      // the noise sequence (and a run without the fault) stays the same.
      bool got_fix = sensors.gps(t, truth.pose, fix) && fault(FaultType::kGpsDropout, t) == nullptr;
      if (const Fault* jump = fault(FaultType::kGpsJump, t); got_fix && jump) fix.x_m += jump->magnitude;
      if (got_fix) {
        const Localizer::FixOutcome o = est.offer_fix(t, fix);
        if (o.accepted) {
          rejecting = false;
        } else {
          ++sum.gps_fixes_rejected;
          if (!rejecting) {
            char b[96];
            std::snprintf(b, sizeof b, "fix %.2f m from the estimate (gate %.2f m)", o.offset_m, o.gate_m);
            event(t, "gps_rejected", b);
          }
          rejecting = true;
        }
      }
      const bool was_localized = localized;
      localized = est.localized(t);
      if (localized != was_localized) event(t, localized ? "localized" : "localization_lost", "");
      Scan scan;
      bool scanned = false;
      if (sensors.lidar(t, truth.pose, world, scan) && fault(FaultType::kLidarMiss, t) == nullptr) {
        perception.insert(scan, t);
        scanned = true;
      }
      if (sensors.radar(t, truth.pose, world, scan) && fault(FaultType::kRadarMiss, t) == nullptr) {
        perception.insert(scan, t);
        scanned = true;
      }
      if (scanned) {
        const map::Polygon body = footprint.polygon(est.pose());  // where the van stands is free
        const std::vector<map::CellIndex> changed = perception.project(&body);
        const map::OccupancyGrid& perceived = perception.perceived();
        if (!changed.empty() && planner) {
          planner->update_grid(perceived, changed);
          blocked_checker->update_grid(perceived, changed);
          body_checker->update_grid(perceived, changed);
          if (!detected_reported) {
            std::string cells;
            for (std::size_t i = 0; i < std::min<std::size_t>(changed.size(), 4); ++i) {
              const Point2 c = static_map.cell_center(changed[i].x, changed[i].y);
              char b[48];
              std::snprintf(b, sizeof b, " (%.2f, %.2f)", c.x_m, c.y_m);
              cells += b;
            }
            event(t, "obstacle_detected", std::to_string(changed.size()) + " cells:" + cells);
            detected_reported = true;
          }
        }
      }

      VehicleState estimate = truth;
      estimate.pose = est.pose();
      estimate.vx_mps = odo_v;

      control::ControlOutput out;
      if (mode == Mode::kManual) {
        cmd = driver->step(truth, dt);
        if (driver->arrived(truth)) {
          // The driver stopped at the entrance and hands over: the space was picked.
          event(t, "handover", "driver stopped at the end of the manual route");
          mode = Mode::kAuto;
          event(t, "mode", to_string(mode));
          if (can) {  // the driver lets go of the wheel and the pedals; the gate engages
            hil::RigState rig;
            rig.steering_rad = truth.steering_rad;
            if (!can->engage(rig, t)) {
              event(t, "gate", can->gate().reason());
              sum.end_reason = "gate_refused";
            }
          }
          have_plan = sum.end_reason.empty() && plan_from(est.pose(), t);
          if (!have_plan && sum.end_reason.empty()) sum.end_reason = "no_path";
        }
      }
      if (mode == Mode::kAuto && have_plan && !localized) {
        char b[96];
        std::snprintf(b, sizeof b, "localization lost: no accepted GPS fix for %.1f s", t - est.last_fix_s());
        emergency_stop(t, b);
      }
      if (mode == Mode::kAuto && have_plan) {
        out = controller->step(estimate, reference, t);
        cmd = out.command;
        if (out.status != last_status) {
          // The controller's fallbacks (shifted plan, controlled stop) are causes worth a line.
          if (out.status != control::ControlStatus::kFinished) event(t, "controller", control::to_string(out.status));
          last_status = out.status;
        }
        const double deviation = std::abs(out.command.steering_rad - truth.steering_rad);
        if (std::abs(truth.vx_mps) > 0.1 && deviation > sc.safety.max_steering_deviation_rad) {
          if (steering_deviating_since < 0.0) steering_deviating_since = t;
        } else {
          steering_deviating_since = -1.0;
        }
        // Collision imminent: the van's own motion (its speed and actual
        // steering, whatever the plan says) over its stopping distance plus
        // half a metre, against what the sensors saw (the bare body). Catches an actuator
        // that does not follow and any deviation from the checked path; the
        // van then brakes with all it has (other stops brake at safety.emergency_decel_mps2).
        double imminent_at = -1.0;
        if (body_checker && std::abs(odo_v) > 0.1) {
          // Not past the segment's end, where the van stops anyway (a space's end, a cusp).
          const double reach = std::min(odo_v * odo_v / (2.0 * sc.safety.emergency_decel_mps2) + 0.5,
                                        out.tracking.remaining_in_segment_m);
          const double kappa = std::tan(truth.steering_rad) / params.geometry.wheelbase_m;
          const double sign = odo_v > 0.0 ? 1.0 : -1.0;
          for (double s = 0.25; s <= reach + 1e-9 && imminent_at < 0.0; s += 0.25) {
            if (body_checker->in_collision(planning::drive_arc(est.pose(), kappa, sign * s))) imminent_at = s;
          }
        }
        if (imminent_at >= 0.0) {
          char b[128];
          std::snprintf(b, sizeof b, "collision imminent %.2f m ahead at steering %.2f rad (command %.2f)", imminent_at,
                        truth.steering_rad, out.command.steering_rad);
          emergency_stop(t, b, true);
        } else if (std::abs(out.tracking.cross_track_m) > sc.safety.max_tracking_error_m) {
          char b[96];
          std::snprintf(b, sizeof b, "tracking error %.2f m (limit %.2f m)", out.tracking.cross_track_m,
                        sc.safety.max_tracking_error_m);
          emergency_stop(t, b);
        } else if (steering_deviating_since >= 0.0 && t - steering_deviating_since >= sc.safety.steering_fault_time_s) {
          char b[112];
          std::snprintf(b, sizeof b, "steering actuator: %.2f rad from the command for %.1f s", deviation,
                        t - steering_deviating_since);
          emergency_stop(t, b);
          steering_deviating_since = -1.0;
        }
        // The path ahead against what the sensors saw (a way out planned
        // with the bare body: against the bare body).
        const control::Tracking& tr = out.tracking;
        const Path& path = reference.path();
        const bool escaping = planner && plan_margin_m < sc.safety.blocked_margin_m;
        const collision::FclCollisionChecker* ahead_checker = escaping ? &*body_checker : &*blocked_checker;
        double blocked_at = -1.0;
        Pose2 blocked_pose;
        if (planner) {
          if (const auto b = first_blocked(path, tr.index, tr.s_m, sc.safety.lookahead_m, *ahead_checker)) {
            blocked_at = b->ahead_m;
            blocked_pose = b->pose;
          }
        }
        if (escaping && blocked_at < 0.0 && t >= next_retry && tr.s_m >= 1.0 &&
            !blocked_checker->in_collision(est.pose())) {
          // A metre out and clear of the thin margin: the rest of the way
          // with the margins, or a stop (the way out is not a way to the goal).
          ++sum.replans;
          event(t, "escaped", "clear of the thin margin: planning with the margins");
          if (!plan_from(est.pose(), t)) {
            emergency_stop(t, "no path with the margins from where the way out led");
            next_retry = t + 1.0;
          }
        }
        if (blocked_at >= 0.0) {
          const double v = std::abs(truth.vx_mps);
          const double stop = v * v / (2.0 * sc.safety.emergency_decel_mps2) + sc.safety.stop_margin_m;
          char buf[160];
          std::snprintf(buf, sizeof buf, "path blocked %.1f m ahead (pose %.2f, %.2f) at %.2f m/s", blocked_at,
                        blocked_pose.x_m, blocked_pose.y_m, v);
          if (blocked_at <= stop) {
            emergency_stop(t, buf);
          } else {
            ++sum.replans;
            have_plan = plan_from(est.pose(), t);
            if (!have_plan) {
              mode = Mode::kEmergencyStop;
              next_retry = t + 1.0;
            }
          }
        }
        // Stalled: standing still for 3 s without finishing (e.g. stopped beside
        // the goal with a lateral offset the tracker cannot remove): a new plan
        // from here, at most three times.
        // (A route is not re-planned: its scenario ends by timeout instead.)
        if (!on_route && out.status != control::ControlStatus::kFinished && std::abs(truth.vx_mps) < 0.05) {
          if (stalled_since < 0.0) stalled_since = t;
          if (t - stalled_since >= 3.0 && corrections < 3) {
            stalled_since = -1.0;
            if (!correct(t, "stalled", "standing still for 3 s without arriving")) {
              mode = Mode::kEmergencyStop;
              next_retry = t + 1.0;
            }
          }
        } else {
          stalled_since = -1.0;
        }
        if (out.status == control::ControlStatus::kFinished && on_route) {
          std::tie(sum.final_position_error_m, sum.final_yaw_error_rad) = goal_error(truth.pose);
          sum.end_reason = "finished";
          event(t, "finished", "end of the route");
        } else if (out.status == control::ControlStatus::kFinished) {
          const auto [best_pos, best_yaw] = goal_error(truth.pose);
          sum.final_position_error_m = best_pos;
          sum.final_yaw_error_rad = best_yaw;
          if (best_pos <= sc.parked.position_m && best_yaw <= sc.parked.yaw_rad &&
              std::abs(truth.vx_mps) <= sc.parked.speed_mps) {
            sum.parked = true;
            sum.end_reason = "parked";
            mode = Mode::kParked;
            event(t, "parked", "");
            event(t, "mode", to_string(mode));
          } else if (std::abs(truth.vx_mps) <= sc.parked.speed_mps) {
            // Stopped at the end of the path but outside the tolerance: a driver
            // would pull forward and try again; so does a new plan from here.
            char buf[96];
            std::snprintf(buf, sizeof buf, "stopped %.2f m / %.1f deg from the goal", best_pos,
                          best_yaw * 180.0 / M_PI);
            if (corrections >= 3 || !correct(t, "off_target", buf, kCorrectionStraightM)) {
              sum.end_reason = "finished_off_target";
            }
          }
        }
      }
      if (mode == Mode::kEmergencyStop) {
        const double decel_pct =
            full_brake ? 100.0 : std::min(100.0, 100.0 * sc.safety.emergency_decel_mps2 / params.brakes.max_decel_mps2);
        cmd = Command{truth.steering_rad, 0.0, decel_pct, cmd.gear};
        if (std::abs(truth.vx_mps) < 0.05) {
          if (stopped_since < 0.0) stopped_since = t;
          if (t - stopped_since >= sc.safety.resume_delay_s && t >= next_retry && localized) {
            ++sum.replans;
            have_plan = plan_from(est.pose(), t);
            if (have_plan) {
              mode = Mode::kAuto;
              full_brake = false;  // the next stop that is not an emergency_stop() brakes as configured
              event(t, "mode", to_string(mode));
            } else {
              next_retry = t + 1.0;
            }
          }
        }
      }

      // Record this step.
      const map::Polygon body = footprint.polygon(truth.pose);
      const double clearance = world.clearance_m(body);
      sum.min_clearance_m = std::min(sum.min_clearance_m, clearance);
      const double lat = snap.lat_accel_mps2;
      if (step > 0) sum.max_lat_jerk_mps3 = std::max(sum.max_lat_jerk_mps3, std::abs(lat - prev_lat) / dt);
      prev_lat = lat;
      sum.max_lat_accel_mps2 = std::max(sum.max_lat_accel_mps2, std::abs(lat));
      sum.energy_pedal_q += std::max(0.0, cmd.pedal_pct) / 3600.0 * (dt / 0.1);  // eq. (32), samples at 10 Hz
      const bool tracking = mode == Mode::kAuto && have_plan;
      control::ReferencePoint rp;
      if (tracking) {
        truth_tracking = reference.track(truth, truth_tracking);
        rp = reference.window(truth_tracking, 1, dt).front();
        cross.push_back(truth_tracking.cross_track_m);
        speed_error.push_back(truth.vx_mps - rp.v_mps);
        sum.max_heading_error_rad = std::max(sum.max_heading_error_rad, std::abs(truth_tracking.heading_error_rad));
        solve_ms.push_back(out.compute_time_ms);
      }
      // Ipopt's iterations of this step's solve (0: no solve this step, or no MPC).
      int iterations = 0;
      if (mpc && mpc->solve_count() != solves_logged) {
        solves_logged = mpc->solve_count();
        iterations = mpc->last_solution().iterations;
      }
      if (csv.is_open()) {
        char row[640];
        std::snprintf(row, sizeof row,
                      "%.2f,%.4f,%.4f,%.5f,%.4f,%.5f,%.5f,%.2f,%.2f,%d,%s,%.4f,%.4f,%.5f,%.4f,%.4f,%.5f,%.4f,%.5f,%.3f,"
                      "%.4f,%.3f,%s,%d\n",
                      t, truth.pose.x_m, truth.pose.y_m, truth.pose.yaw_rad, truth.vx_mps, truth.steering_rad,
                      cmd.steering_rad, cmd.pedal_pct, cmd.brake_pct, static_cast<int>(cmd.gear), to_string(mode),
                      rp.pose.x_m, rp.pose.y_m, rp.pose.yaw_rad, rp.v_mps,
                      tracking ? truth_tracking.cross_track_m : 0.0, tracking ? truth_tracking.heading_error_rad : 0.0,
                      lat, truth.yaw_rate_radps, opt.deterministic ? 0.0 : out.compute_time_ms, snap.energy_used_wh,
                      clearance, tracking ? control::to_string(out.status) : "-", iterations);
        csv << row;
      }
      if (clearance <= 0.0) {  // clearance_m is 0 exactly when the body collides
        ++sum.collisions;
        sum.end_reason = "collision";
        event(t, "collision", "");
        break;
      }
      if (mode == Mode::kParked || !sum.end_reason.empty()) break;

      Command applied = cmd;
      if (can) {
        hil::RigState rig;
        rig.steering_rad = truth.steering_rad;
        if (mode == Mode::kManual) {  // the driver model at the rig's wheel and pedals
          rig.driver_present = true;
          rig.driver_wheel_rad = cmd.steering_rad * params.steering.ratio;
          rig.driver_accel_pct = cmd.pedal_pct;
          rig.driver_brake_pct = cmd.brake_pct;
        }
        const Fault* delay = fault(FaultType::kCanDelay, t);
        can->set_link_fault({fault(FaultType::kCanLoss, t) != nullptr, fault(FaultType::kCanCorrupt, t) != nullptr,
                             delay ? delay->magnitude : 0.0});
        const int watchdog = can->rig_timeouts();
        applied = can->step(cmd, rig, t);
        if (can->rig_timeouts() != watchdog)
          event(t, "rig_watchdog", "no valid command frame for 0.25 s: the rig brakes");
        if (can->gate().mode() != gate_mode) {
          gate_mode = can->gate().mode();
          event(t, "gate", std::string(hil::to_string(gate_mode)) + ": " + can->gate().reason());
        }
      }
      // A weak EPS limits what the actuator does, whichever way the command
      // reached it (directly or through the CAN loop's rig).
      if (const Fault* weak = fault(FaultType::kSteeringRateLimit, t)) {
        const double step_rad = weak->magnitude * dt;
        applied.steering_rad =
            applied_steering + std::clamp(applied.steering_rad - applied_steering, -step_rad, step_rad);
      }
      applied_steering = applied.steering_rad;
      step_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - step_t0).count() -
                        planning_in_step_ms);
      for (int i = 0; i < substeps; ++i) plant.step(applied, sc.plant_dt_s);
    }
  } catch (const std::exception& e) {
    sum.end_reason = "error";
    sum.error = e.what();
    event(static_cast<double>(step) * dt, "error", e.what());
  }
  if (csv.is_open()) csv.flush();

  const vehicle::PlantSnapshot last = plant.snapshot();
  sum.final_pose = last.state.pose;
  sum.sim_time_s = static_cast<double>(step) * dt;
  sum.energy_wh = last.energy_used_wh;
  if (!sum.parked && sum.end_reason != "collision") {
    std::tie(sum.final_position_error_m, sum.final_yaw_error_rad) = goal_error(last.state.pose);
  }
  if (!cross.empty()) {
    double s2 = 0.0;
    for (double c : cross) {
      sum.max_cross_track_m = std::max(sum.max_cross_track_m, std::abs(c));
      s2 += c * c;
    }
    sum.rms_cross_track_m = std::sqrt(s2 / static_cast<double>(cross.size()));
    double e2 = 0.0;
    for (double e : speed_error) e2 += e * e;
    sum.rms_speed_error_mps = std::sqrt(e2 / static_cast<double>(speed_error.size()));
  }
  if (!std::isfinite(sum.min_clearance_m)) sum.min_clearance_m = 0.0;
  if (!opt.deterministic) {
    sum.solve_median_ms = percentile(solve_ms, 50.0);
    sum.solve_p99_ms = percentile(solve_ms, 99.0);
    sum.solve_max_ms = solve_ms.empty() ? 0.0 : *std::max_element(solve_ms.begin(), solve_ms.end());
    sum.step_median_ms = percentile(step_ms, 50.0);
    sum.step_p99_ms = percentile(step_ms, 99.0);
    sum.step_max_ms = step_ms.empty() ? 0.0 : *std::max_element(step_ms.begin(), step_ms.end());
    sum.steps_over_50ms =
        static_cast<int>(std::count_if(step_ms.begin(), step_ms.end(), [](double v) { return v > 50.0; }));
  }
  sum.wall_time_s = std::chrono::duration<double>(Clock::now() - wall0).count();
  sum.real_time_factor = sum.wall_time_s > 0.0 ? sum.sim_time_s / sum.wall_time_s : 0.0;
  if (!opt.out_dir.empty()) {
    // The scripted obstacles as they stand at the end, for the plots.
    std::ofstream ob(opt.out_dir + "/obstacles.csv");
    ob << "id,vertex,x,y\n";
    for (std::size_t i = 0; i < world.active_obstacles().size(); ++i) {
      const auto& verts = world.active_obstacles()[i].vertices;
      for (std::size_t k = 0; k < verts.size(); ++k) {
        ob << world.active_ids()[i] << ',' << k << ',' << verts[k].x_m << ',' << verts[k].y_m << '\n';
      }
    }
    std::ofstream js(opt.out_dir + "/summary.json");
    js << summary_json(sum);
    if (!js) throw Error(opt.out_dir + "/summary.json", "cannot write");
  }
  return sum;
}

}  // namespace autodrive::sim
