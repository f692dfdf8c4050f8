#pragma once
// Linearisation x' ~= f(xr, ur) + A (x - xr) + B (u - ur) and its
// discretisation for the MPC's prediction model.

#include <Eigen/Core>
#include <unsupported/Eigen/MatrixFunctions>

namespace autodrive::vehicle {

template <int NX, int NU>
struct Jacobians {
  Eigen::Matrix<double, NX, NX> A;  ///< df/dx at the linearisation point
  Eigen::Matrix<double, NX, NU> B;  ///< df/du at the linearisation point
};

template <int NX, int NU>
struct DiscreteModel {
  Eigen::Matrix<double, NX, NX> Ad;
  Eigen::Matrix<double, NX, NU> Bd;
};

/// Zero-order-hold discretisation, exact for the linear model:
/// exp([[A, B], [0, 0]] dt) = [[Ad, Bd], [0, I]].
template <int NX, int NU>
DiscreteModel<NX, NU> discretize_zoh(const Jacobians<NX, NU>& j, double dt_s) {
  Eigen::Matrix<double, NX + NU, NX + NU> m = Eigen::Matrix<double, NX + NU, NX + NU>::Zero();
  m.template topLeftCorner<NX, NX>() = j.A * dt_s;
  m.template topRightCorner<NX, NU>() = j.B * dt_s;
  const Eigen::Matrix<double, NX + NU, NX + NU> e = m.exp();
  return {e.template topLeftCorner<NX, NX>(), e.template topRightCorner<NX, NU>()};
}

/// Central finite-difference Jacobians of f (for tests and for checking new
/// models); `h` is the relative step.
template <int NX, int NU, typename F>
Jacobians<NX, NU> numeric_jacobians(const F& f, const Eigen::Matrix<double, NX, 1>& x,
                                    const Eigen::Matrix<double, NU, 1>& u, double h = 1e-6) {
  Jacobians<NX, NU> j;
  for (int i = 0; i < NX; ++i) {
    const double step = h * (1.0 + std::abs(x(i)));
    Eigen::Matrix<double, NX, 1> xp = x, xm = x;
    xp(i) += step;
    xm(i) -= step;
    j.A.col(i) = (f(xp, u) - f(xm, u)) / (2.0 * step);
  }
  for (int i = 0; i < NU; ++i) {
    const double step = h * (1.0 + std::abs(u(i)));
    Eigen::Matrix<double, NU, 1> up = u, um = u;
    up(i) += step;
    um(i) -= step;
    j.B.col(i) = (f(x, up) - f(x, um)) / (2.0 * step);
  }
  return j;
}

}  // namespace autodrive::vehicle
