#include "bench_mpc.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "autodrive/control/config_io.hpp"
#include "autodrive/control/mpc.hpp"
#include "autodrive/core/angles.hpp"
#include "autodrive/core/stats.hpp"
#include "autodrive/map/route.hpp"
#include "autodrive/stack/config.hpp"
#include "autodrive/vehicle/params.hpp"
#include "autodrive/vehicle/plant.hpp"

#include "control/mpc_qp.hpp"

namespace autodrive::apps {
namespace {

// A parking manoeuvre with a cusp: 12 m forward past the space, then back
// into it along a quarter circle of 5 m radius.
Path parking_path() {
  std::vector<Pose2> poses;
  std::vector<Direction> dirs;
  for (double x = 0.0; x <= 12.0 + 1e-9; x += 0.1) {
    poses.push_back({x, 0.0, 0.0});
    dirs.push_back(Direction::kForward);
  }
  const double r = 5.0;
  for (double a = 0.0; a <= kPi / 2 + 1e-9; a += 0.1 / r) {
    // Reverse along a left-hand arc: the heading turns from 0 to pi/2 while the rear moves into -y.
    poses.push_back({12.0 - r * std::sin(a), -r * (1.0 - std::cos(a)), a});
    dirs.push_back(Direction::kReverse);
  }
  for (double s = 0.1; s <= 3.0 + 1e-9; s += 0.1) {
    poses.push_back({12.0 - r, -r - s, kPi / 2});
    dirs.push_back(Direction::kReverse);
  }
  return Path::from_poses(poses, dirs);
}

struct Run {
  std::vector<double> solve_ms;
  std::vector<double> shadow_ms;  ///< the comparison controller's solves of the same problems
  // Where both solved the same problem: the largest differences of their inputs and costs.
  int agreed_solves{0};
  double max_steering_diff_rad{0.0}, max_pedal_diff_pct{0.0}, max_cost_diff_rel{0.0};
  std::vector<int> iterations;
  std::vector<int> shadow_iterations;
  int failures{0};         ///< solves that ended unsolved, not by the time cap
  int timeouts{0};         ///< solves stopped by the wall-clock cap
  int shadow_failures{0};  ///< the comparison's solves that did not solve
  double max_cross_track_m{0.0};
  bool finished{false};
};

// `shadow`, if given, is a second controller that solves every problem the
// first one solves (the same state, previous command and reference window;
// its commands are not applied), each right after the first, so machine noise
// affects both alike; it warm-starts from its own last solution.
Run closed_loop(const vehicle::VehicleParams& p, const control::MpcConfig& cfg, const control::ReferenceTrajectory& ref,
                const VehicleState& start, double duration_s, const control::MpcConfig* shadow_cfg = nullptr) {
  control::MpcController mpc(p, cfg);
  std::unique_ptr<control::MpcController> shadow;
  if (shadow_cfg != nullptr) shadow = std::make_unique<control::MpcController>(p, *shadow_cfg);
  vehicle::VehiclePlant plant(p, vehicle::BodyModel::kFourWheel, start);
  Run run;
  Command previous{};
  // The next problems are the same only after both solved the last one (a
  // solution picks the next linearisation's pedal gains).
  bool in_step = true;
  for (double t = 0.0; t < duration_s; t += cfg.dt_s) {
    // Steps that hold the van on the brake (the wheel turning at a segment's
    // start) solve nothing: only steps with a solve are counted.
    const VehicleState state = plant.snapshot().state;
    const std::uint64_t before = mpc.solve_count();
    const control::ControlOutput out = mpc.step(state, ref, t);
    if (shadow && mpc.solve_count() != before) {
      const control::MpcSolution b =
          shadow->solve(state, previous, ref.window(out.tracking, shadow_cfg->horizon, shadow_cfg->dt_s));
      run.shadow_ms.push_back(b.solve_time_ms);
      run.shadow_iterations.push_back(b.iterations);
      if (b.status != control::MpcStatus::kSolved) ++run.shadow_failures;
      const control::MpcSolution& a = mpc.last_solution();
      const bool both = a.status == control::MpcStatus::kSolved && b.status == control::MpcStatus::kSolved;
      const bool same_problem = in_step;
      in_step = both;
      if (both && same_problem && a.steering_rad.size() == b.steering_rad.size()) {
        ++run.agreed_solves;
        for (std::size_t k = 0; k < a.steering_rad.size(); ++k) {
          run.max_steering_diff_rad =
              std::max(run.max_steering_diff_rad, std::abs(a.steering_rad[k] - b.steering_rad[k]));
          run.max_pedal_diff_pct = std::max(run.max_pedal_diff_pct, std::abs(a.pedal_pct[k] - b.pedal_pct[k]));
        }
        run.max_cost_diff_rel =
            std::max(run.max_cost_diff_rel, std::abs(a.cost - b.cost) / std::max(1.0, std::abs(a.cost)));
      }
    }
    previous = out.command;
    if (out.status == control::ControlStatus::kFinished) {
      run.finished = true;
      break;
    }
    const control::MpcSolution& s = mpc.last_solution();
    if (mpc.solve_count() != before) {
      run.solve_ms.push_back(s.solve_time_ms);
      run.iterations.push_back(s.iterations);
      // Over the wall-clock cap is a figure of the machine (a deadline miss);
      // any other unsolved status is a failure of the solver on this path.
      if (s.status == control::MpcStatus::kTimeout) ++run.timeouts;
      if (s.status != control::MpcStatus::kSolved && s.status != control::MpcStatus::kTimeout) ++run.failures;
    }
    run.max_cross_track_m = std::max(run.max_cross_track_m, std::abs(out.tracking.cross_track_m));
    for (int i = 0; i < 50; ++i) plant.step(out.command, cfg.dt_s / 50.0);
  }
  return run;
}

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

// q in 0..1.
double percentile(const std::vector<double>& v, double q) {
  return autodrive::percentile(v, 100.0 * q);
}

// One MPC problem on the lane change (0.3 m off the line, at speed, before the
// first transition), the inputs our solver saw and its optimal cost, as JSON.
nlohmann::json export_problem(const vehicle::VehicleParams& p, const control::MpcConfig& cfg,
                              const control::ReferenceTrajectory& ref, const VehicleState& s, const Command& prev,
                              int repeats) {
  control::MpcController mpc(p, cfg);
  const control::Tracking t = ref.track(s, control::Tracking{});
  const auto window = ref.window(t, cfg.horizon, cfg.dt_s);
  const bool dynamic = std::abs(s.vx_mps) >= cfg.switch_speed_mps;
  const auto problem = control::detail::build_problem(p, cfg, s, prev, window, dynamic, nullptr);
  std::vector<double> times;
  control::MpcSolution sol;
  for (int i = 0; i < repeats; ++i) {
    mpc.reset();  // cold start each time: the cross-check solves cold too
    sol = mpc.solve(s, prev, window);
    times.push_back(sol.solve_time_ms);
  }
  nlohmann::json j;
  j["n"] = cfg.horizon;
  j["nx"] = problem.layout.nx;
  j["index"] = {{"x", problem.layout.x}, {"y", problem.layout.y}, {"yaw", problem.layout.yaw}, {"v", problem.layout.v}};
  j["x0"] = std::vector<double>(problem.x0.data(), problem.x0.data() + problem.x0.size());
  j["steering_prev_rad"] = problem.steering_prev_rad;
  j["pedal_prev_pct"] = problem.pedal_prev_pct;
  j["stages"] = nlohmann::json::array();
  for (const auto& st : problem.stages) {
    nlohmann::json a = nlohmann::json::array(), b = nlohmann::json::array();
    for (int r = 0; r < st.Ad.rows(); ++r) {
      a.push_back(std::vector<double>(st.Ad.cols()));
      b.push_back(std::vector<double>(st.Bd.cols()));
      for (int c = 0; c < st.Ad.cols(); ++c) a[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] = st.Ad(r, c);
      for (int c = 0; c < st.Bd.cols(); ++c) b[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] = st.Bd(r, c);
    }
    j["stages"].push_back(
        {{"Ad", a}, {"Bd", b}, {"cd", std::vector<double>(st.cd.data(), st.cd.data() + st.cd.size())}});
  }
  j["reference"] = nlohmann::json::array();
  for (std::size_t k = 0; k < problem.reference.size(); ++k) {
    const auto& r = problem.reference[k];
    j["reference"].push_back({{"x", r.pose.x_m},
                              {"y", r.pose.y_m},
                              {"yaw", r.pose.yaw_rad},
                              {"yaw_unwrapped", problem.yaw_ref_unwrapped[k]},
                              {"v", r.v_mps},
                              {"steering_ref", problem.steering_ref_rad[k]}});
  }
  const auto& w = problem.weights;
  j["weights"] = {{"w_et", w.w_et},       {"w_epsi", w.w_epsi},     {"w_p", w.w_p},           {"w_pdot", w.w_pdot},
                  {"w_delta", w.w_delta}, {"w_ddelta", w.w_ddelta}, {"w_vdelta", w.w_vdelta}, {"w_v", w.w_v}};
  const auto& sc = problem.scales;
  j["scales"] = {{"cross_track_m", sc.cross_track_m},
                 {"heading_rad", sc.heading_rad},
                 {"pedal_pct", sc.pedal_pct},
                 {"pedal_step_pct", sc.pedal_step_pct},
                 {"steering_rad", sc.steering_rad},
                 {"steering_step_rad", sc.steering_step_rad},
                 {"speed_steering_mps_rad", sc.speed_steering_mps_rad},
                 {"speed_mps", sc.speed_mps}};
  j["limits"] = {{"max_steering_rad", problem.max_steering_rad},
                 {"max_steering_step_rad", problem.max_steering_step_rad},
                 {"max_pedal_step_pct", problem.max_pedal_step_pct},
                 {"lane_half_width_m", problem.lane_half_width_m},
                 {"slack_weight", problem.slack_weight},
                 {"slack_linear_weight", problem.slack_linear_weight}};
  j["autodrive"] = {{"status", control::to_string(sol.status)},
                    {"cost", sol.cost},
                    {"iterations", sol.iterations},
                    {"solve_ms_median", percentile(times, 0.5)}};
  return j;
}

}  // namespace

int run_bench_mpc(const BenchMpcOptions& opt) {
  const vehicle::VehicleParams p = vehicle::load_vehicle_params(opt.source_dir + "/config/evan.yaml");
  // The benchmark times every solve to its end: no step deadline (a late
  // solve would leave its step to the shifted plan and go uncounted).
  const control::MpcConfig base = [&] {
    control::MpcConfig c = control::load_mpc_config(opt.source_dir + "/config/mpc_setting1.yaml");
    c.solver.deadline_s = 0.0;
    if (const auto b = control::parse_qp_backend(opt.backend, "--backend")) c.solver.backend = *b;
    if (opt.mpc_time_cap_s > 0.0) c.solver.max_cpu_time_s = opt.mpc_time_cap_s;
    return c;
  }();
  std::optional<control::MpcConfig> compare =
      opt.compare_config.empty() ? std::nullopt : std::optional(control::load_mpc_config(opt.compare_config));
  if (const auto b = control::parse_qp_backend(opt.compare_backend, "--compare-backend")) {
    if (!compare) compare = base;
    compare->solver.backend = *b;
  }
  const map::Route dlc = map::load_route(opt.source_dir + "/maps/dlc.route.yaml");
  const double v_dlc = kph_to_mps(opt.dlc_speed_kph);
  const control::ReferenceTrajectory dlc_ref = control::ReferenceTrajectory::constant_speed(dlc.to_path(), v_dlc);
  // The parking path's speed profile as the stack drives one
  // (stack::planned_speed_profile: the EPS's rate limits the speed where the
  // steering changes, the wheel turns at a cusp before the van moves off).
  control::SpeedProfileConfig lot_speed;
  lot_speed.max_speed_mps = kph_to_mps(8.0);
  const control::ReferenceTrajectory park_ref(parking_path(), stack::planned_speed_profile(lot_speed, p));

  if (!opt.export_dir.empty()) {
    std::filesystem::create_directories(opt.export_dir);
    VehicleState s;
    s.pose = {-5.0, 0.3, 0.02};
    s.vx_mps = v_dlc;
    for (int n : {20, 30, 40}) {
      control::MpcConfig cfg = base;
      cfg.horizon = n;
      // The export is about the optimum, not the control period: no 50 ms cap
      // (sanitised or loaded machines need longer for a cold solve).
      cfg.solver.max_cpu_time_s = 5.0;
      const auto j = export_problem(p, cfg, dlc_ref, s, Command{0.0, 10.0, 0.0, Gear::kDrive}, 21);
      const std::string path =
          (std::filesystem::path(opt.export_dir) / ("mpc_problem_n" + std::to_string(n) + ".json")).string();
      std::ofstream(path) << j.dump(1) << '\n';
      std::printf("wrote %s (autodrive: cost %.9g, median cold solve %.2f ms)\n", path.c_str(),
                  j["autodrive"]["cost"].get<double>(), j["autodrive"]["solve_ms_median"].get<double>());
    }
    return 0;
  }

  nlohmann::json out;
  out["machine_threads"] = 1;
  out["dlc_speed_kph"] = opt.dlc_speed_kph;
  out["horizons"] = nlohmann::json::array();
  if (!opt.json) {
    std::printf("%-8s %-4s %10s %10s %10s %8s %8s %8s %10s\n", "scenario", "N", "median_ms", "p99_ms", "max_ms",
                "med_it", "failures", "timeouts", "max_ct_m");
  }
  int failures = 0, timeouts = 0, unfinished = 0, runs = 0;
  for (const char* scenario : {"dlc", "parking"}) {
    for (int n : {20, 30, 40}) {
      control::MpcConfig cfg = base;
      cfg.horizon = n;
      control::MpcConfig shadow = compare.value_or(cfg);
      shadow.horizon = n;
      shadow.solver.deadline_s = 0.0;
      if (opt.mpc_time_cap_s > 0.0) shadow.solver.max_cpu_time_s = opt.mpc_time_cap_s;
      const control::MpcConfig* shadow_cfg = compare ? &shadow : nullptr;
      VehicleState s0;
      Run r;
      if (std::string(scenario) == "dlc") {
        s0.pose = {dlc.points[0].x_m, dlc.points[0].y_m, 0.0};
        s0.vx_mps = v_dlc;
        r = closed_loop(p, cfg, dlc_ref, s0, 12.0, shadow_cfg);
      } else {
        r = closed_loop(p, cfg, park_ref, s0, 60.0, shadow_cfg);
      }
      std::vector<double> it(r.iterations.begin(), r.iterations.end());
      nlohmann::json h;
      h["n"] = n;
      h["scenario"] = scenario;
      h["solves"] = r.solve_ms.size();
      h["median_ms"] = percentile(r.solve_ms, 0.5);
      h["p99_ms"] = percentile(r.solve_ms, 0.99);
      h["max_ms"] = percentile(r.solve_ms, 1.0);
      h["median_iterations"] = percentile(it, 0.5);
      h["failures"] = r.failures;
      h["timeouts"] = r.timeouts;
      h["max_cross_track_m"] = r.max_cross_track_m;
      h["finished"] = r.finished;
      h["mean_iterations"] = mean(it);
      if (shadow_cfg != nullptr) {
        std::vector<double> sit(r.shadow_iterations.begin(), r.shadow_iterations.end());
        nlohmann::json c;
        c["config"] = opt.compare_config;
        c["backend"] = control::to_string(compare->solver.backend);
        c["agreed_solves"] = r.agreed_solves;
        c["max_steering_diff_rad"] = r.max_steering_diff_rad;
        c["max_pedal_diff_pct"] = r.max_pedal_diff_pct;
        c["max_cost_diff_rel"] = r.max_cost_diff_rel;
        c["solves"] = r.shadow_ms.size();
        c["median_ms"] = percentile(r.shadow_ms, 0.5);
        c["p99_ms"] = percentile(r.shadow_ms, 0.99);
        c["max_ms"] = percentile(r.shadow_ms, 1.0);
        c["mean_iterations"] = mean(sit);
        c["failures"] = r.shadow_failures;
        c["median_ratio"] = c["median_ms"].get<double>() / std::max(1e-9, h["median_ms"].get<double>());
        c["p99_ratio"] = c["p99_ms"].get<double>() / std::max(1e-9, h["p99_ms"].get<double>());
        h["compare"] = c;
      }
      out["horizons"].push_back(h);
      ++runs;
      failures += r.failures;
      timeouts += r.timeouts;
      unfinished += r.finished ? 0 : 1;
      if (!opt.json) {
        std::printf("%-8s %-4d %10.2f %10.2f %10.2f %8.0f %8d %8d %10.3f\n", scenario, n, h["median_ms"].get<double>(),
                    h["p99_ms"].get<double>(), h["max_ms"].get<double>(), h["median_iterations"].get<double>(),
                    r.failures, r.timeouts, r.max_cross_track_m);
        if (shadow_cfg != nullptr) {
          const nlohmann::json& c = h["compare"];
          std::printf(
              "  compared config: median %.2f ms (%.2fx), p99 %.2f (%.2fx), max %.2f; mean iterations %.2f vs %.2f; "
              "failures %d of %zu%s\n"
              "  same problems, both solved: %d (not after a step one of them did not solve); largest differences: "
              "steering %.1e rad, pedal %.1e %%, cost %.1e "
              "(relative)\n",
              c["median_ms"].get<double>(), c["median_ratio"].get<double>(), c["p99_ms"].get<double>(),
              c["p99_ratio"].get<double>(), c["max_ms"].get<double>(), c["mean_iterations"].get<double>(),
              h["mean_iterations"].get<double>(), r.shadow_failures, r.shadow_ms.size(),
              r.shadow_failures > 0 ? " (its times are not comparable)" : "", r.agreed_solves, r.max_steering_diff_rad,
              r.max_pedal_diff_pct, r.max_cost_diff_rel);
        }
      }
    }
  }
  // Totals of the table: a closed loop whose solver failed or that did not
  // reach its end has no figure worth quoting, so the command then exits 1.
  out["runs"] = runs;
  out["failures"] = failures;
  out["timeouts"] = timeouts;
  out["unfinished"] = unfinished;
  if (opt.json) std::printf("%s\n", out.dump(2).c_str());
  if (failures > 0 || unfinished > 0) {
    std::fprintf(stderr,
                 "autodrive: bench mpc: %d solves failed (not by the time cap), %d of %d closed loops did not finish\n",
                 failures, unfinished, runs);
    return 1;
  }
  return 0;
}

}  // namespace autodrive::apps
