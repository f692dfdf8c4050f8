#pragma once
// Angle helpers. All angles are in radians unless the name says otherwise.

#include <cmath>

namespace autodrive {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kTwoPi = 2.0 * kPi;

constexpr double deg_to_rad(double deg) noexcept {
  return deg * kPi / 180.0;
}
constexpr double rad_to_deg(double rad) noexcept {
  return rad * 180.0 / kPi;
}
constexpr double kph_to_mps(double kph) noexcept {
  return kph / 3.6;
}
constexpr double mps_to_kph(double mps) noexcept {
  return mps * 3.6;
}

/// Wraps an angle to [-pi, pi). Finite input gives finite output.
inline double wrap_angle(double a_rad) noexcept {
  double w = std::fmod(a_rad + kPi, kTwoPi);
  if (w < 0.0) w += kTwoPi;
  return w - kPi;
}

/// Smallest signed difference a - b, in [-pi, pi).
inline double angle_diff(double a_rad, double b_rad) noexcept {
  return wrap_angle(a_rad - b_rad);
}

/// Linear interpolation between two angles along the shorter arc, t in [0, 1].
inline double angle_lerp(double a_rad, double b_rad, double t) noexcept {
  return wrap_angle(a_rad + t * angle_diff(b_rad, a_rad));
}

}  // namespace autodrive
