// The MPC's QP through qpOASES (Ferreau et al., "qpOASES: a parametric
// active-set algorithm for quadratic programming", Math. Prog. Comp. 2014):
// the condensed, dense form, hot-started each step from the working set of
// the last solution shifted by a stage (the controller shifts the
// multipliers; a non-zero one marks an active bound), at most
// max_working_set_changes changes and the wall-clock cap per solve. Built
// when CMake finds qpOASES (AUTODRIVE_HAVE_QPOASES); otherwise the factory
// says that the backend is absent.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include <dlfcn.h>

#include "autodrive/core/error.hpp"

#include "qp_solver.hpp"

#ifdef AUTODRIVE_HAVE_QPOASES
#include <qpOASES.hpp>
#endif

namespace autodrive::control {

bool qpoases_available() noexcept {
#ifdef AUTODRIVE_HAVE_QPOASES
  return true;
#else
  return false;
#endif
}

namespace detail {

void require_backend(QpBackend backend, const std::string& where) {
  if (backend == QpBackend::kQpoases && !qpoases_available()) {
    throw Error(where,
                "qpoases: this build has no qpOASES (scripts/setup.sh installs it; CMake looks for it with "
                "find_package(qpOASES CONFIG), see docs/control.md)");
  }
}

#ifdef AUTODRIVE_HAVE_QPOASES
void check_blas() {
  for (const char* routine : {"dgemm_", "dpotrf_", "dtrtrs_", "dtrcon_"}) {
    Dl_info info{};
    void* f = dlsym(RTLD_DEFAULT, routine);
    if (f == nullptr || dladdr(f, &info) == 0 || info.dli_fname == nullptr) continue;
    if (std::strstr(info.dli_fname, "qpOASES") != nullptr) {
      throw Error("mpc", std::string("the process's ") + routine + " is qpOASES's stand-in (" + info.dli_fname +
                             "), which breaks Ipopt's MUMPS: link libblas and liblapack ahead of libqpOASES "
                             "(CMakeLists.txt does for autodrive::control)");
    }
  }
}

namespace {

// A multiplier this large marks its bound active in a start's working set
// (qpOASES's own are exact zeros when inactive; Ipopt's never quite are).
constexpr double kActive = 1e-9;

using Clock = std::chrono::steady_clock;

double seconds_left(Clock::time_point t0, Clock::duration cap) {
  return std::chrono::duration<double>(t0 + cap - Clock::now()).count();
}

bool usable(qpOASES::returnValue rv) {
  return rv == qpOASES::SUCCESSFUL_RETURN || rv == qpOASES::RET_MAX_NWSR_REACHED;
}

/// One dense QP in qpOASES over a subset of a Qp's variables (the others
/// held at 0), with the working set qpOASES keeps between solves.
class DenseQp {
 public:
  /// `columns`: the Qp's variables it solves over, in order.
  void densify(const Qp& qp, const std::vector<int>& columns) {
    const auto n = columns.size(), m = static_cast<std::size_t>(qp.m);
    where_.assign(static_cast<std::size_t>(qp.n), -1);
    for (std::size_t c = 0; c < n; ++c) where_[static_cast<std::size_t>(columns[c])] = static_cast<int>(c);
    columns_ = columns;
    // 1/2 y' H y + g' y: the residuals' Hessian (2 sum w a a', from its lower
    // triangle) and the gradient at 0; rows of the constraint matrix.
    H_.assign(n * n, 0.0);
    for (std::size_t k = 0; k < qp.hess_val.size(); ++k) {
      const int i = where_[static_cast<std::size_t>(qp.hess_row[k])],
                j = where_[static_cast<std::size_t>(qp.hess_col[k])];
      if (i < 0 || j < 0) continue;
      const auto ui = static_cast<std::size_t>(i), uj = static_cast<std::size_t>(j);
      H_[ui * n + uj] += qp.hess_val[k];
      if (ui != uj) H_[uj * n + ui] += qp.hess_val[k];
    }
    std::vector<double> zero(static_cast<std::size_t>(qp.n), 0.0), g(static_cast<std::size_t>(qp.n));
    qp.gradient(zero.data(), g.data());
    g_.resize(n);
    for (std::size_t c = 0; c < n; ++c) g_[c] = g[static_cast<std::size_t>(columns[c])];
    A_.assign(m * n, 0.0);
    for (std::size_t k = 0; k < qp.jac_val.size(); ++k) {
      const int j = where_[static_cast<std::size_t>(qp.jac_col[k])];
      if (j >= 0) A_[static_cast<std::size_t>(qp.jac_row[k]) * n + static_cast<std::size_t>(j)] += qp.jac_val[k];
    }
    auto finite = [](double x) { return std::clamp(x, -qpOASES::INFTY, qpOASES::INFTY); };
    lb_.resize(n);
    ub_.resize(n);
    for (std::size_t c = 0; c < n; ++c) {
      lb_[c] = finite(qp.x_l[static_cast<std::size_t>(columns[c])]);
      ub_[c] = finite(qp.x_u[static_cast<std::size_t>(columns[c])]);
    }
    lbA_.resize(m);
    ubA_.resize(m);
    for (std::size_t r = 0; r < m; ++r) {
      lbA_[r] = finite(qp.g_l[r]);
      ubA_[r] = finite(qp.g_u[r]);
    }
    if (static_cast<int>(n) != n_ || qp.m != m_ || !problem_) reset(static_cast<int>(n), qp.m);
  }

