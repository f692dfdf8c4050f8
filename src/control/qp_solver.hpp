#pragma once
// The seam between the MPC and the solver of its quadratic program (private
// to the control module): a problem and a start in, a solution and a status
// out. Behind it Ipopt (qp_ipopt.cpp, the paper's solver: interior point,
// sparse or condensed) or qpOASES (qp_qpoases.cpp: online active set on the
// condensed, dense form, hot-started from the last working set). The
// controller does not know which it has.

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "autodrive/control/mpc.hpp"

#include "mpc_qp.hpp"

namespace autodrive::control::detail {

/// Where a solve starts, in the solved QP's variables; each may be null.
/// Multipliers follow Ipopt's signs: zl, zu >= 0 on the lower and upper
/// bounds, lambda < 0 on a constraint's lower bound, > 0 on its upper one.
/// With multipliers the start is a warm start (Ipopt) or the working set to
/// begin from (qpOASES: a non-zero multiplier marks an active bound).
struct QpStart {
  const std::vector<double>* x{nullptr};
  const std::vector<double>* zl{nullptr};
  const std::vector<double>* zu{nullptr};
  const std::vector<double>* lambda{nullptr};
};

struct QpResult {
  MpcStatus status{MpcStatus::kFailed};
  int iterations{0};  ///< Ipopt's iterations, qpOASES's working-set changes
  /// The last iterate (also of a solve cut short) and its multipliers, in
  /// QpStart's signs; empty when the solver gave none.
  std::vector<double> x, zl, zu, lambda;
};

class QpSolver {
 public:
  virtual ~QpSolver() = default;
  /// Solves `qp` from `start` within `cap` of wall-clock time.
  virtual QpResult solve(const Qp& qp, const QpStart& start, std::chrono::steady_clock::duration cap) = 0;
  /// New options (validated by MpcConfig); throws autodrive::Error for one the
  /// solver refuses, leaving the ones in use as they were.
  virtual void configure(const MpcSolverOptions& options) = 0;
  /// Whether the solver takes the condensed form (states eliminated) only.
  virtual bool dense_only() const noexcept = 0;
};

/// Throws autodrive::Error when Ipopt cannot be initialised or refuses an option.
std::unique_ptr<QpSolver> make_ipopt_solver(const MpcSolverOptions& options);
/// Throws autodrive::Error naming `where` when `backend` is qpOASES and this
/// build has none (qpoases_available()): the one check of the config, the
/// command line and the factory.
void require_backend(QpBackend backend, const std::string& where);
/// Throws autodrive::Error when this build has no qpOASES (require_backend).
std::unique_ptr<QpSolver> make_qpoases_solver(const MpcSolverOptions& options);
/// Either, by options.backend. In a build with qpOASES it first checks that
/// the process's BLAS and LAPACK routines are the real ones, not qpOASES's
/// stand-ins (which break MUMPS, so Ipopt): else autodrive::Error.
std::unique_ptr<QpSolver> make_qp_solver(const MpcSolverOptions& options);
void check_blas();

}  // namespace autodrive::control::detail
