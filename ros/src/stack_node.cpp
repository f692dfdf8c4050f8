// stack: the van's computer. Hosts stack::Stack (localisation, perception,
// planning on its own thread, control and the supervisor: the code that
// `autodrive run` drives with) on raw sensor messages; the node converts
// messages and hosts, it supervises nothing itself.
// Each control period (config control_dt_s): on the first /vehicle/odometry
// stamped at or after the period's start (with the sim in lockstep, every
// step sees its own period), after ~sensor_wait_s of wall time for that
// period's other messages, one Stack::step with the GPS fix and the scans
// that came since the last step.
// In:  /vehicle/odometry (nav_msgs/Odometry: wheel speed, yaw rate, the IMU's
//      lateral velocity; see conversions.hpp), /vehicle/imu (sensor_msgs/Imu),
//      /vehicle/status (autodrive/DriveCommand: the measured steering angle),
//      /gps/pose (geometry_msgs/PoseStamped, map frame: a fix of the rear axle),
//      /lidar/points, /radar/points (sensor_msgs/PointCloud2, map frame; each
//      scan's origin is the stack's estimate composed with the stack file's mount),
//      /hmi/mode (std_msgs/String, latched: MANUAL or AUTO; MANUAL -> AUTO is the
//      driver's handover), /select_space (std_msgs/String: a space id),
//      /move_base_simple/goal (RViz's 2D Nav Goal: the free space nearest the click).
// Out: /cmd (autodrive/DriveCommand, mode MANUAL, AUTO, EMERGENCY_STOP or PARKED;
//      in MANUAL nothing to apply: the driver drives), /odom (nav_msgs/Odometry:
//      the stack's estimate of the rear axle) and tf map -> base_link,
//      /stack/events (std_msgs/String, one line per stack::Event: "<t_s> <type>[ <detail>]"),
//      /stack/event_log (std_msgs/String, latched: every line so far, newline-separated),
//      /emergency_stop (std_msgs/String: why, for each emergency stop),
//      /map, /parking_spaces, /parking_markers (latched), /path, /drive_path,
//      /path_markers, /planner/goal (latched, each new plan), /planner/status,
//      /controller/status, /mpc/prediction, /planner/search_tree (~search_tree),
//      /diagnostics ("stack: planning", "stack: control loop", "stack: supervisor").
// Run time: the MPC's eight weights by dynamic_reconfigure (/stack, cfg/MpcWeights.cfg).
// Parameters: ~stack (a stack file, config/stack.yaml; required), ~lot (a
//      parking-lot file; required), ~direction (auto|forward|reverse: which way
//      into a space; auto), ~mpc_time_cap_s (0: the stack file's MPC cap; > 0 a
//      cap per solve and no step deadline), ~search_tree (false), ~sensor_wait_s (0.005).
// The stack is made at the first control period with a GPS fix (its start
// pose) and an HMI mode (its initial mode); until then the node publishes nothing.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <limits>
#include <memory>
#include <optional>

#include <diagnostic_updater/diagnostic_updater.h>
#include <dynamic_reconfigure/server.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <std_msgs/String.h>
#include <tf2_ros/transform_broadcaster.h>

#include <autodrive/MpcWeightsConfig.h>

#include "autodrive/control/mpc.hpp"
#include "autodrive/core/error.hpp"
#include "autodrive/core/stats.hpp"
#include "autodrive/map/map_io.hpp"
#include "autodrive/map/parking_lot.hpp"
#include "autodrive/stack/config_io.hpp"
#include "autodrive/stack/localizer.hpp"
#include "autodrive/stack/planner.hpp"
#include "autodrive/stack/stack.hpp"

#include "conversions.hpp"
#include "node.hpp"

