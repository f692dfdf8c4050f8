#pragma once
// A human driver for MANUAL mode: follows a route (a polyline) with a
// pure-pursuit look-ahead, reacts with a delay, moves the wheel and the pedals
// smoothly, and slows down to stop at the route's end (the lot's entrance in
// the paper's integral test).

#include <deque>
#include <vector>

#include "autodrive/core/command.hpp"
#include "autodrive/core/state.hpp"

namespace autodrive::sim {

struct DriverModelConfig {
  double cruise_speed_mps{3.0};
  double lookahead_m{4.0};
  double reaction_time_s{0.3};       ///< commands act this much later
  double steering_smoothing_s{0.4};  ///< first-order smoothing of the wheel
  double speed_gain_pct_per_mps{25.0};
  double stop_decel_mps2{1.0};  ///< how a driver plans the stop at the end
  double arrive_tolerance_m{1.0};
  void validate() const;
};

class DriverModel {
 public:
  /// Throws autodrive::Error for fewer than 2 points or a bad config.
  DriverModel(std::vector<Point2> route, double wheelbase_m, double max_steering_rad, const DriverModelConfig& c = {});

  /// One control step (dt_s apart).
  Command step(const VehicleState& s, double dt_s);
  /// Near the end of the route and (nearly) stopped.
  bool arrived(const VehicleState& s) const noexcept;
  double remaining_m(Point2 p) const noexcept;

 private:
  std::vector<Point2> route_;
  std::vector<double> s_;  ///< arc length at each route point
  double wheelbase_m_;
  double max_steer_;
  DriverModelConfig c_;
  double steer_{0.0};
  std::deque<Command> delay_;
  std::size_t seg_{0};
};

}  // namespace autodrive::sim
