#include "soak.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "autodrive/control/config_io.hpp"
#include "autodrive/core/error.hpp"
#include "autodrive/map/parking_lot.hpp"
#include "autodrive/sim/runner.hpp"

#include "process.hpp"

namespace autodrive::apps {
namespace {

struct Leg {
  int index{0};
  std::string space, direction;
  sim::RunSummary summary;
  double rss_mb{0.0};
  double heap_mb{0.0};  ///< malloc's blocks in use after the leg
  double anon_mb{0.0};  ///< the anonymous resident memory after the leg
  int obstacles_appeared{0};
};

/// What the soak keeps of the legs: counts, and per leg only the few numbers
/// its report needs, in vectors reserved up front. Each leg's row is written
/// to legs.csv when it ends (and its run folder holds the rest), so that the
/// soak's own bookkeeping neither grows the memory it measures nor loses the
/// legs so far when the process dies.
struct Tally {
  std::ofstream csv;
  std::map<std::string, int> reasons;
  std::size_t legs{0};
  int parked{0}, collisions{0}, stops{0}, replans{0}, appeared{0}, over50{0};
  int other_space{0};  ///< legs that ended in (or at) an alternative the operator picked
  double step_max{0.0}, step_p99_max{0.0}, solve_max{0.0};
  std::vector<double> plans_ms, step_medians, rss_mb, anon_mb, heap_mb;

  Tally(const std::filesystem::path& csv_file, std::size_t expected_legs) : csv(csv_file) {
    if (!csv) throw Error(csv_file.string(), "cannot be written");
    csv << "leg,space,direction,end_reason,parked,sim_time_s,wall_time_s,collisions,emergency_stops,replans,"
           "obstacles_appeared,final_position_error_m,step_median_ms,step_p99_ms,step_max_ms,steps_over_50ms,"
           "solve_max_ms,rss_mb,anon_mb,heap_mb,space_at_end\n";
    csv.flush();
    for (std::vector<double>* v : {&step_medians, &rss_mb, &anon_mb, &heap_mb}) v->reserve(expected_legs);
    plans_ms.reserve(4 * expected_legs);
  }

