// planner: hybrid A* from the van's pose to a parking space of the lot, and
// the path's watch: what the sensors see goes into the obstacle layer
// (stack::Perception) and the planner's map; a path blocked within the stopping
// distance is an emergency stop (/emergency_stop), then, stopped for
// safety.resume_delay_s, a re-plan (farther ahead too: a stop, then a re-plan);
// standing still for 3 s outside the scenario's parking tolerance (stalled
// beside the goal, or stopped off it), a new plan from there, at most 3 times.
// A space selected before the first odometry is planned when it comes.
// In:  /odom, /select_space (std_msgs/String: a space id), /move_base_simple/goal
//      (RViz's 2D Nav Goal: the free space nearest to the click is selected),
//      /lidar/points, /radar/points (sensor_msgs/PointCloud2, map frame; the
//      sensors' origins from the scenario's mounts on the /odom pose)
// Out: /map (nav_msgs/OccupancyGrid, latched), /parking_spaces
//      (autodrive/ParkingSpaceArray, latched), /parking_markers, /path
//      (nav_msgs/Path, latched, for RViz), /drive_path (autodrive/DrivePath,
//      latched: with directions and curvature, for the controller), /path_markers (footprints), /planner/goal
//      (geometry_msgs/PoseStamped: the goal reached), /planner/status, /emergency_stop
//      (std_msgs/String: why; the controller brakes until the next path), /planner/events,
//      /diagnostics
//      ("planner: planning": the last plan's outcome and time, counts).
// Parameters: ~scenario (file: lot, vehicle, planner config, safety margin,
//      parking direction), ~direction (auto|forward|reverse, overrides the scenario's),
//      ~search_tree (false: true publishes each search's tree on /planner/search_tree,
//      visualization_msgs/Marker LINE_LIST, latched).

#include <limits>
#include <optional>

#include <diagnostic_updater/diagnostic_updater.h>
#include <geometry_msgs/PoseStamped.h>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/point_cloud2_iterator.h>
#include <std_msgs/String.h>

#include "autodrive/collision/collision_checker.hpp"
#include "autodrive/core/angles.hpp"
#include "autodrive/core/error.hpp"
#include "autodrive/map/map_io.hpp"
#include "autodrive/sim/scenario.hpp"
#include "autodrive/stack/perception.hpp"
#include "autodrive/stack/planner.hpp"

#include "conversions.hpp"
#include "node.hpp"

namespace {

using namespace autodrive;

class PlannerNode {
 public:
  PlannerNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : sc_(sim::load_scenario(ros_bridge::scenario_file(pnh))),
        params_(vehicle::load_vehicle_params(sc_.vehicle_file)),
        cfg_(sim::stack_config(sc_)),
        lot_(map::load_parking_lot(sc_.lot_file.empty() ? throw Error("~scenario", "the planner needs a lot (map:)")
                                                        : sc_.lot_file)),
        grid_(map::load_map(lot_.map_file)),
        planner_(cfg_, grid_, stack::MarginPlannerOptions{false, search_tree_param(pnh)}),
        radar_(sim::radar_config(sc_, params_)),
        perception_(grid_, cfg_.safety, cfg_.range_noise_m),
        blocked_(blocked_footprint(), grid_, std::vector<map::Polygon>{}) {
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
    stop_pub_ = nh.advertise<std_msgs::String>("emergency_stop", 5);
    if (search_tree_param(pnh)) tree_pub_ = nh.advertise<visualization_msgs::Marker>("planner/search_tree", 1, true);
    events_pub_ = nh.advertise<std_msgs::String>("planner/events", 20);
    lidar_sub_ =
        nh.subscribe<sensor_msgs::PointCloud2>("lidar/points", 2, [this](const auto& m) { on_scan(*m, sc_.lidar); });
    radar_sub_ =
        nh.subscribe<sensor_msgs::PointCloud2>("radar/points", 2, [this](const auto& m) { on_scan(*m, radar_); });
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
    d.add("emergency stops", emergency_stops_);
    d.add("re-plans after stops", replans_);
    d.add("stopped for an obstacle", stopping_ ? "yes" : "no");
  }

  static bool search_tree_param(const ros::NodeHandle& pnh) {
    bool on = false;
    pnh.param("search_tree", on, false);
    return on;
  }

  collision::Footprint blocked_footprint() const {
    collision::Footprint f = stack::van_footprint(params_);
    f.margin_m = sc_.safety.blocked_margin_m;
    return f;
  }

  void event(const std::string& type, const std::string& detail) {
    std_msgs::String m;
    m.data = type + ": " + detail;
    events_pub_.publish(m);
    ROS_INFO("planner: %s", m.data.c_str());
  }

