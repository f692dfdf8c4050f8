#include "autodrive/sim/driver_model.hpp"

#include <algorithm>
#include <cmath>

#include "autodrive/core/error.hpp"
#include "autodrive/core/validate.hpp"

namespace autodrive::sim {

void DriverModelConfig::validate() const {
  require::positive(cruise_speed_mps, "driver.cruise_speed_mps");
  require::positive(lookahead_m, "driver.lookahead_m");
  require::non_negative(reaction_time_s, "driver.reaction_time_s");
  require::positive(steering_smoothing_s, "driver.steering_smoothing_s");
  require::positive(speed_gain_pct_per_mps, "driver.speed_gain_pct_per_mps");
  require::positive(stop_decel_mps2, "driver.stop_decel_mps2");
  require::positive(arrive_tolerance_m, "driver.arrive_tolerance_m");
}

DriverModel::DriverModel(std::vector<Point2> route, double wheelbase_m, double max_steering_rad,
                         const DriverModelConfig& c)
    : route_(std::move(route)), wheelbase_m_(wheelbase_m), max_steer_(max_steering_rad), c_(c) {
  c_.validate();
  if (route_.size() < 2) throw Error("manual.route", "needs at least 2 points");
  s_.push_back(0.0);
  for (std::size_t i = 1; i < route_.size(); ++i) s_.push_back(s_.back() + distance(route_[i - 1], route_[i]));
  if (s_.back() <= 0.0) throw Error("manual.route", "has zero length");
}

double DriverModel::remaining_m(Point2 p) const noexcept {
  // Projection onto the nearest segment from the current one on.
  double best_d = 1e18, best_s = 0.0;
  for (std::size_t i = seg_; i + 1 < route_.size(); ++i) {
    const Point2 a = route_[i], b = route_[i + 1];
    const double ex = b.x_m - a.x_m, ey = b.y_m - a.y_m, l2 = ex * ex + ey * ey;
    const double t = l2 > 0.0 ? std::clamp(((p.x_m - a.x_m) * ex + (p.y_m - a.y_m) * ey) / l2, 0.0, 1.0) : 0.0;
    const Point2 q{a.x_m + t * ex, a.y_m + t * ey};
    const double d = distance(p, q);
    if (d < best_d) {
      best_d = d;
      best_s = s_[i] + t * std::sqrt(l2);
    }
  }
  return std::max(0.0, s_.back() - best_s);
}

bool DriverModel::arrived(const VehicleState& s) const noexcept {
  return distance(s.pose.position(), route_.back()) <= c_.arrive_tolerance_m && std::abs(s.vx_mps) < 0.1;
}

Command DriverModel::step(const VehicleState& s, double dt_s) {
  const Point2 p = s.pose.position();
  // Advance the segment the driver is on.
  while (seg_ + 2 < route_.size() && distance(p, route_[seg_ + 1]) < c_.lookahead_m) ++seg_;
  // Look-ahead point: on the route, lookahead_m beyond the projection.
  const double rem = remaining_m(p);
  const double target_s = std::min(s_.back(), s_.back() - rem + c_.lookahead_m);
  Point2 goal = route_.back();
  for (std::size_t i = 0; i + 1 < route_.size(); ++i) {
    if (target_s <= s_[i + 1]) {
      const double t = (target_s - s_[i]) / std::max(1e-9, s_[i + 1] - s_[i]);
      goal = {route_[i].x_m + t * (route_[i + 1].x_m - route_[i].x_m),
              route_[i].y_m + t * (route_[i + 1].y_m - route_[i].y_m)};
      break;
    }
  }
  const Point2 local = s.pose.inverse_transform(goal);
  const double ld2 = std::max(1e-6, local.x_m * local.x_m + local.y_m * local.y_m);
  const double want = std::clamp(std::atan(2.0 * wheelbase_m_ * local.y_m / ld2), -max_steer_, max_steer_);
  steer_ += (want - steer_) * std::min(1.0, dt_s / c_.steering_smoothing_s);

  // Speed: cruise, braking early enough to stop at the end.
  const double v_ref = std::min(c_.cruise_speed_mps, std::sqrt(2.0 * c_.stop_decel_mps2 * std::max(0.0, rem - 0.3)));
  const double e = v_ref - s.vx_mps;
  Command cmd =
      Command::from_signed_pedal(steer_, std::clamp(c_.speed_gain_pct_per_mps * e, -60.0, 60.0), Gear::kDrive);
  if (rem < 0.3 && std::abs(s.vx_mps) < 0.3) cmd = Command{steer_, 0.0, 40.0, Gear::kDrive};  // hold it there

  // Reaction delay: what the driver decided reaction_time_s ago acts now.
  delay_.push_back(cmd);
  const std::size_t lag = static_cast<std::size_t>(std::lround(c_.reaction_time_s / dt_s));
  if (delay_.size() <= lag) return Command{0.0, 0.0, 30.0, Gear::kDrive};  // still reacting: foot on the brake
  const Command out = delay_.front();
  delay_.pop_front();
  return out;
}

}  // namespace autodrive::sim