  void add(const Leg& l) {
    const sim::RunSummary& s = l.summary;
    char row[512];
    std::snprintf(row, sizeof row,
                  "%d,%s,%s,%s,%d,%.1f,%.2f,%d,%d,%d,%d,%.4f,%.3f,%.3f,%.3f,%d,%.3f,%.2f,%.2f,%.3f,%s\n", l.index,
                  l.space.c_str(), l.direction.c_str(), s.end_reason.c_str(), s.parked ? 1 : 0, s.sim_time_s,
                  s.wall_time_s, s.collisions, s.emergency_stops, s.replans, l.obstacles_appeared,
                  s.final_position_error_m, s.step_median_ms, s.step_p99_ms, s.step_max_ms, s.steps_over_50ms,
                  s.solve_max_ms, l.rss_mb, l.anon_mb, l.heap_mb, s.space.c_str());
    csv << row << std::flush;
    ++legs;
    ++reasons[s.end_reason];
    other_space += s.space != l.space;
    parked += s.parked;
    collisions += s.collisions;
    stops += s.emergency_stops;
    replans += s.replans;
    appeared += l.obstacles_appeared;
    over50 += s.steps_over_50ms;
    step_max = std::max(step_max, s.step_max_ms);
    step_p99_max = std::max(step_p99_max, s.step_p99_ms);
    solve_max = std::max(solve_max, s.solve_max_ms);
    step_medians.push_back(s.step_median_ms);
    plans_ms.insert(plans_ms.end(), s.planning_time_ms.begin(), s.planning_time_ms.end());
    rss_mb.push_back(l.rss_mb);
    anon_mb.push_back(l.anon_mb);
    heap_mb.push_back(l.heap_mb);
  }
};

/// A memory series after the warm-up: its value then, its maximum after, its
/// end, and the trend: the second half's maximum less the first half's (a
/// creep shows there; a one-time step to a high-water mark, such as a second
/// thread's malloc arena first holding a large search, does not).
struct Growth {
  double after_warmup{0.0}, max_after_warmup{0.0}, end{0.0}, second_half{0.0};
  Growth(const std::vector<double>& v, std::size_t warm) {
    if (v.empty()) return;
    warm = std::min(warm, v.size() - 1);
    after_warmup = max_after_warmup = v[warm];
    for (std::size_t i = warm; i < v.size(); ++i) max_after_warmup = std::max(max_after_warmup, v[i]);
    end = v.back();
    const std::size_t mid = warm + (v.size() - warm) / 2;
    double first = v[warm], second = v[mid];
    for (std::size_t i = warm; i < mid; ++i) first = std::max(first, v[i]);
    for (std::size_t i = mid; i < v.size(); ++i) second = std::max(second, v[i]);
    second_half = second - first;
  }
  double growth() const { return max_after_warmup - after_warmup; }
  nlohmann::json json() const {
    return {{"after_warmup", after_warmup},
            {"max_after_warmup", max_after_warmup},
            {"end", end},
            {"growth_after_warmup", growth()},
            {"growth_second_half", second_half}};
  }
};

}  // namespace

int soak_command(const SoakOptions& opt) {
  const sim::Scenario base = sim::load_scenario(opt.scenario_file);
  if (base.lot_file.empty())
    throw Error(opt.scenario_file, "a soak drives in a parking lot: the scenario needs `map:`");
  if (!(opt.hours > 0.0)) throw Error("--hours", "must be positive");
  const map::ParkingLot lot = map::load_parking_lot(base.lot_file);
  std::vector<std::string> free;
  for (const map::ParkingSpace& s : lot.spaces) {
    if (!s.occupied) free.push_back(s.id);
  }
  if (free.size() < 2) throw Error(base.lot_file, "a soak needs at least two free spaces");
  // Visit the spaces in a stride coprime with their number, so that
  // consecutive legs go to different parts of the lot and every space comes up.
  std::size_t stride = 7;
  while (std::gcd(stride, free.size()) != 1) ++stride;
  constexpr std::size_t kAlternatives = 3;
  std::filesystem::create_directories(opt.out_dir);

  std::optional<StopOnSignal> stop(std::in_place);
  // A leg is 30-60 s of simulated time; the reserve only has to be generous.
  Tally tally(std::filesystem::path(opt.out_dir) / "legs.csv",
              static_cast<std::size_t>(opt.hours * 3600.0 / 10.0) + 16);
  double sim_s = 0.0, wall_s = 0.0;
  std::optional<Pose2> start = base.start;
  int failed_in_a_row = 0, restarts = 0;
  bool interrupted = false;
  std::printf("soak: %.2f h simulated in %s, %zu free spaces\n", opt.hours, lot.name.c_str(), free.size());
  for (int i = 0; sim_s < opt.hours * 3600.0; ++i) {
    Leg leg;
    leg.index = i;
    leg.space = free[(static_cast<std::size_t>(i) * stride) % free.size()];
    const bool reverse = i % 2 == 0;
    leg.direction = reverse ? "reverse" : "forward";
    sim::Scenario sc = base;
    sc.name = base.name + "_leg" + std::to_string(i);
    sc.target_space = leg.space;
    // Told that the way is blocked, the operator picks later spaces of the
    // stride (not the next leg's: that leg would start in its own target).
    sc.target_alternatives.clear();
    for (std::size_t k = 2; k < 2 + kAlternatives; ++k) {
      sc.target_alternatives.push_back(free[(static_cast<std::size_t>(i) * stride + k * stride) % free.size()]);
    }
    sc.target_pose.reset();
    sc.target_direction = reverse ? planning::ParkingChoice::kReverseIn : planning::ParkingChoice::kForwardIn;
    sc.start = start;
    sc.seed = base.seed + static_cast<std::uint32_t>(i);
    if (i > 0) {
      sc.manual_route.clear();  // after the first leg the van leaves a space, in AUTO
      sc.randomize.start_xy_m = sc.randomize.start_yaw_rad = 0.0;
    }
    sc.validate();
    sim::RunOptions ro;
    char dir[32];
    std::snprintf(dir, sizeof dir, "leg_%04d", i);
    ro.out_dir = (std::filesystem::path(opt.out_dir) / dir).string();
    std::filesystem::create_directories(ro.out_dir);
    ro.controller.mpc_time_cap_s = opt.mpc_time_cap_s;
    ro.controller.mpc_backend = control::parse_qp_backend(opt.mpc_backend, "--mpc-backend");
    ro.stop_requested = [] { return StopOnSignal::requested(); };
    leg.summary = sim::run_scenario(sc, ro);
    for (const sim::RunEvent& e : leg.summary.events) leg.obstacles_appeared += e.type == "obstacle_appeared";
    // The events are in the leg's summary.json; kept here they would grow the
    // memory measured below by a few kB a leg.
    std::vector<sim::RunEvent>().swap(leg.summary.events);
    leg.rss_mb = trimmed_rss_mb();
    leg.heap_mb = heap_in_use_mb();
    leg.anon_mb = resident_anon_mb();
    sim_s += leg.summary.sim_time_s;
    wall_s += leg.summary.wall_time_s;
    const sim::RunSummary& s = leg.summary;
    const bool retargeted = s.space != leg.space;
    std::printf(
        "  leg %3d %s-in %-4s %-10s %6.1f s, %d ES, %d replans, step max %5.1f ms, RSS %.1f MB (anon %.2f), heap %.2f "
        "MB%s%s\n",
        i, leg.direction.c_str(), leg.space.c_str(), s.end_reason.c_str(), s.sim_time_s, s.emergency_stops, s.replans,
        s.step_max_ms, leg.rss_mb, leg.anon_mb, leg.heap_mb, retargeted ? "; blocked, the operator picked " : "",
        retargeted ? s.space.c_str() : "");
    std::fflush(stdout);
    tally.add(leg);
    if (s.end_reason == "interrupted") {
      interrupted = true;
      break;
    }
    if (s.collisions > 0 || s.end_reason == "error") break;  // nothing sensible to drive on from
    // A leg that did not park is counted and the van is taken back to the
    // start (the entrance), as a driver would get it out: the soak goes on.
    failed_in_a_row = s.parked ? 0 : failed_in_a_row + 1;
    if (failed_in_a_row >= 3) break;  // not even from the entrance: give up
    start = s.parked ? std::optional<Pose2>(s.final_pose) : base.start;
    if (!s.parked) ++restarts;
  }
  stop.reset();

  std::vector<double>& plans_ms = tally.plans_ms;
  std::sort(plans_ms.begin(), plans_ms.end());
  const double plan_median = plans_ms.empty() ? 0.0 : plans_ms[plans_ms.size() / 2];
  const double plan_max = plans_ms.empty() ? 0.0 : plans_ms.back();
  std::vector<double>& step_medians = tally.step_medians;
  std::sort(step_medians.begin(), step_medians.end());
  const std::size_t warm = static_cast<std::size_t>(std::max(opt.warmup_legs, 0));
  const Growth rss(tally.rss_mb, warm), anon(tally.anon_mb, warm), heap(tally.heap_mb, warm);
  const int parked = tally.parked, collisions = tally.collisions, stops = tally.stops, replans = tally.replans;
  const int appeared = tally.appeared, other_space = tally.other_space;
  const std::size_t legs = tally.legs;

  nlohmann::json reasons_json = nlohmann::json::object();
  for (const auto& [k, v] : tally.reasons) reasons_json[k] = v;
  const nlohmann::json j = {
      {"scenario", base.name},
      {"legs", legs},
      {"parked", parked},
      {"retargeted_by_operator", other_space},
      {"end_reasons", reasons_json},
      {"collisions", collisions},
      {"emergency_stops", stops},
      {"replans", replans},
      {"obstacles_appeared", appeared},
      {"sim_time_s", sim_s},
      {"wall_time_s", wall_s},
      {"real_time_factor", wall_s > 0.0 ? sim_s / wall_s : 0.0},
      {"step_time_ms",
       {{"median_of_legs", step_medians.empty() ? 0.0 : step_medians[step_medians.size() / 2]},
        {"p99_worst_leg", tally.step_p99_max},
        {"max", tally.step_max},
        {"over_50", tally.over50}}},
      {"solve_max_ms", tally.solve_max},
      {"planning_time_ms", {{"plans", plans_ms.size()}, {"median", plan_median}, {"max", plan_max}}},
      {"rss_mb",
       [&] {
         nlohmann::json r = rss.json();
         r["peak"] = peak_rss_mb();
         return r;
       }()},
      {"anon_rss_mb", anon.json()},
      {"heap_in_use_mb", heap.json()},
      {"restarts_from_start", restarts},
      {"interrupted", interrupted},
  };
  std::ofstream(std::filesystem::path(opt.out_dir) / "soak.json") << j.dump(2) << "\n";
  if (opt.json) {
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf(
        "soak: %zu legs, %.2f h simulated in %.0f s (%.0fx real time): %d parked, %d collisions, %d emergency "
        "stops, %d replans, %d obstacles appeared; %d legs did not park (the next started from the start); %d legs "
        "blocked on their way to the space and the operator picked another\n",
        legs, sim_s / 3600.0, wall_s, wall_s > 0.0 ? sim_s / wall_s : 0.0, parked, collisions, stops, replans, appeared,
        restarts, other_space);
    std::printf(
        "  control step compute (without the planner): max %.1f ms, worst leg's p99 %.1f ms, %d steps over 50 ms; "
        "MPC solve max %.1f ms\n",
        tally.step_max, tally.step_p99_max, tally.over50, tally.solve_max);
    std::printf("  planner: %zu plans, median %.1f ms, max %.1f ms\n", plans_ms.size(), plan_median, plan_max);
    std::printf(
        "  resident memory: %.1f MB after %zu legs, at most %.1f MB after (growth %.1f MB), %.1f MB at the end; "
        "second half's maximum over the first's %+.2f MB\n",
        rss.after_warmup, std::min(warm, legs == 0 ? 0 : legs - 1) + 1, rss.max_after_warmup, rss.growth(), rss.end,
        rss.second_half);
    std::printf(
        "  of it anonymous (heap, stacks): %.2f MB after the warm-up, at most %.2f MB after (growth %.2f MB); "
        "second half over the first %+.2f MB; malloc's blocks in use %.2f MB, at most %.2f MB (growth %.2f MB, "
        "second half over the first %+.2f MB)\n",
        anon.after_warmup, anon.max_after_warmup, anon.growth(), anon.second_half, heap.after_warmup,
        heap.max_after_warmup, heap.growth(), heap.second_half);
    std::printf("  %s/legs.csv, %s/soak.json\n", opt.out_dir.c_str(), opt.out_dir.c_str());
  }
  if (interrupted) return 130;
  return collisions > 0 || tally.reasons.count("error") > 0 ? 1 : 0;
}

}  // namespace autodrive::apps