  // A scan into the obstacle layer; changed cells reach the planner and the path's watch.
  void on_scan(const sensor_msgs::PointCloud2& c, const sim::RangeSensorConfig& sensor) {
    if (!pose_) return;
    stack::Scan scan;
    scan.origin = pose_->compose(sensor.mount).position();
    for (sensor_msgs::PointCloud2ConstIterator<float> x(c, "x"), y(c, "y"); x != x.end(); ++x, ++y) {
      scan.hits.push_back({*x, *y});
    }
    perception_.insert(scan, c.header.stamp.toSec());
    const map::Polygon body = stack::van_footprint(params_).polygon(*pose_);  // where the van stands is free
    const std::vector<map::CellIndex> changed = perception_.project(&body);
    if (changed.empty()) return;
    planner_.update_grid(perception_.perceived(), changed);
    blocked_.update_grid(perception_.perceived(), changed);
    if (!seen_reported_) event("obstacle_detected", std::to_string(changed.size()) + " cells");
    seen_reported_ = true;
  }

  void on_odom(const nav_msgs::Odometry& o) {
    pose_ = ros_bridge::to_pose2(o.pose.pose);
    speed_mps_ = o.twist.twist.linear.x;
    const double t = o.header.stamp.toSec();
    if (!pending_.empty()) {
      const std::string id = pending_;
      pending_.clear();
      plan_to(id);
    }
    if (!path_ || t < next_watch_s_) return;
    next_watch_s_ = t + 0.1;  // the control period
    watch(t);
  }

  // Progress along the path (the nearest point, forward from the last), the
  // path ahead against what the sensors saw; stopped after a stop: re-plan.
  void watch(double t) {
    const Path& path = *path_;
    std::size_t best = progress_;
    double best_d = std::numeric_limits<double>::infinity();
    for (std::size_t i = progress_; i < std::min(path.size(), progress_ + 60); ++i) {
      const double d = std::hypot(path[i].pose.x_m - pose_->x_m, path[i].pose.y_m - pose_->y_m);
      if (d < best_d) best = i, best_d = d;
    }
    progress_ = best;
    // Still for 3 s, and not where the van should be: a correction from here.
    if (!stopping_ && std::abs(speed_mps_) < 0.05) {
      if (still_since_s_ < 0.0) still_since_s_ = t;
      const double off_m = std::hypot(pose_->x_m - goal_.x_m, pose_->y_m - goal_.y_m);
      const double off_rad = std::abs(angle_diff(pose_->yaw_rad, goal_.yaw_rad));
      if (t - still_since_s_ >= 3.0 && corrections_ < 3 &&
          (off_m > sc_.parked.position_m || off_rad > sc_.parked.yaw_rad)) {
        ++corrections_;
        char b[120];
        std::snprintf(b, sizeof b, "standing %.2f m / %.1f deg from the goal: a new plan from here", off_m,
                      off_rad * 180.0 / M_PI);
        event("correction", b);
        still_since_s_ = -1.0;
        // At the end of the path: come back in straight (supervisor.correction_straight_m).
        const bool at_end = progress_ + 5 >= path.size();
        plan_to(target_, at_end ? cfg_.supervisor.correction_straight_m : 0.0);
        return;
      }
    } else {
      still_since_s_ = -1.0;
    }
    if (stopping_) {
      if (std::abs(speed_mps_) >= 0.05) {
        stopped_since_ = -1.0;
      } else if (stopped_since_ < 0.0) {
        stopped_since_ = t;
      } else if (t - stopped_since_ >= sc_.safety.resume_delay_s && t >= next_retry_s_) {
        ++replans_;
        if (plan_to(target_)) {
          stopping_ = false;
        } else {
          next_retry_s_ = t + 1.0;
        }
      }
      return;
    }
    const auto blocked = stack::first_blocked(path, progress_, path[progress_].s_m, sc_.safety.lookahead_m, blocked_);
    if (!blocked) return;
    const double v = std::abs(speed_mps_);
    const double stop = v * v / (2.0 * sc_.safety.emergency_decel_mps2) + sc_.safety.stop_margin_m;
    char buf[160];
    std::snprintf(buf, sizeof buf, "path blocked %.1f m ahead (pose %.2f, %.2f) at %.2f m/s", blocked->ahead_m,
                  blocked->pose.x_m, blocked->pose.y_m, v);
    // Blocked farther ahead than the stopping distance, the runner re-plans on
    // the move; here a search runs in wall time beside the moving van (1.7 s
    // of it is 7 s of a 4x simulation) and its path would start behind the
    // van (a test drove into a parked car so): stop, then re-plan.
    const std::string why = blocked->ahead_m <= stop ? std::string(buf) : std::string(buf) + ": stopping to re-plan";
    ++emergency_stops_;
    std_msgs::String m;
    m.data = why;
    stop_pub_.publish(m);
    event("emergency_stop", why);
    stopping_ = true;
    stopped_since_ = -1.0;
    next_retry_s_ = t;
  }

