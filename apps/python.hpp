#pragma once
// The project's Python as the CLI uses it (the plots of `autodrive run`): one
// interpreter, chosen by the set-up (scripts/python.sh), recorded by the build
// (AUTODRIVE_PYTHON), and overridden at run time by $AUTODRIVE_PYTHON. Never
// the first python3 on PATH.

#include <string>
#include <vector>

namespace autodrive::apps {

/// $AUTODRIVE_PYTHON if set and non-empty, else the build's interpreter.
std::string python_interpreter();

/// The path of scripts/<name>: the source tree's when it is there (a build
/// tree), else the installed copy (share/autodrive/scripts); "" if neither.
std::string project_script(const std::string& name);

/// Empty when the interpreter can draw (it imports matplotlib and yaml);
/// otherwise one line that says what is missing and how to fix it. Asked of
/// the interpreter once per process.
const std::string& plots_unavailable();

/// Runs the interpreter with `args` (no shell) and waits; the exit status, or
/// 127 when it could not be started, 128 + N when signal N ended it.
int run_python(const std::vector<std::string>& args, bool quiet = false);

}  // namespace autodrive::apps
