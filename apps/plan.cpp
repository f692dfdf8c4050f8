#include "plan.hpp"

#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "autodrive/core/error.hpp"

#include "plan_png.hpp"
#include "planning_setup.hpp"

namespace autodrive::apps {
namespace {

Pose2 pose_arg(const std::vector<double>& v, const char* name) {
  if (v.size() != 3) throw Error(std::string("--") + name, "expected x y yaw (3 numbers)");
  const Pose2 p{v[0], v[1], v[2]};
  if (!p.is_finite()) throw Error(std::string("--") + name, "not finite");
  return p;
}

}  // namespace

int run_plan(const PlanOptions& opt) {
  if (opt.lot_file.empty() == opt.tpcap_file.empty()) throw Error("autodrive plan", "give either --lot or --tpcap");
  PlanningWorld w;
  planning::PlanRequest req;
  req.max_time_ms = opt.time_limit_ms;
  req.final_straight_m = opt.final_straight_m;
  if (!opt.tpcap_file.empty()) {
    map::TpcapCase tc;
    w = tpcap_world(opt.tpcap_file, opt.steering_limit_rad, opt.config_file, tc);
    req.start = opt.start.empty() ? tc.start : w.to_local(pose_arg(opt.start, "start"));
    req.goals = {opt.goal.empty() ? tc.goal : w.to_local(pose_arg(opt.goal, "goal"))};
  } else {
    w = lot_world(opt.lot_file, opt.vehicle_file, opt.config_file);
    req.start = opt.start.empty() ? w.lot.entrance : pose_arg(opt.start, "start");
    if (!opt.space.empty() == !opt.goal.empty()) throw Error("autodrive plan", "give either --space or --goal");
    req.goals = opt.space.empty() ? std::vector<Pose2>{pose_arg(opt.goal, "goal")}
                                  : planning::parking_goals(
                                        w.lot.space(opt.space),
                                        planning::parse_parking_choice(opt.direction, "--direction"), w.footprint);
    if (!opt.space_crossing.empty())
      w.lot.space_crossing = map::parse_space_crossing(opt.space_crossing, "--space-crossing");
    // The lot's other spaces are keep-out (its space_crossing), as for the stack.
    req.keep_out = planning::lot_keep_out(w.lot, w.footprint, req.start, req.goals);
    if (w.lot.space_crossing == map::SpaceCrossing::kCost) req.keep_out_cost_per_m = w.lot.crossing_cost_per_m;
  }
  w.config.record_tree = !opt.png_file.empty();
  planning::HybridAStar planner(w.config, w.footprint, w.grid, w.polygons);
  const planning::PlanResult r = planner.plan(req);

  const planning::PathCheck check = planning::check_path(r.path, planner.checker());
  double pos_err = NAN, yaw_err = NAN;
  if (r.solved()) {
    const Pose2& goal = req.goals[static_cast<std::size_t>(r.goal_index)];
    pos_err = distance(r.path.back().pose, goal);
    yaw_err = std::abs(angle_diff(r.path.back().pose.yaw_rad, goal.yaw_rad));
  }

  if (opt.json) {
    nlohmann::json j;
    j["status"] = planning::to_string(r.status);
    j["message"] = r.message;
    j["planning_time_ms"] = r.stats.time_ms;
    j["expansions"] = r.stats.expansions;
    j["nodes_generated"] = r.stats.nodes_generated;
    j["collision_checks"] = r.stats.collision_checks;
    j["shots_tried"] = r.stats.shots_tried;
    j["segments"] = r.stats.segments;
    j["smoothed_segments"] = r.stats.smoothed_segments;
    j["raw_path_length_m"] = r.raw_path.length_m();
    j["heuristic_time_ms"] = r.stats.heuristic_time_ms;
    j["rs_table_build_ms"] = planner.rs_table_build_ms();
    j["path_length_m"] = r.path.length_m();
    j["cusps"] = r.path.cusp_count();
    j["cost"] = r.cost;
    j["goal_index"] = r.goal_index;
    j["collision_free"] = check.collision_free;
    j["min_clearance_m"] = r.solved() ? check.min_clearance_m : 0.0;
    j["max_curvature_1pm"] = check.max_curvature_1pm;
    j["max_spacing_m"] = check.max_spacing_m;
    j["final_position_error_m"] = r.solved() ? nlohmann::json(pos_err) : nlohmann::json(nullptr);
    j["final_yaw_error_rad"] = r.solved() ? nlohmann::json(yaw_err) : nlohmann::json(nullptr);
    nlohmann::json poses = nlohmann::json::array();
    for (const PathPoint& p : r.path.points()) {
      const Pose2 q = w.to_input(p.pose);
      poses.push_back({q.x_m, q.y_m, q.yaw_rad, p.direction == Direction::kForward ? 1 : -1});
    }
    j["poses"] = poses;
    std::printf("%s\n", j.dump(1).c_str());
  } else {
    std::printf("%s: %s in %.2f ms (%lld expansions)%s%s\n", w.name.c_str(), planning::to_string(r.status),
                r.stats.time_ms, static_cast<long long>(r.stats.expansions), r.message.empty() ? "" : ": ",
                r.message.c_str());
    if (r.solved()) {
      std::printf("  length %.2f m, %zu cusps, min clearance %.3f m, goal error %.2g m / %.2g rad, %s\n",
                  r.path.length_m(), r.path.cusp_count(), check.min_clearance_m, pos_err, yaw_err,
                  check.collision_free ? "collision-free" : "COLLIDES");
    }
  }
  if (!opt.png_file.empty()) {
    draw_plan_png(opt.png_file, w, planner.checker(), req, r);
    if (!opt.json) std::printf("  drawing: %s\n", opt.png_file.c_str());
  }
  // Exit codes: 0 solved, 1 no path (or a budget ran out), 2 bad input.
  if (r.status == planning::PlanStatus::kInvalidStart || r.status == planning::PlanStatus::kInvalidGoal) return 2;
  return r.solved() && check.collision_free ? 0 : 1;
}

}  // namespace autodrive::apps
