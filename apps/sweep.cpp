#include "sweep.hpp"

#include <array>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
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

#include "process.hpp"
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
                                       // One spelling for every shard and host: absolute.
                                       scenarios.push_back(std::filesystem::absolute(f).lexically_normal().string());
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

  /// `result`: false for a run that was stopped (it is left to be redone).
  void finished(const Job& j, int status, bool result, const std::string& log) {
    ++done_;
    const bool failed = result && status != 0;
    failed_ += failed ? 1 : 0;
    const char* what = !result ? "stopped" : failed ? "FAILED" : "done";
    if (tty_) {
      if (failed || !result)
        std::fprintf(stderr, "\r\033[K  %s %s (exit %d; log %s)\n", j.name.c_str(), what, status, log.c_str());
    } else {
      std::fprintf(stderr, "  [%zu/%zu] %-40s %s\n", done_, total_, j.name.c_str(), what);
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

// --- The sweep's folder: manifest, run records, table -----------------------

std::string manifest_path(const std::string& dir) {
  return dir + "/sweep.json";
}
std::string record_path(const std::string& dir, const std::string& name) {
  return dir + "/" + name + ".done.json";
}

nlohmann::json job_json(const Job& j) {
  nlohmann::json o = {{"name", j.name},   {"scenario", j.scenario},   {"seed", j.seed},
                      {"space", j.space}, {"direction", j.direction}, {"weight_set", nullptr}};
  if (j.weights) {
    nlohmann::json w = {{"name", j.weights->name}};
    control::MpcWeights v = j.weights->weights;
    const auto f = weight_fields(v);
    for (std::size_t i = 0; i < f.size(); ++i) w[kWeightNames[i]] = *f[i];
    o["weight_set"] = w;
  }
  return o;
}

Job job_from_json(const nlohmann::json& o) {
  Job j;
  j.name = o.at("name").get<std::string>();
  j.scenario = o.at("scenario").get<std::string>();
  j.seed = o.at("seed").get<long>();
  j.space = o.at("space").get<std::string>();
  j.direction = o.at("direction").get<std::string>();
  if (!o.at("weight_set").is_null()) {
    WeightSet w;
    w.name = o["weight_set"].at("name").get<std::string>();
    const auto f = weight_fields(w.weights);
    for (std::size_t i = 0; i < f.size(); ++i) *f[i] = o["weight_set"].at(kWeightNames[i]).get<double>();
    j.weights = w;
  }
  return j;
}

// Writes `text` to `path` through a temporary file and a rename: a reader (or
// a resumed sweep) sees the whole file or none.
void write_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    f << text;
    f.flush();
    if (!f) throw Error(tmp, "cannot write");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw Error(path, "cannot write (" + ec.message() + ")");
}

struct Manifest {
  std::vector<Job> jobs;
  nlohmann::json options;
  std::string executable;  ///< executable_id() of the build that began the sweep
};

Manifest read_manifest(const std::string& dir) {
  const std::string path = manifest_path(dir);
  std::ifstream f(path);
  if (!f) throw Error(path, "cannot open the sweep's manifest (is " + dir + " a sweep's --out folder?)");
  try {
    nlohmann::json m;
    f >> m;
    Manifest out;
    out.options = m.at("options");
    out.executable = m.at("executable").get<std::string>();
    for (const auto& r : m.at("runs")) out.jobs.push_back(job_from_json(r));
    return out;
  } catch (const std::exception& e) {
    throw Error(path, std::string("not a sweep manifest: ") + e.what());
  }
}

// Which build ran the sweep: a 64-bit FNV-1a of this executable's file. A
// folder is resumed only by the same build (a rebuilt autodrive would mix
// two programs' results in one table).
std::string executable_id() {
  std::ifstream f("/proc/self/exe", std::ios::binary);
  std::uint64_t h = 1469598103934665603ULL;
  std::vector<char> buf(1 << 16);
  while (f.read(buf.data(), static_cast<std::streamsize>(buf.size())) || f.gcount() > 0) {
    for (std::streamsize i = 0; i < f.gcount(); ++i) {
      h = (h ^ static_cast<unsigned char>(buf[static_cast<std::size_t>(i)])) * 1099511628211ULL;
    }
  }
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

nlohmann::json options_json(const SweepOptions& opt) {
  return {{"mpc_time_cap_s", opt.mpc_time_cap_s}, {"mpc_backend", opt.mpc_backend}};
}

struct RunRecord {
  int exit_code{0};
  std::string shard, host;
  double wall_s{0.0};
};

// A run is done when its record is whole, and a run that ended with a result
// (exit 0 or 1) has its summary.
std::optional<RunRecord> read_record(const std::string& dir, const std::string& name) {
  std::ifstream f(record_path(dir, name));
  if (!f) return std::nullopt;
  try {
    nlohmann::json r;
    f >> r;
    RunRecord rec{r.at("exit_code").get<int>(), r.at("shard").get<std::string>(), r.at("host").get<std::string>(),
                  r.at("wall_s").get<double>()};
    if (rec.exit_code <= 1 && !std::filesystem::exists(dir + "/" + name + "/summary.json")) return std::nullopt;
    return rec;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::string host_name() {
  char buf[256] = {};
  return ::gethostname(buf, sizeof buf - 1) == 0 ? std::string(buf) : std::string("?");
}

void write_record(const std::string& dir, const std::string& name, const RunRecord& r) {
  const nlohmann::json j = {{"exit_code", r.exit_code}, {"shard", r.shard}, {"host", r.host}, {"wall_s", r.wall_s}};
  write_atomically(record_path(dir, name), j.dump() + "\n");
}

// An interrupted run (SIGINT/SIGTERM: `autodrive run` ends "interrupted" with
// 130) or one killed by a signal is not a result: it is left to be redone.
bool is_a_result(int status) {
  return status != 130 && status <= 128;
}

}  // namespace

namespace detail {

std::size_t prepare_sweep_folder(const SweepOptions& opt) {
  const std::vector<Job> jobs = load_jobs(opt.sweep_file);
  nlohmann::json runs = nlohmann::json::array();
  for (const Job& j : jobs) runs.push_back(job_json(j));
  std::filesystem::create_directories(opt.out_dir);
  const std::string path = manifest_path(opt.out_dir);
  if (std::filesystem::exists(path)) {
    const Manifest m = read_manifest(opt.out_dir);
    nlohmann::json had = nlohmann::json::array();
    for (const Job& j : m.jobs) had.push_back(job_json(j));
    if (m.executable != executable_id()) {
      throw Error(path, "the folder's runs were made by another autodrive build (executable " + m.executable +
                            ", this one " + executable_id() +
                            "): use another --out, or remove the folder to start again");
    }
    if (m.options != options_json(opt)) {
      throw Error(path, "the folder holds this sweep run with other options (" + m.options.dump() + ", asked " +
                            options_json(opt).dump() + "): use another --out, or remove the folder to start again");
    }
    if (had != runs) {
      throw Error(path, "the folder holds another sweep (" + std::to_string(m.jobs.size()) + " runs, not the " +
                            std::to_string(jobs.size()) + " of " + opt.sweep_file +
                            "): use another --out, or remove the folder to start again");
    }
    return jobs.size();
  }
  const nlohmann::json m = {{"sweep_file", std::filesystem::absolute(opt.sweep_file).string()},
                            {"executable", executable_id()},
                            {"options", options_json(opt)},
                            {"runs", runs}};
  write_atomically(path, m.dump(1) + "\n");
  return jobs.size();
}

MergeResult write_sweep_table(const std::string& out_dir) {
  const Manifest m = read_manifest(out_dir);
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
  std::ostringstream csv;
  csv << "name,scenario,seed,space,direction,weight_set";
  for (const char* k : kWeightNames) csv << ',' << k;
  csv << ",exit_code,shard";
  for (const char* k : keys) csv << ',' << k;
  csv << '\n';
  MergeResult out;
  out.total = m.jobs.size();
  for (const Job& job : m.jobs) {
    csv << job.name << ',' << job.scenario << ',' << job.seed << ',' << job.space << ',' << job.direction << ',';
    if (job.weights) {
      control::MpcWeights w = job.weights->weights;
      csv << job.weights->name;
      for (double* v : weight_fields(w)) csv << ',' << *v;
    } else {
      csv << ",,,,,,,,";
    }
    const std::optional<RunRecord> rec = read_record(out_dir, job.name);
    csv << ',';
    if (rec) {
      csv << rec->exit_code << ',' << rec->shard;
      ++out.done;
      out.failed += rec->exit_code != 0 ? 1 : 0;
    } else {
      csv << ',';
    }
    nlohmann::json j;
    std::ifstream js(out_dir + "/" + job.name + "/summary.json");
    if (rec && js) {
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
  }
  write_atomically(out_dir + "/sweep.csv", csv.str());
  return out;
}

}  // namespace detail

int merge_sweep(const std::string& out_dir) {
  const detail::MergeResult r = detail::write_sweep_table(out_dir);
  std::printf("sweep: %zu runs, %zu done, %zu failed, %zu not done; table: %s/sweep.csv\n", r.total, r.done, r.failed,
              r.total - r.done, out_dir.c_str());
  if (r.done < r.total)
    std::printf("  run the same sweep into %s again (any shard, or --slurm) to do only what is missing\n",
                out_dir.c_str());
  return r.done == r.total && r.failed == 0 ? 0 : 1;
}

int run_sweep(const SweepOptions& opt) {
  if (opt.shard_count < 1 || opt.shard_index < 1 || opt.shard_index > opt.shard_count) {
    throw Error("--shard", "expected K/N with 1 <= K <= N");
  }
  detail::prepare_sweep_folder(opt);
  const std::vector<Job> all = read_manifest(opt.out_dir).jobs;
  std::vector<Job> jobs;
  std::size_t done_before = 0;
  int failed_before = 0;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (static_cast<int>(i % static_cast<std::size_t>(opt.shard_count)) != opt.shard_index - 1) continue;
    if (const auto rec = read_record(opt.out_dir, all[i].name)) {
      ++done_before;
      failed_before += rec->exit_code != 0 ? 1 : 0;
      continue;
    }
    // Half-written by a run that was stopped: begin again.
    std::error_code ec;
    std::filesystem::remove_all(opt.out_dir + "/" + all[i].name, ec);
    jobs.push_back(all[i]);
  }
  const std::string shard = std::to_string(opt.shard_index) + "/" + std::to_string(opt.shard_count);
  const std::string host = host_name();
  const int parallel = opt.jobs > 0 ? opt.jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  StopOnSignal stop;  // SIGINT / SIGTERM (a scheduler's cancel): stop the runs, record none of them
  bool stopping = false;
  struct Running {
    std::size_t job;
    std::chrono::steady_clock::time_point t0;
  };
  std::map<pid_t, Running> running;
  std::size_t next = 0;
  int failed = 0, left_undone = 0;
  Progress progress(jobs.size());
  while ((next < jobs.size() && !stopping) || !running.empty()) {
    if (StopOnSignal::requested() && !stopping) {
      stopping = true;
      for (const auto& r : running) ::kill(r.first, SIGTERM);
    }
    while (!stopping && next < jobs.size() && static_cast<int>(running.size()) < parallel) {
      running[start(opt, jobs[next])] = {next, std::chrono::steady_clock::now()};
      ++next;
    }
    progress.show(running.size());
    int st = 0;
    // Polled: the line's clock moves between runs, and a stop request is seen.
    const pid_t pid = ::waitpid(-1, &st, WNOHANG);
    if (pid == 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      continue;
    }
    if (pid < 0) {
      if (errno == EINTR) continue;
      break;
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const Job& job = jobs[it->second.job];
    const int status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + (WIFSIGNALED(st) ? WTERMSIG(st) : 0);
    if (is_a_result(status)) {
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - it->second.t0).count();
      write_record(opt.out_dir, job.name, {status, shard, host, wall});
      failed += status != 0 ? 1 : 0;
    } else {
      ++left_undone;
    }
    progress.finished(job, status, is_a_result(status), opt.out_dir + "/" + job.name + ".log");
    running.erase(it);
  }
  progress.end();
  left_undone += static_cast<int>(jobs.size() - next);

  std::printf("sweep: shard %s: %zu runs of %zu (%zu done before), %d failed", shard.c_str(), jobs.size() + done_before,
              all.size(), done_before, failed + failed_before);
  if (left_undone > 0) std::printf(", %d left undone (stopped)", left_undone);
  std::printf("\n");
  // Whoever finishes the last run writes the table (two shards ending at
  // once both write the same one: the rename keeps it whole).
  const detail::MergeResult merged = detail::write_sweep_table(opt.out_dir);
  if (merged.done == merged.total) {
    std::printf("sweep: all %zu runs done, %zu failed; table: %s/sweep.csv\n", merged.total, merged.failed,
                opt.out_dir.c_str());
  } else {
    std::printf("sweep: %zu of %zu runs done; %s/sweep.csv has the rows of the others empty\n", merged.done,
                merged.total, opt.out_dir.c_str());
  }
  if (stopping) return 130;
  return failed + failed_before == 0 && left_undone == 0 ? 0 : 1;
}

}  // namespace autodrive::apps
