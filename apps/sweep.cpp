#include "sweep.hpp"

#include <array>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include "autodrive/control/mpc.hpp"
#include "autodrive/core/error.hpp"
#include "autodrive/map/parking_lot.hpp"
#include "autodrive/planning/hybrid_astar.hpp"
#include "autodrive/sim/scenario.hpp"

#include "util/yaml_fields.hpp"

namespace autodrive::apps {
namespace {

struct WeightSet {
  std::string name;
  control::MpcWeights weights;
};

struct Job {
  std::string name;
  std::string scenario;
  long seed{-1};                 ///< -1: the scenario's own
  std::string space, direction;  ///< empty: the scenario's target
  std::optional<WeightSet> weights;
};

struct Target {
  std::string space, direction;
};

const char* const kWeightNames[] = {"w_et", "w_epsi", "w_p", "w_pdot", "w_delta", "w_ddelta", "w_vdelta", "w_v"};

std::array<double*, 8> weight_fields(control::MpcWeights& w) {
  return {&w.w_et, &w.w_epsi, &w.w_p, &w.w_pdot, &w.w_delta, &w.w_ddelta, &w.w_vdelta, &w.w_v};
}

WeightSet parse_weight_set(const YAML::Node& n, const std::string& where) {
  WeightSet s;
  util::FieldTable t = {{"name", [&s](const YAML::Node& v, const std::string& w) { s.name = util::as_string(v, w); }}};
  const auto fields = weight_fields(s.weights);
  for (int i = 0; i < 8; ++i) t.emplace(kWeightNames[i], util::set_number(*fields[static_cast<std::size_t>(i)]));
  util::require_field(n, "name", where);
  for (const char* k : kWeightNames) util::require_field(n, k, where);
  util::apply_fields(n, where, t);
  try {
    s.weights.validate();
  } catch (const Error& e) {
    throw e.within(where);
  }
  return s;
}

// `targets: {spaces: free | [ids], directions: [forward, reverse, auto]}`:
// "free" = every space of the scenario's lot that is not occupied.
std::vector<Target> expand_targets(const YAML::Node& n, const std::string& where, const sim::Scenario& sc) {
  std::vector<std::string> spaces, directions;
  const util::FieldTable t = {{"spaces",
                               [&](const YAML::Node& v, const std::string& w) {
                                 if (v.IsScalar() && v.as<std::string>() == "free") {
                                   if (sc.lot_file.empty())
                                     throw Error(w, "'free' needs a scenario with a parking lot (map:)");
                                   for (const auto& s : map::load_parking_lot(sc.lot_file).spaces) {
                                     if (!s.occupied) spaces.push_back(s.id);
                                   }
                                   return;
                                 }
                                 if (!v.IsSequence() || v.size() == 0)
                                   throw Error(w + util::yaml_line(v),
                                               "expected 'free' or a non-empty list of space ids");
                                 const map::ParkingLot lot = map::load_parking_lot(sc.lot_file);
                                 for (std::size_t i = 0; i < v.size(); ++i) {
                                   spaces.push_back(util::as_string(v[i], w + "[" + std::to_string(i) + "]"));
                                   try {
                                     if (lot.space(spaces.back()).occupied)
                                       throw Error("parking space '" + spaces.back() + "'", "is occupied");
                                   } catch (const Error& e) {
                                     throw e.within(w + "[" + std::to_string(i) + "]");
                                   }
                                 }
                               }},
                              {"directions", [&](const YAML::Node& v, const std::string& w) {
                                 if (!v.IsSequence() || v.size() == 0)
                                   throw Error(w + util::yaml_line(v), "expected a non-empty list");
                                 for (std::size_t i = 0; i < v.size(); ++i) {
                                   const std::string wi = w + "[" + std::to_string(i) + "]";
                                   directions.push_back(util::as_string(v[i], wi));
                                   planning::parse_parking_choice(directions.back(), wi);
                                 }
                               }}};
  util::require_field(n, "spaces", where);
  util::apply_fields(n, where, t);
  if (directions.empty()) directions.emplace_back("auto");
  std::vector<Target> out;
  for (const auto& s : spaces) {
    for (const auto& d : directions) out.push_back({s, d});
  }
  return out;
}

// The sweep file: `scenarios: [files]` (relative to it), optionally `seeds:
// [n, ...]`, `weight_sets: [{name, w_et, ..., w_v}]` and `targets` (above);
// every scenario runs with every seed, every MPC scenario with every weight
// set, and every lot scenario with every target.
std::vector<Job> load_jobs(const std::string& path) {
  const YAML::Node root = util::load_yaml_file(path, "sweep");
  std::vector<std::string> scenarios;
  std::vector<long> seeds;
  std::vector<WeightSet> weight_sets;
  std::optional<YAML::Node> targets_node;
  try {
    const util::FieldTable top = {{"name", util::ignore_field()},
                                  {"description", util::ignore_field()},
                                  {"scenarios",
                                   [&](const YAML::Node& n, const std::string& w) {
                                     if (!n.IsSequence() || n.size() == 0)
                                       throw Error(w + util::yaml_line(n), "expected a non-empty list");
                                     for (std::size_t i = 0; i < n.size(); ++i) {
                                       const std::string f = util::resolve_beside(
                                           path, util::as_string(n[i], w + "[" + std::to_string(i) + "]"));
                                       if (!std::filesystem::exists(f))
                                         throw Error(w + "[" + std::to_string(i) + "]", "no such file: " + f);
                                       scenarios.push_back(f);
                                     }
                                   }},
                                  {"weight_sets",
                                   [&](const YAML::Node& n, const std::string& w) {
                                     if (!n.IsSequence() || n.size() == 0)
                                       throw Error(w + util::yaml_line(n), "expected a non-empty list");
                                     for (std::size_t i = 0; i < n.size(); ++i) {
                                       weight_sets.push_back(parse_weight_set(n[i], w + "[" + std::to_string(i) + "]"));
                                     }
                                   }},
                                  {"targets", [&](const YAML::Node& n, const std::string&) { targets_node = n; }},
                                  {"seeds", [&](const YAML::Node& n, const std::string& w) {
                                     if (!n.IsSequence() || n.size() == 0)
                                       throw Error(w + util::yaml_line(n), "expected a non-empty list");
                                     for (std::size_t i = 0; i < n.size(); ++i) {
                                       const int s = util::as_int(n[i], w + "[" + std::to_string(i) + "]");
                                       if (s < 0)
                                         throw Error(w + "[" + std::to_string(i) + "]", "expected a non-negative seed");
                                       seeds.push_back(s);
                                     }
                                   }}};
    util::require_field(root, "scenarios", "");
    util::apply_fields(root, "", top);
  } catch (const Error& e) {
    throw e.within(path);
  }
  if (seeds.empty()) seeds.push_back(-1);
  std::vector<Job> jobs;
  for (const std::string& sc : scenarios) {
    const sim::Scenario scenario = sim::load_scenario(sc);
    // Weight sets apply to MPC scenarios; a PID scenario runs once (a baseline).
    std::vector<std::optional<WeightSet>> variants = {std::nullopt};
    if (!weight_sets.empty() && scenario.controller == sim::ControllerType::kMpc) {
      variants.assign(weight_sets.begin(), weight_sets.end());
    }
    std::vector<Target> targets = {Target{}};
    if (targets_node) {
      if (scenario.lot_file.empty()) throw Error(path + ": targets", "scenario " + sc + " follows a route, not a lot");
      targets = expand_targets(*targets_node, path + ": targets", scenario);
    }
    for (const auto& target : targets) {
      for (const auto& ws : variants) {
        for (long seed : seeds) {
          std::string name = std::filesystem::path(sc).stem().string();
          if (!target.space.empty()) name += "_" + target.space + "_" + target.direction;
          if (ws) name += "_" + ws->name;
          if (seed >= 0) name += "_seed" + std::to_string(seed);
          jobs.push_back({name, sc, seed, target.space, target.direction, ws});
        }
      }
    }
  }
  return jobs;
}

// Runs `autodrive run` for a job in a child process; returns its pid.
pid_t start(const SweepOptions& opt, const Job& j) {
  const std::string out = opt.out_dir + "/" + j.name;
  std::vector<std::string> args = {opt.self, "run", j.scenario, "--out", out, "--no-plots"};
  if (j.seed >= 0) {
    args.emplace_back("--seed");
    args.push_back(std::to_string(j.seed));
  }
  if (!j.space.empty()) {
    for (const char* a : {"--space", j.space.c_str(), "--direction", j.direction.c_str()}) args.emplace_back(a);
  }
  if (opt.mpc_time_cap_s > 0.0) {
    args.emplace_back("--mpc-time-cap");
    args.push_back(std::to_string(opt.mpc_time_cap_s));
  }
  if (!opt.mpc_backend.empty()) {
    args.emplace_back("--mpc-backend");
    args.push_back(opt.mpc_backend);
  }
  if (j.weights) {
    args.emplace_back("--weights");
    control::MpcWeights w = j.weights->weights;
    for (double* v : weight_fields(w)) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.17g", *v);
      args.emplace_back(buf);
    }
  }
  const pid_t pid = ::fork();
  if (pid == 0) {
    const std::string log = out + ".log";
    std::filesystem::create_directories(opt.out_dir);
    // The run's output and messages go to its log (a terminal keeps the
    // sweep's own progress line).
    if (std::freopen(log.c_str(), "w", stdout) == nullptr) _exit(126);
    if (::dup2(fileno(stdout), STDERR_FILENO) < 0) _exit(126);
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(opt.self.c_str(), argv.data());
    _exit(127);
  }
  if (pid < 0) throw Error("autodrive sweep", "fork failed");
  return pid;
}

std::string clock_text(double s) {
  const long t = std::lround(std::max(0.0, s));
  char buf[32];
  if (t >= 3600) {
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, t / 60 % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  }
  return buf;
}

// What a sweep shows while it runs: on a terminal one live line (done / total,
// failures, running, elapsed, ETA from the mean time per finished run) with
// each failure printed above it; otherwise, for logs, one plain line per run.
class Progress {
 public:
  explicit Progress(std::size_t total)
      : total_(total), tty_(isatty(fileno(stderr)) != 0), t0_(std::chrono::steady_clock::now()) {}

