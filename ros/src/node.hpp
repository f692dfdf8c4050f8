#pragma once
// What every autodrive node shares: start-up with the error policy (a bad
// parameter or file is one clear fatal message and exit code 2, never a
// crash), and parameter access that names the missing parameter.

#include <functional>
#include <string>

#include <ros/node_handle.h>

namespace autodrive::ros_bridge {

/// ros::init, then body(nh, private nh); catches autodrive::Error and other
/// exceptions from the set-up, logs them with ROS_FATAL and returns 2.
int run_node(int argc, char** argv, const std::string& name,
             const std::function<void(ros::NodeHandle&, ros::NodeHandle&)>& body);

/// A parameter that must be given (throws autodrive::Error naming it).
std::string required_string(const ros::NodeHandle& pnh, const std::string& name);

}  // namespace autodrive::ros_bridge
