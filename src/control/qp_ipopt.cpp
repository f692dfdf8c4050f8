// The MPC's QP through Ipopt's C++ TNLP interface (the paper's solver): the
// QP's sparse or condensed form as an NLP with a constant Hessian and
// Jacobian, warm-started from the last iterate and its multipliers. Ipopt
// types stay here.

#include <algorithm>
#include <chrono>
#include <cstdlib>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include "autodrive/core/error.hpp"

#include "qp_solver.hpp"

namespace autodrive::control::detail {
namespace {

class QpNlp final : public Ipopt::TNLP {
 public:
  const Qp* qp{nullptr};
  const std::vector<double>* start{nullptr};     // primal warm start (size n) or null
  const std::vector<double>* start_zl{nullptr};  // bound multipliers or null
  const std::vector<double>* start_zu{nullptr};
  const std::vector<double>* start_lambda{nullptr};
  std::vector<double> x, zl, zu, lambda;
  Ipopt::SolverReturn status{Ipopt::INTERNAL_ERROR};
  double objective{0.0};
  // Wall-clock cap, checked after every iteration. (Ipopt 3.11's max_cpu_time
  // keeps counting across ReOptimizeTNLP calls, so it cannot serve as a
  // per-solve cap.)
  std::chrono::steady_clock::time_point deadline;
  bool timed_out{false};

  bool intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                             Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Index,
                             const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    timed_out = std::chrono::steady_clock::now() > deadline;
    return !timed_out;
  }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac, Ipopt::Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = qp->n;
    m = qp->m;
    nnz_jac = static_cast<Ipopt::Index>(qp->jac_val.size());
    nnz_h = static_cast<Ipopt::Index>(qp->hess_val.size());
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* xl, Ipopt::Number* xu, Ipopt::Index m, Ipopt::Number* gl,
                       Ipopt::Number* gu) override {
    const double big = 1e19;  // Ipopt's infinity
    for (int i = 0; i < n; ++i) {
      xl[i] = std::max(qp->x_l[static_cast<std::size_t>(i)], -big);
      xu[i] = std::min(qp->x_u[static_cast<std::size_t>(i)], big);
    }
    for (int i = 0; i < m; ++i) {
      gl[i] = std::max(qp->g_l[static_cast<std::size_t>(i)], -big);
      gu[i] = std::min(qp->g_u[static_cast<std::size_t>(i)], big);
    }
    return true;
  }
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x0, bool init_z, Ipopt::Number* z_l,
                          Ipopt::Number* z_u, Ipopt::Index m, bool init_lambda, Ipopt::Number* lam) override {
    if (init_x) {
      for (int i = 0; i < n; ++i) {
        double v = start ? (*start)[static_cast<std::size_t>(i)] : 0.0;
        v = std::clamp(v, qp->x_l[static_cast<std::size_t>(i)], qp->x_u[static_cast<std::size_t>(i)]);
        x0[i] = v;
      }
    }
    if (init_z) {
      for (int i = 0; i < n; ++i) {
        z_l[i] = start_zl ? (*start_zl)[static_cast<std::size_t>(i)] : 0.0;
        z_u[i] = start_zu ? (*start_zu)[static_cast<std::size_t>(i)] : 0.0;
      }
    }
    if (init_lambda) {
      for (int i = 0; i < m; ++i) lam[i] = start_lambda ? (*start_lambda)[static_cast<std::size_t>(i)] : 0.0;
    }
    return true;
  }
  bool eval_f(Ipopt::Index, const Ipopt::Number* z, bool, Ipopt::Number& f) override {
    f = qp->objective(z);
    return true;
  }
  bool eval_grad_f(Ipopt::Index, const Ipopt::Number* z, bool, Ipopt::Number* g) override {
    qp->gradient(z, g);
    return true;
  }
  bool eval_g(Ipopt::Index, const Ipopt::Number* z, bool, Ipopt::Index m, Ipopt::Number* g) override {
    std::fill(g, g + m, 0.0);
    for (std::size_t k = 0; k < qp->jac_val.size(); ++k) g[qp->jac_row[k]] += qp->jac_val[k] * z[qp->jac_col[k]];
    return true;
  }
  bool eval_jac_g(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Index, Ipopt::Index, Ipopt::Index* rows,
                  Ipopt::Index* cols, Ipopt::Number* values) override {
    if (values == nullptr) {
      for (std::size_t k = 0; k < qp->jac_val.size(); ++k) {
        rows[k] = qp->jac_row[k];
        cols[k] = qp->jac_col[k];
      }
    } else {
      std::copy(qp->jac_val.begin(), qp->jac_val.end(), values);
    }
    return true;
  }
  bool eval_h(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Number obj_factor, Ipopt::Index, const Ipopt::Number*,
              bool, Ipopt::Index, Ipopt::Index* rows, Ipopt::Index* cols, Ipopt::Number* values) override {
    if (values == nullptr) {
      for (std::size_t k = 0; k < qp->hess_val.size(); ++k) {
        rows[k] = qp->hess_row[k];
        cols[k] = qp->hess_col[k];
      }
    } else {
      for (std::size_t k = 0; k < qp->hess_val.size(); ++k) values[k] = obj_factor * qp->hess_val[k];
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn s, Ipopt::Index n, const Ipopt::Number* z, const Ipopt::Number* z_l,
                         const Ipopt::Number* z_u, Ipopt::Index m, const Ipopt::Number*, const Ipopt::Number* lam,
                         Ipopt::Number obj, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    status = s;
    objective = obj;
    x.assign(z, z + n);
    zl.assign(z_l, z_l + n);
    zu.assign(z_u, z_u + n);
    lambda.assign(lam, lam + m);
  }
};

