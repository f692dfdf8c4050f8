#pragma once
// The van's pose estimate from its sensors: dead reckoning with wheel
// odometry, corrected by GPS fixes that pass a gate.

#include <cmath>

#include "autodrive/core/angles.hpp"
#include "autodrive/core/types.hpp"
#include "autodrive/stack/config.hpp"

namespace autodrive::stack {

/// Pose estimate of the rear axle: dead reckoning with odometry (speed and
/// yaw rate, trapezoidal over the step) and the rear axle's lateral velocity
/// v_y - l_r psi_dot (the velocity state the controller is given too; on the
/// van an IMU supplies it), corrected towards each GPS fix by fixed gains (a
/// steady-state Kalman filter, LocalizerConfig). A fix
/// farther from the estimate than SafetyConfig::gps_gate_m (growing by
/// gps_gate_growth_mps per second without an accepted fix) is rejected; the
/// van is localised while its last accepted fix is at most
/// localization_timeout_s old.
class Localizer {
 public:
  struct FixOutcome {
    bool accepted{false};
    double offset_m{0.0};  ///< of the fix from the estimate before the correction
    double gate_m{0.0};
  };

  Localizer(const Pose2& start, const LocalizerConfig& gains, const SafetyConfig& safety, double t0_s = 0.0) noexcept
      : pose_(start),
        position_gain_(gains.position_gain),
        yaw_gain_(gains.yaw_gain),
        gate_m_(safety.gps_gate_m),
        gate_growth_mps_(safety.gps_gate_growth_mps),
        timeout_s_(safety.localization_timeout_s),
        last_fix_s_(t0_s) {}

  void predict(double speed_mps, double lateral_mps, double yaw_rate_radps, double dt_s) noexcept {
    if (!have_last_) {
      last_speed_ = speed_mps;
      last_lateral_ = lateral_mps;
      last_yaw_rate_ = yaw_rate_radps;
    }
    const double v = 0.5 * (speed_mps + last_speed_), vl = 0.5 * (lateral_mps + last_lateral_);
    const double r = 0.5 * (yaw_rate_radps + last_yaw_rate_);
    const double mid = pose_.yaw_rad + 0.5 * r * dt_s;
    pose_.x_m += (v * std::cos(mid) - vl * std::sin(mid)) * dt_s;
    pose_.y_m += (v * std::sin(mid) + vl * std::cos(mid)) * dt_s;
    pose_.yaw_rad = wrap_angle(pose_.yaw_rad + r * dt_s);
    last_speed_ = speed_mps;
    last_lateral_ = lateral_mps;
    last_yaw_rate_ = yaw_rate_radps;
    have_last_ = true;
  }

  /// A GPS fix at time t: corrects the estimate if it passes the gate.
  FixOutcome offer_fix(double t_s, const Pose2& fix) noexcept {
    FixOutcome o;
    o.gate_m = gate_m_ + gate_growth_mps_ * (t_s - last_fix_s_);
    o.offset_m = std::hypot(fix.x_m - pose_.x_m, fix.y_m - pose_.y_m);
    o.accepted = o.offset_m <= o.gate_m;
    if (o.accepted) {
      pose_.x_m += position_gain_ * (fix.x_m - pose_.x_m);
      pose_.y_m += position_gain_ * (fix.y_m - pose_.y_m);
      pose_.yaw_rad = wrap_angle(pose_.yaw_rad + yaw_gain_ * angle_diff(fix.yaw_rad, pose_.yaw_rad));
      last_fix_s_ = t_s;
    }
    return o;
  }

  const Pose2& pose() const noexcept { return pose_; }
  double last_fix_s() const noexcept { return last_fix_s_; }
  bool localized(double t_s) const noexcept { return t_s - last_fix_s_ <= timeout_s_; }

 private:
  Pose2 pose_;
  double position_gain_, yaw_gain_, gate_m_, gate_growth_mps_, timeout_s_;
  double last_fix_s_;
  double last_speed_{0.0}, last_lateral_{0.0}, last_yaw_rate_{0.0};
  bool have_last_{false};
};

}  // namespace autodrive::stack
