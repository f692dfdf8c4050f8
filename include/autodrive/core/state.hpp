#pragma once
// State of the van as the planner, controller and simulator exchange it.

#include "autodrive/core/pose.hpp"

namespace autodrive {

struct VehicleState {
  Pose2 pose;                  ///< pose of the rear-axle centre in the map frame
  double vx_mps{0.0};          ///< longitudinal velocity, body frame (+ forward)
  double vy_mps{0.0};          ///< lateral velocity of the centre of mass, body frame (+ left)
  double yaw_rate_radps{0.0};  ///< + counter-clockwise
  double steering_rad{0.0};    ///< actual road-wheel steering angle
  double ax_mps2{0.0};         ///< longitudinal acceleration, body frame

  /// Speed of the rear-axle centre, signed by the direction of travel.
  double speed_mps() const noexcept { return vx_mps; }
};

}  // namespace autodrive