namespace {

using namespace autodrive;
using stack::Mode;

class StackNode {
 public:
  StackNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : config_(stack::load_stack_config(ros_bridge::required_string(pnh, "stack"), overrides(pnh))),
        lot_(map::load_parking_lot(ros_bridge::required_string(pnh, "lot"))),
        grid_(map::load_map(lot_.map_file)),
        footprint_(stack::van_footprint(config_.vehicle)) {
    std::string direction = "auto";
    pnh.param("direction", direction, direction);
    if (direction.empty()) direction = "auto";
    direction_ = planning::parse_parking_choice(direction, pnh.resolveName("direction"));
    pnh.param("search_tree", search_tree_, false);
    pnh.param("sensor_wait_s", sensor_wait_s_, 0.005);
    if (!(sensor_wait_s_ >= 0.0 && sensor_wait_s_ <= 1.0)) {
      throw Error(pnh.resolveName("sensor_wait_s"), "expected 0 .. 1 s of wall time");
    }
    dt_ = config_.control_dt_s;

    cmd_pub_ = nh.advertise<autodrive::DriveCommand>("cmd", 10);
    odom_pub_ = nh.advertise<nav_msgs::Odometry>("odom", 10);
    events_pub_ = nh.advertise<std_msgs::String>("stack/events", 50);
    log_pub_ = nh.advertise<std_msgs::String>("stack/event_log", 1, true);
    stop_pub_ = nh.advertise<std_msgs::String>("emergency_stop", 10);
    map_pub_ = nh.advertise<nav_msgs::OccupancyGrid>("map", 1, true);
    spaces_pub_ = nh.advertise<autodrive::ParkingSpaceArray>("parking_spaces", 1, true);
    space_markers_pub_ = nh.advertise<visualization_msgs::MarkerArray>("parking_markers", 1, true);
    path_pub_ = nh.advertise<nav_msgs::Path>("path", 1, true);
    drive_path_pub_ = nh.advertise<autodrive::DrivePath>("drive_path", 1, true);
    path_markers_pub_ = nh.advertise<visualization_msgs::Marker>("path_markers", 1, true);
    goal_pub_ = nh.advertise<geometry_msgs::PoseStamped>("planner/goal", 1, true);
    planner_status_pub_ = nh.advertise<std_msgs::String>("planner/status", 10, true);
    controller_status_pub_ = nh.advertise<std_msgs::String>("controller/status", 10, true);
    prediction_pub_ = nh.advertise<visualization_msgs::Marker>("mpc/prediction", 2);
    if (search_tree_) tree_pub_ = nh.advertise<visualization_msgs::Marker>("planner/search_tree", 1, true);

    // The sensors without Nagle's delay: a period's messages come as they are
    // sent, not up to a delayed ACK later (they would miss their step).
    const ros::TransportHints no_delay = ros::TransportHints().tcpNoDelay();
    subs_.push_back(nh.subscribe("vehicle/odometry", 20, &StackNode::on_wheels, this, no_delay));
    subs_.push_back(nh.subscribe<sensor_msgs::Imu>(
        "vehicle/imu", 20, [this](const auto& m) { imu_ = *m; }, nullptr, no_delay));
    subs_.push_back(nh.subscribe<autodrive::DriveCommand>(
        "vehicle/status", 20, [this](const auto& m) { steering_rad_ = m->steering_rad; }, nullptr, no_delay));
    subs_.push_back(nh.subscribe<geometry_msgs::PoseStamped>(
        "gps/pose", 20,
        [this](const auto& m) {
          fix_ = ros_bridge::to_pose2(m->pose);
          fix_t_ = m->header.stamp.toSec();
        },
        nullptr, no_delay));
    subs_.push_back(nh.subscribe<sensor_msgs::PointCloud2>(
        "lidar/points", 5,
        [this](const auto& m) {
          clouds_.push_back({*m, &config_.lidar_mount});
        },
        nullptr, no_delay));
    subs_.push_back(nh.subscribe<sensor_msgs::PointCloud2>(
        "radar/points", 5,
        [this](const auto& m) {
          clouds_.push_back({*m, &config_.radar_mount});
        },
        nullptr, no_delay));
    subs_.push_back(nh.subscribe("hmi/mode", 5, &StackNode::on_mode, this, no_delay));
    subs_.push_back(nh.subscribe<std_msgs::String>("select_space", 5, [this](const auto& m) { select(m->data); }));
    subs_.push_back(nh.subscribe("move_base_simple/goal", 5, &StackNode::on_click, this));

    if (config_.controller == stack::ControllerType::kMpc) start_reconfigure(pnh);
    diagnostics_.setHardwareID("autodrive van");
    diagnostics_.add("planning", this, &StackNode::diagnose_planning);
    diagnostics_.add("control loop", this, &StackNode::diagnose_control);
    diagnostics_.add("supervisor", this, &StackNode::diagnose_supervisor);
    diagnostics_timer_ = nh.createTimer(ros::Duration(1.0), [this](const ros::TimerEvent&) { diagnostics_.update(); });

    const ros::Time now = ros::Time::now();
    map_pub_.publish(ros_bridge::to_msg(grid_, "map", now));
    spaces_pub_.publish(ros_bridge::to_msg(lot_, "map", now));
    space_markers_pub_.publish(ros_bridge::space_markers(lot_, "", "map", now));
    planner_status("ready: select a space (select_space or 2D Nav Goal)");
    ROS_INFO("stack: %s every %.0f ms, lot %s (%zu spaces)",
             config_.controller == stack::ControllerType::kMpc ? "MPC" : "PID", 1000.0 * dt_, lot_.name.c_str(),
             lot_.spaces.size());
  }

