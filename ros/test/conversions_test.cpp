// The message conversions keep what the stack needs: a path's directions and
// cusps through nav_msgs/Path, poses through quaternions, commands clamped.

#include "conversions.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "autodrive/core/angles.hpp"
#include "autodrive/core/error.hpp"

namespace autodrive::ros_bridge {
namespace {

Path forward_then_reverse() {
  std::vector<Pose2> poses;
  std::vector<Direction> dirs;
  for (int i = 0; i <= 20; ++i) {
    poses.push_back({0.1 * i, 0.0, 0.0});
    dirs.push_back(Direction::kForward);
  }
  for (int i = 1; i <= 30; ++i) {  // back along a left arc of radius 5
    const double a = 0.02 * i;
    poses.push_back({2.0 - 5.0 * std::sin(a), -5.0 * (1.0 - std::cos(a)), a});
    dirs.push_back(Direction::kReverse);
  }
  return Path::from_poses(poses, dirs);
}

TEST(Conversions, APathKeepsItsDirectionsAndCuspThroughNavMsgsPath) {
  const Path p = forward_then_reverse();
  const Path q = to_path(to_msg(p, "map", ros::Time(1.0)));
  ASSERT_EQ(q.size(), p.size());
  EXPECT_EQ(q.cusp_count(), 1u);
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(q[i].direction, p[i].direction) << i;
    EXPECT_NEAR(angle_diff(q[i].pose.yaw_rad, p[i].pose.yaw_rad), 0.0, 1e-12) << i;
  }
}

TEST(Conversions, ADrivePathIsExactAndABrokenOneIsRejectedByName) {
  const Path p = forward_then_reverse();
  autodrive::DrivePath m = to_drive_msg(p, "map", ros::Time(1.0));
  const Path q = to_path(m);
  ASSERT_EQ(q.size(), p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(q[i].direction, p[i].direction);
    EXPECT_EQ(q[i].curvature_1pm, p[i].curvature_1pm);
    EXPECT_EQ(q[i].s_m, p[i].s_m);
  }
  m.curvature_1pm[3] = std::nan("");
  try {
    to_path(m);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("point 3"), std::string::npos) << e.what();
  }
  m.curvature_1pm.pop_back();
  EXPECT_THROW(to_path(m), Error);
}

TEST(Conversions, CommandsFromOutsideAreClampedAndNeverNaN) {
  autodrive::DriveCommand m;
  m.steering_rad = std::nan("");
  m.pedal_pct = 250.0;
  m.brake_pct = std::nan("");
  m.gear = 9;
  const Command c = to_command(m);
  EXPECT_EQ(c.steering_rad, 0.0);
  EXPECT_EQ(c.pedal_pct, 100.0);
  EXPECT_EQ(c.brake_pct, 100.0);  // an unreadable brake brakes
  EXPECT_EQ(c.gear, Gear::kPark);
}

// The search tree and the MPC's prediction as RViz lines in the map frame.
TEST(Conversions, TreeAndPredictionBecomeLinesOfTheirPoints) {
  const ros::Time stamp(12.5);
  const visualization_msgs::Marker tree =
      tree_marker({{{0.0, 0.0}, {1.0, 0.5}}, {{1.0, 0.5}, {2.0, 1.5}}}, "map", stamp);
  EXPECT_EQ(tree.type, visualization_msgs::Marker::LINE_LIST);
  ASSERT_EQ(tree.points.size(), 4u);  // two points per edge
  EXPECT_DOUBLE_EQ(tree.points[3].x, 2.0);
  EXPECT_DOUBLE_EQ(tree.points[3].y, 1.5);
  EXPECT_EQ(tree.header.frame_id, "map");
  EXPECT_EQ(tree.header.stamp, stamp);
  const visualization_msgs::Marker line = prediction_marker({{0.0, 0.0, 0.0}, {0.5, 0.1, 0.2}}, "map", stamp);
  EXPECT_EQ(line.type, visualization_msgs::Marker::LINE_STRIP);
  ASSERT_EQ(line.points.size(), 2u);
  EXPECT_DOUBLE_EQ(line.points[1].x, 0.5);
  EXPECT_EQ(line.ns, "mpc_prediction");
  EXPECT_GT(line.color.a, 0.0f);
}

}  // namespace
}  // namespace autodrive::ros_bridge
