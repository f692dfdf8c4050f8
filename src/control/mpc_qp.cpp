#include "mpc_qp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace autodrive::control::detail {

double Qp::objective(const double* z) const noexcept {
  double f = 0.0;
  for (const Residual& r : residuals) {
    double e = -r.b;
    for (const auto& [i, a] : r.a) e += a * z[i];
    f += r.weight * e * e;
  }
  for (int i = 0; i < n; ++i) f += linear[static_cast<std::size_t>(i)] * z[i];
  return f;
}

void Qp::gradient(const double* z, double* grad) const noexcept {
  for (int i = 0; i < n; ++i) grad[i] = linear[static_cast<std::size_t>(i)];
  for (const Residual& r : residuals) {
    double e = -r.b;
    for (const auto& [i, a] : r.a) e += a * z[i];
    for (const auto& [i, a] : r.a) grad[i] += 2.0 * r.weight * e * a;
  }
}

std::array<double, 9> Qp::terms(const double* z) const noexcept {
  std::array<double, 9> t{};
  for (const Residual& r : residuals) {
    double e = -r.b;
    for (const auto& [i, a] : r.a) e += a * z[i];
    t[static_cast<std::size_t>(r.term)] += r.weight * e * e;
  }
  for (int i = 0; i < n; ++i) t[8] += linear[static_cast<std::size_t>(i)] * z[i];
  return t;
}

