// The message conversions keep what the stack needs: a path's directions and
// cusps through nav_msgs/Path, poses through quaternions, commands clamped,
// the motion sensors' fields, scans, the event lines, the keep-out markers.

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

// The spaces' markers carry the keep-out zones of every space but the target
// (two triangles each), and none when the lot allows crossing.
TEST(Conversions, TheSpaceMarkersDrawTheKeepOutZones) {
  map::ParkingLot lot;
  for (int i = 0; i < 3; ++i) {
    map::ParkingSpace s;
    s.id = "S" + std::to_string(i);
    s.center = {2.5 * i, 0.0, M_PI / 2};
    lot.spaces.push_back(s);
  }
  auto zones = [](const visualization_msgs::MarkerArray& a) {
    for (const auto& m : a.markers) {
      if (m.ns == "keep_out") return m;
    }
    return visualization_msgs::Marker{};
  };
  const visualization_msgs::Marker m = zones(space_markers(lot, "S1", "map", ros::Time(1.0)));
  EXPECT_EQ(m.type, visualization_msgs::Marker::TRIANGLE_LIST);
  EXPECT_EQ(m.points.size(), 2u * 2u * 3u);  // S0 and S2
  lot.space_crossing = map::SpaceCrossing::kAllow;
  EXPECT_EQ(zones(space_markers(lot, "S1", "map", ros::Time(1.0))).action, visualization_msgs::Marker::DELETE);
}

TEST(Conversions, AStackEventIsOneLineAndReadsBack) {
  const stack::Event e{19.9, "emergency_stop", "path blocked 2.6 m ahead (pose 14.38, 10.44) at 1.99 m/s"};
  const std::string line = to_line(e);
  EXPECT_EQ(line, "19.90 emergency_stop path blocked 2.6 m ahead (pose 14.38, 10.44) at 1.99 m/s");
  const stack::Event back = event_from_line(line);
  EXPECT_DOUBLE_EQ(back.t_s, 19.9);
  EXPECT_EQ(back.type, e.type);
  EXPECT_EQ(back.detail, e.detail);
  EXPECT_EQ(to_line({44.1, "parked", ""}), "44.10 parked");  // no detail: no trailing space
  EXPECT_EQ(event_from_line("44.10 parked").detail, "");
  EXPECT_THROW(event_from_line("parked"), Error);
  EXPECT_THROW(event_from_line("x1 parked"), Error);
}

TEST(Conversions, MotionSensorsGiveTheStacksMeasurements) {
  VehicleState truth;
  truth.vx_mps = 1.5;
  truth.vy_mps = 0.08;
  truth.yaw_rate_radps = 0.2;
  truth.ax_mps2 = -0.4;
  const double lr_m = 1.4;
  const double lateral = truth.vy_mps - lr_m * truth.yaw_rate_radps;  // the rear axle's
  const nav_msgs::Odometry wheels = to_wheel_odometry(1.49, 0.21, lateral, ros::Time(3.2));
  const sensor_msgs::Imu imu = to_imu(truth, ros::Time(3.2));
  const stack::Measurements m = to_measurements(wheels, &imu, 0.12, lr_m);
  EXPECT_DOUBLE_EQ(m.t_s, 3.2);
  EXPECT_DOUBLE_EQ(m.speed_mps, 1.49);
  EXPECT_DOUBLE_EQ(m.yaw_rate_radps, 0.21);  // the wheels' (dead reckoning)
  EXPECT_DOUBLE_EQ(m.lateral_mps, lateral);
  EXPECT_DOUBLE_EQ(m.motion.yaw_rate_radps, 0.2);  // the IMU's (the controller)
  EXPECT_NEAR(m.motion.vy_mps, truth.vy_mps, 1e-12);
  EXPECT_DOUBLE_EQ(m.motion.ax_mps2, -0.4);
  EXPECT_DOUBLE_EQ(m.motion.steering_rad, 0.12);
  EXPECT_FALSE(m.gps.has_value());
  EXPECT_TRUE(m.scans.empty());
}

TEST(Conversions, AScanKeepsItsHitsAndTakesTheGivenOrigin) {
  stack::Scan s;
  s.origin = {1.0, 2.0};
  s.hits = {{3.0, 4.0}, {5.5, -1.25}};
  const stack::Scan back = to_scan(to_cloud(s, "map", ros::Time(1.0)), {7.0, 8.0});
  ASSERT_EQ(back.hits.size(), 2u);
  EXPECT_FLOAT_EQ(static_cast<float>(back.hits[1].x_m), 5.5f);
  EXPECT_FLOAT_EQ(static_cast<float>(back.hits[1].y_m), -1.25f);
  EXPECT_DOUBLE_EQ(back.origin.x_m, 7.0);
  EXPECT_TRUE(to_scan(to_cloud(stack::Scan{}, "map", ros::Time(1.0)), {0.0, 0.0}).hits.empty());
}

}  // namespace
}  // namespace autodrive::ros_bridge
