#include "run.hpp"

#include <cstdio>

#include <unistd.h>

#include "autodrive/control/config_io.hpp"
#include "autodrive/core/error.hpp"
#include "autodrive/planning/hybrid_astar.hpp"
#include "autodrive/sim/runner.hpp"

#include "process.hpp"
#include "python.hpp"

namespace autodrive::apps {
int run_scenario_command(const RunCommandOptions& opt) {
  sim::Scenario sc = sim::load_scenario(opt.scenario_file);
  if (opt.seed >= 0) sc.seed = static_cast<std::uint32_t>(opt.seed);
  if (!opt.space.empty() || !opt.direction.empty()) {
    if (sc.lot_file.empty()) throw Error("--space/--direction", "the scenario follows a route, not a parking lot");
    if (!opt.space.empty()) {
      sc.target_space = opt.space;
      sc.target_pose.reset();
    }
    if (!opt.direction.empty()) sc.target_direction = planning::parse_parking_choice(opt.direction, "--direction");
    sc.validate();
  }
  sim::RunOptions ro;
  ro.out_dir = opt.out_dir;
  ro.deterministic = opt.deterministic;
  ro.controller.mpc_time_cap_s = opt.mpc_time_cap_s;
  ro.plan_latency_s = opt.plan_latency_s;
  ro.controller.mpc_backend = control::parse_qp_backend(opt.mpc_backend, "--mpc-backend");
  if (!opt.weights.empty()) {
    if (opt.weights.size() != 8)
      throw Error("--weights", "expected 8 numbers: w_et w_epsi w_p w_pdot w_delta w_ddelta w_vdelta w_v");
    const auto& w = opt.weights;
    ro.controller.mpc_weights = control::MpcWeights{w[0], w[1], w[2], w[3], w[4], w[5], w[6], w[7]};
    ro.controller.mpc_weights->validate();
  }
  const bool tty = isatty(fileno(stderr)) != 0;
  if (tty) {
    ro.progress = [](double t, double total) {
      const int width = 30, done = static_cast<int>(width * std::min(1.0, t / total));
      std::fprintf(stderr, "\r  [%.*s%*s] %5.0f / %.0f s simulated", done, "##############################",
                   width - done, "", t, total);
    };
  }
  // SIGINT / SIGTERM during a run: the run ends at the next control step as
  // "interrupted", with its files written (a second signal kills as usual).
  ro.stop_requested = [] { return StopOnSignal::requested(); };
  const sim::RunSummary s = [&] {
    const StopOnSignal stop;
    return sim::run_scenario(sc, ro);
  }();
  if (tty) std::fprintf(stderr, "\r%*s\r", 70, "");

  std::printf("%s: %s, final error %.3f m / %.2f deg, %d emergency stops, %d replans, %d collisions\n",
              s.scenario.c_str(), s.end_reason.c_str(), s.final_position_error_m, s.final_yaw_error_rad * 180.0 / M_PI,
              s.emergency_stops, s.replans, s.collisions);
  std::printf(
      "  %.1f s simulated in %.2f s (%.0fx real time); cross-track max %.3f m, rms %.3f m; min clearance %.2f m\n",
      s.sim_time_s, s.wall_time_s, s.real_time_factor, s.max_cross_track_m, s.rms_cross_track_m, s.min_clearance_m);
  std::printf("  run folder: %s (run.csv, paths.csv, summary.json)\n", opt.out_dir.c_str());
  if (s.end_reason == "interrupted") return 130;  // the shell's code for SIGINT
  if (s.end_reason == "error") {
    std::fprintf(stderr, "autodrive: error during the run: %s\n", s.error.c_str());
    return 1;
  }

  int code = 0;
  if (opt.check) {
    const auto failed = s.failed_checks(sc.checks);
    for (const auto& f : failed) std::printf("  CHECK FAILED: %s\n", f.c_str());
    if (failed.empty()) std::printf("  all checks passed\n");
    code = failed.empty() ? 0 : 1;
  }
  if (opt.plots) {
    const std::string script = opt.plot_script.empty() ? project_script("plot_run.py") : opt.plot_script;
    if (script.empty()) {
      std::fprintf(stderr, "autodrive: plots not made: scripts/plot_run.py is in neither the source tree nor %s\n",
                   AUTODRIVE_INSTALLED_SCRIPTS_DIR);
    } else if (!plots_unavailable().empty()) {
      std::fprintf(stderr, "autodrive: %s\n", plots_unavailable().c_str());
    } else {
      const std::string map_file = sc.route_file.empty() ? sc.lot_file : sc.route_file;
      const int rc = run_python({script, opt.out_dir, map_file});
      if (rc != 0) {
        // The interpreter can draw, so a failing script is a bug of ours.
        std::fprintf(stderr, "autodrive: internal error: %s %s exited with %d; the run's files are written\n",
                     python_interpreter().c_str(), script.c_str(), rc);
        code = 3;
      } else {
        std::printf("  plots: %s/map.png, %s/signals.png\n", opt.out_dir.c_str(), opt.out_dir.c_str());
      }
    }
  }

  return code;
}

}  // namespace autodrive::apps
