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
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/PointCloud2.h>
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
#include "autodrive/stack/measurements.hpp"
#include "autodrive/stack/supervisor.hpp"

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

/// The van's own motion sensors as the sim publishes them and the stack node
/// reads them, once per control period, stamped with the sample's time:
/// wheel odometry (nav_msgs/Odometry, /vehicle/odometry; pose unused):
///   twist.linear.x the wheel speed [m/s, signed by the direction of travel],
///   twist.angular.z the yaw rate the wheels give [rad/s] (dead reckoning),
///   twist.linear.y the rear axle's lateral velocity from the IMU [m/s];
/// the IMU (sensor_msgs/Imu, /vehicle/imu, frame base_link):
///   angular_velocity.z the yaw rate [rad/s], linear_acceleration.x the
///   longitudinal acceleration [m/s^2], linear_acceleration.y unused.
nav_msgs::Odometry to_wheel_odometry(double speed_mps, double yaw_rate_radps, double lateral_mps,
                                     const ros::Time& stamp);
sensor_msgs::Imu to_imu(const VehicleState& s, const ros::Time& stamp);
/// Measurements of one control step from those two and the EPS's measured
/// angle (/vehicle/status): t_s, speed, yaw rate, lateral velocity, and the
/// motion the controller is given (vy = lateral + lr * yaw rate, with the
/// van's lr_m; the IMU's yaw rate and ax; the measured steering). Without an
/// IMU message the wheels' yaw rate stands in and ax is 0. No GPS, no scans.
stack::Measurements to_measurements(const nav_msgs::Odometry& wheels, const sensor_msgs::Imu* imu, double steering_rad,
                                    double lr_m);

/// A range sensor's returns as a point cloud in `frame` (x, y; z = 0.5 m) and back:
/// the scan's origin is not in the cloud; the reader gives it.
sensor_msgs::PointCloud2 to_cloud(const stack::Scan& scan, const std::string& frame, const ros::Time& stamp);
stack::Scan to_scan(const sensor_msgs::PointCloud2& cloud, const Point2& origin);

/// A stack event as one line of /stack/events: "<t_s, 2 decimals> <type>[ <detail>]",
/// e.g. "19.90 emergency_stop path blocked 2.6 m ahead (pose 14.38, 10.44) at 1.99 m/s";
/// the type has no spaces. from_line reads it back (throws autodrive::Error if malformed).
std::string to_line(const stack::Event& e);
stack::Event event_from_line(const std::string& line);

autodrive::DriveCommand to_msg(const Command& c, const std::string& mode, const ros::Time& stamp);
Command to_command(const autodrive::DriveCommand& msg);

autodrive::ParkingSpaceArray to_msg(const map::ParkingLot& lot, const std::string& frame, const ros::Time& stamp);

/// Spaces as outlines (free green, occupied grey, `selected` orange) with their
/// ids, and the keep-out zones of every space but `selected` (map/keep_out.hpp).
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
