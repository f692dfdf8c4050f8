#include "autodrive/vehicle/dynamic_bicycle.hpp"

#include <algorithm>
#include <cmath>

#include "autodrive/vehicle/longitudinal.hpp"
#include "autodrive/vehicle/low_speed_blend.hpp"
#include "autodrive/vehicle/tyre.hpp"

namespace autodrive::vehicle {
namespace {

// A value with its gradient with respect to [z (6), u (2)]: the chain rule
// written out by hand, term by term, for the analytic Jacobians.
using Grad = Eigen::Matrix<double, 1, 8>;
constexpr int kD = 6;  // column of delta in Grad
constexpr int kA = 7;  // column of the accel input

struct Terms {
  double vy_dot, vx_dot, r_dot;
  Grad g_vy_dot, g_vx_dot, g_r_dot;
};

// Eq. (17)-(19) with exact tyre kinematics; gradients when `grad`.
Terms dynamic_terms(const DynamicBicycle& model, const DynamicBicycle::State& z, const DynamicBicycle::Input& u,
                    bool grad) noexcept {
  using S = DynamicBicycle;
  const VehicleParams& p = model.params();
  const double m = p.inertia.mass_kg, iz = p.inertia.yaw_inertia_kgm2;
  const double lf = p.geometry.lf_m, lr = p.geometry.lr_m;
  const double vy = z(S::kVy), vx = z(S::kVx), r = z(S::kYawRate), delta = u(S::kDelta);
  const double s = std::sin(delta), c = std::cos(delta);

  const double qf = vy + lf * r;
  const double vlong_f = c * vx + s * qf;
  const double vlat_f = -s * vx + c * qf;
  const double alpha_f = slip_angle_rad(vlong_f, vlat_f);
  const double alpha_r = slip_angle_rad(vx, vy - lr * r);
  const double ff = model.front_tyres().force_n(alpha_f);  // eq. (4) when linear
  const double fr = model.rear_tyres().force_n(alpha_r);
  const double cf = model.front_tyres().slope_npr(alpha_f), cr = model.rear_tyres().slope_npr(alpha_r);
  const double fres = resistance_force_n(p, vx);

  Terms t{};
  t.vy_dot = (ff * c + fr) / m - vx * r;                     // eq. (17)
  t.vx_dot = u(S::kAccel) - ff * s / m - fres / m + vy * r;  // eq. (18), see header
  t.r_dot = (lf * ff * c - lr * fr) / iz;                    // eq. (19)
  if (!grad) return t;

  double ga_f, gb_f, ga_r, gb_r;
  slip_angle_gradient(vlong_f, vlat_f, &ga_f, &gb_f);
  slip_angle_gradient(vx, vy - lr * r, &ga_r, &gb_r);
  Grad g_vlong = Grad::Zero(), g_vlat = Grad::Zero();
  g_vlong(S::kVx) = c;
  g_vlong(S::kVy) = s;
  g_vlong(S::kYawRate) = s * lf;
  g_vlong(kD) = -s * vx + c * qf;
  g_vlat(S::kVx) = -s;
  g_vlat(S::kVy) = c;
  g_vlat(S::kYawRate) = c * lf;
  g_vlat(kD) = -c * vx - s * qf;
  const Grad g_ff = cf * (ga_f * g_vlong + gb_f * g_vlat);
  Grad g_fr = Grad::Zero();
  g_fr(S::kVx) = cr * ga_r;
  g_fr(S::kVy) = cr * gb_r;
  g_fr(S::kYawRate) = -cr * lr * gb_r;

  t.g_vy_dot = (c * g_ff + g_fr) / m;
  t.g_vy_dot(S::kVx) -= r;
  t.g_vy_dot(S::kYawRate) -= vx;
  t.g_vy_dot(kD) -= ff * s / m;

  t.g_vx_dot = -s * g_ff / m;
  t.g_vx_dot(S::kVx) -= resistance_force_derivative(p, vx) / m;
  t.g_vx_dot(S::kVy) += r;
  t.g_vx_dot(S::kYawRate) += vy;
  t.g_vx_dot(kD) -= ff * c / m;
  t.g_vx_dot(kA) += 1.0;

  t.g_r_dot = (lf * c * g_ff - lr * g_fr) / iz;
  t.g_r_dot(kD) -= lf * s * ff / iz;
  return t;
}

// Low-speed relaxation towards the no-slip (kinematic) lateral states.
Terms kinematic_terms(const VehicleParams& p, const DynamicBicycle::State& z, const DynamicBicycle::Input& u,
                      bool grad) noexcept {
  using S = DynamicBicycle;
  const double wb = p.geometry.wheelbase_m, lr = p.geometry.lr_m, tau = p.low_speed.relax_time_s;
  const double vx = z(S::kVx), delta = u(S::kDelta);
  const double c = std::cos(delta), tn = std::tan(delta);
  const double r_kin = vx * tn / wb;
  Terms t{};
  t.vy_dot = (lr * r_kin - z(S::kVy)) / tau;
  t.vx_dot = u(S::kAccel) - resistance_force_n(p, vx) / p.inertia.mass_kg;
  t.r_dot = (r_kin - z(S::kYawRate)) / tau;
  if (!grad) return t;
  t.g_vy_dot = Grad::Zero();
  t.g_vy_dot(S::kVx) = lr * tn / (wb * tau);
  t.g_vy_dot(S::kVy) = -1.0 / tau;
  t.g_vy_dot(kD) = lr * vx / (wb * c * c * tau);
  t.g_vx_dot = Grad::Zero();
  t.g_vx_dot(S::kVx) = -resistance_force_derivative(p, vx) / p.inertia.mass_kg;
  t.g_vx_dot(kA) = 1.0;
  t.g_r_dot = Grad::Zero();
  t.g_r_dot(S::kVx) = tn / (wb * tau);
  t.g_r_dot(S::kYawRate) = -1.0 / tau;
  t.g_r_dot(kD) = vx / (wb * c * c * tau);
  return t;
}

Terms blended_terms(const DynamicBicycle& model, const DynamicBicycle::State& z, const DynamicBicycle::Input& u,
                    bool grad) noexcept {
  const VehicleParams& p = model.params();
  const double vx = z(DynamicBicycle::kVx);
  const double w = dynamic_weight(p.low_speed, vx);
  Terms k = kinematic_terms(p, z, u, grad);
  if (w <= 0.0) return k;
  Terms d = dynamic_terms(model, z, u, grad);
  if (w >= 1.0) return d;
  Terms t{};
  t.vy_dot = w * d.vy_dot + (1.0 - w) * k.vy_dot;
  t.vx_dot = w * d.vx_dot + (1.0 - w) * k.vx_dot;
  t.r_dot = w * d.r_dot + (1.0 - w) * k.r_dot;
  if (!grad) return t;
  const double dw = dynamic_weight_derivative(p.low_speed, vx);
  t.g_vy_dot = w * d.g_vy_dot + (1.0 - w) * k.g_vy_dot;
  t.g_vx_dot = w * d.g_vx_dot + (1.0 - w) * k.g_vx_dot;
  t.g_r_dot = w * d.g_r_dot + (1.0 - w) * k.g_r_dot;
  t.g_vy_dot(DynamicBicycle::kVx) += dw * (d.vy_dot - k.vy_dot);
  t.g_vx_dot(DynamicBicycle::kVx) += dw * (d.vx_dot - k.vx_dot);
  t.g_r_dot(DynamicBicycle::kVx) += dw * (d.r_dot - k.r_dot);
  return t;
}

}  // namespace

DynamicBicycle::State DynamicBicycle::derivative(const State& z, const Input& u) const noexcept {
  const Terms t = blended_terms(*this, z, u, false);
  const double lr = p_.geometry.lr_m;
  const double vx = z(kVx), psi = z(kYaw), r = z(kYawRate);
  const double vy_ra = z(kVy) - lr * r;  // lateral velocity of the rear axle
  State dz;
  dz(kVy) = t.vy_dot;
  dz(kVx) = t.vx_dot;
  dz(kYaw) = r;
  dz(kYawRate) = t.r_dot;
  dz(kY) = vx * std::sin(psi) + vy_ra * std::cos(psi);  // eq. (21) at the rear axle
  dz(kX) = vx * std::cos(psi) - vy_ra * std::sin(psi);  // eq. (20) at the rear axle
  return dz;
}

Jacobians<6, 2> DynamicBicycle::linearize(const State& z, const Input& u) const noexcept {
  const Terms t = blended_terms(*this, z, u, true);
  const double lr = p_.geometry.lr_m;
  const double vx = z(kVx), psi = z(kYaw), r = z(kYawRate);
  const double vy_ra = z(kVy) - lr * r;
  const double sp = std::sin(psi), cp = std::cos(psi);

  Jacobians<6, 2> j;
  j.A.setZero();
  j.B.setZero();
  auto put = [&](int row, const Grad& g) {
    j.A.row(row) = g.head<6>();
    j.B.row(row) = g.tail<2>();
  };
  put(kVy, t.g_vy_dot);
  put(kVx, t.g_vx_dot);
  put(kYawRate, t.g_r_dot);
  j.A(kYaw, kYawRate) = 1.0;
  // eq. (23) rows 5-6 with A53, A63 of eq. (27)-(28), at the rear axle
  j.A(kY, kVy) = cp;
  j.A(kY, kVx) = sp;
  j.A(kY, kYawRate) = -lr * cp;
  j.A(kY, kYaw) = vx * cp - vy_ra * sp;
  j.A(kX, kVy) = -sp;
  j.A(kX, kVx) = cp;
  j.A(kX, kYawRate) = lr * sp;
  j.A(kX, kYaw) = -vx * sp - vy_ra * cp;
  return j;
}

std::array<AxleTyres, 2> saturated_axles(const VehicleParams& p, double vx_mps, double ax_mps2,
                                         double ay_mps2) noexcept {
  const double mu = p.tyres.friction_coefficient;
  const WheelLoads axle = wheel_loads(p, vx_mps, ax_mps2);
  const WheelLoads dn = lateral_load_transfer(p, ay_mps2);
  auto tyres = [&](double stiffness, double load, double transfer) {
    return AxleTyres{stiffness, mu * std::max(0.0, load - transfer), mu * std::max(0.0, load + transfer), false};
  };
  return {tyres(p.tyres.cornering_stiffness_front_npr, axle.front_n, dn.front_n),
          tyres(p.tyres.cornering_stiffness_rear_npr, axle.rear_n, dn.rear_n)};
}

SteadyTurn steady_turn(const DynamicBicycle& model, double vx_mps, double curvature_1pm) noexcept {
  const VehicleParams& p = model.params();
  const double lf = p.geometry.lf_m, lr = p.geometry.lr_m, wb = p.geometry.wheelbase_m;
  const double r = vx_mps * curvature_1pm;
  if (vx_mps < 1.0) return {lr * r, std::atan(wb * curvature_1pm)};
  // Lateral force m v r shared so that the moments about the centre of mass
  // cancel (the front force's cos(delta) neglected: delta is small here).
  const double fy = p.inertia.mass_kg * vx_mps * r;
  const double alpha_r = model.rear_tyres().slip_for_force_rad(fy * lf / wb);
  const double alpha_f = model.front_tyres().slip_for_force_rad(fy * lr / wb);
  // alpha_r = -atan((v_y - l_r r) / v_x); alpha_f = delta - atan((v_y + l_f r) / v_x).
  const double vy = lr * r - vx_mps * std::tan(alpha_r);
  return {vy, alpha_f + std::atan((vy + lf * r) / vx_mps)};
}

}  // namespace autodrive::vehicle
