// rostest: the simulated van and the stack node park the van in the space
// selected through the HMI's topic (/select_space), within the parking
// tolerance, without a collision, within a limit of simulated time. Options:
// the events' sequence against `autodrive run`'s (~expected_events), an
// emergency stop for a named reason (~expect_stop_reason), the handover of a
// scenario whose driver drives first, the CAN gate, diagnostics and a weight
// changed through dynamic_reconfigure.

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <diagnostic_msgs/DiagnosticArray.h>
#include <dynamic_reconfigure/Reconfigure.h>
#include <geometry_msgs/PoseStamped.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <std_msgs/String.h>
#include <visualization_msgs/Marker.h>

#include <autodrive/DriveCommand.h>
#include <autodrive/DrivePath.h>
#include <autodrive/ParkingSpaceArray.h>

#include "conversions.hpp"

namespace {

// The value of one key of a diagnostic status ("" if it has none).
std::string value_of(const diagnostic_msgs::DiagnosticStatus& d, const std::string& key) {
  for (const auto& kv : d.values) {
    if (kv.key == key) return kv.value;
  }
  return "";
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < s.size()) {
    const std::size_t j = s.find(' ', i);
    if (j != i) out.push_back(s.substr(i, j == std::string::npos ? std::string::npos : j - i));
    if (j == std::string::npos) break;
    i = j + 1;
  }
  return out;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : " ") + x;
  return s;
}

// The events that parity compares, in order: the mode changes (with the
// mode), the emergency stops, the plans and re-plans, parked. The same
// tokens as ros_test.sh takes from summary.json of `autodrive run`.
std::vector<std::string> parity_tokens(const std::string& log) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < log.size()) {
    std::size_t j = log.find('\n', i);
    if (j == std::string::npos) j = log.size();
    const std::string line = log.substr(i, j - i);
    i = j + 1;
    if (line.empty()) continue;
    const autodrive::stack::Event e = autodrive::ros_bridge::event_from_line(line);
    if (e.type == "mode") {
      out.push_back("mode:" + e.detail);
    } else if (e.type == "emergency_stop" || e.type == "plan" || e.type == "replan" || e.type == "parked") {
      out.push_back(e.type);
    }
  }
  return out;
}

