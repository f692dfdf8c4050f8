#include "autodrive/vehicle/powertrain.hpp"

#include <algorithm>
#include <cmath>

#include "autodrive/vehicle/longitudinal.hpp"

namespace autodrive::vehicle {

double Powertrain::available_torque_nm(double motor_speed_radps) const noexcept {
  const auto& pt = p_.powertrain;
  const double w = std::abs(motor_speed_radps);
  if (w >= pt.max_motor_speed_radps) return 0.0;
  if (w * pt.max_torque_nm <= pt.rated_power_w) return pt.max_torque_nm;
  return pt.rated_power_w / w;
}

PowertrainOutput Powertrain::evaluate(double pedal_pct, double brake_pct, Gear gear, double vx_mps) const noexcept {
  const auto& pt = p_.powertrain;
  const double m = p_.inertia.mass_kg, rw = p_.geometry.wheel_radius_m, eta_dt = pt.drivetrain_efficiency;
  const double pedal = std::clamp(pedal_pct, 0.0, 100.0) / 100.0;
  const double brake = std::clamp(brake_pct, 0.0, 100.0) / 100.0;

  PowertrainOutput o;
  o.motor_speed_radps = vx_mps * pt.gear_ratio / rw;
  const double t_avail = available_torque_nm(o.motor_speed_radps);
  double torque = pedal * t_avail * gear_sign(gear);

  // Brake blending: regeneration first, within the blend limit, the motor's
  // torque and the battery's charge power; the friction brakes take the rest.
  const double brake_demand_n = brake * p_.brakes.max_decel_mps2 * m;
  const double sgn = motion_sign(p_, vx_mps);
  double regen_n = 0.0;
  if (brake_demand_n > 0.0 && std::abs(sgn) >= 1.0) {
    const double v = std::abs(vx_mps);
    const double blend_cap_n = p_.brakes.regen_blend_max_decel_mps2 * m;
    const double torque_cap_n = t_avail * pt.gear_ratio / (rw * eta_dt);
    const double power_cap_n = pt.max_regen_power_w / (pt.motor_efficiency * eta_dt * v);
    regen_n = std::min({brake_demand_n, blend_cap_n, torque_cap_n, power_cap_n});
    torque -= sgn * regen_n * rw * eta_dt / pt.gear_ratio;
  }
  torque = std::clamp(torque, -t_avail, t_avail);
  o.friction_brake_force_n = std::max(brake_demand_n - regen_n, 0.0);
  o.motor_torque_nm = torque;
  o.motor_power_w = torque * o.motor_speed_radps;
  // Losses: the gearbox takes its share on the way to the wheels when
  // motoring and on the way back when regenerating; likewise the motor.
  o.drive_force_n =
      o.motor_power_w >= 0.0 ? torque * pt.gear_ratio * eta_dt / rw : torque * pt.gear_ratio / (eta_dt * rw);
  const double electrical_w =
      o.motor_power_w >= 0.0 ? o.motor_power_w / pt.motor_efficiency : o.motor_power_w * pt.motor_efficiency;
  o.battery_power_w = electrical_w + p_.battery.auxiliary_power_w;
  return o;
}

double Powertrain::accel_per_pedal_pct(double vx_mps) const noexcept {
  const auto& pt = p_.powertrain;
  const double w = vx_mps * pt.gear_ratio / p_.geometry.wheel_radius_m;
  return available_torque_nm(w) * pt.gear_ratio * pt.drivetrain_efficiency /
         (p_.geometry.wheel_radius_m * p_.inertia.mass_kg) / 100.0;
}

void Battery::draw(double power_w, double dt_s) noexcept {
  const double e = power_w * dt_s / 3600.0;
  used_wh_ += e;
  energy_wh_ = std::clamp(energy_wh_ - e, 0.0, capacity_wh_);
}

}  // namespace autodrive::vehicle
