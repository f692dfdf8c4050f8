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

class QpoasesQpSolver final : public QpSolver {
 public:
  explicit QpoasesQpSolver(const MpcSolverOptions& o) : options_(o) {}

  bool dense_only() const noexcept override { return true; }
  void configure(const MpcSolverOptions& o) override { options_ = o; }

  QpResult solve(const Qp& qp, const QpStart& start, std::chrono::steady_clock::duration cap) override {
    const auto t0 = std::chrono::steady_clock::now();
    QpResult r;
    if (cap <= std::chrono::steady_clock::duration::zero() || seconds_left(t0, cap) <= 0.0) {
      r.status = MpcStatus::kTimeout;  // no time to start (a cap of nothing: the fault injection's)
      return r;
    }
    densify(qp);
    const bool resized = qp.n != n_ || qp.m != m_;
    if (resized || !problem_) reset(qp.n, qp.m);
    const bool guess = start.zl != nullptr && start.zu != nullptr && start.lambda != nullptr &&
                       static_cast<int>(start.zl->size()) == n_ && static_cast<int>(start.zu->size()) == n_ &&
                       static_cast<int>(start.lambda->size()) == m_;
    qpOASES::returnValue rv = qpOASES::RET_QP_NOT_SOLVED;
    int changes = 0;
    if (initialised_ && guess) {
      qpOASES::Bounds bounds(n_);
      qpOASES::Constraints constraints(m_);
      working_set(*start.zl, *start.zu, *start.lambda, bounds, constraints);
      rv = hotstart(t0, cap, changes, &bounds, &constraints);
    } else if (initialised_) {
      rv = hotstart(t0, cap, changes, nullptr, nullptr);  // the last working set as it is
    }
    if ((!initialised_ || !usable(rv)) && seconds_left(t0, cap) > 0.0) {
      // From scratch: a first solve, or a hot start qpOASES could not make
      // (a guessed working set it found dependent, a failed factorisation).
      reset(n_, m_);
      int more = 0;
      rv = init(t0, cap, more);
      changes += more;
    }
    initialised_ = usable(rv);
    r.iterations = changes;
    // As Ipopt's cap: a solve that ends past it is a timeout (its iterate
    // still starts the next one).
    const bool late = std::chrono::steady_clock::now() - t0 > cap;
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
    if (usable(rv)) {
      r.x.resize(static_cast<std::size_t>(n_));
      std::vector<double> y(static_cast<std::size_t>(n_ + m_));
      problem_->getPrimalSolution(r.x.data());
      problem_->getDualSolution(y.data());
      // qpOASES: y > 0 on a lower bound, < 0 on an upper one; Ipopt's signs (QpStart).
      r.zl.resize(static_cast<std::size_t>(n_));
      r.zu.resize(static_cast<std::size_t>(n_));
      for (int i = 0; i < n_; ++i) {
        const double yi = y[static_cast<std::size_t>(i)];
        r.zl[static_cast<std::size_t>(i)] = std::max(yi, 0.0);
        r.zu[static_cast<std::size_t>(i)] = std::max(-yi, 0.0);
      }
      r.lambda.resize(static_cast<std::size_t>(m_));
      for (int j = 0; j < m_; ++j) r.lambda[static_cast<std::size_t>(j)] = -y[static_cast<std::size_t>(n_ + j)];
    }
    return r;
  }

 private:
  static bool usable(qpOASES::returnValue rv) {
    return rv == qpOASES::SUCCESSFUL_RETURN || rv == qpOASES::RET_MAX_NWSR_REACHED;
  }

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

