#include "autodrive/vehicle/params.hpp"

#include <cmath>

#include "autodrive/core/error.hpp"
#include "autodrive/core/validate.hpp"

namespace autodrive::vehicle {

void VehicleParams::validate() const {
  using namespace autodrive::require;
  const auto& g = geometry;
  positive(g.wheelbase_m, "geometry.wheelbase_m");
  positive(g.lf_m, "geometry.lf_m");
  positive(g.lr_m, "geometry.lr_m");
  if (std::abs(g.lf_m + g.lr_m - g.wheelbase_m) > 1e-3) {
    throw Error("geometry.wheelbase_m", "expected lf_m + lr_m = wheelbase_m within 1 mm, got " +
                                            std::to_string(g.lf_m) + " + " + std::to_string(g.lr_m) +
                                            " != " + std::to_string(g.wheelbase_m));
  }
  positive(g.track_front_m, "geometry.track_front_m");
  positive(g.track_rear_m, "geometry.track_rear_m");
  positive(g.width_m, "geometry.width_m");
  positive(g.length_m, "geometry.length_m");
  non_negative(g.rear_overhang_m, "geometry.rear_overhang_m");
  less(g.wheelbase_m + g.rear_overhang_m, "geometry.wheelbase_m + geometry.rear_overhang_m", g.length_m + 1e-9,
       "geometry.length_m");
  positive(g.cg_height_m, "geometry.cg_height_m");
  non_negative(g.aero_height_m, "geometry.aero_height_m");
  positive(g.wheel_radius_m, "geometry.wheel_radius_m");

  positive(inertia.mass_kg, "inertia.mass_kg");
  positive(inertia.yaw_inertia_kgm2, "inertia.yaw_inertia_kgm2");

  positive(tyres.cornering_stiffness_front_npr, "tyres.cornering_stiffness_front_npr");
  positive(tyres.cornering_stiffness_rear_npr, "tyres.cornering_stiffness_rear_npr");
  in_range(tyres.friction_coefficient, 0.05, 2.0, "tyres.friction_coefficient");

  const auto& r = resistance;
  non_negative(r.drag_coefficient, "resistance.drag_coefficient");
  non_negative(r.frontal_area_m2, "resistance.frontal_area_m2");
  positive(r.air_density_kgpm3, "resistance.air_density_kgpm3");
  in_range(r.rolling_coefficient, 0.0, 0.1, "resistance.rolling_coefficient");
  positive(r.gravity_mps2, "resistance.gravity_mps2");
  in_range(r.grade_rad, -0.5, 0.5, "resistance.grade_rad");
  positive(r.standstill_speed_mps, "resistance.standstill_speed_mps");

  positive(low_speed.low_speed_mps, "low_speed.low_speed_mps");
  less(low_speed.low_speed_mps, "low_speed.low_speed_mps", low_speed.high_speed_mps, "low_speed.high_speed_mps");
  positive(low_speed.relax_time_s, "low_speed.relax_time_s");

  in_range(steering.max_angle_rad, 0.05, 1.2, "steering.max_angle_rad");
  positive(steering.max_rate_radps, "steering.max_rate_radps");
  positive(steering.time_constant_s, "steering.time_constant_s");
  positive(steering.ratio, "steering.ratio");

  const auto& pt = powertrain;
  positive(pt.rated_power_w, "powertrain.rated_power_w");
  positive(pt.max_torque_nm, "powertrain.max_torque_nm");
  positive(pt.max_motor_speed_radps, "powertrain.max_motor_speed_radps");
  positive(pt.gear_ratio, "powertrain.gear_ratio");
  in_range(pt.drivetrain_efficiency, 0.5, 1.0, "powertrain.drivetrain_efficiency");
  in_range(pt.motor_efficiency, 0.5, 1.0, "powertrain.motor_efficiency");
  non_negative(pt.max_regen_power_w, "powertrain.max_regen_power_w");
  positive(pt.pedal_lag_s, "powertrain.pedal_lag_s");

  positive(brakes.max_decel_mps2, "brakes.max_decel_mps2");
  in_range(brakes.front_bias, 0.0, 1.0, "brakes.front_bias");
  non_negative(brakes.regen_blend_max_decel_mps2, "brakes.regen_blend_max_decel_mps2");

  positive(battery.capacity_wh, "battery.capacity_wh");
  in_range(battery.initial_soc, 0.0, 1.0, "battery.initial_soc");
  non_negative(battery.auxiliary_power_w, "battery.auxiliary_power_w");
}

double VehicleParams::min_turning_radius_m() const noexcept {
  return geometry.wheelbase_m / std::tan(steering.max_angle_rad);
}

}  // namespace autodrive::vehicle