Qp assemble(const MpcProblem& p, bool hessian) {
  const int nx = p.layout.nx, nu = 2;
  const int N = static_cast<int>(p.stages.size());
  const double inf = std::numeric_limits<double>::infinity();
  Qp q;
  q.nx = nx;
  q.nu = nu;
  q.n = N * (nu + nx + 1);
  q.x_l.assign(static_cast<std::size_t>(q.n), -inf);
  q.x_u.assign(static_cast<std::size_t>(q.n), inf);
  q.linear.assign(static_cast<std::size_t>(q.n), 0.0);

  // Bounds: steering lock, pedal range; the first input also within one rate
  // step of the last applied input (eq. 31, hard).
  for (int k = 0; k < N; ++k) {
    q.x_l[q.u_index(k, 0)] = -p.max_steering_rad;
    q.x_u[q.u_index(k, 0)] = p.max_steering_rad;
    q.x_l[q.u_index(k, 1)] = -100.0;
    q.x_u[q.u_index(k, 1)] = 100.0;
    q.x_l[q.s_index(k + 1)] = 0.0;
  }
  auto tighten = [&](int idx, double lo, double hi) {
    q.x_l[idx] = std::max(q.x_l[idx], lo);
    q.x_u[idx] = std::min(q.x_u[idx], hi);
    if (q.x_l[idx] > q.x_u[idx]) q.x_l[idx] = q.x_u[idx] = 0.5 * (q.x_l[idx] + q.x_u[idx]);
  };
  tighten(q.u_index(0, 0), p.steering_prev_rad - p.max_steering_step_rad,
          p.steering_prev_rad + p.max_steering_step_rad);
  tighten(q.u_index(0, 1), p.pedal_prev_pct - p.max_pedal_step_pct, p.pedal_prev_pct + p.max_pedal_step_pct);

  int row = 0;
  auto add = [&](int r, int c, double v) {
    q.jac_row.push_back(r);
    q.jac_col.push_back(c);
    q.jac_val.push_back(v);
  };
  // Dynamics: x_{k+1} - Ad x_k - Bd u_k = cd (+ Ad x0 for k = 0).
  for (int k = 0; k < N; ++k) {
    const StageModel& s = p.stages[static_cast<std::size_t>(k)];
    Eigen::VectorXd rhs = s.cd;
    if (k == 0) rhs += s.Ad * p.x0;
    for (int i = 0; i < nx; ++i) {
      add(row + i, q.x_index(k + 1, i), 1.0);
      if (k > 0) {
        // Dense blocks: the sparsity pattern must not change from step to
        // step (the solver re-uses its symbolic factorisation).
        for (int j = 0; j < nx; ++j) add(row + i, q.x_index(k, j), -s.Ad(i, j));
      }
      for (int j = 0; j < nu; ++j) add(row + i, q.u_index(k, j), -s.Bd(i, j));
      q.g_l.push_back(rhs(i));
      q.g_u.push_back(rhs(i));
    }
    row += nx;
  }
  // Input rates for k >= 1 (hard).
  for (int k = 1; k < N; ++k) {
    const double lim[2] = {p.max_steering_step_rad, p.max_pedal_step_pct};
    for (int j = 0; j < nu; ++j) {
      add(row, q.u_index(k, j), 1.0);
      add(row, q.u_index(k - 1, j), -1.0);
      q.g_l.push_back(-lim[j]);
      q.g_u.push_back(lim[j]);
      ++row;
    }
  }
  // Soft cross-track bound: |n . (pos - pos_ref)| <= b + s.
  for (int k = 0; k < N; ++k) {
    const ReferencePoint& r = p.reference[static_cast<std::size_t>(k)];
    const double nxr = -std::sin(r.pose.yaw_rad), nyr = std::cos(r.pose.yaw_rad);
    const double off = nxr * r.pose.x_m + nyr * r.pose.y_m;
    for (double sign : {1.0, -1.0}) {
      add(row, q.x_index(k + 1, p.layout.x), sign * nxr);
      add(row, q.x_index(k + 1, p.layout.y), sign * nyr);
      add(row, q.s_index(k + 1), -1.0);
      q.g_l.push_back(-inf);
      q.g_u.push_back(p.lane_half_width_m + sign * off);
      ++row;
    }
  }
  q.m = row;

  // Eq. (30), each term made dimensionless by its scale.
  const MpcWeights& w = p.weights;
  const MpcScales& sc = p.scales;
  auto weight = [](double w_pct, double scale) { return w_pct / 100.0 / (scale * scale); };
  auto residual = [&](int term, double wt, std::vector<std::pair<int, double>> a, double b) {
    if (wt > 0.0) q.residuals.push_back({std::move(a), b, wt, term});
  };
  for (int k = 0; k < N; ++k) {
    const ReferencePoint& r = p.reference[static_cast<std::size_t>(k)];
    const double nxr = -std::sin(r.pose.yaw_rad), nyr = std::cos(r.pose.yaw_rad);
    const int ix = q.x_index(k + 1, p.layout.x), iy = q.x_index(k + 1, p.layout.y);
    const int iyaw = q.x_index(k + 1, p.layout.yaw), iv = q.x_index(k + 1, p.layout.v);
    const int id = q.u_index(k, 0), ip = q.u_index(k, 1);
    // e_t: lateral offset from the reference line at the reference point.
    residual(0, weight(w.w_et, sc.cross_track_m), {{ix, nxr}, {iy, nyr}}, nxr * r.pose.x_m + nyr * r.pose.y_m);
    residual(1, weight(w.w_epsi, sc.heading_rad), {{iyaw, 1.0}}, p.yaw_ref_unwrapped[static_cast<std::size_t>(k)]);
    residual(2, weight(w.w_p, sc.pedal_pct), {{ip, 1.0}}, 0.0);
    if (k == 0) {
      residual(3, weight(w.w_pdot, sc.pedal_step_pct), {{ip, 1.0}}, p.pedal_prev_pct);
      residual(5, weight(w.w_ddelta, sc.steering_step_rad), {{id, 1.0}}, p.steering_prev_rad);
    } else {
      residual(3, weight(w.w_pdot, sc.pedal_step_pct), {{ip, 1.0}, {q.u_index(k - 1, 1), -1.0}}, 0.0);
      residual(5, weight(w.w_ddelta, sc.steering_step_rad), {{id, 1.0}, {q.u_index(k - 1, 0), -1.0}}, 0.0);
    }
    residual(4, weight(w.w_delta, sc.steering_rad), {{id, 1.0}}, 0.0);
    // v * delta at the reference speed: v_r delta. The full linearisation
    // v_r delta + delta_r v - v_r delta_r vanishes at v = v_r (1 - delta / delta_r),
    // so it rewards speeding up whenever the steering opposes the reference's;
    // this form only asks for less steering at speed, which is what the weight
    // is for.
    const double vr = r.v_mps;
    residual(6, weight(w.w_vdelta, sc.speed_steering_mps_rad), {{id, vr}}, 0.0);
    residual(7, weight(w.w_v, sc.speed_mps), {{iv, 1.0}}, vr);
    residual(8, p.slack_weight, {{q.s_index(k + 1), 1.0}}, 0.0);
    q.linear[static_cast<std::size_t>(q.s_index(k + 1))] = p.slack_linear_weight;
    q.slacks.push_back(q.s_index(k + 1));
  }

  if (hessian) hessian_from_residuals(q);
  return q;
}

