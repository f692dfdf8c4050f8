#include "python.hpp"

#include <cerrno>
#include <cstdlib>
#include <filesystem>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace autodrive::apps {
namespace {
// $AUTODRIVE_PYTHON when set and non-empty, else nullptr.
const char* python_from_env() {
  const char* env = std::getenv("AUTODRIVE_PYTHON");
  return env != nullptr && *env != '\0' ? env : nullptr;
}
}  // namespace

std::string python_interpreter() {
  const char* env = python_from_env();
  return env != nullptr ? env : AUTODRIVE_DEFAULT_PYTHON;
}

std::string project_script(const std::string& name) {
  for (const char* dir : {AUTODRIVE_SOURCE_SCRIPTS_DIR, AUTODRIVE_INSTALLED_SCRIPTS_DIR}) {
    const auto p = std::filesystem::path(dir) / name;
    std::error_code ec;
    if (std::filesystem::is_regular_file(p, ec)) return p.string();
  }
  return "";
}

int run_python(const std::vector<std::string>& args, bool quiet) {
  std::vector<std::string> argv_s = {python_interpreter()};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (quiet) {
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  }
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return 127;
  int st = 0;
  while (waitpid(pid, &st, 0) < 0) {
    if (errno != EINTR) return 127;
  }
  if (WIFEXITED(st)) return WEXITSTATUS(st);
  return WIFSIGNALED(st) ? 128 + WTERMSIG(st) : 127;
}

const std::string& plots_unavailable() {
  static const std::string reason = [] {
    const std::string py = python_interpreter();
    const std::string from =
        python_from_env() != nullptr ? " (from $AUTODRIVE_PYTHON)" : " (the build's AUTODRIVE_PYTHON)";
    const int rc = run_python({"-c", "import matplotlib, yaml"}, true);
    if (rc == 0) return std::string();
    const std::string what = rc == 127 ? " cannot be started" : " cannot import matplotlib and yaml";
    return "plots not made: " + py + from + what +
           "; run scripts/setup.sh (it makes the project's Python environment), or set AUTODRIVE_PYTHON to a "
           "Python 3 with matplotlib and PyYAML";
  }();
  return reason;
}

}  // namespace autodrive::apps
