// The autodrive command line. Exit codes: 0 success, 1 a check failed,
// 2 bad input or usage (with a message on stderr).

#include <cstdio>
#include <sstream>
#include <string>

#include <CLI/CLI.hpp>

#include "autodrive/core/error.hpp"
#include "autodrive/map/generators.hpp"
#include "autodrive/vehicle/params.hpp"

#include "bench_map_update.hpp"
#include "bench_mpc.hpp"
#include "bench_planner.hpp"
#include "can_vectors.hpp"
#include "demo.hpp"
#include "plan.hpp"
#include "run.hpp"
#include "soak.hpp"
#include "sweep.hpp"
#include "tune_pid.hpp"

namespace {
int run(int argc, char** argv) {
  CLI::App app{"autodrive: plan, control and simulate a self-driving electric van"};
  app.require_subcommand(1);

  autodrive::apps::DemoOptions demo;
  CLI::App* demo_cmd = app.add_subcommand("demo", "Drive the vehicle models through a scripted test drive");
  demo_cmd->add_option("--vehicle", demo.vehicle_file, "Vehicle file")->required()->check(CLI::ExistingFile);
  demo_cmd->add_option("--out", demo.out_dir, "Output folder for trace.csv and summary.json")->required();
  demo_cmd->add_option("--model", demo.model, "Body model")
      ->check(CLI::IsMember({"four_wheel", "dynamic_bicycle", "kinematic"}));
  demo_cmd->add_option("--dt", demo.dt_s, "Integration step [s]")->check(CLI::Range(1e-4, 0.05));

  std::string vehicle_file;
  CLI::App* check_cmd = app.add_subcommand("check-vehicle", "Validate a vehicle file and print derived figures");
  check_cmd->add_option("file", vehicle_file, "Vehicle file")->required();

  std::string maps_dir;
  std::string maps_vehicle = "config/evan.yaml";
  CLI::App* maps_cmd =
      app.add_subcommand("make-maps", "Regenerate the shipped maps (parking lot, route, ISO 3888-2 course)");
  maps_cmd->add_option("--out", maps_dir, "Output folder")->required();
  maps_cmd->add_option("--vehicle", maps_vehicle, "Vehicle file (its width sizes the lane-change course)");

  autodrive::apps::PlanOptions plan;
  CLI::App* plan_cmd = app.add_subcommand("plan", "Plan a path (hybrid A*) on a parking lot or a TPCAP case");
  plan_cmd->add_option("--lot", plan.lot_file, "Parking-lot file (its map is read from it)")->check(CLI::ExistingFile);
  plan_cmd->add_option("--tpcap", plan.tpcap_file, "TPCAP case file (the benchmark's vehicle)")
      ->check(CLI::ExistingFile);
  plan_cmd->add_option("--vehicle", plan.vehicle_file, "Vehicle file (lot planning)")->check(CLI::ExistingFile);
  plan_cmd->add_option("--config", plan.config_file, "Planner config (default: built-in defaults)")
      ->check(CLI::ExistingFile);
  plan_cmd->add_option("--start", plan.start, "Start pose x y yaw of the rear axle (default: the lot's entrance)")
      ->expected(3);
  plan_cmd->add_option("--goal", plan.goal, "Goal pose x y yaw of the rear axle")->expected(3);
  plan_cmd->add_option("--space", plan.space, "Parking space id (lot planning)");
  plan_cmd->add_option("--direction", plan.direction, "Parking direction: auto, forward or reverse");
  plan_cmd
      ->add_option("--space-crossing", plan.space_crossing, "Through other parking spaces: instead of the lot's rule")
      ->check(CLI::IsMember({"forbid", "cost", "allow"}));
  plan_cmd->add_option("--steering-limit", plan.steering_limit_rad, "Steering limit of the TPCAP vehicle [rad]")
      ->check(CLI::Range(0.1, 1.0));
  plan_cmd->add_option("--time-limit-ms", plan.time_limit_ms, "Planning time budget [ms]")->check(CLI::Range(1.0, 1e6));
  plan_cmd->add_flag("--json", plan.json, "Print one JSON object");
  plan_cmd
      ->add_option("--final-straight", plan.final_straight_m,
                   "End with a straight move of up to this length into the goal [m] (0 = off)")
      ->check(CLI::Range(0.0, 50.0));
  plan_cmd->add_option("--png", plan.png_file, "Draw the map, search tree and path into this PNG");

  autodrive::apps::RunCommandOptions run_opt;
  CLI::App* run_cmd = app.add_subcommand("run", "Run a scenario closed loop into a run folder");
  run_cmd->add_option("scenario", run_opt.scenario_file, "Scenario file")->required()->check(CLI::ExistingFile);
  run_cmd->add_option("--out", run_opt.out_dir, "Run folder (run.csv, paths.csv, summary.json, plots)")->required();
  run_cmd->add_flag("--deterministic", run_opt.deterministic,
                    "Write wall-clock times as 0, so the same seed gives a byte-identical run.csv");
  run_cmd->add_flag("--check", run_opt.check, "Exit 1 when one of the scenario's KPI checks fails");
  run_cmd->add_flag("!--no-plots", run_opt.plots, "Do not draw the plots");
  run_cmd->add_option("--seed", run_opt.seed, "Replace the scenario's seed")->check(CLI::Range(0L, 2147483647L));
  run_cmd->add_option("--space", run_opt.space, "Park in this space instead of the scenario's target");
  run_cmd->add_option("--direction", run_opt.direction,
                      "Parking direction instead of the scenario's: auto, forward or reverse");
  run_cmd
      ->add_option("--mpc-time-cap", run_opt.mpc_time_cap_s,
                   "Replace the MPC's wall-clock cap per solve [s] (tests on slow builds)")
      ->check(CLI::Range(0.001, 60.0));
  run_cmd
      ->add_option("--plan-latency", run_opt.plan_latency_s,
                   "Take each plan this long after it was asked for, the van driving on meanwhile [s] "
                   "(a car computer's planning time, repeatably)")
      ->check(CLI::Range(0.0, 10.0));
  run_cmd->add_option("--mpc-backend", run_opt.mpc_backend, "The MPC's QP solver instead of its config's")
      ->check(CLI::IsMember({"ipopt", "qpoases"}));
  run_cmd
      ->add_option("--weights", run_opt.weights,
                   "Replace the MPC's 8 weights (w_et w_epsi w_p w_pdot w_delta w_ddelta w_vdelta w_v)")
      ->expected(8);

  std::string can_dbc = "config/evan.dbc", can_out;
  int can_count = 50;
  unsigned can_seed = 1;
  CLI::App* can_cmd = app.add_subcommand("can", "CAN protocol tools");
  can_cmd->require_subcommand(1);
  CLI::App* can_vectors_cmd = can_cmd->add_subcommand(
      "vectors", "Frames of every message with random values (for scripts/cantools_crosscheck.py)");
  can_vectors_cmd->add_option("--dbc", can_dbc, "DBC file")->check(CLI::ExistingFile);
  can_vectors_cmd->add_option("--out", can_out, "Output folder (vectors.jsonl, can.log)")->required();
  can_vectors_cmd->add_option("--count", can_count, "Frames per message")->check(CLI::Range(1, 100000));
  can_vectors_cmd->add_option("--seed", can_seed, "Random seed");

  std::string hub_host = "127.0.0.1", hub_bus = "can0";
  int hub_port = 29536;
  double hub_seconds = 0.0;
  CLI::App* hub_cmd = app.add_subcommand("canhub", "A socketcand-protocol CAN bus over TCP (where there is no vcan)");
  hub_cmd->add_option("--host", hub_host, "Address to listen on");
  hub_cmd->add_option("--port", hub_port, "TCP port (0: any free one)")->check(CLI::Range(0, 65535));
  hub_cmd->add_option("--bus", hub_bus, "Bus name clients open");
  hub_cmd->add_option("--seconds", hub_seconds, "Stop after this long (0: until SIGINT/SIGTERM)");
  int echo_frames = 10;
  double echo_timeout = 5.0;
  CLI::App* echo_cmd = can_cmd->add_subcommand("echo", "Answer STEER_CMD frames with EPS_STATUS on a socketcand bus");
  echo_cmd->add_option("--dbc", can_dbc, "DBC file")->check(CLI::ExistingFile);
  echo_cmd->add_option("--host", hub_host, "Bus server address");
  echo_cmd->add_option("--port", hub_port, "Bus server port")->check(CLI::Range(1, 65535));
  echo_cmd->add_option("--frames", echo_frames, "Answer this many, then exit")->check(CLI::Range(1, 1000000));
  echo_cmd->add_option("--timeout", echo_timeout, "Give up after this long without a frame [s]");

  autodrive::apps::SweepOptions sweep;
  autodrive::apps::SlurmOptions slurm;
  std::string shard = "1/1";
  bool use_slurm = false;
  CLI::App* sweep_cmd = app.add_subcommand(
      "sweep", "Many scenario runs in parallel processes and a merged KPI table; resumable, on one machine or Slurm");
  sweep_cmd->add_option("sweep", sweep.sweep_file, "Sweep file (scenarios, seeds, weight sets, targets)")
      ->check(CLI::ExistingFile);
  sweep_cmd->add_option("--out", sweep.out_dir, "Folder for the run folders and sweep.csv (shared by the shards)");
  sweep_cmd->add_option("--mpc-time-cap", sweep.mpc_time_cap_s, "Passed to every run (tests on slow builds)")
      ->check(CLI::Range(0.001, 60.0));
  sweep_cmd->add_option("--mpc-backend", sweep.mpc_backend, "The MPC's QP solver of every run")
      ->check(CLI::IsMember({"ipopt", "qpoases"}));
  sweep_cmd->add_option("--jobs", sweep.jobs, "Parallel runs (default: one per core; under --slurm one per task)")
      ->check(CLI::Range(1, 256));
  sweep_cmd->add_option("--shard", shard, "K/N: run every N-th job starting at the K-th (batch systems)");
  sweep_cmd->add_flag("--slurm", use_slurm, "Submit the sweep as one Slurm array job (sbatch), a task per shard");
  sweep_cmd->add_option("--shards", slurm.shards, "With --slurm: array tasks (default: one per run)")
      ->check(CLI::Range(1, 100000));
  sweep_cmd->add_option("--max-parallel", slurm.max_parallel, "With --slurm: tasks at once (--array=1-N%K)")
      ->check(CLI::Range(1, 100000));
  sweep_cmd->add_option("--partition", slurm.partition, "With --slurm: the partition");
  sweep_cmd->add_option("--sbatch-arg", slurm.sbatch_args, "With --slurm: passed to sbatch (repeatable)")
      ->allow_extra_args(false);
  sweep_cmd->add_flag("--wait", slurm.wait, "With --slurm: wait for the job, merge, report (exit 1 if a run failed)");
  std::string merge_dir;
  CLI::App* merge_cmd =
      sweep_cmd->add_subcommand("merge", "DIR/sweep.csv from a sweep's folder (every shard's runs), and what is left");
  merge_cmd->add_option("dir", merge_dir, "The sweep's --out folder")->required()->check(CLI::ExistingDirectory);

  autodrive::apps::SoakOptions soak;
  CLI::App* soak_cmd = app.add_subcommand(
      "soak", "Hours of driving in the lot, leg after leg (leave a space, park in the next): memory and step times");
  soak_cmd->add_option("scenario", soak.scenario_file, "A parking-lot scenario (config/scenarios/soak.yaml)")
      ->required()
      ->check(CLI::ExistingFile);
  soak_cmd->add_option("--out", soak.out_dir, "Folder for legs.csv, soak.json and the legs' run folders")->required();
  soak_cmd->add_option("--hours", soak.hours, "Simulated hours to drive (default 1)")->check(CLI::Range(0.001, 100.0));
  soak_cmd->add_option("--mpc-time-cap", soak.mpc_time_cap_s, "Replace the MPC's wall-clock cap per solve [s]")
      ->check(CLI::Range(0.001, 60.0));
  soak_cmd->add_option("--mpc-backend", soak.mpc_backend, "The MPC's QP solver instead of its config's")
      ->check(CLI::IsMember({"ipopt", "qpoases"}));
  soak_cmd->add_option("--warmup-legs", soak.warmup_legs, "Legs before the memory baseline (default 3)")
      ->check(CLI::Range(0, 1000));
  soak_cmd->add_flag("--json", soak.json, "Print the summary as one JSON object");

  autodrive::apps::BenchMpcOptions bench_mpc;
  CLI::App* bench_cmd = app.add_subcommand("bench", "Benchmarks");
  CLI::App* bench_mpc_cmd = bench_cmd->add_subcommand("mpc", "Closed-loop MPC solve times at N = 20, 30, 40");
  bench_cmd->require_subcommand(1);
  bench_mpc_cmd->add_flag("--json", bench_mpc.json, "Print one JSON object");
  bench_mpc_cmd->add_option("--source", bench_mpc.source_dir, "Folder with config/ and maps/")
      ->check(CLI::ExistingDirectory);
  bench_mpc_cmd->add_option("--dlc-speed-kph", bench_mpc.dlc_speed_kph, "Entry speed of the lane change")
      ->check(CLI::Range(5.0, 120.0));
  bench_mpc_cmd
      ->add_option("--compare-config", bench_mpc.compare_config,
                   "Also solve every step with the MPC of this config file (its horizon set to N), side by side")
      ->check(CLI::ExistingFile);
  bench_mpc_cmd
      ->add_option("--mpc-time-cap", bench_mpc.mpc_time_cap_s,
                   "Replace the wall-clock cap per solve [s] (tests on slow builds: the loops then time no deadline)")
      ->check(CLI::Range(0.001, 60.0));
  bench_mpc_cmd->add_option("--backend", bench_mpc.backend, "The QP solver of the MPC (default: its config's, ipopt)")
      ->check(CLI::IsMember({"ipopt", "qpoases"}));
  bench_mpc_cmd
      ->add_option("--compare-backend", bench_mpc.compare_backend,
                   "Also solve every step with this QP solver (and --compare-config's file, else the same config)")
      ->check(CLI::IsMember({"ipopt", "qpoases"}));
  bench_mpc_cmd->add_option("--export-problems", bench_mpc.export_dir,
                            "Write MPC problems as JSON for scripts/casadi_crosscheck.py, then exit");

  autodrive::apps::BenchMapUpdateOptions bench_map;
  CLI::App* bench_map_cmd = bench_cmd->add_subcommand(
      "map-update", "What an obstacle appearing costs: distance field rebuilt vs updated, checker, planner");
  bench_map_cmd->add_option("--source", bench_map.source_dir, "Folder with config/ and maps/")
      ->check(CLI::ExistingDirectory);
  bench_map_cmd->add_option("--updates", bench_map.updates, "Boxes placed (and removed)")->check(CLI::Range(1, 100000));
  bench_map_cmd->add_flag("--json", bench_map.json, "Print one JSON object");

  autodrive::apps::BenchPlannerOptions bench_planner;
  CLI::App* bench_planner_cmd =
      bench_cmd->add_subcommand("planner", "Hybrid A* on lot queries and TPCAP cases, side by side with OMPL's RRT*");
  bench_planner_cmd->add_flag("--json", bench_planner.json, "Print one JSON object");
  bench_planner_cmd->add_option("--source", bench_planner.source_dir, "Folder with config/ and maps/")
      ->check(CLI::ExistingDirectory);
  bench_planner_cmd->add_option("--ompl-times", bench_planner.ompl_times_s, "RRT* time budgets [s] (0 = skip RRT*)");
  bench_planner_cmd->add_option("--repeat", bench_planner.repeat, "Runs per query (the median is reported)")
      ->check(CLI::Range(1, 50));
  bench_planner_cmd->add_option("--lot-config", bench_planner.lot_config, "Planner config for the lot queries")
      ->check(CLI::ExistingFile);
  bench_planner_cmd->add_option("--tpcap-config", bench_planner.tpcap_config, "Planner config for the TPCAP cases")
      ->check(CLI::ExistingFile);
  bench_planner_cmd->add_option("--only", bench_planner.only, "Run only queries whose name contains this");
  bench_planner_cmd
      ->add_option("--space-crossing", bench_planner.space_crossing,
                   "The lot's rule for other spaces; with zones each lot query is also planned through them")
      ->check(CLI::IsMember({"forbid", "cost", "allow"}));
  bench_planner_cmd->add_flag("--compare-fcl", bench_planner.compare_fcl,
                              "Also plan every query with FCL's exact check, interleaved, and print the time ratio");

  std::string tuning_source = ".";
  CLI::App* tune_cmd = bench_cmd->add_subcommand("pid-tuning", "The grid search behind config/pid.yaml");
  tune_cmd->add_option("--source", tuning_source, "Folder with config/ and maps/")->check(CLI::ExistingDirectory);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  try {
    if (*demo_cmd) return autodrive::apps::run_demo(demo);
    if (*hub_cmd) return autodrive::apps::run_canhub(hub_host, hub_port, hub_bus, hub_seconds);
    if (*echo_cmd) return autodrive::apps::run_can_echo(can_dbc, hub_host, hub_port, echo_frames, echo_timeout);
    if (*can_vectors_cmd) return autodrive::apps::run_can_vectors(can_dbc, can_out, can_count, can_seed);
    if (*merge_cmd) return autodrive::apps::merge_sweep(merge_dir);
    if (*sweep_cmd) {
      if (sweep.sweep_file.empty() || sweep.out_dir.empty())
        throw autodrive::Error("autodrive sweep", "expected a sweep file and --out DIR (or: sweep merge DIR)");
      const bool slurm_only = slurm.shards > 0 || slurm.max_parallel > 0 || !slurm.partition.empty() ||
                              !slurm.sbatch_args.empty() || slurm.wait;
      if (slurm_only && !use_slurm)
        throw autodrive::Error("autodrive sweep",
                               "--shards, --max-parallel, --partition, --sbatch-arg and --wait need --slurm");
      if (use_slurm && shard != "1/1")
        throw autodrive::Error("autodrive sweep", "--slurm makes the shards itself: no --shard with it");
      int k = 0, n = 0;
      char slash = 0;
      std::istringstream in(shard);
      if (!(in >> k >> slash >> n) || slash != '/')
        throw autodrive::Error("--shard", "expected K/N, got '" + shard + "'");
      sweep.shard_index = k;
      sweep.shard_count = n;
      sweep.self = argv[0];
      if (use_slurm) return autodrive::apps::submit_sweep_slurm(sweep, slurm);
      return autodrive::apps::run_sweep(sweep);
    }
    if (*run_cmd) return autodrive::apps::run_scenario_command(run_opt);
    if (*soak_cmd) return autodrive::apps::soak_command(soak);
    if (*plan_cmd) return autodrive::apps::run_plan(plan);
    if (*bench_planner_cmd) return autodrive::apps::run_bench_planner(bench_planner);
    if (*bench_map_cmd) return autodrive::apps::run_bench_map_update(bench_map);
    if (*bench_mpc_cmd) return autodrive::apps::run_bench_mpc(bench_mpc);
    if (*tune_cmd) return autodrive::apps::run_pid_tuning(tuning_source);
    if (*maps_cmd) {
      const auto p = autodrive::vehicle::load_vehicle_params(maps_vehicle);
      autodrive::map::write_shipped_maps(maps_dir, p.geometry.width_m);
      std::printf("wrote the shipped maps to %s\n", maps_dir.c_str());
      return 0;
    }
    if (*check_cmd) {
      const auto p = autodrive::vehicle::load_vehicle_params(vehicle_file);
      std::printf("%s: ok\n", vehicle_file.c_str());
      std::printf("  mass %.0f kg, wheelbase %.3f m, min turning radius %.2f m (rear axle)\n", p.inertia.mass_kg,
                  p.geometry.wheelbase_m, p.min_turning_radius_m());
      return 0;
    }
  } catch (const autodrive::Error& e) {
    std::fprintf(stderr, "autodrive: error: %s\n", e.what());
    return 2;
  }
  return 2;
}
}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "autodrive: internal error: %s\n", e.what());
    return 3;
  }
}