CondensedQp condense(const Qp& full, const MpcProblem& p) {
  const int nx = full.nx, nu = full.nu, N = static_cast<int>(p.stages.size());
  const int stride = nu + nx + 1, ny = N * (nu + 1);
  CondensedQp c;
  c.dynamics_rows = nx * N;
  // Which y variable a full u or s index is (-1 for states), and the stage
  // up to which a full variable depends on the inputs (for a fixed pattern).
  std::vector<int> y_of(static_cast<std::size_t>(full.n), -1), depth(static_cast<std::size_t>(full.n), 0);
  for (int k = 0; k < N; ++k) {
    for (int i = 0; i < nu; ++i) {
      y_of[static_cast<std::size_t>(full.u_index(k, i))] = k * (nu + 1) + i;
      c.kept.push_back(full.u_index(k, i));
    }
    y_of[static_cast<std::size_t>(full.s_index(k + 1))] = k * (nu + 1) + nu;
    c.kept.push_back(full.s_index(k + 1));
    for (int i = 0; i < nx; ++i) depth[static_cast<std::size_t>(full.x_index(k + 1, i))] = k;
  }
  // T and t: identity on u and s; x_{k+1} = Ad_k x_k + Bd_k u_k + cd_k with x_0 given.
  c.T = Eigen::MatrixXd::Zero(full.n, ny);
  c.t = Eigen::VectorXd::Zero(full.n);
  for (int j = 0; j < ny; ++j) c.T(c.kept[static_cast<std::size_t>(j)], j) = 1.0;
  Eigen::MatrixXd Tx = Eigen::MatrixXd::Zero(nx, ny);
  Eigen::VectorXd tx = p.x0;
  for (int k = 0; k < N; ++k) {
    const StageModel& st = p.stages[static_cast<std::size_t>(k)];
    Eigen::MatrixXd next = st.Ad * Tx;
    next.middleCols(k * (nu + 1), nu) += st.Bd;
    tx = st.Ad * tx + st.cd;
    Tx = std::move(next);
    c.T.middleRows(k * stride + nu, nx) = Tx;
    c.t.segment(k * stride + nu, nx) = tx;
  }
  // A sparse row over z as a row over y: constant part returned.
  auto rewrite = [&](const std::vector<std::pair<int, double>>& a, std::vector<std::pair<int, double>>& out) {
    std::vector<double> dense(static_cast<std::size_t>(ny), 0.0);
    std::vector<bool> used(static_cast<std::size_t>(ny), false);
    double constant = 0.0;
    for (const auto& [i, ai] : a) {
      const int yi = y_of[static_cast<std::size_t>(i)];
      if (yi >= 0) {
        dense[static_cast<std::size_t>(yi)] += ai;
        used[static_cast<std::size_t>(yi)] = true;
        continue;
      }
      constant += ai * c.t(i);
      for (int k = 0; k <= depth[static_cast<std::size_t>(i)]; ++k) {
        for (int j = 0; j < nu; ++j) {
          const int yj = k * (nu + 1) + j;
          dense[static_cast<std::size_t>(yj)] += ai * c.T(i, yj);
          used[static_cast<std::size_t>(yj)] = true;
        }
      }
    }
    out.clear();
    for (int j = 0; j < ny; ++j) {
      if (used[static_cast<std::size_t>(j)]) out.emplace_back(j, dense[static_cast<std::size_t>(j)]);
    }
    return constant;
  };

  Qp& q = c.qp;
  q.nu = nu;
  q.nx = 0;
  q.n = ny;
  for (int j : c.kept) {
    q.x_l.push_back(full.x_l[static_cast<std::size_t>(j)]);
    q.x_u.push_back(full.x_u[static_cast<std::size_t>(j)]);
    q.linear.push_back(full.linear[static_cast<std::size_t>(j)]);
  }
  // The full Jacobian's rows after the dynamics, gathered per row.
  std::vector<std::vector<std::pair<int, double>>> rows(static_cast<std::size_t>(full.m));
  for (std::size_t e = 0; e < full.jac_row.size(); ++e) {
    rows[static_cast<std::size_t>(full.jac_row[e])].emplace_back(full.jac_col[e], full.jac_val[e]);
  }
  std::vector<std::pair<int, double>> a;
  for (int r = c.dynamics_rows; r < full.m; ++r) {
    const double constant = rewrite(rows[static_cast<std::size_t>(r)], a);
    for (const auto& [j, v] : a) {
      q.jac_row.push_back(r - c.dynamics_rows);
      q.jac_col.push_back(j);
      q.jac_val.push_back(v);
    }
    q.g_l.push_back(full.g_l[static_cast<std::size_t>(r)] - constant);
    q.g_u.push_back(full.g_u[static_cast<std::size_t>(r)] - constant);
  }
  q.m = full.m - c.dynamics_rows;
  for (int j : full.slacks) q.slacks.push_back(y_of[static_cast<std::size_t>(j)]);
  for (const Residual& res : full.residuals) {
    Residual out = res;
    out.b = res.b - rewrite(res.a, out.a);
    q.residuals.push_back(std::move(out));
  }
  hessian_from_residuals(q);
  return c;
}