  /// Hot-started from `start`'s working set (its multipliers over the Qp's
  /// variables), else from the last one; from scratch when there is none or
  /// qpOASES refuses it and `cold` allows. Adds the working-set changes.
  qpOASES::returnValue solve(const QpStart& start, Clock::time_point t0, Clock::duration cap, int max_changes,
                             bool cold, int& changes) {
    const std::size_t full = where_.size();
    const bool guess = start.zl != nullptr && start.zu != nullptr && start.lambda != nullptr &&
                       start.zl->size() == full && start.zu->size() == full &&
                       static_cast<int>(start.lambda->size()) == m_;
    qpOASES::returnValue rv = qpOASES::RET_QP_NOT_SOLVED;
    if (initialised_ && guess) {
      qpOASES::Bounds bounds(n_);
      qpOASES::Constraints constraints(m_);
      working_set(*start.zl, *start.zu, *start.lambda, bounds, constraints);
      rv = run(t0, cap, max_changes, changes, &bounds, &constraints, false);
    } else if (initialised_) {
      rv = run(t0, cap, max_changes, changes, nullptr, nullptr, false);  // the last working set as it is
    }
    if ((!initialised_ || !usable(rv)) && cold && seconds_left(t0, cap) > 0.0) {
      // From scratch: a first solve, or a hot start qpOASES could not make
      // (a guessed working set it found dependent, a failed factorisation).
      reset(n_, m_);
      rv = run(t0, cap, max_changes, changes, nullptr, nullptr, true);
    }
    initialised_ = usable(rv);
    return rv;
  }

  /// The solution over the Qp's variables (0 off the columns) and its
  /// multipliers in QpStart's signs (none for the variables off the columns).
  void result(QpResult& r) const {
    const std::size_t full = where_.size();
    std::vector<double> x(static_cast<std::size_t>(n_)), y(static_cast<std::size_t>(n_ + m_));
    problem_->getPrimalSolution(x.data());
    problem_->getDualSolution(y.data());
    r.x.assign(full, 0.0);
    r.zl.assign(full, 0.0);
    r.zu.assign(full, 0.0);
    // qpOASES: y > 0 on a lower bound, < 0 on an upper one; Ipopt's signs (QpStart).
    for (std::size_t c = 0; c < columns_.size(); ++c) {
      const auto i = static_cast<std::size_t>(columns_[c]);
      r.x[i] = x[c];
      r.zl[i] = std::max(y[c], 0.0);
      r.zu[i] = std::max(-y[c], 0.0);
    }
    r.lambda.resize(static_cast<std::size_t>(m_));
    for (int j = 0; j < m_; ++j) r.lambda[static_cast<std::size_t>(j)] = -y[static_cast<std::size_t>(n_ + j)];
  }