  void on_click(const geometry_msgs::PoseStamped& g) {
    const Point2 p{g.pose.position.x, g.pose.position.y};
    const map::ParkingSpace* best = nullptr;
    double best_d = std::numeric_limits<double>::infinity();
    for (const map::ParkingSpace& s : lot_.spaces) {
      const double d = std::hypot(s.center.x_m - p.x_m, s.center.y_m - p.y_m);
      if (!s.occupied && d < best_d) best = &s, best_d = d;
    }
    if (best == nullptr) return status("no free space in the lot");
    select(best->id);
  }

  void on_select(const std_msgs::String& m) { select(m.data); }

  void select(const std::string& id) {
    stopping_ = false;  // a new selection: whatever stopped the van, this is the new plan
    corrections_ = 0;
    if (!pose_) {
      pending_ = id;
      return status("no odometry yet: " + id + " will be planned when it comes");
    }
    plan_to(id);
  }

  // Plans from the van's pose to space `id` and publishes the path; false
  // (and a status) when there is none.
  bool plan_to(const std::string& id, double final_straight_m = 0.0) {
    if (!pose_) return status("no odometry yet: cannot plan to " + id), false;
    const map::ParkingSpace* space = nullptr;
    for (const map::ParkingSpace& s : lot_.spaces) {
      if (s.id == id) space = &s;
    }
    if (space == nullptr) return status("unknown parking space '" + id + "'"), false;
    if (space->occupied) return status("space " + id + " is occupied"), false;
    planning::PlanRequest req;
    req.start = *pose_;
    req.goals = stack::space_goals(cfg_, lot_, id, sc_.target_direction);
    req.final_straight_m = final_straight_m;
    const stack::MarginPlanner::Outcome planned = planner_.plan(req);
    const planning::PlanResult& r = planned.result;
    ++plans_;
    last_solved_ = r.solved();
    failures_ += !last_solved_;
    last_time_ms_ = planned.time_ms;
    last_length_m_ = last_solved_ ? r.path.length_m() : 0.0;
    const ros::Time now = ros::Time::now();
    if (tree_pub_) tree_pub_.publish(ros_bridge::tree_marker(r.tree, "map", now));
    space_markers_pub_.publish(ros_bridge::space_markers(lot_, id, "map", now));
    char buf[200];
    std::snprintf(buf, sizeof buf, "%s to %s: %.1f m, %zu cusps, %.1f ms", planning::to_string(r.status), id.c_str(),
                  r.path.length_m(), r.path.cusp_count(), planned.time_ms);
    if (!r.solved()) return status(std::string(buf) + ": " + r.message + planned.note), false;
    path_pub_.publish(ros_bridge::to_msg(r.path, "map", now));
    drive_path_pub_.publish(ros_bridge::to_drive_msg(r.path, "map", now));
    path_markers_pub_.publish(ros_bridge::footprint_markers(r.path, stack::van_footprint(params_), 2.0, "map", now));
    geometry_msgs::PoseStamped goal;
    goal.header.frame_id = "map";
    goal.header.stamp = now;
    goal.pose = ros_bridge::to_msg(req.goals[static_cast<std::size_t>(r.goal_index)]);
    goal_pub_.publish(goal);
    status(buf + planned.note);
    target_ = id;
    path_ = r.path;
    goal_ = req.goals[static_cast<std::size_t>(r.goal_index)];
    progress_ = 0;
    still_since_s_ = -1.0;
    return true;
  }

  sim::Scenario sc_;
  vehicle::VehicleParams params_;
  stack::StackConfig cfg_;
  map::ParkingLot lot_;
  map::OccupancyGrid grid_;
  stack::MarginPlanner planner_;
  std::optional<Pose2> pose_;
  ros::Publisher map_pub_, spaces_pub_, space_markers_pub_, path_pub_, drive_path_pub_, path_markers_pub_, goal_pub_,
      status_pub_;
  ros::Subscriber odom_sub_, select_sub_, goal_sub_, lidar_sub_, radar_sub_;
  ros::Publisher stop_pub_, events_pub_, tree_pub_;
  sim::RangeSensorConfig radar_;
  stack::Perception perception_;
  collision::FclCollisionChecker blocked_;  ///< the van grown by safety.blocked_margin_m, on the perceived map
  std::optional<Path> path_;                ///< the path being driven
  std::string target_, pending_;            ///< the space being driven to; one selected before any odometry
  Pose2 goal_;                              ///< the pose the path ends at
  std::size_t progress_{0};
  double still_since_s_{-1.0};
  int corrections_{0};
  double speed_mps_{0.0}, next_watch_s_{0.0}, stopped_since_{-1.0}, next_retry_s_{0.0};
  bool stopping_{false}, seen_reported_{false};
  int emergency_stops_{0}, replans_{0};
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
