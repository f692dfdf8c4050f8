#include "autodrive/vehicle/longitudinal.hpp"

#include <algorithm>
#include <cmath>

namespace autodrive::vehicle {

WheelLoads wheel_loads(const VehicleParams& p, double vx_mps, double ax_mps2) noexcept {
  const auto& g = p.geometry;
  const auto& r = p.resistance;
  const double m = p.inertia.mass_kg;
  const double wb = g.wheelbase_m;
  const double cos_t = std::cos(r.grade_rad), sin_t = std::sin(r.grade_rad);
  const double drag_n = 0.5 * r.air_density_kgpm3 * r.drag_coefficient * r.frontal_area_m2 * vx_mps * std::abs(vx_mps);
  // Moment about the contact points: aerodynamic drag at h_a, inertia and the
  // grade's weight component at h_m shift load from front to rear.
  const double transfer = drag_n * g.aero_height_m + m * g.cg_height_m * (ax_mps2 + r.gravity_mps2 * sin_t);
  WheelLoads w;
  w.front_n = (m * r.gravity_mps2 * g.lr_m * cos_t - transfer) / (2.0 * wb);  // eq. (6)
  w.rear_n = (m * r.gravity_mps2 * g.lf_m * cos_t + transfer) / (2.0 * wb);   // eq. (7)
  return w;
}

WheelLoads lateral_load_transfer(const VehicleParams& p, double ay_mps2) noexcept {
  const double roll = 0.5 * p.inertia.mass_kg * ay_mps2 * p.geometry.cg_height_m;
  return {roll / p.geometry.track_front_m, roll / p.geometry.track_rear_m};
}

double motion_sign(const VehicleParams& p, double vx_mps) noexcept {
  return std::clamp(vx_mps / p.resistance.standstill_speed_mps, -1.0, 1.0);
}

double motion_sign_derivative(const VehicleParams& p, double vx_mps) noexcept {
  const double e = p.resistance.standstill_speed_mps;
  return std::abs(vx_mps) < e ? 1.0 / e : 0.0;
}

double resistance_force_n(const VehicleParams& p, double vx_mps) noexcept {
  const auto& r = p.resistance;
  const double m = p.inertia.mass_kg;
  const double grade_n = m * r.gravity_mps2 * std::sin(r.grade_rad);
  const double drag_n = 0.5 * r.air_density_kgpm3 * r.drag_coefficient * r.frontal_area_m2 * vx_mps * std::abs(vx_mps);
  // 2 C_t (N_f + N_r) of eq. (8) = C_t m g cos(theta), acting against the motion.
  const double rolling_n = r.rolling_coefficient * m * r.gravity_mps2 * std::cos(r.grade_rad) * motion_sign(p, vx_mps);
  return grade_n + drag_n + rolling_n;
}

double resistance_force_derivative(const VehicleParams& p, double vx_mps) noexcept {
  const auto& r = p.resistance;
  const double m = p.inertia.mass_kg;
  return r.air_density_kgpm3 * r.drag_coefficient * r.frontal_area_m2 * std::abs(vx_mps) +
         r.rolling_coefficient * m * r.gravity_mps2 * std::cos(r.grade_rad) * motion_sign_derivative(p, vx_mps);
}

double longitudinal_accel_mps2(const VehicleParams& p, double traction_force_n, double vx_mps) noexcept {
  return (traction_force_n - resistance_force_n(p, vx_mps)) / p.inertia.mass_kg;  // eq. (8)
}

}  // namespace autodrive::vehicle