 private:
  void reset(int n, int m) {
    n_ = n;
    m_ = m;
    problem_ = std::make_unique<qpOASES::SQProblem>(n, m);
    qpOASES::Options o;
    o.setToDefault();  // setToMPC() measured about 5 % faster here, with fewer safeguards
    o.printLevel = qpOASES::PL_NONE;
    problem_->setOptions(o);
    initialised_ = false;
  }

  void working_set(const std::vector<double>& zl, const std::vector<double>& zu, const std::vector<double>& lambda,
                   qpOASES::Bounds& bounds, qpOASES::Constraints& constraints) const {
    for (std::size_t c = 0; c < columns_.size(); ++c) {
      const auto i = static_cast<std::size_t>(columns_[c]);
      const qpOASES::SubjectToStatus s = lb_[c] == ub_[c]  ? qpOASES::ST_LOWER
                                         : zl[i] > kActive ? qpOASES::ST_LOWER
                                         : zu[i] > kActive ? qpOASES::ST_UPPER
                                                           : qpOASES::ST_INACTIVE;
      bounds.setupBound(static_cast<int>(c), s);
    }
    for (int j = 0; j < m_; ++j) {
      const double l = lambda[static_cast<std::size_t>(j)];
      constraints.setupConstraint(j, l < -kActive  ? qpOASES::ST_LOWER
                                     : l > kActive ? qpOASES::ST_UPPER
                                                   : qpOASES::ST_INACTIVE);
    }
  }

  qpOASES::returnValue run(Clock::time_point t0, Clock::duration cap, int max_changes, int& changes,
                           const qpOASES::Bounds* bounds, const qpOASES::Constraints* constraints, bool init) {
    qpOASES::int_t nwsr = max_changes;
    qpOASES::real_t seconds = seconds_left(t0, cap);
    const qpOASES::returnValue rv =
        init ? problem_->init(H_.data(), g_.data(), A_.data(), lb_.data(), ub_.data(), lbA_.data(), ubA_.data(), nwsr,
                              &seconds)
             : problem_->hotstart(H_.data(), g_.data(), A_.data(), lb_.data(), ub_.data(), lbA_.data(), ubA_.data(),
                                  nwsr, &seconds, bounds, constraints);
    changes += static_cast<int>(nwsr);
    return rv;
  }

  std::unique_ptr<qpOASES::SQProblem> problem_;
  bool initialised_{false};
  int n_{-1}, m_{-1};
  std::vector<int> columns_, where_;
  // qpOASES keeps shallow copies of the matrices: they live here between solves.
  std::vector<double> H_, g_, A_, lb_, ub_, lbA_, ubA_;
};

class QpoasesQpSolver final : public QpSolver {
 public:
  explicit QpoasesQpSolver(const MpcSolverOptions& o) : options_(o) {}

  bool dense_only() const noexcept override { return true; }
  void configure(const MpcSolverOptions& o) override { options_ = o; }

