#pragma once
// Longitudinal dynamics of the seed paper, eq. (6)-(8).

#include "autodrive/vehicle/params.hpp"

namespace autodrive::vehicle {

/// Normal load on one tyre of each axle [N].
struct WheelLoads {
  double front_n{0.0};
  double rear_n{0.0};
};

/// Eq. (6)-(7): per-tyre normal loads with longitudinal load transfer from
/// acceleration and aerodynamic drag, on a grade. The paper prints m h_m v_x in
/// the transfer term; dimensionally and physically it is m h_m dv_x/dt (the
/// acceleration), which is what we use. We also keep the grade's own transfer
/// m g h_m sin(theta), which the paper drops. Whatever the inputs,
/// 2 (N_f + N_r) = m g cos(theta).
WheelLoads wheel_loads(const VehicleParams& p, double vx_mps, double ax_mps2) noexcept;

/// Quasi-static lateral load transfer per wheel at lateral acceleration
/// `ay_mps2`, the roll moment m a_y h_m shared equally by the two axles: the
/// outer wheels gain it and the inner lose it (left wheels lose it for a_y > 0).
WheelLoads lateral_load_transfer(const VehicleParams& p, double ay_mps2) noexcept;

/// Regularised sign(v): clamp(v / standstill_speed, -1, 1).
double motion_sign(const VehicleParams& p, double vx_mps) noexcept;

/// d motion_sign / d vx.
double motion_sign_derivative(const VehicleParams& p, double vx_mps) noexcept;

/// Eq. (8): resistance to motion [N], positive opposing forward motion:
/// m g sin(theta) + 1/2 rho C_d A_f v|v| + C_t m g cos(theta) sign(v).
double resistance_force_n(const VehicleParams& p, double vx_mps) noexcept;

/// d resistance_force_n / d vx.
double resistance_force_derivative(const VehicleParams& p, double vx_mps) noexcept;

/// Eq. (8) solved for the acceleration: dv_x/dt = (F_x - resistance) / m.
double longitudinal_accel_mps2(const VehicleParams& p, double traction_force_n, double vx_mps) noexcept;

}  // namespace autodrive::vehicle