  // 1/2 y' H y + g' y: the residuals' Hessian (2 sum w a a', from its lower
  // triangle) and the gradient at 0; rows of the constraint matrix.
  void densify(const Qp& qp) {
    const auto n = static_cast<std::size_t>(qp.n), m = static_cast<std::size_t>(qp.m);
    H_.assign(n * n, 0.0);
    for (std::size_t k = 0; k < qp.hess_val.size(); ++k) {
      const auto i = static_cast<std::size_t>(qp.hess_row[k]), j = static_cast<std::size_t>(qp.hess_col[k]);
      H_[i * n + j] += qp.hess_val[k];
      if (i != j) H_[j * n + i] += qp.hess_val[k];
    }
    g_.assign(n, 0.0);
    const std::vector<double> zero(n, 0.0);
    qp.gradient(zero.data(), g_.data());
    A_.assign(m * n, 0.0);
    for (std::size_t k = 0; k < qp.jac_val.size(); ++k) {
      A_[static_cast<std::size_t>(qp.jac_row[k]) * n + static_cast<std::size_t>(qp.jac_col[k])] += qp.jac_val[k];
    }
    auto finite = [](const std::vector<double>& v) {
      std::vector<double> out(v);
      for (double& x : out) x = std::clamp(x, -qpOASES::INFTY, qpOASES::INFTY);
      return out;
    };
    lb_ = finite(qp.x_l);
    ub_ = finite(qp.x_u);
    lbA_ = finite(qp.g_l);
    ubA_ = finite(qp.g_u);
  }

  void working_set(const std::vector<double>& zl, const std::vector<double>& zu, const std::vector<double>& lambda,
                   qpOASES::Bounds& bounds, qpOASES::Constraints& constraints) const {
    for (int i = 0; i < n_; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const qpOASES::SubjectToStatus s = lb_[k] == ub_[k]  ? qpOASES::ST_LOWER
                                         : zl[k] > kActive ? qpOASES::ST_LOWER
                                         : zu[k] > kActive ? qpOASES::ST_UPPER
                                                           : qpOASES::ST_INACTIVE;
      bounds.setupBound(i, s);
    }
    for (int j = 0; j < m_; ++j) {
      const double l = lambda[static_cast<std::size_t>(j)];
      constraints.setupConstraint(j, l < -kActive  ? qpOASES::ST_LOWER
                                     : l > kActive ? qpOASES::ST_UPPER
                                                   : qpOASES::ST_INACTIVE);
    }
  }

  static double seconds_left(std::chrono::steady_clock::time_point t0, std::chrono::steady_clock::duration cap) {
    return std::chrono::duration<double>(t0 + cap - std::chrono::steady_clock::now()).count();
  }

  qpOASES::returnValue hotstart(std::chrono::steady_clock::time_point t0, std::chrono::steady_clock::duration cap,
                                int& changes, const qpOASES::Bounds* bounds, const qpOASES::Constraints* constraints) {
    qpOASES::int_t nwsr = options_.max_working_set_changes;
    qpOASES::real_t seconds = seconds_left(t0, cap);
    const qpOASES::returnValue rv = problem_->hotstart(H_.data(), g_.data(), A_.data(), lb_.data(), ub_.data(),
                                                       lbA_.data(), ubA_.data(), nwsr, &seconds, bounds, constraints);
    changes += static_cast<int>(nwsr);
    return rv;
  }

  qpOASES::returnValue init(std::chrono::steady_clock::time_point t0, std::chrono::steady_clock::duration cap,
                            int& changes) {
    qpOASES::int_t nwsr = options_.max_working_set_changes;
    qpOASES::real_t seconds = seconds_left(t0, cap);
    const qpOASES::returnValue rv = problem_->init(H_.data(), g_.data(), A_.data(), lb_.data(), ub_.data(), lbA_.data(),
                                                   ubA_.data(), nwsr, &seconds);
    changes += static_cast<int>(nwsr);
    return rv;
  }

  MpcSolverOptions options_;
  std::unique_ptr<qpOASES::SQProblem> problem_;
  bool initialised_{false};
  int n_{-1}, m_{-1};
  // qpOASES keeps shallow copies of the matrices: they live here between solves.
  std::vector<double> H_, g_, A_, lb_, ub_, lbA_, ubA_;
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