  /// The callbacks and, once a period's odometry is in and its wait is over, the step.
  void spin() {
    ros::CallbackQueue& queue = *ros::getGlobalCallbackQueue();
    while (ros::ok()) {
      queue.callAvailable(ros::WallDuration(0.001));
      if (due_ && ros::WallTime::now() >= due_wall_) {
        const nav_msgs::Odometry wheels = *due_;
        due_.reset();
        step(wheels);
      }
    }
  }

 private:
  struct Cloud {
    sensor_msgs::PointCloud2 msg;
    const Pose2* mount;  ///< config_'s lidar_mount or radar_mount
  };

  static stack::ControllerOverrides overrides(const ros::NodeHandle& pnh) {
    stack::ControllerOverrides o;
    pnh.param("mpc_time_cap_s", o.mpc_time_cap_s, 0.0);
    if (!(o.mpc_time_cap_s >= 0.0 && o.mpc_time_cap_s <= 60.0)) {
      throw Error(pnh.resolveName("mpc_time_cap_s"), "expected 0 (the stack file's cap) .. 60 s");
    }
    return o;
  }

  void start_reconfigure(ros::NodeHandle& pnh) {
    reconfigure_ = std::make_unique<dynamic_reconfigure::Server<autodrive::MpcWeightsConfig>>(reconfigure_mutex_, pnh);
    const control::MpcWeights& w = config_.mpc.weights;
    autodrive::MpcWeightsConfig c;
    c.w_et = w.w_et, c.w_epsi = w.w_epsi, c.w_p = w.w_p, c.w_pdot = w.w_pdot;
    c.w_delta = w.w_delta, c.w_ddelta = w.w_ddelta, c.w_vdelta = w.w_vdelta, c.w_v = w.w_v;
    reconfigure_->updateConfig(c);  // before the callback: the stack file's weights, not the .cfg's defaults
    reconfigure_->setCallback([this](const autodrive::MpcWeightsConfig& n, std::uint32_t) {
      weights_ = control::MpcWeights{n.w_et, n.w_epsi, n.w_p, n.w_pdot, n.w_delta, n.w_ddelta, n.w_vdelta, n.w_v};
      apply_weights();
    });
  }

  control::MpcController* mpc() {
    return stack_ ? dynamic_cast<control::MpcController*>(&stack_->controller()) : nullptr;
  }

  void apply_weights() {
    control::MpcController* m = mpc();
    if (!m || !weights_) return;  // no stack yet: applied when it is made
    try {
      m->set_weights(*weights_);
    } catch (const Error& e) {
      ROS_ERROR("stack: weights rejected: %s", e.what());
    }
    weights_.reset();
  }

  void on_wheels(const nav_msgs::Odometry& o) {
    const double t = o.header.stamp.toSec();
    if (t + 1e-6 < next_step_s_) return;
    next_step_s_ = std::floor(t / dt_ + 1e-6) * dt_ + dt_;
    due_ = o;
    due_wall_ = ros::WallTime::now() + ros::WallDuration(sensor_wait_s_);
  }

