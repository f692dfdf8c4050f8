#pragma once
// What the van's sensors give the stack each control step.

#include <optional>
#include <vector>

#include "autodrive/core/pose.hpp"
#include "autodrive/core/state.hpp"

namespace autodrive::stack {

/// A range sensor's returns (lidar, radar) in the map frame.
struct Scan {
  Point2 origin;             ///< sensor position in the map frame
  std::vector<Point2> hits;  ///< returns (map frame)
};

struct Measurements {
  double t_s{0.0};
  double speed_mps{0.0};       ///< wheel odometry, signed by the direction of travel
  double yaw_rate_radps{0.0};  ///< wheel odometry (dead reckoning)
  double lateral_mps{0.0};     ///< lateral velocity of the rear axle (IMU)
  /// The body's motion as the controller is given it (IMU, the EPS's angle
  /// sensor): vy, yaw rate, steering angle, ax. Its pose and vx are ignored:
  /// the stack's estimate and speed_mps replace them.
  VehicleState motion;
  std::optional<Pose2> gps;  ///< a fix taken this step
  std::vector<Scan> scans;   ///< this step's lidar and radar scans
  /// The driver hands over this step (MANUAL -> AUTO: the HMI's request, the
  /// gate engaged): the stack plans from its estimate and drives.
  bool handover{false};
};

}  // namespace autodrive::stack