  bool live() const { return tty_; }

  void finished(const Job& j, int status, const std::string& log) {
    ++done_;
    failed_ += status != 0 ? 1 : 0;
    if (tty_) {
      if (status != 0)
        std::fprintf(stderr, "\r\033[K  %s FAILED (exit %d; log %s)\n", j.name.c_str(), status, log.c_str());
    } else {
      std::fprintf(stderr, "  [%zu/%zu] %-40s %s\n", done_, total_, j.name.c_str(), status == 0 ? "done" : "FAILED");
    }
  }

  void show(std::size_t running) const {
    if (!tty_) return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    const std::string eta =
        done_ == 0 ? "--" : clock_text(elapsed / static_cast<double>(done_) * static_cast<double>(total_ - done_));
    std::fprintf(stderr, "\r\033[K  sweep: %zu/%zu done, %zu failed, %zu running, elapsed %s, ETA %s", done_, total_,
                 failed_, running, clock_text(elapsed).c_str(), eta.c_str());
    std::fflush(stderr);
  }

  void end() const {
    if (tty_) std::fprintf(stderr, "\r\033[K");
  }

 private:
  std::size_t total_, done_{0}, failed_{0};
  bool tty_;
  std::chrono::steady_clock::time_point t0_;
};

}  // namespace