  // With soft bounds, first the QP with their slacks held at 0 (the bounds
  // hard: a third fewer variables, and no slack bounds for the hot start to
  // add one by one). Its solution is the soft QP's own when every slack's
  // bound multiplier is >= 0 there (exact penalty: the linear weight exceeds
  // what the bounds' multipliers ask), which the KKT conditions of the soft
  // QP then confirm; otherwise (or when that QP is infeasible) the soft QP.
  // After a solution with a slack in use, the soft QP is solved directly
  // until one needs none.
  QpResult solve(const Qp& qp, const QpStart& start, Clock::duration cap) override {
    const auto t0 = Clock::now();
    QpResult r;
    if (cap <= Clock::duration::zero() || seconds_left(t0, cap) <= 0.0) {
      r.status = MpcStatus::kTimeout;  // no time to start (a cap of nothing: the fault injection's)
      return r;
    }
    int changes = 0;
    qpOASES::returnValue rv = qpOASES::RET_QP_NOT_SOLVED;
    bool solved_hard = false;
    if (!qp.slacks.empty() && hard_first_) {
      std::vector<char> slack(static_cast<std::size_t>(qp.n), 0);
      for (int i : qp.slacks) slack[static_cast<std::size_t>(i)] = 1;
      std::vector<int> columns;
      for (int i = 0; i < qp.n; ++i) {
        if (!slack[static_cast<std::size_t>(i)]) columns.push_back(i);
      }
      hard_.densify(qp, columns);
      rv = hard_.solve(start, t0, cap, options_.max_working_set_changes, true, changes);
      if (rv == qpOASES::SUCCESSFUL_RETURN) {
        hard_.result(r);
        solved_hard = slacks_unused(qp, r);
      } else if (usable(rv) && Clock::now() - t0 > cap) {
        hard_.result(r);  // out of time: its iterate starts the next solve
        r.iterations = changes;
        r.status = MpcStatus::kTimeout;
        return r;
      }
    }
    if (!solved_hard && seconds_left(t0, cap) <= 0.0) {
      r.iterations = changes;  // the hard QP's solution (if any) starts the next solve
      r.status = MpcStatus::kTimeout;
      return r;
    }
    if (!solved_hard) {
      std::vector<int> columns(static_cast<std::size_t>(qp.n));
      for (int i = 0; i < qp.n; ++i) columns[static_cast<std::size_t>(i)] = i;
      soft_.densify(qp, columns);
      rv = soft_.solve(start, t0, cap, options_.max_working_set_changes, true, changes);
      if (usable(rv)) {
        soft_.result(r);
        hard_first_ = true;
        for (int i : qp.slacks) hard_first_ = hard_first_ && r.x[static_cast<std::size_t>(i)] <= 0.0;
      }
    }
    r.iterations = changes;
    // As Ipopt's cap: a solve that ends past it is a timeout (its iterate
    // still starts the next one).
    const bool late = Clock::now() - t0 > cap;
    switch (rv) {
      case qpOASES::SUCCESSFUL_RETURN:
        r.status = late ? MpcStatus::kTimeout : MpcStatus::kSolved;
        break;
      case qpOASES::RET_MAX_NWSR_REACHED:
        r.status = late ? MpcStatus::kTimeout : MpcStatus::kMaxIterations;
        break;
      case qpOASES::RET_INIT_FAILED_INFEASIBILITY:
      case qpOASES::RET_HOTSTART_STOPPED_INFEASIBILITY:
        r.status = MpcStatus::kInfeasible;
        break;
      default:
        r.status = MpcStatus::kFailed;
    }
    if (!usable(rv) && !solved_hard) {
      r.x.clear();
      r.zl.clear();
      r.zu.clear();
      r.lambda.clear();
    }
    return r;
  }

 private:
  // Stationarity of the soft QP in each slack at s = 0 gives its bound's
  // multiplier: zl = linear + sum over its rows of (coefficient x lambda).
  // All >= 0 (to a tolerance): the hard QP's solution is the soft one's.
  static bool slacks_unused(const Qp& qp, QpResult& r) {
    std::vector<double> zl(static_cast<std::size_t>(qp.n), 0.0);
    std::vector<char> slack(static_cast<std::size_t>(qp.n), 0);
    for (int i : qp.slacks) {
      slack[static_cast<std::size_t>(i)] = 1;
      zl[static_cast<std::size_t>(i)] = qp.linear[static_cast<std::size_t>(i)];
    }
    for (std::size_t e = 0; e < qp.jac_val.size(); ++e) {
      const auto i = static_cast<std::size_t>(qp.jac_col[e]);
      if (slack[i]) zl[i] += qp.jac_val[e] * r.lambda[static_cast<std::size_t>(qp.jac_row[e])];
    }
    for (int i : qp.slacks) {
      const auto k = static_cast<std::size_t>(i);
      if (zl[k] < -1e-9 * std::max(1.0, std::abs(qp.linear[k]))) return false;
      r.zl[k] = std::max(zl[k], 0.0);
    }
    return true;
  }

  MpcSolverOptions options_;
  DenseQp hard_, soft_;
  bool hard_first_{true};
};

}  // namespace

std::unique_ptr<QpSolver> make_qpoases_solver(const MpcSolverOptions& options) {
  return std::make_unique<QpoasesQpSolver>(options);
}

#else

void check_blas() {}

std::unique_ptr<QpSolver> make_qpoases_solver(const MpcSolverOptions&) {
  require_backend(QpBackend::kQpoases, "mpc.solver.backend");
  return nullptr;  // not reached: the build has no qpOASES
}

#endif

}  // namespace detail
}  // namespace autodrive::control
