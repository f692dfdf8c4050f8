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

#include "autodrive/control/mpc.hpp"
#include "autodrive/core/error.hpp"
#include "autodrive/core/stats.hpp"
#include "autodrive/map/map_io.hpp"
#include "autodrive/map/parking_lot.hpp"
#include "autodrive/map/route.hpp"
#include "autodrive/sim/simulated_van.hpp"
#include "autodrive/stack/stack.hpp"
#include "autodrive/vehicle/params.hpp"

namespace autodrive::sim {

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
  if (c.space && *c.space != space) out.push_back("space is " + space + ", expected " + *c.space);
  if (c.end_reason && *c.end_reason != end_reason) {
    out.push_back("end_reason is " + end_reason + ", expected " + *c.end_reason);
  }
  return out;
}

std::string summary_json(const RunSummary& s) {
  nlohmann::json events = nlohmann::json::array();
  for (const RunEvent& e : s.events) events.push_back({{"t", e.t_s}, {"type", e.type}, {"detail", e.detail}});
  const nlohmann::json j = {
      {"scenario", s.scenario},
      {"parked", s.parked},
      {"end_reason", s.end_reason},
      {"error", s.error},
      {"space", s.space},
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
      {"solve_time_ms",
       {{"median", s.solve_median_ms}, {"p99", s.solve_p99_ms}, {"max", s.solve_max_ms}, {"late", s.solves_late}}},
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

namespace {

using Clock = std::chrono::steady_clock;

/// The run folder: run.csv (a row per control step), paths.csv (every plan),
/// and at the end obstacles.csv and summary.json.
class RunFolder {
 public:
  explicit RunFolder(const std::string& dir) : dir_(dir) {
    if (dir_.empty()) return;
    std::error_code ec;
    std::filesystem::create_directories(dir_, ec);
    if (ec) throw Error(dir_, "cannot create the run folder: " + ec.message());
    csv_.open(dir_ + "/run.csv");
    paths_.open(dir_ + "/paths.csv");
    if (!csv_ || !paths_) throw Error(dir_, "cannot write the run folder");
    csv_ << "t,x,y,yaw,v,steering_rad,steering_cmd_rad,pedal_pct,brake_pct,gear,mode,ref_x,ref_y,ref_yaw,ref_v,"
            "cross_track_m,heading_error_rad,lat_accel_mps2,yaw_rate_radps,solve_time_ms,energy_wh,clearance_m,"
            "controller_status,mpc_iterations\n";
    paths_ << "plan,i,x,y,yaw,direction\n";
  }
  bool open() const noexcept { return !dir_.empty(); }
  std::string file(const char* name) const { return dir_.empty() ? "" : dir_ + "/" + name; }

  void path(const Path& path) {
    if (!paths_.is_open()) return;
    for (std::size_t i = 0; i < path.size(); ++i) {
      const PathPoint& p = path[i];
      paths_ << plans_ << ',' << i << ',' << p.pose.x_m << ',' << p.pose.y_m << ',' << p.pose.yaw_rad << ','
             << (p.direction == Direction::kForward ? 1 : -1) << '\n';
    }
    ++plans_;
  }
  void row(const char* text) {
    if (csv_.is_open()) csv_ << text;
  }
  void finish(const World& world, const RunSummary& sum) {
    if (dir_.empty()) return;
    csv_.flush();
    // The scripted obstacles as they stand at the end, for the plots.
    std::ofstream ob(dir_ + "/obstacles.csv");
    ob << "id,vertex,x,y\n";
    for (std::size_t i = 0; i < world.active_obstacles().size(); ++i) {
      const auto& verts = world.active_obstacles()[i].vertices;
      for (std::size_t k = 0; k < verts.size(); ++k) {
        ob << world.active_ids()[i] << ',' << k << ',' << verts[k].x_m << ',' << verts[k].y_m << '\n';
      }
    }
    std::ofstream js(dir_ + "/summary.json");
    js << summary_json(sum);
    if (!js) throw Error(dir_ + "/summary.json", "cannot write");
  }

 private:
  std::string dir_;
  std::ofstream csv_, paths_;
  int plans_{0};
};

}  // namespace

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
  const stack::StackConfig config = stack_config(sc, opt.controller);
  const vehicle::VehicleParams& params = config.vehicle;
  const collision::Footprint footprint = stack::van_footprint(params);
  const Path route_path = on_route ? route->to_path() : Path{};
  std::vector<Pose2> goals;
  if (on_route) {
    goals = {route_path.back().pose};
  } else if (sc.target_pose) {
    goals = {*sc.target_pose};
  } else {
    goals = stack::space_goals(config, *lot, sc.target_space, sc.target_direction);
  }
  // The operator's picks when the stack gives up on its target (checked now:
  // an unknown space is an error before the run, not in the middle of it).
  std::vector<std::vector<Pose2>> alternatives;
  for (const std::string& id : sc.target_alternatives) {
    alternatives.push_back(stack::space_goals(config, *lot, id, sc.target_direction));
  }
  std::size_t next_alternative = 0;

  // The simulated van and its world.
  Pose2 start = sc.start ? *sc.start : (on_route ? route_path.front().pose : lot->entrance);
  const Scenario drawn = randomized(sc, &start);  // Monte Carlo offsets from the seed (if any)
  RunFolder folder(opt.out_dir);
  SimulatedVan van(drawn, params, static_map, start, stack::gate_config(config), folder.file("can.log"));
  const bool manual_first = !sc.manual_route.empty();  // MANUAL first when the scenario has a route for the driver

  RunSummary sum;
  sum.scenario = sc.name;
  sum.space = sc.target_space;
  std::vector<double> cross, solve_ms, speed_error, step_ms;
  // Where the vehicle really is relative to the reference (the stack sees
  // its estimate): the tracking KPIs and run.csv use this.
  control::Tracking truth_tracking;
  // The stack's plans: paths.csv and the planning times (the search runs
  // beside the control loop on the van: not in the step's time).
  double planning_in_step_ms = 0.0;
  auto record = [&](std::vector<stack::Event> events, const std::vector<stack::PlanReport>& plans) {
    for (stack::Event& e : events) sum.events.push_back(std::move(e));
    for (const stack::PlanReport& p : plans) {
      if (p.solved) truth_tracking = control::Tracking{};
      if (on_route) continue;
      sum.planning_time_ms.push_back(opt.deterministic ? 0.0 : p.time_ms);
      planning_in_step_ms += p.time_ms;
      if (p.solved) folder.path(p.path);
    }
  };

  // The driving stack, as on the van.
  stack::StackOptions stack_options;
  stack_options.lot = lot;  // its other spaces are keep-out for the planner
  stack_options.plan_latency_s = opt.plan_latency_s;
  stack::Stack stack(config, static_map,
                     on_route ? stack::Task::follow(route_path, route->name) : stack::Task::park(goals), start,
                     manual_first ? Mode::kManual : Mode::kAuto, 0.0, stack_options);
  record(stack.take_events(), stack.take_plans());
  if (stack.end() != stack::End::kNone) sum.end_reason = to_string(stack.end());
  // Optionally through CAN: stack -> gate -> bus -> rig emulator -> plant.
  van.start(!manual_first && sum.end_reason.empty(), sum.events);
  if (van.gate_refused()) sum.end_reason = "gate_refused";
  Command cmd;
  cmd.gear = Gear::kDrive;

  auto* mpc = dynamic_cast<control::MpcController*>(&stack.controller());
  const control::MpcSolverOptions mpc_solver = mpc ? mpc->config().solver : control::MpcSolverOptions{};
  bool mpc_forced = false;
  std::uint64_t solves_logged = 0;
  double prev_lat = 0.0, last_progress = 0.0;
  sum.min_clearance_m = std::numeric_limits<double>::infinity();
  const double dt = sc.control_dt_s;
  std::size_t step = 0;

  // An exception inside the loop ends the run as "error": what was logged
  // until then is kept and the summary says why (nothing is lost).
  try {
    for (; sum.end_reason.empty() && stack.active(); ++step) {
      const auto step_t0 = Clock::now();
      planning_in_step_ms = 0.0;
      const double t = static_cast<double>(step) * dt;
      if (t > sc.duration_s + 1e-9) {
        sum.end_reason = "timeout";
        break;
      }
      if (opt.stop_requested && opt.stop_requested()) {
        sum.end_reason = "interrupted";
        sum.events.push_back({t, "interrupted", "stop requested"});
        break;
      }
      // The simulated world and what the van's sensors make of it.
      stack::Measurements m = van.sense(t, sum.events);
      if (mpc && (van.fault(FaultType::kMpcTimeout, t) != nullptr) != mpc_forced) {
        mpc_forced = !mpc_forced;
        control::MpcSolverOptions o = mpc_solver;
        if (mpc_forced) o.max_cpu_time_s = 1e-9;  // every solve times out: the fallback, then a controlled stop
        mpc->set_solver_options(o);
      }
      if (opt.progress && t - last_progress >= 1.0) {
        opt.progress(t, sc.duration_s);
        last_progress = t;
      }
      const vehicle::PlantSnapshot& snap = van.truth();
      const VehicleState& truth = snap.state;
      if (stack.mode() == Mode::kManual) {
        cmd = van.drive(t, m.handover, sum.events);
        if (van.gate_refused()) sum.end_reason = "gate_refused";
      }

      stack::StackOutput out = stack.step(m);
      record(std::move(out.events), out.plans);
      if (out.command) cmd = *out.command;
      const Mode mode = out.mode;
      // Told that the way to the space is blocked, the operator picks the next one.
      if (stack.end() == stack::End::kBlocked && next_alternative < alternatives.size()) {
        const std::string& id = sc.target_alternatives[next_alternative];
        goals = alternatives[next_alternative++];
        stack.set_goals(goals, t);
        sum.space = id;
        sum.events.push_back({t, "operator", "picks " + id});
        record(stack.take_events(), stack.take_plans());
      }
      if (stack.end() != stack::End::kNone && sum.end_reason.empty()) sum.end_reason = to_string(stack.end());
      sum.parked = stack.end() == stack::End::kParked;

      // Record this step.
      const map::Polygon body = footprint.polygon(truth.pose);
      const double clearance = van.world().clearance_m(body);
      sum.min_clearance_m = std::min(sum.min_clearance_m, clearance);
      const double lat = snap.lat_accel_mps2;
      if (step > 0) sum.max_lat_jerk_mps3 = std::max(sum.max_lat_jerk_mps3, std::abs(lat - prev_lat) / dt);
      prev_lat = lat;
      sum.max_lat_accel_mps2 = std::max(sum.max_lat_accel_mps2, std::abs(lat));
      sum.energy_pedal_q += std::max(0.0, cmd.pedal_pct) / 3600.0 * (dt / 0.1);  // eq. (32), samples at 10 Hz
      const bool tracking = mode == Mode::kAuto && stack.supervisor().planned();
      control::ReferencePoint rp;
      if (tracking) {
        truth_tracking = stack.reference().track(truth, truth_tracking);
        rp = stack.reference().window(truth_tracking, 1, dt).front();
        cross.push_back(truth_tracking.cross_track_m);
        speed_error.push_back(truth.vx_mps - rp.v_mps);
        sum.max_heading_error_rad = std::max(sum.max_heading_error_rad, std::abs(truth_tracking.heading_error_rad));
        solve_ms.push_back(out.control.compute_time_ms);
      }
      // Ipopt's iterations of this step's solve (0: no solve this step, or no MPC).
      int iterations = 0;
      if (mpc && mpc->solve_count() != solves_logged) {
        solves_logged = mpc->solve_count();
        iterations = mpc->last_solution().iterations;
      }
      if (folder.open()) {
        char row[640];
        std::snprintf(row, sizeof row,
                      "%.2f,%.4f,%.4f,%.5f,%.4f,%.5f,%.5f,%.2f,%.2f,%d,%s,%.4f,%.4f,%.5f,%.4f,%.4f,%.5f,%.4f,%.5f,%.3f,"
                      "%.4f,%.3f,%s,%d\n",
                      t, truth.pose.x_m, truth.pose.y_m, truth.pose.yaw_rad, truth.vx_mps, truth.steering_rad,
                      cmd.steering_rad, cmd.pedal_pct, cmd.brake_pct, static_cast<int>(cmd.gear), to_string(mode),
                      rp.pose.x_m, rp.pose.y_m, rp.pose.yaw_rad, rp.v_mps,
                      tracking ? truth_tracking.cross_track_m : 0.0, tracking ? truth_tracking.heading_error_rad : 0.0,
                      lat, truth.yaw_rate_radps, opt.deterministic ? 0.0 : out.control.compute_time_ms,
                      snap.energy_used_wh, clearance, tracking ? control::to_string(out.control.status) : "-",
                      iterations);
        folder.row(row);
      }
      if (clearance <= 0.0) {  // clearance_m is 0 exactly when the body collides
        ++sum.collisions;
        sum.end_reason = "collision";
        sum.events.push_back({t, "collision", ""});
        break;
      }
      if (!sum.end_reason.empty()) break;

      // Not the planner's time, nor the wait that stands in for real time between steps.
      step_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - step_t0).count() -
                        planning_in_step_ms - out.control.waited_ms);
      van.actuate(cmd, mode == Mode::kManual, t, sum.events);
    }
  } catch (const std::exception& e) {
    sum.end_reason = "error";
    sum.error = e.what();
    sum.events.push_back({static_cast<double>(step) * dt, "error", e.what()});
  }

  const vehicle::PlantSnapshot last = van.final_state();
  sum.faults_injected = van.faults_injected();
  sum.final_pose = last.state.pose;
  sum.sim_time_s = static_cast<double>(step) * dt;
  sum.energy_wh = last.energy_used_wh;
  sum.emergency_stops = stack.supervisor().emergency_stops();
  sum.replans = stack.supervisor().replans();
  sum.gps_fixes_rejected = stack.gps_fixes_rejected();
  if (mpc) sum.solves_late = static_cast<int>(mpc->late_solves());
  if (sum.end_reason != "collision") {
    std::tie(sum.final_position_error_m, sum.final_yaw_error_rad) = stack::goal_error(goals, last.state.pose);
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
  folder.finish(van.world(), sum);
  return sum;
}

}  // namespace autodrive::sim
