#pragma once
// Tyre lateral slip and force.

#include <algorithm>
#include <cmath>

namespace autodrive::vehicle {

/// Floor on |v_long| in slip_angle_rad so that a tyre moving purely sideways
/// (or not at all) gets a finite slip angle; far below any speed at which the
/// dynamic models are used (LowSpeedBlendParams).
inline constexpr double kMinSlipSpeedMps = 1e-3;

/// Slip angle of a tyre from its velocity in the wheel frame, alpha =
/// -atan(v_lat / |v_long|): positive when the tyre is pushed to its left, valid
/// driving forward and in reverse (the force always opposes lateral sliding).
inline double slip_angle_rad(double v_long_mps, double v_lat_mps) noexcept {
  return -std::atan(v_lat_mps / std::max(std::abs(v_long_mps), kMinSlipSpeedMps));
}

/// Partial derivatives of slip_angle_rad with respect to v_long and v_lat.
inline void slip_angle_gradient(double v_long_mps, double v_lat_mps, double* d_dlong, double* d_dlat) noexcept {
  const double d = std::max(std::abs(v_long_mps), kMinSlipSpeedMps);
  const double sgn = std::abs(v_long_mps) < kMinSlipSpeedMps ? 0.0 : (v_long_mps >= 0.0 ? 1.0 : -1.0);
  const double den = d * d + v_lat_mps * v_lat_mps;
  *d_dlat = -d / den;
  *d_dlong = v_lat_mps * sgn / den;
}

/// Linear tyre of eq. (4) saturated at the friction limit: F = F_max tanh(C alpha
/// / F_max), equal to C alpha for small slip. F_max <= 0 gives 0.
inline double saturated_lateral_force_n(double stiffness_npr, double alpha_rad, double f_max_n) noexcept {
  if (f_max_n <= 0.0) return 0.0;
  return f_max_n * std::tanh(stiffness_npr * alpha_rad / f_max_n);
}

}  // namespace autodrive::vehicle
