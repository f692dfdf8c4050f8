#include "bench_planner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include <nlohmann/json.hpp>

#include "autodrive/core/error.hpp"
#include "autodrive/core/stats.hpp"
#include "autodrive/map/keep_out.hpp"

#include "ompl_baseline.hpp"
#include "planning_setup.hpp"
#include "process.hpp"

namespace autodrive::apps {
namespace {

struct Query {
  std::string name;
  bool tpcap{false};
  int world{0};  ///< index into the worlds
  Pose2 start;
  Pose2 goal;
  std::vector<map::Polygon> keep_out;  ///< the lot's other spaces (its space_crossing)
  double keep_out_cost_per_m{0.0};
};

struct Row {
  Query q;
  bool solved{false};
  std::string status;
  double time_ms{0.0};
  long long expansions{0};
  double length_m{0.0};
  std::size_t cusps{0};
  double min_clearance_m{0.0};
  bool collision_free{false};
  double pos_err_m{0.0};
  double yaw_err_rad{0.0};
  double fcl_time_ms{0.0};    ///< --compare-fcl: the same query with FCL's exact check
  bool fcl_same_path{false};  ///< ... and whether it found the same path
  /// A lot query with keep-out zones is also planned through the spaces
  /// (space_crossing allow), interleaved: the problem RRT* solves.
  bool through{false};
  double through_time_ms{0.0};
  double through_length_m{0.0};
  /// What RRT* is compared with: the query through the spaces where there is one.
  double same_problem_ms() const noexcept { return through ? through_time_ms : time_ms; }
  double same_problem_length_m() const noexcept { return through ? through_length_m : length_m; }
  std::vector<OmplRun> ompl;
};

// No value: NaN (null in the JSON), not a time.
double median(const std::vector<double>& v) {
  return autodrive::median(v, NAN);
}
double percentile(const std::vector<double>& v, double p) {
  return autodrive::percentile(v, p, NAN);
}

/// Lot queries: from the entrance and from aisle positions to free spaces,
/// forward-in and reverse-in (forced), spread over the lot.
std::vector<Query> lot_queries(const PlanningWorld& w) {
  const std::vector<Pose2> starts = {w.lot.entrance,         {30.0, 9.5, 0.0},  {45.0, 27.5, M_PI},
                                     {61.0, 20.0, M_PI / 2}, {20.0, 27.5, 0.0}, {10.0, 35.0, -M_PI / 2}};
  const char* start_names[] = {"entrance", "aisle1_x30", "aisle2_x45", "east_y20", "aisle2_x20", "west_y35"};
  std::vector<const map::ParkingSpace*> free_spaces;
  for (const auto& s : w.lot.spaces) {
    if (!s.occupied) free_spaces.push_back(&s);
  }
  std::vector<Query> out;
  const std::size_t n = 24;
  for (std::size_t i = 0; i < n && !free_spaces.empty(); ++i) {
    const map::ParkingSpace& s = *free_spaces[(i * 7) % free_spaces.size()];
    const bool reverse = i % 2 == 1;
    const std::size_t si = i % starts.size();
    Query q;
    q.world = 0;
    q.start = starts[si];
    q.goal = planning::parking_goals(
                 s, reverse ? planning::ParkingChoice::kReverseIn : planning::ParkingChoice::kForwardIn, w.footprint)
                 .front();
    q.name = std::string("lot/") + start_names[si] + "->" + s.id + (reverse ? "_rev" : "_fwd");
    q.keep_out = planning::lot_keep_out(w.lot, w.footprint, q.start, {q.goal});
    if (w.lot.space_crossing == map::SpaceCrossing::kCost) q.keep_out_cost_per_m = w.lot.crossing_cost_per_m;
    out.push_back(q);
  }
  return out;
}

map::BoundingBox world_bounds(const PlanningWorld& w, const collision::FclCollisionChecker& c) {
  if (w.grid.width() > 0) {
    return {w.grid.origin(), {w.grid.origin().x_m + w.grid.width_m(), w.grid.origin().y_m + w.grid.height_m()}};
  }
  const auto& r = c.distance_field().obstacles();
  return {r.origin(), {r.origin().x_m + r.width_m(), r.origin().y_m + r.height_m()}};
}

}  // namespace

int run_bench_planner(const BenchPlannerOptions& opt) {
  const std::string src = opt.source_dir;
  std::vector<PlanningWorld> worlds;
  std::vector<std::unique_ptr<planning::HybridAStar>> planners;
  std::vector<Query> queries;

  worlds.push_back(lot_world(src + "/maps/parking_lot.lot.yaml", src + "/config/evan.yaml", opt.lot_config));
  if (!opt.space_crossing.empty()) {
    worlds.back().lot.space_crossing = map::parse_space_crossing(opt.space_crossing, "--space-crossing");
  }
  for (Query& q : lot_queries(worlds[0])) queries.push_back(q);

  std::vector<std::string> cases;
  for (const auto& e : std::filesystem::directory_iterator(src + "/maps/tpcap")) {
    if (e.path().extension() == ".csv") cases.push_back(e.path().string());
  }
  std::sort(cases.begin(), cases.end(), [](const std::string& a, const std::string& b) {
    auto num = [](const std::string& s) { return std::stoi(std::filesystem::path(s).stem().string().substr(4)); };
    return num(a) < num(b);
  });
  for (const std::string& file : cases) {
    map::TpcapCase tc;
    worlds.push_back(tpcap_world(file, 0.7, opt.tpcap_config, tc));
    Query q;
    q.name = "tpcap/" + tc.name;
    q.tpcap = true;
    q.world = static_cast<int>(worlds.size()) - 1;
    q.start = tc.start;
    q.goal = tc.goal;
    queries.push_back(q);
  }
  if (!opt.only.empty()) {
    queries.erase(std::remove_if(queries.begin(), queries.end(),
                                 [&](const Query& q) { return q.name.find(opt.only) == std::string::npos; }),
                  queries.end());
  }
  // Planners are built when first needed, so that the memory figure taken
  // after the lot queries is of the lot's planner alone.
  double table_ms = 0.0;
  planners.resize(worlds.size());
  std::vector<std::unique_ptr<planning::HybridAStar>> fcl_planners(worlds.size());
  // One planner per world and exact check (ours, or FCL's for --compare-fcl).
  auto planner_in = [&](std::vector<std::unique_ptr<planning::HybridAStar>>& slots, int world,
                        bool fcl) -> planning::HybridAStar& {
    auto& p = slots[static_cast<std::size_t>(world)];
    if (!p) {
      const PlanningWorld& w = worlds[static_cast<std::size_t>(world)];
      collision::CollisionOptions co;
      co.exact_through_fcl = fcl;
      p = std::make_unique<planning::HybridAStar>(w.config, w.footprint, w.grid, w.polygons, co);
      table_ms = std::max(table_ms, p->rs_table_build_ms());
    }
    return *p;
  };
  auto planner_for = [&](int world) -> planning::HybridAStar& { return planner_in(planners, world, false); };
  auto fcl_planner_for = [&](int world) -> planning::HybridAStar& { return planner_in(fcl_planners, world, true); };

  // Ours first, then RRT*.
  std::vector<Row> rows;
  double lot_rss_mb = 0.0;
  for (const Query& q : queries) {
    if (q.tpcap && lot_rss_mb == 0.0) lot_rss_mb = peak_rss_mb();
    planning::HybridAStar& planner = planner_for(q.world);
    Row row;
    row.q = q;
    std::vector<double> times, fcl_times, allow_times;
    planning::PlanResult r, rf, ra;
    planning::PlanRequest req;
    req.start = q.start;
    req.goals = {q.goal};
    req.keep_out = q.keep_out;
    req.keep_out_cost_per_m = q.keep_out_cost_per_m;
    planning::PlanRequest through = req;
    through.keep_out.clear();
    const bool crossing = !q.keep_out.empty();
    for (int k = 0; k < opt.repeat; ++k) {
      r = planner.plan(req);
      times.push_back(r.stats.time_ms);
      if (opt.compare_fcl) {
        rf = fcl_planner_for(q.world).plan(req);
        fcl_times.push_back(rf.stats.time_ms);
      }
      if (crossing) {
        ra = planner.plan(through);
        allow_times.push_back(ra.stats.time_ms);
      }
    }
    if (crossing) {
      row.through = true;
      row.through_time_ms = median(allow_times);
      row.through_length_m = ra.solved() ? ra.path.length_m() : NAN;
    }
    if (opt.compare_fcl) {
      row.fcl_time_ms = median(fcl_times);
      row.fcl_same_path = rf.status == r.status && rf.path.size() == r.path.size() &&
                          (!r.solved() || std::abs(rf.path.length_m() - r.path.length_m()) < 1e-9);
    }
    row.solved = r.solved();
    row.status = planning::to_string(r.status);
    row.time_ms = median(times);
    row.expansions = r.stats.expansions;
    if (r.solved()) {
      const planning::PathCheck c = planning::check_path(r.path, planner.checker());
      row.length_m = r.path.length_m();
      row.cusps = r.path.cusp_count();
      row.min_clearance_m = c.min_clearance_m;
      row.collision_free = c.collision_free;
      row.pos_err_m = distance(r.path.back().pose, q.goal);
      row.yaw_err_rad = std::abs(angle_diff(r.path.back().pose.yaw_rad, q.goal.yaw_rad));
    }
    rows.push_back(row);
    if (!opt.json) {
      std::fprintf(stderr, "  %-34s %-8s %8.2f ms %7lld exp %7.2f m %2zu cusps clr %.2f m%s", q.name.c_str(),
                   row.status.c_str(), row.time_ms, row.expansions, row.length_m, row.cusps, row.min_clearance_m,
                   row.solved && !row.collision_free ? " COLLIDES" : "");
      if (crossing) {
        std::fprintf(stderr, " | through spaces %8.2f ms %7.2f m", row.through_time_ms, row.through_length_m);
      }
      if (opt.compare_fcl) {
        std::fprintf(stderr, " | FCL %8.2f ms (%.1fx)%s", row.fcl_time_ms,
                     row.fcl_time_ms / std::max(1e-9, row.time_ms), row.fcl_same_path ? "" : " DIFFERENT PATH");
      }
      std::fprintf(stderr, "\n");
    }
  }
  if (lot_rss_mb == 0.0) lot_rss_mb = peak_rss_mb();
  const double rss_mb = peak_rss_mb();

  std::vector<double> budgets;
  for (double t : opt.ompl_times_s) {
    if (t > 0.0) budgets.push_back(t);
  }
  for (Row& row : rows) {
    const PlanningWorld& w = worlds[static_cast<std::size_t>(row.q.world)];
    const planning::HybridAStar& planner = planner_for(row.q.world);
    for (double t : budgets) {
      row.ompl.push_back(run_rrtstar(planner.checker(), world_bounds(w, planner.checker()),
                                     w.config.min_turning_radius_m(), row.q.start, row.q.goal, t, 42));
    }
  }

  // Summary.
  std::vector<double> lot_ms, tpcap_ms, time_ratio, fcl_lot_ms, fcl_ratio, allow_lot_ms, length_ratio;
  int fcl_same = 0;
  int lot_solved = 0, tpcap_solved = 0, tpcap_total = 0, shorter = 0, compared = 0;
  for (const Row& r : rows) {
    if (opt.compare_fcl) {
      if (!r.q.tpcap) fcl_lot_ms.push_back(r.fcl_time_ms);
      fcl_ratio.push_back(r.fcl_time_ms / std::max(1e-9, r.time_ms));
      fcl_same += r.fcl_same_path ? 1 : 0;
    }
    if (r.through) {
      allow_lot_ms.push_back(r.through_time_ms);
      if (r.solved && r.through_length_m > 0.0) length_ratio.push_back(r.length_m / r.through_length_m);
    }
    if (r.q.tpcap) {
      ++tpcap_total;
      tpcap_ms.push_back(r.time_ms);
      const bool ok =
          r.solved && r.collision_free && r.pos_err_m <= 0.05 && r.yaw_err_rad <= M_PI / 180.0 && r.time_ms <= 1000.0;
      tpcap_solved += ok ? 1 : 0;
    } else {
      lot_ms.push_back(r.time_ms);
      lot_solved += r.solved && r.collision_free ? 1 : 0;
    }
    if (!r.ompl.empty() && r.solved) {
      const OmplRun& last = r.ompl.back();
      if (last.solved) {
        ++compared;
        shorter += r.same_problem_length_m() <= last.length_m + 1e-6 ? 1 : 0;
      }
      if (r.ompl.back().first_solution_ms > 0.0)
        time_ratio.push_back(r.ompl.back().first_solution_ms / r.same_problem_ms());
    }
  }
  nlohmann::json summary = {
      {"lot_queries", lot_ms.size()},
      {"lot_solved", lot_solved},
      {"lot_median_ms", median(lot_ms)},
      {"lot_p95_ms", percentile(lot_ms, 95.0)},
      {"lot_max_ms", lot_ms.empty() ? NAN : *std::max_element(lot_ms.begin(), lot_ms.end())},
      {"tpcap_solved", tpcap_solved},
      {"tpcap_total", tpcap_total},
      {"tpcap_median_ms", median(tpcap_ms)},
      {"tpcap_max_ms", tpcap_ms.empty() ? NAN : *std::max_element(tpcap_ms.begin(), tpcap_ms.end())},
      {"peak_rss_mb", lot_rss_mb},  // the process after the lot queries
      {"peak_rss_all_mb", rss_mb},  // after every query of ours
      {"rs_table_build_ms", table_ms},
      {"repeat", opt.repeat},
      {"space_crossing", map::to_string(worlds.front().lot.space_crossing)},
  };
  if (!allow_lot_ms.empty()) {
    summary["through_spaces_lot_median_ms"] = median(allow_lot_ms);
    summary["through_spaces_lot_p95_ms"] = percentile(allow_lot_ms, 95.0);
    summary["length_ratio_median"] = median(length_ratio);  // the lot's rule / through the spaces
  }
  if (opt.compare_fcl) {
    summary["fcl_lot_median_ms"] = median(fcl_lot_ms);
    summary["fcl_lot_p95_ms"] = percentile(fcl_lot_ms, 95.0);
    summary["fcl_time_ratio_median"] = median(fcl_ratio);  // FCL's time / ours
    summary["fcl_same_paths"] = fcl_same;
  }
  if (!budgets.empty()) {
    summary["ompl_budget_s"] = budgets.back();
    summary["ompl_compared"] = compared;
    summary["ours_no_longer_fraction"] = compared ? static_cast<double>(shorter) / compared : NAN;
    summary["median_first_solution_ratio"] = median(time_ratio);  // OMPL first solution / ours
  }

  if (opt.json) {
    nlohmann::json qs = nlohmann::json::array();
    for (const Row& r : rows) {
      nlohmann::json j = {{"name", r.q.name},
                          {"status", r.status},
                          {"solved", r.solved},
                          {"time_ms", r.time_ms},
                          {"expansions", r.expansions},
                          {"length_m", r.length_m},
                          {"cusps", r.cusps},
                          {"min_clearance_m", r.min_clearance_m},
                          {"collision_free", r.collision_free},
                          {"final_position_error_m", r.pos_err_m},
                          {"final_yaw_error_rad", r.yaw_err_rad}};
      if (r.through) {
        j["through_spaces_time_ms"] = r.through_time_ms;
        j["through_spaces_length_m"] = r.through_length_m;
      }
      if (opt.compare_fcl) {
        j["fcl_time_ms"] = r.fcl_time_ms;
        j["fcl_same_path"] = r.fcl_same_path;
      }
      nlohmann::json om = nlohmann::json::array();
      for (std::size_t k = 0; k < r.ompl.size(); ++k) {
        om.push_back({{"budget_s", budgets[k]},
                      {"solved", r.ompl[k].solved},
                      {"first_solution_ms", r.ompl[k].first_solution_ms},
                      {"length_m", r.ompl[k].length_m}});
      }
      j["ompl"] = om;
      if (!r.ompl.empty()) {
        j["ompl_first_solution_ms"] = r.ompl.back().first_solution_ms;
        j["ompl_length_m"] = r.ompl.back().length_m;
      }
      qs.push_back(j);
    }
    std::printf("%s\n", nlohmann::json{{"queries", qs}, {"summary", summary}}.dump(1).c_str());
  } else {
    std::printf("%-34s %8s %8s %8s %5s %6s", "query", "ms", "exp", "len m", "cusp", "clr m");
    for (double t : budgets) std::printf(" | RRT*%.0fs first ms  len m  ratio t  ratio len", t);
    std::printf("\n");
    for (const Row& r : rows) {
      std::printf("%-34s %8.2f %8lld %8.2f %5zu %6.2f", r.q.name.c_str(), r.time_ms, r.expansions, r.length_m, r.cusps,
                  r.min_clearance_m);
      for (const OmplRun& o : r.ompl) {
        std::printf(" | %17.1f %6.2f %8.1f %9.3f", o.first_solution_ms, o.length_m,
                    o.first_solution_ms > 0 ? o.first_solution_ms / r.same_problem_ms() : NAN,
                    o.solved ? r.same_problem_length_m() / o.length_m : NAN);
      }
      std::printf("%s\n", r.solved ? "" : ("  " + r.status).c_str());
    }
    std::printf("\n%s\n", summary.dump(1).c_str());
  }
  bool ok = lot_solved == static_cast<int>(lot_ms.size());
  for (const Row& r : rows) ok = ok && (!r.solved || r.collision_free);
  return ok ? 0 : 1;
}

}  // namespace autodrive::apps
