#pragma once
// Fixed-step integration of x' = f(x, u) with u held over the step.

namespace autodrive::vehicle {

/// One classical Runge-Kutta (RK4) step. `f(x, u)` returns dx/dt.
template <typename Vec, typename In, typename F>
Vec rk4_step(const F& f, const Vec& x, const In& u, double dt_s) {
  const Vec k1 = f(x, u);
  const Vec k2 = f(Vec(x + 0.5 * dt_s * k1), u);
  const Vec k3 = f(Vec(x + 0.5 * dt_s * k2), u);
  const Vec k4 = f(Vec(x + dt_s * k3), u);
  return x + (dt_s / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

}  // namespace autodrive::vehicle