  void on_mode(const std_msgs::String& m) {
    if (m.data != "AUTO" && m.data != "MANUAL") {
      ROS_ERROR("stack: /hmi/mode: expected AUTO or MANUAL, got '%s'", m.data.c_str());
      return;
    }
    if (hmi_mode_ == "MANUAL" && m.data == "AUTO") handover_ = true;
    if (hmi_mode_ == "AUTO" && m.data == "MANUAL" && stack_ && stack_->mode() != Mode::kManual) {
      ROS_WARN("stack: MANUAL asked in %s: the stack has no way back to MANUAL; the driver takes over at the gate",
               stack::to_string(stack_->mode()));
    }
    hmi_mode_ = m.data;
  }

  void on_click(const geometry_msgs::PoseStamped& g) {
    const map::ParkingSpace* best = nullptr;
    double best_d = std::numeric_limits<double>::infinity();
    for (const map::ParkingSpace& s : lot_.spaces) {
      const double d = std::hypot(s.center.x_m - g.pose.position.x, s.center.y_m - g.pose.position.y);
      if (!s.occupied && d < best_d) best = &s, best_d = d;
    }
    if (best == nullptr) return planner_status("no free space in the lot");
    select(best->id);
  }

  // A space picked: checked here, handed to the stack at the next step (set_goals).
  void select(const std::string& id) {
    const auto it =
        std::find_if(lot_.spaces.begin(), lot_.spaces.end(), [&](const map::ParkingSpace& s) { return s.id == id; });
    if (it == lot_.spaces.end()) return planner_status("unknown parking space '" + id + "'");
    if (it->occupied) return planner_status("space " + id + " is occupied");
    picked_ = id;
    planner_status("selected " + id + ": planning at the next step");
  }

  void step(const nav_msgs::Odometry& wheels) {
    const double t = wheels.header.stamp.toSec();
    const ros::Time now = wheels.header.stamp;
    if (!stack_) {
      if (!fix_ || hmi_mode_.empty()) {
        clouds_.clear();
        ROS_INFO_THROTTLE(5.0, "stack: waiting for %s", !fix_ ? "a GPS fix (the start pose)" : "the HMI's mode");
        return;
      }
      last_step_s_ = t;
      stack::StackOptions options;
      options.plan_async = true;
      options.lot = lot_;  // the other spaces are keep-out, as in autodrive run
      stack_.emplace(config_, grid_, stack::Task::park({}), *fix_, hmi_mode_ == "MANUAL" ? Mode::kManual : Mode::kAuto,
                     t, options);
      handover_ = false;
      apply_weights();
      publish_events(stack_->take_events());
      ROS_INFO("stack: started in %s at (%.2f, %.2f, %.2f) at t = %.2f s", stack::to_string(stack_->mode()), fix_->x_m,
               fix_->y_m, fix_->yaw_rad, t);
    }
    if (!picked_.empty()) {
      if (stack_->set_goals(stack::space_goals(config_, lot_, picked_, direction_), t)) {
        target_ = picked_;
        picked_.clear();
        space_markers_pub_.publish(ros_bridge::space_markers(lot_, target_, "map", now));
        publish_events(stack_->take_events());
        publish_plans(stack_->take_plans(), now);
      }  // else a search is running: again at the next step
    }

    stack::Measurements m =
        ros_bridge::to_measurements(wheels, imu_ ? &*imu_ : nullptr, steering_rad_, config_.vehicle.geometry.lr_m);
    // A fix of this period (one that came too late for its own step is dropped:
    // the van has moved on since it was taken).
    if (fix_ && std::abs(fix_t_ - t) < 0.5 * dt_) {
      m.gps = fix_;
    } else if (fix_) {
      ++late_fixes_;
      ROS_WARN_THROTTLE(5.0, "stack: a GPS fix of t = %.2f s came after its step (%d so far): dropped", fix_t_,
                        late_fixes_);
    }
    fix_.reset();
    // Scans start where the sensor sits on the estimated van at this step: the
    // stack localises inside step(), after taking the scans, so the last
    // estimate is carried forward over this step's odometry by a
    // stack::Localizer of its own (dead reckoning only; at 2 m/s the last
    // estimate alone would put the origin 0.2 m behind).
    if (!clouds_.empty()) {
      stack::Localizer ahead(stack_->estimate(), config_.localizer, config_.safety, t);
      ahead.predict(m.speed_mps, m.lateral_mps, m.yaw_rate_radps, t - last_step_s_);
      for (const Cloud& c : clouds_) {
        m.scans.push_back(ros_bridge::to_scan(c.msg, ahead.pose().compose(*c.mount).position()));
      }
    }
    clouds_.clear();
    m.handover = handover_;
    handover_ = false;

    const auto t0 = std::chrono::steady_clock::now();
    stack::StackOutput out = stack_->step(m);
    last_step_s_ = t;
    const double step_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();

    const Command cmd = out.command ? *out.command : Command{m.motion.steering_rad, 0.0, 0.0, Gear::kDrive};
    cmd_pub_.publish(ros_bridge::to_msg(cmd, stack::to_string(out.mode), now));
    publish_estimate(m, now);
    publish_events(std::move(out.events));
    publish_plans(out.plans, now);
    if (out.controlled) {
      controller_status(control::to_string(out.control.status));
      if (const control::MpcController* c = mpc()) {
        prediction_pub_.publish(ros_bridge::prediction_marker(c->last_solution().predicted_poses, "map", now));
      }
    }
    record_step(t, step_ms, out);
  }

