#include <cstdio>
#include <exception>

#include <ros/ros.h>

#include "autodrive/core/error.hpp"

#include "node.hpp"

namespace autodrive::ros_bridge {

int run_node(int argc, char** argv, const std::string& name,
             const std::function<void(ros::NodeHandle&, ros::NodeHandle&)>& body) {
  ros::init(argc, argv, name);
  try {
    ros::NodeHandle nh, pnh("~");
    body(nh, pnh);
  } catch (const std::exception& e) {
    // Also on stderr: rosconsole may not be up when the set-up fails early.
    std::fprintf(stderr, "[FATAL] %s: %s\n", name.c_str(), e.what());
    ROS_FATAL("%s: %s", name.c_str(), e.what());
    return 2;
  }
  return 0;
}

std::string required_string(const ros::NodeHandle& pnh, const std::string& name) {
  std::string v;
  if (!pnh.getParam(name, v) || v.empty()) {
    throw Error(pnh.resolveName(name), "missing parameter (a string is expected)");
  }
  return v;
}

}  // namespace autodrive::ros_bridge
