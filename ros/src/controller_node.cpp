// controller: the scenario's MPC or PID, one step per control period: on the
// first odometry stamped at or after each period's start (so that with the sim
// in lockstep every step sees the state of its own period, on any machine).
// In:  /drive_path (autodrive/DrivePath; a new path restarts the tracking), or
//      /path (nav_msgs/Path from another planner: directions from the poses), /odom,
//      /vehicle/status (the actual steering angle),
//      /hmi/mode (std_msgs/String: commands only in AUTO, the default),
//      /emergency_stop (std_msgs/String, from the planner's watch: brake at
//      safety.emergency_decel_mps2 until the next path)
// Out: /cmd (autodrive/DriveCommand, mode AUTO, EMERGENCY_STOP, then PARKED), /controller/status
//      (ok, fallback, stopping, finished), /mpc/prediction (visualization_msgs/Marker),
//      /diagnostics ("controller: control loop": rate, step and solve times, status,
//      the weights in use).
// Run time: the MPC's eight weights by dynamic_reconfigure (/controller, cfg/MpcWeights.cfg;
//      the server starts at the scenario's weights).
// Parameters: ~scenario (file: vehicle, controller, speed profile, control period),
//      ~follow_nav_path (false: true follows /path instead of /drive_path),
//      ~mpc_time_cap_s (0: the config's wall-clock cap per solve; tests on a
//      loaded machine raise it, with the sim in lockstep the result then does
//      not depend on the machine's speed).

#include <algorithm>
#include <chrono>
#include <deque>
#include <memory>
#include <optional>

#include <diagnostic_updater/diagnostic_updater.h>
#include <dynamic_reconfigure/server.h>
#include <ros/ros.h>
#include <std_msgs/String.h>

#include <autodrive/MpcWeightsConfig.h>

#include "autodrive/core/error.hpp"
#include "autodrive/core/stats.hpp"
#include "autodrive/sim/scenario.hpp"
#include "autodrive/stack/planner.hpp"

#include "conversions.hpp"
#include "node.hpp"

namespace {

using namespace autodrive;

class ControllerNode {
 public:
  ControllerNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : sc_(sim::load_scenario(ros_bridge::scenario_file(pnh))),
        params_(vehicle::load_vehicle_params(sc_.vehicle_file)),
        controller_(stack::make_controller(sim::stack_config(sc_, overrides(pnh)))),
        speed_(sc_.route_file.empty() ? stack::planned_speed_profile(sc_.speed, params_) : sc_.speed) {
    cmd_pub_ = nh.advertise<autodrive::DriveCommand>("cmd", 10);
    status_pub_ = nh.advertise<std_msgs::String>("controller/status", 10, true);
    prediction_pub_ = nh.advertise<visualization_msgs::Marker>("mpc/prediction", 2);
    bool follow_nav_path = false;
    pnh.param("follow_nav_path", follow_nav_path, false);
    if (follow_nav_path) {
      path_sub_ = nh.subscribe("path", 1, &ControllerNode::on_path, this);
    } else {
      path_sub_ = nh.subscribe("drive_path", 1, &ControllerNode::on_drive_path, this);
    }
    odom_sub_ = nh.subscribe("odom", 5, &ControllerNode::on_odom, this);
    status_sub_ = nh.subscribe("vehicle/status", 5, &ControllerNode::on_status, this);
    mode_sub_ =
        nh.subscribe<std_msgs::String>("hmi/mode", 1, [this](const auto& m) { auto_mode_ = m->data == "AUTO"; });
    stop_sub_ = nh.subscribe<std_msgs::String>("emergency_stop", 5, [this](const auto& m) {
      if (!stopping_) ROS_WARN("controller: emergency stop: %s", m->data.c_str());
      stopping_ = true;
      publish_status("emergency_stop");
    });
    if (auto* mpc = dynamic_cast<control::MpcController*>(controller_.get())) {
      reconfigure_ =
          std::make_unique<dynamic_reconfigure::Server<autodrive::MpcWeightsConfig>>(reconfigure_mutex_, pnh);
      const control::MpcWeights& w = mpc->config().weights;
      autodrive::MpcWeightsConfig c;
      c.w_et = w.w_et, c.w_epsi = w.w_epsi, c.w_p = w.w_p, c.w_pdot = w.w_pdot;
      c.w_delta = w.w_delta, c.w_ddelta = w.w_ddelta, c.w_vdelta = w.w_vdelta, c.w_v = w.w_v;
      reconfigure_->updateConfig(c);  // before the callback: the scenario's weights, not the .cfg's defaults
      reconfigure_->setCallback([this, mpc](const autodrive::MpcWeightsConfig& n, std::uint32_t) {
        try {
          mpc->set_weights(
              control::MpcWeights{n.w_et, n.w_epsi, n.w_p, n.w_pdot, n.w_delta, n.w_ddelta, n.w_vdelta, n.w_v});
        } catch (const Error& e) {
          ROS_ERROR("controller: weights rejected: %s", e.what());
        }
      });
    }
    diagnostics_.setHardwareID("autodrive van");
    diagnostics_.add("control loop", this, &ControllerNode::diagnose);
    diagnostics_timer_ = nh.createTimer(ros::Duration(1.0), [this](const ros::TimerEvent&) { diagnostics_.update(); });
    ROS_INFO("controller: %s every %.0f ms", controller_->name().c_str(), 1000.0 * sc_.control_dt_s);
  }