  void publish_estimate(const stack::Measurements& m, const ros::Time& now) {
    VehicleState e = m.motion;
    e.pose = stack_->estimate();
    odom_pub_.publish(ros_bridge::to_odometry(e, "map", "base_link", now));
    geometry_msgs::TransformStamped tf;
    tf.header.stamp = now;
    tf.header.frame_id = "map";
    tf.child_frame_id = "base_link";
    const geometry_msgs::Pose p = ros_bridge::to_msg(e.pose);
    tf.transform.translation.x = p.position.x;
    tf.transform.translation.y = p.position.y;
    tf.transform.rotation = p.orientation;
    tf_.sendTransform(tf);
  }

  void publish_events(std::vector<stack::Event> events) {
    for (const stack::Event& e : events) {
      std_msgs::String m;
      m.data = ros_bridge::to_line(e);
      events_pub_.publish(m);
      log_ += m.data + "\n";
      ROS_INFO("stack: %s", m.data.c_str());
      if (e.type == "emergency_stop") {
        std_msgs::String why;
        why.data = e.detail;
        stop_pub_.publish(why);
        ++emergency_stops_;
      }
    }
    if (!events.empty()) {
      std_msgs::String m;
      m.data = log_;
      log_pub_.publish(m);
    }
  }

  void publish_plans(const std::vector<stack::PlanReport>& plans, const ros::Time& now) {
    for (const stack::PlanReport& p : plans) {
      ++plans_;
      last_solved_ = p.solved;
      failures_ += p.solved ? 0 : 1;
      last_time_ms_ = p.time_ms;
      last_length_m_ = p.solved ? p.path.length_m() : 0.0;
      char buf[200];
      if (!p.solved) {
        std::snprintf(buf, sizeof buf, "no path to %s (%s), %.1f ms", target_.c_str(), stack::to_string(p.reason),
                      p.time_ms);
        planner_status(buf);
        continue;
      }
      std::snprintf(buf, sizeof buf, "solved to %s: %.1f m, %zu cusps, %.1f ms (%s)", target_.c_str(),
                    p.path.length_m(), p.path.cusp_count(), p.time_ms, stack::to_string(p.reason));
      planner_status(buf);
      path_pub_.publish(ros_bridge::to_msg(p.path, "map", now));
      drive_path_pub_.publish(ros_bridge::to_drive_msg(p.path, "map", now));
      path_markers_pub_.publish(ros_bridge::footprint_markers(p.path, footprint_, 2.0, "map", now));
      geometry_msgs::PoseStamped goal;
      goal.header.frame_id = "map";
      goal.header.stamp = now;
      goal.pose = ros_bridge::to_msg(p.path.back().pose);
      goal_pub_.publish(goal);
      if (search_tree_) publish_tree(p, now);
    }
  }

