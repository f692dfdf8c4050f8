#pragma once
// The e-van's powertrain: a 45 kW (rated) IPM motor behind a fixed reduction,
// a pedal-to-torque map, blended regenerative and friction braking, and the
// battery's energy.

#include "autodrive/core/command.hpp"
#include "autodrive/vehicle/params.hpp"

namespace autodrive::vehicle {

struct PowertrainOutput {
  double motor_torque_nm{0.0};         ///< + drives the van forward
  double motor_speed_radps{0.0};       ///< + when the van rolls forward
  double motor_power_w{0.0};           ///< shaft power, torque * speed (< 0 when regenerating)
  double drive_force_n{0.0};           ///< total force of the motor at the driven tyres, + forward
  double friction_brake_force_n{0.0};  ///< magnitude, opposes the motion
  double battery_power_w{0.0};         ///< drawn from the battery incl. auxiliaries (< 0 charges)
};

class Powertrain {
 public:
  explicit Powertrain(const VehicleParams& params) noexcept : p_(params) {}

  /// Motor torque available at a motor speed: the torque limit below base
  /// speed, the power limit above it, nothing above the maximum speed.
  double available_torque_nm(double motor_speed_radps) const noexcept;

  /// Forces and powers for actual pedal positions (0..100 %), a gear and the
  /// van's longitudinal speed. The accelerator scales the available torque in
  /// the direction of the gear (no torque in P and N). The brake pedal asks for
  /// a deceleration of brake% * max_decel; the motor serves it first by
  /// regeneration (up to regen_blend_max_decel, its torque and the battery's
  /// charge power), friction brakes the rest.
  PowertrainOutput evaluate(double pedal_pct, double brake_pct, Gear gear, double vx_mps) const noexcept;

  /// Acceleration per percent of accelerator at a speed [m/s^2 per %]
  /// (available torque through the reduction, no resistance): the gain a
  /// controller's pedal model uses.
  double accel_per_pedal_pct(double vx_mps) const noexcept;
  /// Deceleration per percent of brake pedal [m/s^2 per %].
  double decel_per_brake_pct() const noexcept { return p_.brakes.max_decel_mps2 / 100.0; }

 private:
  VehicleParams p_;
};

/// Battery energy bookkeeping [Wh].
class Battery {
 public:
  explicit Battery(const BatteryParams& p) noexcept
      : capacity_wh_(p.capacity_wh), energy_wh_(p.capacity_wh * p.initial_soc) {}

  /// Draws `power_w` (negative charges) for `dt_s`; clamps to [0, capacity].
  void draw(double power_w, double dt_s) noexcept;

  double energy_wh() const noexcept { return energy_wh_; }
  double soc() const noexcept { return energy_wh_ / capacity_wh_; }
  double used_wh() const noexcept { return used_wh_; }  ///< net energy drawn since construction

 private:
  double capacity_wh_;
  double energy_wh_;
  double used_wh_{0.0};
};

}  // namespace autodrive::vehicle
