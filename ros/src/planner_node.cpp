// planner: hybrid A* from the van's pose to a parking space of the lot.
// In:  /odom, /select_space (std_msgs/String: a space id), /move_base_simple/goal
//      (RViz's 2D Nav Goal: the free space nearest to the click is selected)
// Out: /map (nav_msgs/OccupancyGrid, latched), /parking_spaces
//      (autodrive/ParkingSpaceArray, latched), /parking_markers, /path
//      (nav_msgs/Path, latched, for RViz), /drive_path (autodrive/DrivePath,
//      latched: with directions and curvature, for the controller), /path_markers (footprints), /planner/goal
//      (geometry_msgs/PoseStamped: the goal reached), /planner/status, /diagnostics
//      ("planner: planning": the last plan's outcome and time, counts).
// Parameters: ~scenario (file: lot, vehicle, planner config, safety margin,
//      parking direction), ~direction (auto|forward|reverse, overrides the scenario's).

#include <limits>
#include <optional>

#include <diagnostic_updater/diagnostic_updater.h>
#include <geometry_msgs/PoseStamped.h>
#include <ros/ros.h>
#include <std_msgs/String.h>

#include "autodrive/core/error.hpp"
#include "autodrive/map/map_io.hpp"
#include "autodrive/sim/scenario.hpp"
#include "autodrive/sim/stack.hpp"

#include "conversions.hpp"
#include "node.hpp"

namespace {

using namespace autodrive;

class PlannerNode {
 public:
  PlannerNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : sc_(sim::load_scenario(ros_bridge::scenario_file(pnh))),
        params_(vehicle::load_vehicle_params(sc_.vehicle_file)),
        lot_(map::load_parking_lot(sc_.lot_file.empty() ? throw Error("~scenario", "the planner needs a lot (map:)")
                                                        : sc_.lot_file)),
        grid_(map::load_map(lot_.map_file)),
        planner_(sc_, params_, grid_) {
    std::string direction;
    if (pnh.getParam("direction", direction) && !direction.empty()) {  // empty: the scenario's
      sc_.target_direction = planning::parse_parking_choice(direction, pnh.resolveName("direction"));
    }
    map_pub_ = nh.advertise<nav_msgs::OccupancyGrid>("map", 1, true);
    spaces_pub_ = nh.advertise<autodrive::ParkingSpaceArray>("parking_spaces", 1, true);
    space_markers_pub_ = nh.advertise<visualization_msgs::MarkerArray>("parking_markers", 1, true);
    path_pub_ = nh.advertise<nav_msgs::Path>("path", 1, true);
    drive_path_pub_ = nh.advertise<autodrive::DrivePath>("drive_path", 1, true);
    path_markers_pub_ = nh.advertise<visualization_msgs::Marker>("path_markers", 1, true);
    goal_pub_ = nh.advertise<geometry_msgs::PoseStamped>("planner/goal", 1, true);
    status_pub_ = nh.advertise<std_msgs::String>("planner/status", 10, true);
    odom_sub_ = nh.subscribe("odom", 5, &PlannerNode::on_odom, this);
    select_sub_ = nh.subscribe("select_space", 5, &PlannerNode::on_select, this);
    goal_sub_ = nh.subscribe("move_base_simple/goal", 5, &PlannerNode::on_click, this);
    const ros::Time now = ros::Time::now();
    map_pub_.publish(ros_bridge::to_msg(grid_, "map", now));
    spaces_pub_.publish(ros_bridge::to_msg(lot_, "map", now));
    space_markers_pub_.publish(ros_bridge::space_markers(lot_, "", "map", now));
    status("ready: select a space (select_space or 2D Nav Goal)");
    diagnostics_.setHardwareID("autodrive van");
    diagnostics_.add("planning", this, &PlannerNode::diagnose);
    diagnostics_timer_ = nh.createTimer(ros::Duration(1.0), [this](const ros::TimerEvent&) { diagnostics_.update(); });
  }

 private:
  void status(const std::string& text) {
    std_msgs::String m;
    m.data = text;
    last_status_ = text;
    status_pub_.publish(m);
    ROS_INFO("planner: %s", text.c_str());
  }

