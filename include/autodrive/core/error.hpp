#pragma once
// Error policy of autodrive (see README, "Errors").
//
// Three channels, used consistently across the library:
//  1. Programming errors (a violated precondition that the caller controls, such
//     as an index out of range) are checked with AUTODRIVE_CHECK and abort with a
//     message: they are bugs, not conditions to recover from.
//  2. Bad configuration or input (a file, a YAML field, a CLI argument, a CAN
//     frame from outside) throws autodrive::Error. The message names where the
//     problem is (file, field, line or index), what was found, and what is
//     allowed. Loaders never return half-filled objects.
//  3. Expected run-time outcomes (no path, solver did not converge, timeout) are
//     values (result structs with a status and a message); hot paths are noexcept.

#include <sstream>
#include <stdexcept>
#include <string>

namespace autodrive {

/// Thrown for bad configuration or input. `where()` is the location (e.g.
/// "config/evan.yaml: mass"), `what()` is "<where>: <problem>".
class Error : public std::runtime_error {
 public:
  Error(const std::string& where, const std::string& problem);
  ~Error() override;

  Error(const Error&) = default;
  Error& operator=(const Error&) = default;

  const std::string& where() const noexcept { return where_; }
  const std::string& problem() const noexcept { return problem_; }

  /// Returns a copy with `outer` prepended to the location, e.g. a loader adds
  /// the file name to an error raised by a config's validate().
  Error within(const std::string& outer) const;

 private:
  std::string where_;
  std::string problem_;
};

namespace detail {
[[noreturn]] void check_failed(const char* expr, const char* file, int line, const std::string& msg);
}  // namespace detail

}  // namespace autodrive

/// Aborts with a message when a programming contract is violated (channel 1).
#define AUTODRIVE_CHECK(cond, msg)                                                             \
  do {                                                                                         \
    if (!(cond)) {                                                                             \
      std::ostringstream autodrive_check_os_;                                                  \
      autodrive_check_os_ << msg; /* NOLINT(bugprone-macro-parentheses) */                     \
      ::autodrive::detail::check_failed(#cond, __FILE__, __LINE__, autodrive_check_os_.str()); \
    }                                                                                          \
  } while (false)
