#pragma once
// Weight of the dynamic model against the kinematic one (LowSpeedBlendParams).

#include <algorithm>
#include <cmath>

#include "autodrive/vehicle/params.hpp"

namespace autodrive::vehicle {

/// 0 below low_speed, 1 above high_speed, smoothstep in between.
inline double dynamic_weight(const LowSpeedBlendParams& p, double vx_mps) noexcept {
  const double t = std::clamp((std::abs(vx_mps) - p.low_speed_mps) / (p.high_speed_mps - p.low_speed_mps), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

/// d dynamic_weight / d vx.
inline double dynamic_weight_derivative(const LowSpeedBlendParams& p, double vx_mps) noexcept {
  const double span = p.high_speed_mps - p.low_speed_mps;
  const double t = (std::abs(vx_mps) - p.low_speed_mps) / span;
  if (t <= 0.0 || t >= 1.0) return 0.0;
  const double sgn = vx_mps >= 0.0 ? 1.0 : -1.0;
  return 6.0 * t * (1.0 - t) * sgn / span;
}

}  // namespace autodrive::vehicle