  // Error: the last request found no path (the van has none to follow).
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& d) {
    const bool failed = plans_ > 0 && !last_solved_;
    d.summary(failed ? diagnostic_msgs::DiagnosticStatus::ERROR : diagnostic_msgs::DiagnosticStatus::OK, last_status_);
    d.add("plans", plans_);
    d.add("failed plans", failures_);
    d.add("last planning time [ms]", last_time_ms_);
    d.add("last path length [m]", last_length_m_);
  }

  void on_odom(const nav_msgs::Odometry& o) { pose_ = ros_bridge::to_pose2(o.pose.pose); }

  void on_click(const geometry_msgs::PoseStamped& g) {
    const Point2 p{g.pose.position.x, g.pose.position.y};
    const map::ParkingSpace* best = nullptr;
    double best_d = std::numeric_limits<double>::infinity();
    for (const map::ParkingSpace& s : lot_.spaces) {
      const double d = std::hypot(s.center.x_m - p.x_m, s.center.y_m - p.y_m);
      if (!s.occupied && d < best_d) best = &s, best_d = d;
    }
    if (best == nullptr) return status("no free space in the lot");
    plan_to(best->id);
  }

  void on_select(const std_msgs::String& m) { plan_to(m.data); }

  void plan_to(const std::string& id) {
    if (!pose_) return status("no odometry yet: cannot plan to " + id);
    const map::ParkingSpace* space = nullptr;
    for (const map::ParkingSpace& s : lot_.spaces) {
      if (s.id == id) space = &s;
    }
    if (space == nullptr) return status("unknown parking space '" + id + "'");
    if (space->occupied) return status("space " + id + " is occupied");
    sim::Scenario target = sc_;
    target.target_space = id;
    target.target_pose.reset();
    planning::PlanRequest req;
    req.start = *pose_;
    req.goals = sim::target_goals(target, lot_, params_);
    const sim::MarginPlanner::Outcome planned = planner_.plan(req);
    const planning::PlanResult& r = planned.result;
    ++plans_;
    last_solved_ = r.solved();
    failures_ += !last_solved_;
    last_time_ms_ = planned.time_ms;
    last_length_m_ = last_solved_ ? r.path.length_m() : 0.0;
    const ros::Time now = ros::Time::now();
    space_markers_pub_.publish(ros_bridge::space_markers(lot_, id, "map", now));
    char buf[200];
    std::snprintf(buf, sizeof buf, "%s to %s: %.1f m, %zu cusps, %.1f ms", planning::to_string(r.status), id.c_str(),
                  r.path.length_m(), r.path.cusp_count(), planned.time_ms);
    if (!r.solved()) return status(std::string(buf) + ": " + r.message + planned.note);
    path_pub_.publish(ros_bridge::to_msg(r.path, "map", now));
    drive_path_pub_.publish(ros_bridge::to_drive_msg(r.path, "map", now));
    path_markers_pub_.publish(ros_bridge::footprint_markers(r.path, sim::van_footprint(params_), 2.0, "map", now));
    geometry_msgs::PoseStamped goal;
    goal.header.frame_id = "map";
    goal.header.stamp = now;
    goal.pose = ros_bridge::to_msg(req.goals[static_cast<std::size_t>(r.goal_index)]);
    goal_pub_.publish(goal);
    status(buf + planned.note);
  }

  sim::Scenario sc_;
  vehicle::VehicleParams params_;
  map::ParkingLot lot_;
  map::OccupancyGrid grid_;
  sim::MarginPlanner planner_;
  std::optional<Pose2> pose_;
  ros::Publisher map_pub_, spaces_pub_, space_markers_pub_, path_pub_, drive_path_pub_, path_markers_pub_, goal_pub_,
      status_pub_;
  ros::Subscriber odom_sub_, select_sub_, goal_sub_;
  diagnostic_updater::Updater diagnostics_;
  ros::Timer diagnostics_timer_;
  std::string last_status_;
  int plans_{0}, failures_{0};
  bool last_solved_{false};
  double last_time_ms_{0.0}, last_length_m_{0.0};
};

}  // namespace

int main(int argc, char** argv) {
  return autodrive::ros_bridge::run_node(argc, argv, "planner", [](ros::NodeHandle& nh, ros::NodeHandle& pnh) {
    PlannerNode node(nh, pnh);
    ros::spin();
  });
}
