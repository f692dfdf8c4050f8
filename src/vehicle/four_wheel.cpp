#include "autodrive/vehicle/four_wheel.hpp"

#include <algorithm>
#include <cmath>

#include "autodrive/vehicle/longitudinal.hpp"
#include "autodrive/vehicle/low_speed_blend.hpp"
#include "autodrive/vehicle/tyre.hpp"

namespace autodrive::vehicle {

std::array<double, 2> FourWheelModel::ackermann_angles(double steering_rad) const noexcept {
  // Turning centre on the rear-axle line at R = L / tan(delta) from the
  // rear-axle centre: tan(delta_i) = L / (R -+ T/2) = L tan(delta) / (L -+ T/2 tan(delta)).
  const double wb = p_.geometry.wheelbase_m, half_t = 0.5 * p_.geometry.track_front_m;
  const double tn = std::tan(steering_rad);
  return {std::atan(wb * tn / (wb - half_t * tn)), std::atan(wb * tn / (wb + half_t * tn))};
}

std::array<WheelForce, 4> FourWheelModel::wheel_forces(const State& x, const Input& u) const noexcept {
  const auto& g = p_.geometry;
  const double m = p_.inertia.mass_kg, mu = p_.tyres.friction_coefficient;
  const double vx = x(kVx), vy = x(kVy), r = x(kYawRate);
  const std::array<double, 2> ack = ackermann_angles(u.steering_rad);
  const std::array<double, 4> steer{ack[0], ack[1], 0.0, 0.0};
  // Wheel positions relative to the centre of mass (x forward, y left).
  const std::array<double, 4> px{g.lf_m, g.lf_m, -g.lr_m, -g.lr_m};
  const std::array<double, 4> py{0.5 * g.track_front_m, -0.5 * g.track_front_m, 0.5 * g.track_rear_m,
                                 -0.5 * g.track_rear_m};
  const std::array<double, 4> stiffness{
      0.5 * p_.tyres.cornering_stiffness_front_npr, 0.5 * p_.tyres.cornering_stiffness_front_npr,
      0.5 * p_.tyres.cornering_stiffness_rear_npr, 0.5 * p_.tyres.cornering_stiffness_rear_npr};

  // Quasi-static load transfer from the demanded longitudinal force (eq. 6-7)
  // and the centripetal acceleration v_x r, shared equally by the axles' roll
  // stiffness. A left turn (r > 0 driving forward) loads the right wheels.
  double fx_sum = 0.0;
  for (double f : u.wheel_force_n) fx_sum += f;
  const double ax = (fx_sum - resistance_force_n(p_, vx)) / m;
  const double ay = vx * r;
  const WheelLoads axle = wheel_loads(p_, vx, ax);
  const WheelLoads dn = lateral_load_transfer(p_, ay);
  const std::array<double, 4> normal{std::max(0.0, axle.front_n - dn.front_n), std::max(0.0, axle.front_n + dn.front_n),
                                     std::max(0.0, axle.rear_n - dn.rear_n), std::max(0.0, axle.rear_n + dn.rear_n)};

  std::array<WheelForce, 4> out{};
  for (int i = 0; i < 4; ++i) {
    const double c = std::cos(steer[i]), s = std::sin(steer[i]);
    const double vwx = vx - r * py[i], vwy = vy + r * px[i];  // wheel-centre velocity, body frame
    const double v_long = c * vwx + s * vwy, v_lat = -s * vwx + c * vwy;
    const double f_lim = mu * normal[i];
    WheelForce& w = out[i];
    w.steer_rad = steer[i];
    w.normal_n = normal[i];
    w.longitudinal_n = std::clamp(u.wheel_force_n[i], -f_lim, f_lim);
    w.slip_angle_rad = slip_angle_rad(v_long, v_lat);
    // Friction circle: longitudinal force uses up part of the grip.
    const double fy_lim = std::sqrt(std::max(f_lim * f_lim - w.longitudinal_n * w.longitudinal_n, 0.0));
    w.lateral_n = saturated_lateral_force_n(stiffness[i], w.slip_angle_rad, fy_lim);
  }
  return out;
}

FourWheelModel::State FourWheelModel::derivative(const State& x, const Input& u) const noexcept {
  const auto& g = p_.geometry;
  const double m = p_.inertia.mass_kg, iz = p_.inertia.yaw_inertia_kgm2;
  const double vx = x(kVx), vy = x(kVy), r = x(kYawRate), psi = x(kYaw);
  const double fres = resistance_force_n(p_, vx);
  const double w = dynamic_weight(p_.low_speed, vx);

  double dvx = 0.0, dvy = 0.0, dr = 0.0;
  if (w > 0.0) {
    const std::array<WheelForce, 4> f = wheel_forces(x, u);
    const std::array<double, 4> px{g.lf_m, g.lf_m, -g.lr_m, -g.lr_m};
    const std::array<double, 4> py{0.5 * g.track_front_m, -0.5 * g.track_front_m, 0.5 * g.track_rear_m,
                                   -0.5 * g.track_rear_m};
    double fx = 0.0, fy = 0.0, mz = 0.0;
    for (int i = 0; i < 4; ++i) {
      const double c = std::cos(f[i].steer_rad), s = std::sin(f[i].steer_rad);
      const double bx = f[i].longitudinal_n * c - f[i].lateral_n * s;
      const double by = f[i].longitudinal_n * s + f[i].lateral_n * c;
      fx += bx;
      fy += by;
      mz += px[i] * by - py[i] * bx;  // eq. (11)-(12)
    }
    dvx += w * ((fx - fres) / m + vy * r);  // eq. (9) in the body frame
    dvy += w * (fy / m - vx * r);           // eq. (10)
    dr += w * (mz / iz);                    // eq. (11)
  }
  if (w < 1.0) {
    double fx_sum = 0.0;
    for (double f : u.wheel_force_n) fx_sum += f;
    const double tau = p_.low_speed.relax_time_s;
    const double r_kin = vx * std::tan(u.steering_rad) / g.wheelbase_m;
    dvx += (1.0 - w) * (fx_sum - fres) / m;
    dvy += (1.0 - w) * (g.lr_m * r_kin - vy) / tau;
    dr += (1.0 - w) * (r_kin - r) / tau;
  }
  const double vy_ra = vy - g.lr_m * r;
  State dx;
  dx(kVx) = dvx;
  dx(kVy) = dvy;
  dx(kYawRate) = dr;
  dx(kX) = vx * std::cos(psi) - vy_ra * std::sin(psi);
  dx(kY) = vx * std::sin(psi) + vy_ra * std::cos(psi);
  dx(kYaw) = r;
  return dx;
}

}  // namespace autodrive::vehicle
