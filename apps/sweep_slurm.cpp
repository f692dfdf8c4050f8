// `autodrive sweep SWEEP --out DIR --slurm`: the sweep as one Slurm array job.
// Task K of N runs `autodrive sweep SWEEP --out DIR --shard K/N` into the
// shared folder; the folder's records make the tasks resumable (see
// sweep.hpp), so a resubmission runs only what is missing. With --wait the
// command polls squeue until the job has left the queue, then merges and
// reports. Kubernetes' Indexed Jobs are the same contract: task K is
// JOB_COMPLETION_INDEX + 1.

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include "autodrive/core/error.hpp"

#include "sweep.hpp"

namespace autodrive::apps {
namespace {

struct Output {
  int exit_code{0};
  std::string text;  ///< stdout and stderr
};

// Runs a program (found on PATH) and returns its exit code and output.
Output run_program(const std::vector<std::string>& args) {
  int fds[2];
  if (::pipe(fds) != 0) throw Error("autodrive sweep --slurm", "pipe failed");
  const pid_t pid = ::fork();
  if (pid < 0) throw Error("autodrive sweep --slurm", "fork failed");
  if (pid == 0) {
    ::dup2(fds[1], STDOUT_FILENO);
    ::dup2(fds[1], STDERR_FILENO);
    ::close(fds[0]);
    ::close(fds[1]);
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execvp(argv[0], argv.data());
    _exit(127);
  }
  ::close(fds[1]);
  Output out;
  char buf[4096];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) != 0;) {
    if (n < 0) {
      if (errno == EINTR) continue;
      break;
    }
    out.text.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  int st = 0;
  while (::waitpid(pid, &st, 0) < 0 && errno == EINTR) {
  }
  out.exit_code = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + (WIFSIGNALED(st) ? WTERMSIG(st) : 0);
  return out;
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string first_line(const std::string& s) {
  const std::string l = s.substr(0, s.find('\n'));
  return l.empty() ? std::string("(no output)") : l;
}

// The array's tasks as `scontrol show job -o` lists them: task -> state.
std::map<int, std::string> task_states(const std::string& job_id) {
  std::map<int, std::string> states;
  const Output o = run_program({"scontrol", "show", "job", "-o", job_id});
  if (o.exit_code != 0) return states;
  std::istringstream lines(o.text);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    int task = -1;
    std::string state;
    for (std::string w; words >> w;) {
      if (w.rfind("ArrayTaskId=", 0) == 0) task = std::atoi(w.c_str() + 12);
      if (w.rfind("JobState=", 0) == 0) state = w.substr(9);
    }
    if (task >= 0) states[task] = state;
  }
  return states;
}

}  // namespace

int submit_sweep_slurm(const SweepOptions& opt_in, const SlurmOptions& slurm) {
  SweepOptions opt = opt_in;
  opt.out_dir = std::filesystem::absolute(opt.out_dir).lexically_normal().string();
  opt.sweep_file = std::filesystem::absolute(opt.sweep_file).lexically_normal().string();
  const std::size_t runs = detail::prepare_sweep_folder(opt);
  if (runs == 0) throw Error(opt.sweep_file, "the sweep has no runs");
  const int shards = static_cast<int>(slurm.shards > 0 ? std::min<std::size_t>(slurm.shards, runs) : runs);
  const int jobs = opt.jobs > 0 ? opt.jobs : 1;
  // The tasks run this executable: the path must hold on the compute nodes
  // (one machine, or a shared file system).
  const std::string self = std::filesystem::canonical("/proc/self/exe").string();

  const std::string dir = opt.out_dir + "/slurm";
  std::filesystem::create_directories(dir);
  const std::string script = dir + "/sweep.sbatch";
  {
    std::ofstream f(script);
    f << "#!/bin/sh\n"
      << "# " << opt.sweep_file << " as a Slurm array: task K runs shard K/" << shards << " into " << opt.out_dir
      << "\n"
      << "#SBATCH --job-name=autodrive-sweep\n"
      << "#SBATCH --array=1-" << shards;
    if (slurm.max_parallel > 0) f << '%' << slurm.max_parallel;
    f << "\n#SBATCH --cpus-per-task=" << jobs << "\n"
      << "#SBATCH --output=" << dir << "/task_%A_%a.log\n";
    if (!slurm.partition.empty()) f << "#SBATCH --partition=" << slurm.partition << "\n";
    f << "exec " << shell_quote(self) << " sweep " << shell_quote(opt.sweep_file) << " --out "
      << shell_quote(opt.out_dir) << " --shard \"${SLURM_ARRAY_TASK_ID}/" << shards << "\" --jobs " << jobs;
    if (opt.mpc_time_cap_s > 0.0) f << " --mpc-time-cap " << opt.mpc_time_cap_s;
    if (!opt.mpc_backend.empty()) f << " --mpc-backend " << opt.mpc_backend;
    f << "\n";
    if (!f) throw Error(script, "cannot write");
  }
  std::vector<std::string> args = {"sbatch", "--parsable"};
  args.insert(args.end(), slurm.sbatch_args.begin(), slurm.sbatch_args.end());
  args.push_back(script);
  const Output sub = run_program(args);
  if (sub.exit_code == 127) throw Error("--slurm", "cannot run sbatch: is Slurm's client installed and on PATH?");
  if (sub.exit_code != 0) throw Error("sbatch", first_line(sub.text));
  // --parsable prints "JOBID" or "JOBID;CLUSTER".
  const std::string job_id = first_line(sub.text).substr(0, first_line(sub.text).find(';'));
  if (job_id.empty() || job_id.find_first_not_of("0123456789") != std::string::npos)
    throw Error("sbatch", "expected a job id, got '" + first_line(sub.text) + "'");
  std::printf("slurm: submitted job %s: %d array tasks for %zu runs (%s)\n", job_id.c_str(), shards, runs,
              script.c_str());
  std::fflush(stdout);
  if (!slurm.wait) {
    std::printf("slurm: when it has ended: autodrive sweep merge %s\n", opt.out_dir.c_str());
    return 0;
  }

  // squeue until the job has left it (sbatch --wait polls slowly).
  std::string last;
  int misses = 0;
  for (;;) {
    const Output q = run_program({"squeue", "-h", "-j", job_id, "-o", "%T"});
    if (q.exit_code != 0) {
      // A job that has ended and aged out is an unknown id: done. Anything
      // else (the controller away) is given a minute.
      if (q.text.find("Invalid job id") != std::string::npos) break;
      if (++misses > 60) throw Error("squeue", first_line(q.text));
    } else {
      misses = 0;
      std::map<std::string, int> count;
      std::istringstream in(q.text);
      for (std::string s; in >> s;) ++count[s];
      if (count.empty()) break;
      std::string now;
      for (const auto& c : count) now += (now.empty() ? "" : ", ") + std::to_string(c.second) + " " + c.first;
      if (now != last) std::printf("slurm: job %s: %s\n", job_id.c_str(), now.c_str());
      std::fflush(stdout);
      last = now;
    }
    std::this_thread::sleep_for(std::chrono::seconds(1));
  }
  int tasks_failed = 0;
  for (const auto& t : task_states(job_id)) {
    if (t.second != "COMPLETED") {
      std::printf("slurm: task %d ended %s (log %s/task_%s_%d.log)\n", t.first, t.second.c_str(), dir.c_str(),
                  job_id.c_str(), t.first);
      ++tasks_failed;
    }
  }
  const int merged = merge_sweep(opt.out_dir);
  return merged == 0 && tasks_failed == 0 ? 0 : 1;
}

}  // namespace autodrive::apps
