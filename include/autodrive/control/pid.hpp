#pragma once
// The baseline: a lateral PID on the cross-track error (steering) and a
// longitudinal PID on the speed error (signed pedal), with anti-windup and
// output limits. The lateral gains are normalised by speed so that one set
// of gains holds from parking speed to 80 km/h and in reverse:
//   delta = atan(L kappa) - (L / v^2) (kp e_y + ki int e_y + kd de_y/dt),
// with de_y/dt = v sin(e_psi) (the rear axle's lateral speed). For the
// kinematic error dynamics (e_y'' = v^2 / L (delta - delta_ff)) this places
// the closed loop at e_y'' + kd e_y' + kp e_y + ki int e_y = 0 in both
// directions. The gains and how they were tuned are in config/pid.yaml.
//
// The same controller with the pure-pursuit lateral law (lateral_law:
// pure_pursuit; config/pure_pursuit.yaml) is the second baseline, the one
// people often pick instead of an MPC: steer the rear axle onto a circle
// through the path point a look-ahead distance ahead,
//   delta = atan(2 L sin(alpha) / Ld), Ld = max(min_lookahead, lookahead_time |v|),
// alpha = the bearing of that point from the heading (mirrored in reverse).
// The longitudinal PID is shared.

#include <string>

#include "autodrive/control/controller.hpp"
#include "autodrive/vehicle/params.hpp"

namespace autodrive::control {

enum class LateralLaw { kPid, kPurePursuit };

struct PidConfig {
  LateralLaw lateral_law{LateralLaw::kPid};
  double lookahead_time_s{0.8};  ///< pure pursuit: Ld = max(min_lookahead_m, lookahead_time_s |v|)
  double min_lookahead_m{2.0};
  double lateral_kp{0.2};                 ///< [1/s^2]
  double lateral_ki{0.004};               ///< [1/s^3]
  double lateral_kd{1.25};                ///< [1/s]
  double lateral_integral_limit_ms{1.0};  ///< |int e_y dt| bound [m s]
  double min_schedule_speed_mps{1.0};     ///< v in L / v^2 is at least this
  double speed_kp{25.0};                  ///< [% per m/s]
  double speed_ki{8.0};                   ///< [% per m]
  double speed_integral_limit_pct{40.0};
  double max_steering_rad{0.6};
  double max_steering_rate_radps{0.6};
  double max_pedal_rate_pctps{200.0};
  double dt_s{0.1};

  void validate() const;
};

class PidController final : public Controller {
 public:
  PidController(const vehicle::VehicleParams& vehicle, const PidConfig& config);
  ControlOutput step(const VehicleState& state, const ReferenceTrajectory& reference, double t_s) noexcept override;
  void reset() noexcept override;
  std::string name() const override { return config_.lateral_law == LateralLaw::kPid ? "pid" : "pure_pursuit"; }
  const PidConfig& config() const noexcept { return config_; }

 private:
  vehicle::VehicleParams vehicle_;
  PidConfig config_;
  Tracking tracking_;
  double pure_pursuit_steering(const VehicleState& state, const ReferenceTrajectory& reference) const noexcept;
  double lateral_integral_{0.0};
  double speed_integral_{0.0};
  Command previous_{};
};

}  // namespace autodrive::control