 private:
  static stack::ControllerOverrides overrides(const ros::NodeHandle& pnh) {
    stack::ControllerOverrides o;
    pnh.param("mpc_time_cap_s", o.mpc_time_cap_s, 0.0);
    if (!(o.mpc_time_cap_s >= 0.0 && o.mpc_time_cap_s <= 60.0)) {
      throw Error(pnh.resolveName("mpc_time_cap_s"), "expected 0 (the config's cap) .. 60 s");
    }
    return o;
  }

  void on_drive_path(const autodrive::DrivePath& m) {
    follow([&] { return ros_bridge::to_path(m); });
  }
  void on_path(const nav_msgs::Path& m) {
    follow([&] { return ros_bridge::to_path(m); });
  }

  template <class MakePath>
  void follow(MakePath make_path) {
    try {
      reference_.emplace(make_path(), speed_);
    } catch (const Error& e) {  // e.g. a path of one pose: not followed, said so
      reference_.reset();
      publish_status(std::string("rejected path: ") + e.what());
      return;
    }
    controller_->new_reference();
    parked_ = false;
    stopping_ = false;  // the new path is the way on
    ROS_INFO("controller: new path of %.1f m", reference_->path().length_m());
  }
  void on_odom(const nav_msgs::Odometry& o) {
    odom_ = o;
    const double t = o.header.stamp.toSec();
    if (t + 1e-6 < next_step_s_) return;
    next_step_s_ = std::floor(t / sc_.control_dt_s + 1e-6) * sc_.control_dt_s + sc_.control_dt_s;
    step(o.header.stamp);
  }
  void on_status(const autodrive::DriveCommand& s) { steering_rad_ = s.steering_rad; }
  void publish_status(const std::string& s) {
    if (s == last_status_) return;
    std_msgs::String m;
    m.data = s;
    status_pub_.publish(m);
    last_status_ = s;
  }

  void step(const ros::Time& now) {
    if (!reference_ || !auto_mode_) return;  // MANUAL: no commands (the sim brakes, a driver drives)
    const VehicleState state = ros_bridge::to_state(*odom_, steering_rad_);
    if (parked_) {  // hold the van where it stopped
      cmd_pub_.publish(ros_bridge::to_msg(Command{state.steering_rad, 0.0, 100.0, Gear::kPark}, "PARKED", now));
      return;
    }
    if (stopping_) {  // as the runner's emergency stop: the wheel where it is, the configured deceleration
      const double brake_pct = std::min(100.0, 100.0 * sc_.safety.emergency_decel_mps2 / params_.brakes.max_decel_mps2);
      cmd_pub_.publish(
          ros_bridge::to_msg(Command{state.steering_rad, 0.0, brake_pct, last_gear_}, "EMERGENCY_STOP", now));
      return;
    }
    const auto t0 = std::chrono::steady_clock::now();
    const control::ControlOutput out = controller_->step(state, *reference_, now.toSec());
    record_step(now.toSec(), std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count(),
                out.status);
    parked_ = out.status == control::ControlStatus::kFinished && std::abs(state.vx_mps) < 0.05;
    last_gear_ = out.command.gear;
    cmd_pub_.publish(ros_bridge::to_msg(out.command, parked_ ? "PARKED" : "AUTO", now));
    publish_status(control::to_string(out.status));
    if (const auto* mpc = dynamic_cast<const control::MpcController*>(controller_.get())) {
      prediction_pub_.publish(ros_bridge::prediction_marker(mpc->last_solution().predicted_poses, "map", now));
    }
  }

