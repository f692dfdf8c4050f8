<?xml version="1.0"?>
<package format="2">
  <name>autodrive</name>
  <version>0.1.0</version>
  <description>Planning, control and simulation of a self-driving, self-parking electric van:
    a ROS-free C++17 core library with thin ROS 1 nodes (sim, planner, controller).</description>
  <maintainer email="autodrive@example.org">autodrive developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>interactive_markers</depend>
  <depend>diagnostic_updater</depend>
  <depend>dynamic_reconfigure</depend>
  <exec_depend>rviz</exec_depend>
  <exec_depend>roslaunch</exec_depend>
  <!-- The core's system libraries (keys Debian's rosdep database lacks are in
       ros/rosdep.yaml) -->
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>libstb-dev</depend>
  <depend>libfcl-dev</depend>
  <depend>octomap</depend>
  <depend>ompl</depend>
  <depend>coinor-libipopt-dev</depend>
  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>

  <export>
    <build_type>catkin</build_type>
  </export>
</package>
