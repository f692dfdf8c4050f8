#pragma once
// `autodrive run`: one scenario, closed loop, into a run folder.

#include <string>
#include <vector>

namespace autodrive::apps {

struct RunCommandOptions {
  std::string scenario_file;
  std::string out_dir;
  bool deterministic{false};
  bool check{false};            ///< exit 1 when a KPI check of the scenario fails
  bool plots{true};             ///< draw map.png and signals.png (scripts/plot_run.py)
  double mpc_time_cap_s{0.0};   ///< > 0: the MPC's wall-clock cap per solve
  double plan_latency_s{0.0};   ///< > 0: each plan is taken this long after it was asked for
  std::string mpc_backend;      ///< "ipopt" or "qpoases": the MPC's QP solver (empty: the config's)
  long seed{-1};                ///< >= 0: replaces the scenario's seed
  std::string space;            ///< non-empty: replaces the scenario's target by this space
  std::string direction;        ///< non-empty: replaces the scenario's parking direction
  std::vector<double> weights;  ///< empty, or the MPC's 8 weights in the order of eq. (30)
  std::string plot_script;      ///< default: the project's scripts/plot_run.py
};

int run_scenario_command(const RunCommandOptions& opt);

}  // namespace autodrive::apps
