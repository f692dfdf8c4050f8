#pragma once
// Conversions between the core's value types and ROS messages: the one place
// where both meet (the core never includes ROS).

#include <string>
#include <vector>

#include <geometry_msgs/Pose.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/time.h>
#include <visualization_msgs/MarkerArray.h>

#include <autodrive/DriveCommand.h>
#include <autodrive/DrivePath.h>
#include <autodrive/ParkingSpaceArray.h>

#include "autodrive/collision/footprint.hpp"
#include "autodrive/core/command.hpp"
#include "autodrive/core/path.hpp"
#include "autodrive/core/pose.hpp"
#include "autodrive/core/state.hpp"
#include "autodrive/map/occupancy_grid.hpp"
#include "autodrive/map/parking_lot.hpp"
#include "autodrive/planning/hybrid_astar.hpp"

namespace autodrive::ros_bridge {

geometry_msgs::Pose to_msg(const Pose2& p);
Pose2 to_pose2(const geometry_msgs::Pose& p);

/// nav_msgs/Path has no driving direction: each pose's is recovered from the
/// step arriving at it against its heading (backwards: reverse).
nav_msgs::Path to_msg(const Path& path, const std::string& frame, const ros::Time& stamp);
Path to_path(const nav_msgs::Path& msg);

/// The exact path (directions and the planner's curvature). to_path throws
/// autodrive::Error naming the field when the message is inconsistent (sizes,
/// NaN, arc length decreasing).
autodrive::DrivePath to_drive_msg(const Path& path, const std::string& frame, const ros::Time& stamp);
Path to_path(const autodrive::DrivePath& msg);

/// Occupancy 0 free, 100 occupied, -1 unknown (ROS's convention).
nav_msgs::OccupancyGrid to_msg(const map::OccupancyGrid& grid, const std::string& frame, const ros::Time& stamp);

/// Odometry of the rear axle (REP-105 base_link = rear axle, x forward).
nav_msgs::Odometry to_odometry(const VehicleState& s, const std::string& frame, const std::string& child,
                               const ros::Time& stamp);
/// The state a controller sees: pose and velocities from odometry, the actual
/// steering angle from the vehicle's status.
VehicleState to_state(const nav_msgs::Odometry& odom, double steering_rad);

autodrive::DriveCommand to_msg(const Command& c, const std::string& mode, const ros::Time& stamp);
Command to_command(const autodrive::DriveCommand& msg);

autodrive::ParkingSpaceArray to_msg(const map::ParkingLot& lot, const std::string& frame, const ros::Time& stamp);

/// Spaces as outlines (free green, occupied grey, `selected` orange) with their ids.
visualization_msgs::MarkerArray space_markers(const map::ParkingLot& lot, const std::string& selected,
                                              const std::string& frame, const ros::Time& stamp);
/// The footprint every `every_m` metres along a path.
visualization_msgs::Marker footprint_markers(const Path& path, const collision::Footprint& fp, double every_m,
                                             const std::string& frame, const ros::Time& stamp);
/// A planner search's expansions as grey line segments.
visualization_msgs::Marker tree_marker(const std::vector<planning::TreeEdge>& tree, const std::string& frame,
                                       const ros::Time& stamp);
/// The MPC's predicted poses as a magenta line.
visualization_msgs::Marker prediction_marker(const std::vector<Pose2>& poses, const std::string& frame,
                                             const ros::Time& stamp);

}  // namespace autodrive::ros_bridge
