#pragma once
// Actuator command of the e-van: what a controller asks of the EPS, the pedal
// box and the gear selector.

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace autodrive {

enum class Gear : std::uint8_t { kPark = 0, kReverse = 1, kNeutral = 2, kDrive = 3 };

/// +1 for drive, -1 for reverse, 0 for park and neutral.
constexpr int gear_sign(Gear g) noexcept {
  return g == Gear::kDrive ? 1 : (g == Gear::kReverse ? -1 : 0);
}

const char* to_string(Gear g) noexcept;

struct Command {
  double steering_rad{0.0};  ///< road-wheel steering angle, + left
  double pedal_pct{0.0};     ///< accelerator pedal, 0..100 %
  double brake_pct{0.0};     ///< brake pedal, 0..100 %
  Gear gear{Gear::kDrive};

  /// Signed pedal of the paper's MPC (-100..100 %: brake..accelerator).
  double signed_pedal_pct() const noexcept { return pedal_pct - brake_pct; }

  /// Command from a signed pedal (-100..100 %): positive presses the
  /// accelerator, negative the brake; clamped to the pedal range.
  static Command from_signed_pedal(double steering_rad, double signed_pedal_pct, Gear gear) noexcept {
    const double p = std::clamp(signed_pedal_pct, -100.0, 100.0);
    return Command{steering_rad, std::max(p, 0.0), std::max(-p, 0.0), gear};
  }

  bool is_finite() const noexcept {
    return std::isfinite(steering_rad) && std::isfinite(pedal_pct) && std::isfinite(brake_pct);
  }
};

}  // namespace autodrive