  // The stack's plans carry no search tree: for RViz, the same query is
  // searched again here with the tree recorded (a second search, after the
  // step's command is out; ~search_tree only).
  void publish_tree(const stack::PlanReport& p, const ros::Time& now) {
    stack::MarginPlanner planner(config_, stack_->perceived(), stack::MarginPlannerOptions{false, true, lot_});
    planning::PlanRequest req;
    req.start = p.path.front().pose;
    req.goals = stack::space_goals(config_, lot_, target_, direction_);
    req.fine_start = p.reason != stack::PlanReason::kStart;  // as the stack asked it
    const stack::MarginPlanner::Outcome o = planner.plan(req);
    tree_pub_.publish(ros_bridge::tree_marker(o.result.tree, "map", now));
  }

  void planner_status(const std::string& text) {
    std_msgs::String m;
    m.data = text;
    planner_text_ = text;
    planner_status_pub_.publish(m);
    ROS_INFO("stack: planner: %s", text.c_str());
  }

  void controller_status(const std::string& text) {
    if (text == controller_text_) return;
    std_msgs::String m;
    m.data = text;
    controller_text_ = text;
    controller_status_pub_.publish(m);
  }

  // The last steps, for the diagnostics: sim time, the step's wall time, the MPC's solve.
  struct StepRecord {
    double t_s, step_ms, solve_ms;
    int iterations;
    bool controlled;
    control::ControlStatus status;
  };
  void record_step(double t_s, double step_ms, const stack::StackOutput& out) {
    StepRecord r{t_s, step_ms, -1.0, 0, out.controlled, out.control.status};
    if (const control::MpcController* c = mpc(); c && out.controlled) {
      r.solve_ms = c->last_solution().solve_time_ms;
      r.iterations = c->last_solution().iterations;
    }
    steps_.push_back(r);
    while (steps_.size() > 100) steps_.pop_front();
  }

  // Error: the last plan found no path.
  void diagnose_planning(diagnostic_updater::DiagnosticStatusWrapper& d) {
    const bool failed = plans_ > 0 && !last_solved_;
    d.summary(failed ? diagnostic_msgs::DiagnosticStatus::ERROR : diagnostic_msgs::DiagnosticStatus::OK, planner_text_);
    d.add("plans", plans_);
    d.add("failed plans", failures_);
    d.add("last planning time [ms]", last_time_ms_);
    d.add("last path length [m]", last_length_m_);
  }

  // Error: the controller is stopping the van; warning: a fallback or a step
  // over half the control period in the window.
  void diagnose_control(diagnostic_updater::DiagnosticStatusWrapper& d) {
    if (steps_.empty()) {
      d.summary(diagnostic_msgs::DiagnosticStatus::OK,
                stack_ ? "no steps yet" : "waiting for a GPS fix and the HMI's mode");
      return;
    }
    std::vector<double> step_ms, solve_ms;
    int fallbacks = 0;
    for (const StepRecord& r : steps_) {
      step_ms.push_back(r.step_ms);
      if (r.solve_ms >= 0.0) solve_ms.push_back(r.solve_ms);
      fallbacks += r.controlled && r.status == control::ControlStatus::kFallback;
    }
    const double step_max = *std::max_element(step_ms.begin(), step_ms.end());
    const StepRecord& last = steps_.back();
    const std::string status = last.controlled ? control::to_string(last.status) : "not driving";
    if (last.controlled && last.status == control::ControlStatus::kStopping) {
      d.summary(diagnostic_msgs::DiagnosticStatus::ERROR, "stopping: the controller has given up on the path");
    } else if (fallbacks > 0 || step_max > 500.0 * dt_) {
      d.summary(diagnostic_msgs::DiagnosticStatus::WARN,
                status + (fallbacks > 0 ? ": fallbacks in the last steps" : ": a step over half the period"));
    } else {
      d.summary(diagnostic_msgs::DiagnosticStatus::OK, status);
    }
    const double span = steps_.back().t_s - steps_.front().t_s;
    d.add("controller", stack_->controller().name());
    d.add("control rate [Hz]", span > 0.0 ? static_cast<double>(steps_.size() - 1) / span : 0.0);
    d.add("steps in window", static_cast<int>(steps_.size()));
    d.add("step time median [ms]", median(step_ms));
    d.add("step time max [ms]", step_max);
    d.add("fallbacks in window", fallbacks);
    if (const control::MpcController* c = mpc()) {
      d.add("MPC solve median [ms]", median(solve_ms));
      d.add("MPC solve max [ms]", solve_ms.empty() ? 0.0 : *std::max_element(solve_ms.begin(), solve_ms.end()));
      d.add("MPC iterations (last)", steps_.back().iterations);
      d.add("MPC late solves", static_cast<int>(c->late_solves()));
      const control::MpcWeights& w = c->config().weights;
      d.add("w_et", w.w_et), d.add("w_epsi", w.w_epsi), d.add("w_p", w.w_p), d.add("w_pdot", w.w_pdot);
      d.add("w_delta", w.w_delta), d.add("w_ddelta", w.w_ddelta), d.add("w_vdelta", w.w_vdelta), d.add("w_v", w.w_v);
    }
  }

