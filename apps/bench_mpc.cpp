#include "bench_mpc.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "autodrive/control/config_io.hpp"
#include "autodrive/control/mpc.hpp"
#include "autodrive/core/angles.hpp"
#include "autodrive/map/route.hpp"
#include "autodrive/vehicle/params.hpp"
#include "autodrive/vehicle/plant.hpp"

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
    // Reversing from (12, 0) heading +x, turning so the van ends heading +y... rear first into -y.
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
  std::vector<int> iterations;
  int failures{0};
  double max_cross_track_m{0.0};
  bool finished{false};
};

Run closed_loop(const vehicle::VehicleParams& p, const control::MpcConfig& cfg, const control::ReferenceTrajectory& ref,
                const VehicleState& start, double duration_s) {
  control::MpcController mpc(p, cfg);
  vehicle::VehiclePlant plant(p, vehicle::BodyModel::kFourWheel, start);
  Run run;
  for (double t = 0.0; t < duration_s; t += cfg.dt_s) {
    const control::ControlOutput out = mpc.step(plant.snapshot().state, ref, t);
    if (out.status == control::ControlStatus::kFinished) {
      run.finished = true;
      break;
    }
    const control::MpcSolution& s = mpc.last_solution();
    run.solve_ms.push_back(s.solve_time_ms);
    run.iterations.push_back(s.iterations);
    if (s.status != control::MpcStatus::kSolved) ++run.failures;
    run.max_cross_track_m = std::max(run.max_cross_track_m, std::abs(out.tracking.cross_track_m));
    for (int i = 0; i < 50; ++i) plant.step(out.command, cfg.dt_s / 50.0);
  }
  return run;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t i = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size()))) - 1;
  return v[std::min(i, v.size() - 1)];
}

}  // namespace

int run_bench_mpc(const BenchMpcOptions& opt) {
  const vehicle::VehicleParams p = vehicle::load_vehicle_params(opt.source_dir + "/config/evan.yaml");
  const control::MpcConfig base = control::load_mpc_config(opt.source_dir + "/config/mpc_setting1.yaml");
  const map::Route dlc = map::load_route(opt.source_dir + "/maps/dlc.route.yaml");
  const double v_dlc = kph_to_mps(opt.dlc_speed_kph);
  const control::ReferenceTrajectory dlc_ref = control::ReferenceTrajectory::constant_speed(dlc.to_path(), v_dlc);
  control::SpeedProfileConfig sp;
  sp.max_speed_mps = kph_to_mps(8.0);
  const control::ReferenceTrajectory park_ref(parking_path(), sp);

  nlohmann::json out;
  out["machine_threads"] = 1;
  out["dlc_speed_kph"] = opt.dlc_speed_kph;
  out["horizons"] = nlohmann::json::array();
  if (!opt.json) {
    std::printf("%-8s %-4s %10s %10s %10s %8s %8s %10s\n", "scenario", "N", "median_ms", "p99_ms", "max_ms", "med_it",
                "failures", "max_ct_m");
  }
  for (const char* scenario : {"dlc", "parking"}) {
    for (int n : {20, 30, 40}) {
      control::MpcConfig cfg = base;
      cfg.horizon = n;
      VehicleState s0;
      Run r;
      if (std::string(scenario) == "dlc") {
        s0.pose = {dlc.points[0].x_m, dlc.points[0].y_m, 0.0};
        s0.vx_mps = v_dlc;
        r = closed_loop(p, cfg, dlc_ref, s0, 12.0);
      } else {
        r = closed_loop(p, cfg, park_ref, s0, 60.0);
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
      h["max_cross_track_m"] = r.max_cross_track_m;
      h["finished"] = r.finished;
      out["horizons"].push_back(h);
      if (!opt.json) {
        std::printf("%-8s %-4d %10.2f %10.2f %10.2f %8.0f %8d %10.3f\n", scenario, n, h["median_ms"].get<double>(),
                    h["p99_ms"].get<double>(), h["max_ms"].get<double>(), h["median_iterations"].get<double>(),
                    r.failures, r.max_cross_track_m);
      }
    }
  }
  if (opt.json) std::printf("%s\n", out.dump(2).c_str());
  return 0;
}

}  // namespace autodrive::apps