  // The last steps, for the diagnostics: sim time, compute time, MPC solve time.
  struct StepRecord {
    double t_s, step_ms, solve_ms;
    int iterations;
    control::ControlStatus status;
  };
  void record_step(double t_s, double step_ms, control::ControlStatus status) {
    StepRecord r{t_s, step_ms, -1.0, 0, status};
    if (const auto* mpc = dynamic_cast<const control::MpcController*>(controller_.get())) {
      r.solve_ms = mpc->last_solution().solve_time_ms;
      r.iterations = mpc->last_solution().iterations;
    }
    steps_.push_back(r);
    while (steps_.size() > 100) steps_.pop_front();
  }
  // Error: the controller is stopping the van (the solver failed repeatedly);
  // warning: a fallback or a step over half the control period in the window.
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& d) {
    if (steps_.empty()) {
      d.summary(diagnostic_msgs::DiagnosticStatus::OK, auto_mode_ ? "waiting for a path" : "MANUAL: no commands");
      return;
    }
    std::vector<double> step_ms, solve_ms;
    int fallbacks = 0;
    for (const StepRecord& r : steps_) {
      step_ms.push_back(r.step_ms);
      if (r.solve_ms >= 0.0) solve_ms.push_back(r.solve_ms);
      fallbacks += r.status == control::ControlStatus::kFallback;
    }
    const double step_max = *std::max_element(step_ms.begin(), step_ms.end());
    const control::ControlStatus last = steps_.back().status;
    if (last == control::ControlStatus::kStopping) {
      d.summary(diagnostic_msgs::DiagnosticStatus::ERROR, "stopping: the controller has given up on the path");
    } else if (fallbacks > 0 || step_max > 500.0 * sc_.control_dt_s) {
      d.summary(diagnostic_msgs::DiagnosticStatus::WARN,
                std::string(control::to_string(last)) +
                    (fallbacks > 0 ? ": fallbacks in the last steps" : ": a step over half the period"));
    } else {
      d.summary(diagnostic_msgs::DiagnosticStatus::OK, control::to_string(last));
    }
    const double span = steps_.back().t_s - steps_.front().t_s;
    d.add("controller", controller_->name());
    d.add("control rate [Hz]", span > 0.0 ? static_cast<double>(steps_.size() - 1) / span : 0.0);
    d.add("steps in window", static_cast<int>(steps_.size()));
    d.add("step time median [ms]", median(step_ms));
    d.add("step time max [ms]", step_max);
    d.add("fallbacks in window", fallbacks);
    if (const auto* mpc = dynamic_cast<const control::MpcController*>(controller_.get())) {
      d.add("MPC solve median [ms]", median(solve_ms));
      d.add("MPC solve max [ms]", solve_ms.empty() ? 0.0 : *std::max_element(solve_ms.begin(), solve_ms.end()));
      d.add("MPC iterations (last)", steps_.back().iterations);
      const control::MpcWeights& w = mpc->config().weights;
      d.add("w_et", w.w_et), d.add("w_epsi", w.w_epsi), d.add("w_p", w.w_p), d.add("w_pdot", w.w_pdot);
      d.add("w_delta", w.w_delta), d.add("w_ddelta", w.w_ddelta), d.add("w_vdelta", w.w_vdelta), d.add("w_v", w.w_v);
    }
  }

  sim::Scenario sc_;
  vehicle::VehicleParams params_;
  std::unique_ptr<control::Controller> controller_;
  control::SpeedProfileConfig speed_;
  std::optional<control::ReferenceTrajectory> reference_;
  std::optional<nav_msgs::Odometry> odom_;
  double steering_rad_{0.0};
  double next_step_s_{0.0};
  bool parked_{false};
  bool stopping_{false};  ///< an emergency stop from the planner, until the next path
  Gear last_gear_{Gear::kDrive};
  bool auto_mode_{true};  ///< from /hmi/mode; AUTO until an HMI says otherwise
  std::string last_status_;
  ros::Publisher cmd_pub_, status_pub_, prediction_pub_;
  ros::Subscriber path_sub_, odom_sub_, status_sub_, mode_sub_, stop_sub_;
  boost::recursive_mutex reconfigure_mutex_;  // the server's, so that updateConfig() cannot deadlock it
  std::unique_ptr<dynamic_reconfigure::Server<autodrive::MpcWeightsConfig>> reconfigure_;
  diagnostic_updater::Updater diagnostics_;
  ros::Timer diagnostics_timer_;
  std::deque<StepRecord> steps_;
};

}  // namespace

int main(int argc, char** argv) {
  return autodrive::ros_bridge::run_node(argc, argv, "controller", [](ros::NodeHandle& nh, ros::NodeHandle& pnh) {
    ControllerNode node(nh, pnh);
    ros::spin();
  });
}