double yaw_of(const geometry_msgs::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

TEST(ParkThroughRos, SelectingASpaceParksTheVanInIt) {
  ros::NodeHandle nh, pnh("~");
  std::string space = "B05";
  double sim_limit_s = 120.0, tol_m = 0.15, tol_deg = 3.0;
  pnh.param("space", space, space);
  pnh.param("sim_time_limit_s", sim_limit_s, sim_limit_s);
  pnh.param("position_tolerance_m", tol_m, tol_m);
  pnh.param("yaw_tolerance_deg", tol_deg, tol_deg);
  bool expect_tree = false;
  pnh.param("expect_search_tree", expect_tree, expect_tree);
  std::size_t tree_points = 0;
  auto s11 = nh.subscribe<visualization_msgs::Marker>("planner/search_tree", 1,
                                                      [&](const auto& m) { tree_points = m->points.size(); });
  bool wait_for_handover = false;  // a scenario with a driver: select once the driver has stopped at the entrance
  pnh.param("wait_for_handover", wait_for_handover, wait_for_handover);
  // ... or select at once (the stack keeps the space for AUTO) and let the
  // sim's driver set AUTO as they stop (the sim's ~driver_presses_auto).
  bool driver_engages = false;
  pnh.param("driver_engages", driver_engages, driver_engages);
  std_msgs::String msg;
  msg.data = space;
  int min_stops = 0, max_stops = 0;  // emergency stops expected (an obstacle on the way: at least one)
  pnh.param("min_emergency_stops", min_stops, min_stops);
  pnh.param("max_emergency_stops", max_stops, max_stops);

  std::string expected_events;  // parity: the tokens of autodrive run's events (see parity_tokens)
  pnh.param("expected_events", expected_events, expected_events);
  std::string stop_reason;  // an emergency stop whose reason starts with this must happen
  pnh.param("expect_stop_reason", stop_reason, stop_reason);
  bool every_stop_for_reason = false;  // ... and no stop for any other reason
  pnh.param("every_stop_for_reason", every_stop_for_reason, every_stop_for_reason);
  double stops_until_s = 0.0;  // > 0: no stop after this simulated time (a fault's window has ended)
  pnh.param("stops_until_s", stops_until_s, stops_until_s);
  bool check_diagnostics = true, check_reconfigure = true;
  pnh.param("check_diagnostics", check_diagnostics, check_diagnostics);
  pnh.param("check_reconfigure", check_reconfigure, check_reconfigure);
  std::string event_log;  // the stack's, latched: every event line so far
  auto s15 = nh.subscribe<std_msgs::String>("stack/event_log", 2, [&](const auto& m) { event_log = m->data; });
  ros::Publisher set_mode = nh.advertise<std_msgs::String>("hmi/set_mode", 1, true);

  bool expect_gate_auto = false;  // through the CAN bridge: its gate must have engaged
  pnh.param("expect_gate_auto", expect_gate_auto, expect_gate_auto);
  std::vector<std::string> gate_states;
  auto s13 = nh.subscribe<std_msgs::String>("can/gate", 10, [&](const auto& m) { gate_states.push_back(m->data); });
  std::string rig_counts;  // the sim as the rig: what it took from the bus
  auto s14 = nh.subscribe<std_msgs::String>("sim/rig", 2, [&](const auto& m) { rig_counts = m->data; });

  std::optional<autodrive::ParkingSpaceArray> spaces;
  std::optional<geometry_msgs::PoseStamped> goal;
  std::optional<nav_msgs::Odometry> odom;
  std::string mode, status;
  std::vector<std::string> events;
  auto s1 = nh.subscribe<autodrive::ParkingSpaceArray>("parking_spaces", 1, [&](const auto& m) { spaces = *m; });
  auto s2 = nh.subscribe<geometry_msgs::PoseStamped>("planner/goal", 1, [&](const auto& m) { goal = *m; });
  auto s3 = nh.subscribe<nav_msgs::Odometry>("odom", 5, [&](const auto& m) { odom = *m; });
  std::optional<nav_msgs::Odometry> truth;  // where the van is; /odom is the stack's noisy estimate
  auto s8 = nh.subscribe<nav_msgs::Odometry>("sim/truth", 5, [&](const auto& m) { truth = *m; });
  auto s4 = nh.subscribe<autodrive::DriveCommand>("cmd", 5, [&](const auto& m) { mode = m->mode; });
  auto s5 = nh.subscribe<std_msgs::String>("sim/events", 20, [&](const auto& m) { events.push_back(m->data); });
  auto s6 = nh.subscribe<std_msgs::String>("planner/status", 5, [&](const auto& m) { status = m->data; });
  std::map<std::string, diagnostic_msgs::DiagnosticStatus> diagnostics;  // the latest of each name
  auto s7 = nh.subscribe<diagnostic_msgs::DiagnosticArray>("diagnostics", 20, [&](const auto& m) {
    for (const auto& d : m->status) diagnostics[d.name] = d;
  });
  std::string controller_status;
  auto s12 =
      nh.subscribe<std_msgs::String>("controller/status", 5, [&](const auto& m) { controller_status = m->data; });
  std::vector<std::string> stops;
  std::vector<double> stop_times_s;  // simulated time at which each stop arrived
  int paths = 0;
  auto s9 = nh.subscribe<std_msgs::String>("emergency_stop", 20, [&](const auto& m) {
    stops.push_back(m->data);
    stop_times_s.push_back(ros::Time::now().toSec());
  });
  auto s10 = nh.subscribe<autodrive::DrivePath>("drive_path", 5, [&](const auto&) { ++paths; });
  ros::Publisher select = nh.advertise<std_msgs::String>("select_space", 1, true);

  // The planner's latched space list, then the selection (re-sent until a goal comes back).
  const ros::WallTime t0 = ros::WallTime::now();
  while (ros::ok() && (!spaces || !odom) && (ros::WallTime::now() - t0).toSec() < 60.0) {
    ros::spinOnce();
    ros::WallDuration(0.05).sleep();
  }
  ASSERT_TRUE(spaces.has_value()) << "no /parking_spaces from the stack node";
  ASSERT_TRUE(odom.has_value()) << "no /odom from the stack node";
  bool listed = false;
  for (const auto& s : spaces->spaces) listed = listed || s.id == space;
  ASSERT_TRUE(listed) << space << " is not in /parking_spaces";
  if (driver_engages) select.publish(msg);
  if (wait_for_handover) {
    auto handed_over = [&] {
      return std::any_of(events.begin(), events.end(), [](const std::string& e) {
        return autodrive::ros_bridge::event_from_line(e).type == "handover";
      });
    };
    const double manual_s = ros::Time::now().toSec();
    while (ros::ok() && !handed_over() && ros::Time::now().toSec() - manual_s < 60.0) {
      ros::spinOnce();
      ros::WallDuration(0.02).sleep();
    }
    ASSERT_TRUE(handed_over()) << "the driver did not reach the end of the manual route";
    std::printf("handover after %.1f s simulated\n", ros::Time::now().toSec() - manual_s);
  }
  if (!driver_engages) select.publish(msg);
  if (wait_for_handover &&
      !driver_engages) {  // the driver has stopped and the space is picked: AUTO (the driver hands over)
    ros::WallDuration(0.3).sleep();
    std_msgs::String m;
    m.data = "AUTO";
    set_mode.publish(m);
  }
  while (ros::ok() && !goal && (ros::WallTime::now() - t0).toSec() < 90.0) {
    ros::spinOnce();
    ros::WallDuration(0.05).sleep();
  }
  ASSERT_TRUE(goal.has_value()) << "no path to " << space << "; planner status: " << status;
  const bool expect_parked = [&] {
    bool v = true;
    pnh.param("expect_parked", v, v);
    return v;
  }();
  if (expect_tree) {
    for (int i = 0; i < 100 && tree_points == 0; ++i) {
      ros::spinOnce();
      ros::WallDuration(0.05).sleep();
    }
    EXPECT_GT(tree_points, 100u) << "no search tree on /planner/search_tree";
    std::printf("search tree: %zu segments\n", tree_points / 2);
  }

  // Drive until the controller reports PARKED (or the simulated time runs out).
  const double start_s = ros::Time::now().toSec();
  while (ros::ok() && mode != "PARKED" && ros::Time::now().toSec() - start_s < sim_limit_s) {
    ros::spinOnce();
    ros::WallDuration(0.02).sleep();
  }
  ASSERT_TRUE(mode == "PARKED" || !expect_parked)
      << "not parked after " << sim_limit_s << " s of simulated time; controller: " << controller_status
      << "; the van at "
      << (truth ? std::to_string(truth->pose.pose.position.x) + ", " + std::to_string(truth->pose.pose.position.y)
                : std::string("?"))
      << ", the goal at " << goal->pose.position.x << ", " << goal->pose.position.y;
  ros::WallDuration(0.5).sleep();
  ros::spinOnce();
  // The stack's story: the whole log, and the parity with the CLI's.
  std::printf("stack events:\n%s", event_log.c_str());
  const std::vector<std::string> got = parity_tokens(event_log);
  if (!expected_events.empty()) {
    EXPECT_EQ(join(got), expected_events) << "the events through ROS differ from autodrive run's";
    std::printf("parity: %s the events of autodrive run (%zu: %s)\n",
                join(got) == expected_events ? "equal to" : "DIFFERENT FROM", got.size(), join(got).c_str());
  }
  if (!stop_reason.empty()) {
    const std::vector<std::string>& why = stops;
    const bool found =
        std::any_of(why.begin(), why.end(), [&](const std::string& w) { return w.rfind(stop_reason, 0) == 0; });
    EXPECT_TRUE(found) << "no emergency stop for '" << stop_reason << "'";
    std::printf("fault: %s an emergency stop for '%s'\n", found ? "found" : "NO", stop_reason.c_str());
    if (every_stop_for_reason)
      for (const std::string& w : why) EXPECT_EQ(w.rfind(stop_reason, 0), 0u) << "a stop for another reason: " << w;
  }
  if (stops_until_s > 0.0)
    for (std::size_t i = 0; i < stops.size(); ++i)
      EXPECT_LE(stop_times_s[i], stops_until_s) << "a stop after the fault's window: " << stops[i];
  for (const std::string& e : events) EXPECT_EQ(e.find("collision"), std::string::npos) << e;
  if (!expect_parked) {  // a stop, and a new path after it
    EXPECT_GE(static_cast<int>(stops.size()), min_stops);
    EXPECT_GE(paths, 1 + min_stops) << "a stop without a re-plan";
    return;
  }
  ASSERT_TRUE(truth.has_value()) << "no /sim/truth from the sim";
  const auto& p = truth->pose.pose;
  const auto& e = odom->pose.pose;
  const double estimate_off_m = std::hypot(e.position.x - p.position.x, e.position.y - p.position.y);
  EXPECT_GT(estimate_off_m, 0.0) << "/odom is the truth: the sim publishes no estimate";
  EXPECT_LT(estimate_off_m, 0.1) << "/odom is far from the truth";
  const double err_m = std::hypot(p.position.x - goal->pose.position.x, p.position.y - goal->pose.position.y);
  const double err_yaw = std::remainder(yaw_of(p.orientation) - yaw_of(goal->pose.orientation), 2.0 * M_PI);
  EXPECT_LE(err_m, tol_m);
  EXPECT_LE(std::abs(err_yaw) * 180.0 / M_PI, tol_deg);
  EXPECT_LT(std::abs(truth->twist.twist.linear.x), 0.05);
  // Each emergency stop is followed by a new path (the stack's re-plan).
  EXPECT_GE(static_cast<int>(stops.size()), min_stops);
  EXPECT_LE(static_cast<int>(stops.size()), max_stops);
  for (std::size_t i = 0; i < stops.size(); ++i)
    std::printf("emergency stop: %s (at %.2f s)\n", stops[i].c_str(), stop_times_s[i]);
  EXPECT_GE(paths, 1 + static_cast<int>(stops.size())) << "a stop without a re-plan";
  std::printf("parked in %s: %.3f m, %.2f deg from the goal after %.1f s simulated (/odom %.3f m from the truth)\n",
              space.c_str(), err_m, std::abs(err_yaw) * 180.0 / M_PI, ros::Time::now().toSec() - start_s,
              estimate_off_m);

  if (expect_gate_auto) {
    // The drive went through the bridge's gate: it engaged, and the bus carried
    // the frames both ways without a bad one.
    std::string states;
    for (const std::string& g : gate_states) states += " [" + g + "]";
    std::printf("CAN gate:%s\n", states.c_str());
    EXPECT_NE(std::find(gate_states.begin(), gate_states.end(), "AUTO"), gate_states.end()) << states;
    const auto bridge = diagnostics.find("can_bridge: drive-by-wire gate");
    ASSERT_NE(bridge, diagnostics.end()) << "no can_bridge diagnostics";
    EXPECT_EQ(value_of(bridge->second, "rejected frames"), "0");
    EXPECT_GT(std::stod(value_of(bridge->second, "frames sent")), 300.0);
    EXPECT_GT(std::stod(value_of(bridge->second, "frames received")), 1000.0);
    // The rig (the sim) drove the van with what it decoded: command frames taken, none bad, no watchdog trip.
    unsigned long accepted = 0, rejected = 1, trips = 1;
    EXPECT_EQ(
        std::sscanf(rig_counts.c_str(), "accepted %lu, rejected %lu, watchdog trips %lu", &accepted, &rejected, &trips),
        3)
        << "/sim/rig: '" << rig_counts << "'";
    EXPECT_GT(accepted, 300u);
    EXPECT_EQ(rejected, 0u);
    EXPECT_EQ(trips, 0u);
    std::printf("rig: %s\n", rig_counts.c_str());
    std::printf("can_bridge: %s; frames sent %s, received %s\n", bridge->second.message.c_str(),
                value_of(bridge->second, "frames sent").c_str(), value_of(bridge->second, "frames received").c_str());
  }

  if (!check_diagnostics) return;
  // Diagnostics: the stack node's last plan and its control loop at its period.
  const auto planner = diagnostics.find("stack: planning");
  ASSERT_NE(planner, diagnostics.end()) << "no planning diagnostics";
  EXPECT_EQ(planner->second.level, diagnostic_msgs::DiagnosticStatus::OK) << planner->second.message;
  EXPECT_EQ(planner->second.message.rfind("solved to " + space, 0), 0u) << planner->second.message;
  EXPECT_GT(std::stod(value_of(planner->second, "last planning time [ms]")), 0.0);
  const auto control = diagnostics.find("stack: control loop");
  ASSERT_NE(control, diagnostics.end()) << "no control loop diagnostics";
  const diagnostic_msgs::DiagnosticStatus& c = control->second;
  EXPECT_NE(c.level, diagnostic_msgs::DiagnosticStatus::ERROR) << c.message;
  EXPECT_NEAR(std::stod(value_of(c, "control rate [Hz]")), 10.0, 0.5);
  EXPECT_GT(std::stod(value_of(c, "MPC solve median [ms]")), 0.0);
  EXPECT_GT(std::stod(value_of(c, "w_et")), 0.0);
  std::printf(
      "diagnostics: planner '%s' in %s ms; controller '%s' at %s Hz, MPC solve median %s ms, max %s ms, "
      "%s fallbacks in the last %s steps, w_et %s\n",
      planner->second.message.c_str(), value_of(planner->second, "last planning time [ms]").c_str(), c.message.c_str(),
      value_of(c, "control rate [Hz]").c_str(), value_of(c, "MPC solve median [ms]").c_str(),
      value_of(c, "MPC solve max [ms]").c_str(), value_of(c, "fallbacks in window").c_str(),
      value_of(c, "steps in window").c_str(), value_of(c, "w_et").c_str());

  if (!check_reconfigure) return;
  // The MPC's weights at run time (dynamic_reconfigure): the stack's controller takes
  // the new value and says so in its next diagnostics.
  dynamic_reconfigure::Reconfigure srv;
  dynamic_reconfigure::DoubleParameter w_et;
  w_et.name = "w_et";
  w_et.value = 12.5;
  srv.request.config.doubles.push_back(w_et);
  ASSERT_TRUE(ros::service::waitForService("stack/set_parameters", ros::Duration(10.0)));
  ASSERT_TRUE(ros::service::call("stack/set_parameters", srv));
  double echoed = -1.0;
  for (const auto& d : srv.response.config.doubles) {
    if (d.name == "w_et") echoed = d.value;
  }
  EXPECT_DOUBLE_EQ(echoed, 12.5);
  const double asked_s = ros::Time::now().toSec();
  std::string in_use;
  while (ros::ok() && ros::Time::now().toSec() - asked_s < 10.0) {
    ros::spinOnce();
    in_use = value_of(diagnostics["stack: control loop"], "w_et");
    if (!in_use.empty() && std::stod(in_use) == 12.5) break;
    ros::WallDuration(0.05).sleep();
  }
  EXPECT_EQ(std::stod(in_use), 12.5) << "the controller's diagnostics still show w_et " << in_use;
  std::printf("dynamic_reconfigure: w_et 12.5 in use after %.1f s simulated\n", ros::Time::now().toSec() - asked_s);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "park_test");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