  // Error: stopped for a reason, or ended without parking.
  void diagnose_supervisor(diagnostic_updater::DiagnosticStatusWrapper& d) {
    if (!stack_) {
      d.summary(diagnostic_msgs::DiagnosticStatus::OK, "waiting for a GPS fix and the HMI's mode");
      return;
    }
    const stack::Supervisor& s = stack_->supervisor();
    const bool bad_end = s.end() != stack::End::kNone && s.end() != stack::End::kParked;
    const auto level = s.mode() == Mode::kEmergencyStop || bad_end ? diagnostic_msgs::DiagnosticStatus::ERROR
                                                                   : diagnostic_msgs::DiagnosticStatus::OK;
    d.summary(level, std::string(stack::to_string(s.mode())) +
                         (s.end() != stack::End::kNone ? std::string(", ") + stack::to_string(s.end()) : ""));
    d.add("mode", stack::to_string(s.mode()));
    d.add("end", stack::to_string(s.end()));
    d.add("emergency stops", s.emergency_stops());
    d.add("re-plans", s.replans());
    d.add("GPS fixes rejected", stack_->gps_fixes_rejected());
    d.add("GPS fixes too late for their step", late_fixes_);
    d.add("target", target_);
  }

  stack::StackConfig config_;
  map::ParkingLot lot_;
  map::OccupancyGrid grid_;
  collision::Footprint footprint_;
  planning::ParkingChoice direction_{};
  bool search_tree_{false};
  double sensor_wait_s_{0.005}, dt_{0.1};
  std::optional<stack::Stack> stack_;

  // What came since the last step.
  std::optional<nav_msgs::Odometry> due_;  ///< the period's wheel odometry, stepped at due_wall_
  ros::WallTime due_wall_;
  double next_step_s_{0.0}, last_step_s_{0.0};
  std::optional<sensor_msgs::Imu> imu_;
  std::optional<Pose2> fix_;
  double fix_t_{0.0};
  int late_fixes_{0};
  std::vector<Cloud> clouds_;
  double steering_rad_{0.0};
  std::string hmi_mode_;  ///< empty until the HMI's first
  bool handover_{false};
  std::string picked_, target_;  ///< a space picked, not yet given to the stack; the one it drives to
  std::optional<control::MpcWeights> weights_;

  std::string log_, planner_text_, controller_text_;
  int plans_{0}, failures_{0}, emergency_stops_{0};
  bool last_solved_{false};
  double last_time_ms_{0.0}, last_length_m_{0.0};
  std::deque<StepRecord> steps_;

  ros::Publisher cmd_pub_, odom_pub_, events_pub_, log_pub_, stop_pub_, map_pub_, spaces_pub_, space_markers_pub_,
      path_pub_, drive_path_pub_, path_markers_pub_, goal_pub_, planner_status_pub_, controller_status_pub_,
      prediction_pub_, tree_pub_;
  std::vector<ros::Subscriber> subs_;
  tf2_ros::TransformBroadcaster tf_;
  boost::recursive_mutex reconfigure_mutex_;  // the server's, so that updateConfig() cannot deadlock it
  std::unique_ptr<dynamic_reconfigure::Server<autodrive::MpcWeightsConfig>> reconfigure_;
  diagnostic_updater::Updater diagnostics_;
  ros::Timer diagnostics_timer_;
};

}  // namespace

int main(int argc, char** argv) {
  return autodrive::ros_bridge::run_node(argc, argv, "stack", [](ros::NodeHandle& nh, ros::NodeHandle& pnh) {
    StackNode node(nh, pnh);
    node.spin();
  });
}