std::vector<double> CondensedQp::expand(const std::vector<double>& y) const {
  const Eigen::Map<const Eigen::VectorXd> yv(y.data(), static_cast<Eigen::Index>(y.size()));
  const Eigen::VectorXd z = T * yv + t;
  return {z.data(), z.data() + z.size()};
}

std::vector<double> CondensedQp::reduce(const std::vector<double>& z) const {
  std::vector<double> y;
  y.reserve(kept.size());
  for (int j : kept) y.push_back(z[static_cast<std::size_t>(j)]);
  return y;
}

void hessian_from_residuals(Qp& q) {
  // Constant: 2 sum w a a', lower triangle, accumulated densely; each pair
  // of a residual's entries once (the entries in order of their index).
  const auto n = static_cast<std::size_t>(q.n);
  std::vector<double> h(n * n, 0.0);
  std::vector<char> pattern(n * n, 0);
  std::vector<std::pair<int, double>> a;
  for (const Residual& r : q.residuals) {
    a = r.a;
    if (!std::is_sorted(a.begin(), a.end())) std::sort(a.begin(), a.end());
    std::size_t kept = 0;  // an index twice: one entry with the sum
    for (std::size_t u = 0; u < a.size(); ++u) {
      if (kept > 0 && a[kept - 1].first == a[u].first) {
        a[kept - 1].second += a[u].second;
      } else {
        a[kept++] = a[u];
      }
    }
    a.resize(kept);
    const double w2 = 2.0 * r.weight;
    for (std::size_t u = 0; u < a.size(); ++u) {
      const auto i = static_cast<std::size_t>(a[u].first);
      const double wi = w2 * a[u].second;
      double* row = h.data() + i * n;
      char* used = pattern.data() + i * n;
      for (std::size_t v = 0; v <= u; ++v) {
        const auto j = static_cast<std::size_t>(a[v].first);
        row[j] += wi * a[v].second;
        used[j] = 1;
      }
    }
  }
  q.hess_row.clear();
  q.hess_col.clear();
  q.hess_val.clear();
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t i = j; i < n; ++i) {
      if (pattern[i * n + j]) {
        q.hess_row.push_back(static_cast<int>(i));
        q.hess_col.push_back(static_cast<int>(j));
        q.hess_val.push_back(h[i * n + j]);
      }
    }
  }
}

}  // namespace autodrive::control::detail
