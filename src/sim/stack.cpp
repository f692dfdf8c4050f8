#include "autodrive/sim/stack.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <future>
#include <string>

#include "autodrive/control/config_io.hpp"
#include "autodrive/control/pid.hpp"
#include "autodrive/planning/config_io.hpp"

namespace autodrive::sim {

RangeSensorConfig radar_config(const Scenario& sc, const vehicle::VehicleParams& params) {
  return sc.radar ? *sc.radar : default_radar(params.geometry.length_m - params.geometry.rear_overhang_m);
}

collision::Footprint van_footprint(const vehicle::VehicleParams& params) {
  const auto& g = params.geometry;
  return collision::Footprint::from_dimensions(g.wheelbase_m, g.front_overhang_m(), g.rear_overhang_m, g.width_m);
}

planning::PlannerConfig planner_config(const Scenario& sc, const vehicle::VehicleParams& params) {
  planning::PlannerConfig c =
      sc.planner_file.empty() ? planning::PlannerConfig{} : planning::load_planner_config(sc.planner_file);
  c.wheelbase_m = params.geometry.wheelbase_m;
  c.max_steering_rad = params.steering.max_angle_rad;
  return c;
}

collision::Footprint planning_footprint(const Scenario& sc, const vehicle::VehicleParams& params) {
  collision::Footprint f = van_footprint(params);
  f.margin_m = sc.safety.planning_margin_m;
  return f;
}

std::unique_ptr<control::Controller> make_controller(const Scenario& sc, const vehicle::VehicleParams& params,
                                                     const ControllerOverrides& o) {
  if (sc.controller != ControllerType::kMpc) {
    control::PidConfig c = control::load_pid_config(sc.controller_file);
    if (sc.controller == ControllerType::kPurePursuit) c.lateral_law = control::LateralLaw::kPurePursuit;
    return std::make_unique<control::PidController>(params, c);
  }
  control::MpcConfig mc = control::load_mpc_config(sc.controller_file);
  if (o.mpc_time_cap_s > 0.0) mc.solver.max_cpu_time_s = o.mpc_time_cap_s;
  if (o.mpc_weights) mc.weights = *o.mpc_weights;  // the controller validates them
  return std::make_unique<control::MpcController>(params, mc);
}

control::SpeedProfileConfig speed_profile(const Scenario& sc, const vehicle::VehicleParams& params) {
  control::SpeedProfileConfig speed = sc.speed;
  // A planner's path may switch the steering quickly; a route's reference is
  // smooth and its scenario states the speed it is driven at.
  if (sc.route_file.empty() && speed.max_steering_rate_radps == 0.0) {
    speed.max_steering_rate_radps = 0.8 * params.steering.max_rate_radps;  // with a fifth in reserve for corrections
    speed.wheelbase_m = params.geometry.wheelbase_m;
  }
  if (sc.route_file.empty() && speed.standstill_steering_tolerance_rad == 0.0) {
    speed.standstill_steering_tolerance_rad = 0.05;  // turn the wheel at a cusp before moving off
    speed.wheelbase_m = params.geometry.wheelbase_m;
  }
  return speed;
}

hil::GateConfig gate_config(const Scenario& sc, const vehicle::VehicleParams& params) {
  hil::GateConfig gc;
  gc.max_steer_rad = params.steering.max_angle_rad;
  gc.max_steer_rate_radps = params.steering.max_rate_radps;
  gc.command_timeout_s = 1.5 * sc.control_dt_s;
  return gc;
}

std::string can_dbc_file(const Scenario& sc) {
  if (!sc.can_dbc.empty()) return sc.can_dbc;
  return (std::filesystem::path(sc.vehicle_file).parent_path() / "evan.dbc").string();
}

std::optional<Blocked> first_blocked(const Path& path, std::size_t from_index, double s_now_m, double lookahead_m,
                                     const collision::FclCollisionChecker& checker) {
  for (std::size_t i = from_index; i < path.size(); i += 3) {
    const double ahead = path[i].s_m - s_now_m;
    if (ahead > lookahead_m) break;
    if (checker.in_collision(path[i].pose)) return Blocked{std::max(0.0, ahead), path[i].pose};
  }
  return std::nullopt;
}

std::vector<double> close_speed_caps(const Path& path, const collision::FclCollisionChecker& body,
                                     const SafetyConfig& safety, double cruise_mps) {
  const double near = safety.close_clearance_m;
  if (near <= 0.0 || safety.close_speed_mps >= cruise_mps) return {};
  std::vector<double> caps(path.size(), cruise_mps);
  bool any = false;
  for (std::size_t i = 0; i < path.size(); ++i) {
    // The distance field's bound (never above the truth, within about 0.2 m
    // of it): an FCL distance query per point would cost a plan 0.1-0.3 s.
    const double c = body.clearance_bound_m(path[i].pose);
    if (c >= near) continue;
    caps[i] = safety.close_speed_mps + (cruise_mps - safety.close_speed_mps) * c / near;
    any = true;
  }
  if (!any) caps.clear();
  return caps;
}

std::vector<Pose2> target_goals(const Scenario& sc, const map::ParkingLot& lot, const vehicle::VehicleParams& params) {
  if (sc.target_pose) return {*sc.target_pose};
  return planning::parking_goals(lot.space(sc.target_space), sc.target_direction, planning_footprint(sc, params));
}

MarginPlanner::MarginPlanner(const Scenario& sc, const vehicle::VehicleParams& params, const map::OccupancyGrid& grid,
                             const MarginPlannerOptions& options)
    : config_(planner_config(sc, params)), van_(van_footprint(params)), grid_(grid) {
  config_.record_tree = config_.record_tree || options.record_tree;
  margins_.push_back(sc.safety.planning_margin_m);
  if (sc.safety.blocked_margin_m < margins_.back()) margins_.push_back(sc.safety.blocked_margin_m);
  if (options.bare_body_escape && margins_.back() > 0.0) {
    escape_ = margins_.size();
    margins_.push_back(0.0);
  }
  planners_.resize(margins_.size());
  collision::Footprint f = van_;
  f.margin_m = margins_.front();
  planners_.front() = std::make_unique<planning::HybridAStar>(config_, f, grid_);
}

planning::HybridAStar& MarginPlanner::attempt(std::size_t i) {
  if (!planners_[i]) {
    collision::Footprint f = van_;
    f.margin_m = margins_[i];
    planners_[i] = std::make_unique<planning::HybridAStar>(config_, f, grid_);
  }
  return *planners_[i];
}

namespace {

// The search polls its cancel function every 32 expansions.
constexpr long long kPollExpansions = 32;

std::string attempt_note(double margin_m, double previous_m, const planning::PlanResult& previous) {
  char b[200];
  std::snprintf(b, sizeof b, " (margin %.2f m; with %.2f m: %s)", margin_m, previous_m,
                previous.message.empty() ? planning::to_string(previous.status) : previous.message.c_str());
  return b;
}

}  // namespace

MarginPlanner::Outcome MarginPlanner::race(const planning::PlanRequest& request) {
  // The rule, on expansion counts only (so that a run repeats exactly however
  // the threads are scheduled): the planning margin's path wins if it took at
  // most max(kRaceFloorExpansions, kRaceRatio x the thin margin's count).
  // Each search is cancelled as soon as it can no longer change the outcome.
  planning::HybridAStar& wide = attempt(0);
  planning::HybridAStar& thin = attempt(1);
  std::atomic<long long> wide_solved_at{-1}, thin_solved_at{-1};
  std::atomic<bool> abandon{false};
  const auto t0 = std::chrono::steady_clock::now();
  auto caller_cancelled = [&request] { return request.cancel && request.cancel(); };
  planning::PlanRequest thin_request = request;
  thin_request.cancel = [&, polls = 0LL]() mutable {
    if (abandon.load() || caller_cancelled()) return true;
    const long long done = ++polls * kPollExpansions, w = wide_solved_at.load();
    return w >= 0 && (w <= kRaceFloorExpansions || kRaceRatio * done > w);
  };
  std::future<planning::PlanResult> thin_future =
      std::async(std::launch::async, [&thin, &thin_request, &thin_solved_at] {
        planning::PlanResult r = thin.plan(thin_request);
        if (r.solved()) thin_solved_at.store(r.stats.expansions);
        return r;
      });
  planning::PlanRequest wide_request = request;
  wide_request.cancel = [&, polls = 0LL]() mutable {
    if (caller_cancelled()) return true;
    const long long done = ++polls * kPollExpansions, e = thin_solved_at.load();
    return e >= 0 && done > std::max(kRaceFloorExpansions, kRaceRatio * e);
  };
  planning::PlanResult w;
  try {
    w = wide.plan(wide_request);
  } catch (...) {
    abandon.store(true);
    thin_future.wait();
    throw;
  }
  if (w.solved()) wide_solved_at.store(w.stats.expansions);
  planning::PlanResult t = thin_future.get();
  Outcome o;
  o.time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const bool wide_wins = w.solved() && (!t.solved() || w.stats.expansions <= std::max(kRaceFloorExpansions,
                                                                                      kRaceRatio * t.stats.expansions));
  // Without a thin path the wide search was cancelled only by the caller.
  if (wide_wins || (w.status == planning::PlanStatus::kCancelled && !t.solved())) {
    o.result = std::move(w);
    o.margin_m = margins_[0];
    return o;
  }
  if (w.status == planning::PlanStatus::kCancelled || w.solved()) {
    w.message = "no path within " + std::to_string(std::max(kRaceFloorExpansions, kRaceRatio * t.stats.expansions)) +
                " expansions (the larger of " + std::to_string(kRaceFloorExpansions) + " and " +
                std::to_string(kRaceRatio) + "x the thinner margin's " + std::to_string(t.stats.expansions) + ")";
  }
  o.note = attempt_note(margins_[1], margins_[0], w);
  o.result = std::move(t);
  o.margin_m = margins_[1];
  return o;
}

MarginPlanner::Outcome MarginPlanner::plan(const planning::PlanRequest& request) {
  // The planning margin and the thin one search side by side (two cores: the
  // wall time of the faster that wins); the bare body only after both.
  const bool racing = margins_.size() > 1 && escape_ != 1;
  Outcome o;
  if (racing) {
    o = race(request);
  } else {
    o.result = attempt(0).plan(request);
    o.time_ms = o.result.stats.time_ms;
    o.margin_m = margins_[0];
  }
  for (std::size_t i = racing ? 2 : 1; i < margins_.size() && !o.result.solved(); ++i) {
    const planning::PlanStatus last = o.result.status;
    // The bare body only to get out of where the thin margin touches or
    // hems the van in (the search ended within a few expansions).
    const bool hemmed = last == planning::PlanStatus::kInvalidStart ||
                        (last == planning::PlanStatus::kNoPath && o.result.stats.expansions < kHemmedExpansions);
    if (last == planning::PlanStatus::kCancelled || (i == escape_ && !hemmed)) break;
    o.note = attempt_note(margins_[i], margins_[i - 1], o.result) + o.note;
    o.result = attempt(i).plan(request);
    o.time_ms += o.result.stats.time_ms;
    o.margin_m = margins_[i];
  }
  return o;
}

void MarginPlanner::update_grid(const map::OccupancyGrid& grid, const std::vector<map::CellIndex>& changed) {
  grid_ = grid;
  for (auto& p : planners_) {
    if (p) p->update_grid(grid, changed);
  }
}

}  // namespace autodrive::sim