int run_sweep(const SweepOptions& opt) {
  if (opt.shard_count < 1 || opt.shard_index < 1 || opt.shard_index > opt.shard_count) {
    throw Error("--shard", "expected K/N with 1 <= K <= N");
  }
  std::vector<Job> all = load_jobs(opt.sweep_file), jobs;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (static_cast<int>(i % static_cast<std::size_t>(opt.shard_count)) == opt.shard_index - 1) jobs.push_back(all[i]);
  }
  std::filesystem::create_directories(opt.out_dir);
  const int parallel = opt.jobs > 0 ? opt.jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  std::map<pid_t, std::size_t> running;
  std::vector<int> status(jobs.size(), -1);
  std::size_t next = 0;
  Progress progress(jobs.size());
  while (next < jobs.size() || !running.empty()) {
    while (next < jobs.size() && static_cast<int>(running.size()) < parallel) {
      running[start(opt, jobs[next])] = next;
      ++next;
    }
    progress.show(running.size());
    int st = 0;
    // On a terminal, poll so that the line's clock moves between runs.
    const pid_t done = ::waitpid(-1, &st, progress.live() ? WNOHANG : 0);
    if (done == 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(250));
      continue;
    }
    if (done < 0) {
      if (errno == EINTR) continue;
      break;
    }
    const auto it = running.find(done);
    if (it == running.end()) continue;
    status[it->second] = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + (WIFSIGNALED(st) ? WTERMSIG(st) : 0);
    progress.finished(jobs[it->second], status[it->second], opt.out_dir + "/" + jobs[it->second].name + ".log");
    running.erase(it);
  }
  progress.end();

  // The merged table.
  const char* keys[] = {"parked",
                        "end_reason",
                        "final_position_error_m",
                        "final_yaw_error_rad",
                        "max_cross_track_m",
                        "rms_cross_track_m",
                        "rms_speed_error_mps",
                        "max_lat_accel_mps2",
                        "max_lat_jerk_mps3",
                        "min_clearance_m",
                        "collisions",
                        "emergency_stops",
                        "replans",
                        "energy_pedal_q",
                        "energy_wh",
                        "sim_time_s",
                        "wall_time_s",
                        "real_time_factor"};
  std::ofstream csv(opt.out_dir + "/sweep.csv");
  csv << "name,scenario,seed,space,direction,weight_set";
  for (const char* k : kWeightNames) csv << ',' << k;
  csv << ",exit_code";
  for (const char* k : keys) csv << ',' << k;
  csv << '\n';
  int failed = 0;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    csv << jobs[i].name << ',' << jobs[i].scenario << ',' << jobs[i].seed << ',' << jobs[i].space << ','
        << jobs[i].direction << ',';
    if (jobs[i].weights) {
      control::MpcWeights w = jobs[i].weights->weights;
      csv << jobs[i].weights->name;
      for (double* v : weight_fields(w)) csv << ',' << *v;
    } else {
      csv << ",,,,,,,,";
    }
    csv << ',' << status[i];
    std::ifstream js(opt.out_dir + "/" + jobs[i].name + "/summary.json");
    nlohmann::json j;
    if (js) {
      try {
        js >> j;
      } catch (const std::exception&) {
        j = nlohmann::json();
      }
    }
    for (const char* k : keys) {
      csv << ',';
      if (j.contains(k)) {
        const auto& v = j[k];
        if (v.is_string()) {
          csv << v.get<std::string>();
        } else {
          csv << v.dump();
        }
      }
    }
    csv << '\n';
    failed += status[i] != 0 ? 1 : 0;
  }
  std::printf("sweep: %zu runs (shard %d/%d of %zu), %d failed; table: %s/sweep.csv\n", jobs.size(), opt.shard_index,
              opt.shard_count, all.size(), failed, opt.out_dir.c_str());
  return failed == 0 ? 0 : 1;
}

}  // namespace autodrive::apps
