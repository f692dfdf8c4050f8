#include "autodrive/control/pid.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "autodrive/core/validate.hpp"
#include "autodrive/vehicle/longitudinal.hpp"
#include "autodrive/vehicle/powertrain.hpp"

namespace autodrive::control {

void PidConfig::validate() const {
  require::non_negative(lateral_kp, "pid.lateral_kp");
  require::non_negative(lateral_ki, "pid.lateral_ki");
  require::non_negative(lateral_kd, "pid.lateral_kd");
  require::non_negative(lateral_integral_limit_ms, "pid.lateral_integral_limit_ms");
  require::positive(min_schedule_speed_mps, "pid.min_schedule_speed_mps");
  require::non_negative(speed_kp, "pid.speed_kp");
  require::non_negative(speed_ki, "pid.speed_ki");
  require::non_negative(speed_integral_limit_pct, "pid.speed_integral_limit_pct");
  require::in_range(max_steering_rad, 0.01, 1.2, "pid.max_steering_rad");
  require::positive(max_steering_rate_radps, "pid.max_steering_rate_radps");
  require::positive(max_pedal_rate_pctps, "pid.max_pedal_rate_pctps");
  require::in_range(dt_s, 0.005, 1.0, "pid.dt_s");
  require::positive(lookahead_time_s, "pid.lookahead_time_s");
  require::positive(min_lookahead_m, "pid.min_lookahead_m");
}

PidController::PidController(const vehicle::VehicleParams& vehicle, const PidConfig& config)
    : vehicle_(vehicle), config_(config) {
  vehicle_.validate();
  config_.validate();
}

void PidController::reset() noexcept {
  tracking_ = Tracking{};
  lateral_integral_ = 0.0;
  speed_integral_ = 0.0;
  previous_ = Command{};
}

double PidController::pure_pursuit_steering(const VehicleState& state,
                                            const ReferenceTrajectory& reference) const noexcept {
  const Path& path = reference.path();
  const double ld = std::max(config_.min_lookahead_m, config_.lookahead_time_s * std::abs(state.vx_mps));
  // The look-ahead point along the path, not past the end of this segment (a cusp).
  const double s_end = tracking_.s_m + tracking_.remaining_in_segment_m;
  const Point2 target = path.interpolate(std::min(tracking_.s_m + ld, s_end)).pose.position();
  const double sigma = direction_sign(path[tracking_.index].direction);
  const double travel_heading = state.pose.yaw_rad + (sigma > 0.0 ? 0.0 : M_PI);
  const double dx = target.x_m - state.pose.x_m, dy = target.y_m - state.pose.y_m;
  const double dist = std::max(std::hypot(dx, dy), 1e-3);
  const double alpha = std::atan2(dy, dx) - travel_heading;
  // In reverse the rear axle's curve turns the other way for the same steering.
  return sigma * std::atan(2.0 * vehicle_.geometry.wheelbase_m * std::sin(alpha) / std::max(dist, ld));
}

ControlOutput PidController::step(const VehicleState& state, const ReferenceTrajectory& reference, double) noexcept {
  const auto t0 = std::chrono::steady_clock::now();
  ControlOutput out;
  tracking_ = reference.track(state, tracking_);
  out.tracking = tracking_;
  const std::vector<ReferencePoint> win = reference.window(tracking_, 1, config_.dt_s);
  const ReferencePoint& ref = win.front();
  const Gear gear = ref.direction == Direction::kForward ? Gear::kDrive : Gear::kReverse;
  const double dt = config_.dt_s, L = vehicle_.geometry.wheelbase_m;
  if (tracking_.finished) {
    out.status = ControlStatus::kFinished;
    out.command = Command{state.steering_rad, 0.0, 30.0, gear};
    previous_ = out.command;
    return out;
  }
  if (const auto delta = reference.steer_before_moving(tracking_, state)) {
    out.command = Command{*delta, 0.0, 30.0, gear};  // held on the brake; the EPS turns the wheel
    previous_ = out.command;
    return out;
  }

  // Lateral.
  const double e_y = tracking_.cross_track_m, e_psi = tracking_.heading_error_rad;
  const double v = state.vx_mps;
  const double v_sched = std::max(std::abs(v), config_.min_schedule_speed_mps);
  const double e_y_rate = v * std::sin(e_psi);
  const double delta_ff = std::atan(L * ref.steering_curvature_1pm);
  const double lim = config_.max_steering_rad;
  double delta_unsat =
      config_.lateral_law == LateralLaw::kPurePursuit
          ? pure_pursuit_steering(state, reference)
          : delta_ff - (L / (v_sched * v_sched)) * (config_.lateral_kp * e_y + config_.lateral_ki * lateral_integral_ +
                                                    config_.lateral_kd * e_y_rate);
  // Anti-windup: integrate only while the output is not saturated.
  if (config_.lateral_law == LateralLaw::kPid && std::abs(delta_unsat) < lim) {
    lateral_integral_ =
        std::clamp(lateral_integral_ + e_y * dt, -config_.lateral_integral_limit_ms, config_.lateral_integral_limit_ms);
  }
  double delta = std::clamp(delta_unsat, -lim, lim);
  const double step = config_.max_steering_rate_radps * dt;
  delta = std::clamp(delta, previous_.steering_rad - step, previous_.steering_rad + step);

  // Longitudinal: speed error in the direction of travel, with a feed-forward
  // for the resistance to motion at the reference speed.
  const double sigma = direction_sign(ref.direction);
  const double e_v = sigma * (ref.v_mps - v);
  const double accel_per_pct = vehicle::Powertrain(vehicle_).accel_per_pedal_pct(std::abs(ref.v_mps));
  const double ff = std::abs(vehicle::resistance_force_n(vehicle_, ref.v_mps)) / vehicle_.inertia.mass_kg /
                    std::max(accel_per_pct, 1e-6);
  const double p_unsat = ff + config_.speed_kp * e_v + config_.speed_ki * speed_integral_;
  if (std::abs(p_unsat) < 100.0) {
    speed_integral_ =
        std::clamp(speed_integral_ + e_v * dt, -config_.speed_integral_limit_pct / std::max(config_.speed_ki, 1e-9),
                   config_.speed_integral_limit_pct / std::max(config_.speed_ki, 1e-9));
  }
  double p = std::clamp(p_unsat, -100.0, 100.0);
  const double pstep = config_.max_pedal_rate_pctps * dt;
  p = std::clamp(p, previous_.signed_pedal_pct() - pstep, previous_.signed_pedal_pct() + pstep);

  out.command = Command::from_signed_pedal(delta, p, gear);
  if (!out.command.is_finite()) {
    out.command = Command{0.0, 0.0, 30.0, gear};
    out.status = ControlStatus::kStopping;
  }
  previous_ = out.command;
  out.compute_time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace autodrive::control