// The options that hold for every solve (the per-solve ones are set in solve()).
// Measured here: MUMPS with a small work-space reserve and the AMD ordering is
// faster on these small systems than with Ipopt's defaults (README, MPC benchmark).
void apply_solver_options(Ipopt::IpoptApplication& app, const MpcSolverOptions& o) {
  auto opt = app.Options();
  opt->SetIntegerValue("print_level", o.print_level);
  opt->SetIntegerValue("mumps_mem_percent", o.mumps_mem_percent);
  opt->SetIntegerValue("mumps_pivot_order", o.mumps_pivot_order);
}

// solver.ipopt: each value as an integer, a number or a string, whichever
// the option takes (Ipopt refuses the others).
void apply_extra_options(Ipopt::OptionsList& opt, const MpcSolverOptions& o) {
  for (const auto& [name, value] : o.ipopt) {
    char* end = nullptr;
    const long i = std::strtol(value.c_str(), &end, 10);
    const bool is_int = !value.empty() && *end == '\0';
    const double d = std::strtod(value.c_str(), &end);
    const bool is_number = !value.empty() && *end == '\0';
    const bool ok = (is_int && opt.SetIntegerValue(name, static_cast<Ipopt::Index>(i))) ||
                    (is_number && opt.SetNumericValue(name, d)) || opt.SetStringValue(name, value);
    if (!ok) throw Error("mpc.solver.ipopt." + name, "Ipopt does not take '" + value + "' for this option");
  }
}

MpcStatus map_status(Ipopt::SolverReturn s) {
  switch (s) {
    case Ipopt::SUCCESS:
    case Ipopt::STOP_AT_ACCEPTABLE_POINT:
      return MpcStatus::kSolved;
    case Ipopt::MAXITER_EXCEEDED:
      return MpcStatus::kMaxIterations;
    case Ipopt::CPUTIME_EXCEEDED:
      return MpcStatus::kTimeout;
    case Ipopt::LOCAL_INFEASIBILITY:
      return MpcStatus::kInfeasible;
    default:
      return MpcStatus::kFailed;
  }
}

class IpoptQpSolver final : public QpSolver {
 public:
  explicit IpoptQpSolver(const MpcSolverOptions& o) : options_(o) {
    app_ = IpoptApplicationFactory();
    auto opt = app_->Options();
    opt->SetStringValue("sb", "yes");
    opt->SetStringValue("hessian_constant", "yes");
    opt->SetStringValue("jac_c_constant", "yes");
    opt->SetStringValue("jac_d_constant", "yes");
    opt->SetStringValue("linear_solver", "mumps");
    apply_solver_options(*app_, o);
    apply_extra_options(*app_->Options(), o);
    // No options file: the configuration is the only source of options.
    if (app_->Initialize("") != Ipopt::Solve_Succeeded) throw Error("mpc", "Ipopt failed to initialise");
    nlp_ = new QpNlp();
  }

  bool dense_only() const noexcept override { return false; }

  void configure(const MpcSolverOptions& o) override {
    Ipopt::OptionsList trial(*app_->Options());  // Ipopt's refusal leaves the live options as they were
    apply_extra_options(trial, o);
    options_ = o;
    apply_solver_options(*app_, o);
  }

