#pragma once
// Tyre lateral slip and force.

#include <algorithm>
#include <cmath>
#include <limits>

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

/// d/dalpha of saturated_lateral_force_n.
inline double saturated_lateral_slope_npr(double stiffness_npr, double alpha_rad, double f_max_n) noexcept {
  if (f_max_n <= 0.0) return 0.0;
  const double t = std::tanh(stiffness_npr * alpha_rad / f_max_n);
  return stiffness_npr * (1.0 - t * t);
}

/// The two tyres of one axle lumped for a bicycle model: each has half the
/// axle's cornering stiffness and saturates at its own limit (its normal load
/// times mu, less on the inner wheel of a turn), as in FourWheelModel. With
/// `linear` the axle is eq. (4) of the seed paper, F = C alpha.
struct AxleTyres {
  double stiffness_npr{0.0};  ///< both tyres together
  double f_max_left_n{0.0};
  double f_max_right_n{0.0};
  bool linear{true};

  static AxleTyres linear_axle(double stiffness_npr) noexcept { return {stiffness_npr, 0.0, 0.0, true}; }
  double force_n(double alpha_rad) const noexcept {
    if (linear) return stiffness_npr * alpha_rad;
    return saturated_lateral_force_n(0.5 * stiffness_npr, alpha_rad, f_max_left_n) +
           saturated_lateral_force_n(0.5 * stiffness_npr, alpha_rad, f_max_right_n);
  }
  double slope_npr(double alpha_rad) const noexcept {
    if (linear) return stiffness_npr;
    return saturated_lateral_slope_npr(0.5 * stiffness_npr, alpha_rad, f_max_left_n) +
           saturated_lateral_slope_npr(0.5 * stiffness_npr, alpha_rad, f_max_right_n);
  }
  /// The largest force the axle can give (the sum of its limits); infinite when linear.
  double capacity_n() const noexcept {
    return linear ? std::numeric_limits<double>::infinity()
                  : std::max(f_max_left_n, 0.0) + std::max(f_max_right_n, 0.0);
  }
  /// The slip angle at which the axle gives `force_n`, |force| clamped to 95 %
  /// of the capacity (bisection on the monotone force curve).
  double slip_for_force_rad(double force_n) const noexcept {
    if (stiffness_npr <= 0.0) return 0.0;
    if (linear) return force_n / stiffness_npr;
    const double f = std::clamp(force_n, -0.95 * capacity_n(), 0.95 * capacity_n());
    double lo = -1.5, hi = 1.5;  // the force is at its limit long before 1.5 rad
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (lo + hi);
      (this->force_n(mid) < f ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  }
};

}  // namespace autodrive::vehicle