  QpResult solve(const Qp& qp, const QpStart& start, std::chrono::steady_clock::duration cap) override {
    const bool warm = start.zl != nullptr;
    auto opt = app_->Options();
    opt->SetIntegerValue("max_iter", options_.max_iterations);
    opt->SetStringValue("mehrotra_algorithm", options_.mehrotra ? "yes" : "no");
    opt->SetNumericValue("max_cpu_time", 1e6);  // the cap is the wall-clock deadline below
    opt->SetNumericValue("tol", options_.tolerance);
    opt->SetNumericValue("acceptable_tol", std::max(1e-6, 100.0 * options_.tolerance));
    // Mehrotra's predictor-corrector needs the adaptive rule with its probing oracle.
    const bool adaptive = options_.mehrotra || options_.mu_strategy == MuStrategy::kAdaptive;
    opt->SetStringValue("mu_strategy", adaptive ? "adaptive" : "monotone");
    if (adaptive) opt->SetStringValue("mu_oracle", options_.mehrotra ? "probing" : "quality-function");
    if (warm) {
      opt->SetStringValue("warm_start_init_point", "yes");
      opt->SetNumericValue("mu_init", options_.mu_init);
      opt->SetNumericValue("warm_start_bound_push", 1e-6);
      opt->SetNumericValue("warm_start_mult_bound_push", 1e-6);
      opt->SetNumericValue("warm_start_slack_bound_push", 1e-6);
    } else {
      opt->SetStringValue("warm_start_init_point", "no");
      opt->SetNumericValue("mu_init", 0.1);
    }
    apply_extra_options(*opt, options_);
    QpNlp& nlp = *nlp_;
    nlp.qp = &qp;
    nlp.start = start.x;
    nlp.start_zl = start.zl;
    nlp.start_zu = start.zu;
    nlp.start_lambda =
        start.lambda != nullptr && static_cast<int>(start.lambda->size()) == qp.m ? start.lambda : nullptr;
    nlp.status = Ipopt::INTERNAL_ERROR;
    nlp.timed_out = false;
    nlp.x.clear();
    nlp.deadline = std::chrono::steady_clock::now() + cap;
    Ipopt::ApplicationReturnStatus rs = Ipopt::Internal_Error;
    Shape shape{qp.n, qp.m, qp.jac_row, qp.jac_col, qp.hess_row, qp.hess_col};
    const bool same = shape == last_shape_;
    try {
      rs = same ? app_->ReOptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp_)))
                : app_->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp_)));
      last_shape_ = std::move(shape);
    } catch (...) {
      rs = Ipopt::NonIpopt_Exception_Thrown;
    }
    // A solve Ipopt refused or broke off may leave its structures half made:
    // the next one sets them up afresh.
    if (rs == Ipopt::NonIpopt_Exception_Thrown || rs == Ipopt::Invalid_Problem_Definition ||
        rs == Ipopt::Invalid_Option || rs == Ipopt::Internal_Error || rs == Ipopt::Unrecoverable_Exception) {
      last_shape_ = {};
    }
    QpResult r;
    Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app_->Statistics();
    r.iterations = IsValid(stats) ? stats->IterationCount() : 0;
    r.status = rs == Ipopt::NonIpopt_Exception_Thrown ? MpcStatus::kFailed : map_status(nlp.status);
    if (nlp.timed_out) r.status = MpcStatus::kTimeout;
    if (static_cast<int>(nlp.x.size()) == qp.n) {
      r.x = std::move(nlp.x);
      r.zl = std::move(nlp.zl);
      r.zu = std::move(nlp.zu);
      r.lambda = std::move(nlp.lambda);
    }
    nlp.qp = nullptr;
    return r;
  }

 private:
  // Structure of the last problem handed to Ipopt: equal structure allows
  // ReOptimizeTNLP, which skips the set-up of a fresh solve (Ipopt 3.11 still
  // redoes MUMPS's symbolic analysis, even with warm_start_same_structure).
  struct Shape {
    int n{-1}, m{-1};
    std::vector<int> jac_row, jac_col, hess_row, hess_col;
    bool operator==(const Shape& o) const {
      return n == o.n && m == o.m && jac_row == o.jac_row && jac_col == o.jac_col && hess_row == o.hess_row &&
             hess_col == o.hess_col;
    }
  };
  MpcSolverOptions options_;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app_;
  Ipopt::SmartPtr<QpNlp> nlp_;
  Shape last_shape_;
};

}  // namespace

std::unique_ptr<QpSolver> make_ipopt_solver(const MpcSolverOptions& options) {
  return std::make_unique<IpoptQpSolver>(options);
}

std::unique_ptr<QpSolver> make_qp_solver(const MpcSolverOptions& options) {
  check_blas();
  return options.backend == QpBackend::kQpoases ? make_qpoases_solver(options) : make_ipopt_solver(options);
}

}  // namespace autodrive::control::detail
