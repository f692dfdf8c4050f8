// controller: the scenario's MPC or PID, one step per control period: on the
// first odometry stamped at or after each period's start (so that with the sim
// in lockstep every step sees the state of its own period, on any machine).
// In:  /drive_path (autodrive/DrivePath; a new path restarts the tracking), or
//      /path (nav_msgs/Path from another planner: directions from the poses), /odom,
//      /vehicle/status (the actual steering angle), /controller/set_weights
//      (std_msgs/Float64MultiArray: the MPC's 8 weights in the order of eq. 30),
//      /hmi/mode (std_msgs/String: commands only in AUTO, the default)
// Out: /cmd (autodrive/DriveCommand, mode AUTO, then PARKED), /controller/status
//      (ok, fallback, stopping, finished), /mpc/prediction (visualization_msgs/Marker).
// Parameters: ~scenario (file: vehicle, controller, speed profile, control period),
//      ~follow_nav_path (false: true follows /path instead of /drive_path),
//      ~mpc_time_cap_s (0: the config's wall-clock cap per solve; tests on a
//      loaded machine raise it, with the sim in lockstep the result then does
//      not depend on the machine's speed).

#include <memory>
#include <optional>

#include <ros/ros.h>
#include <std_msgs/Float64MultiArray.h>
#include <std_msgs/String.h>

#include "autodrive/core/error.hpp"
#include "autodrive/sim/scenario.hpp"
#include "autodrive/sim/stack.hpp"

#include "conversions.hpp"
#include "node.hpp"

namespace {

using namespace autodrive;

class ControllerNode {
 public:
  ControllerNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : sc_(sim::load_scenario(ros_bridge::scenario_file(pnh))),
        params_(vehicle::load_vehicle_params(sc_.vehicle_file)),
        controller_(sim::make_controller(sc_, params_, overrides(pnh))),
        speed_(sim::speed_profile(sc_, params_)) {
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
    weights_sub_ = nh.subscribe("controller/set_weights", 1, &ControllerNode::on_weights, this);
    mode_sub_ =
        nh.subscribe<std_msgs::String>("hmi/mode", 1, [this](const auto& m) { auto_mode_ = m->data == "AUTO"; });
    ROS_INFO("controller: %s every %.0f ms", controller_->name().c_str(), 1000.0 * sc_.control_dt_s);
  }

 private:
  static sim::ControllerOverrides overrides(const ros::NodeHandle& pnh) {
    sim::ControllerOverrides o;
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
  void on_weights(const std_msgs::Float64MultiArray& m) {
    auto* mpc = dynamic_cast<control::MpcController*>(controller_.get());
    if (mpc == nullptr || m.data.size() != 8) {
      ROS_ERROR(
          "controller: set_weights needs the MPC and 8 numbers (w_et w_epsi w_p w_pdot w_delta w_ddelta w_vdelta w_v)");
      return;
    }
    const auto& w = m.data;
    try {
      mpc->set_weights(control::MpcWeights{w[0], w[1], w[2], w[3], w[4], w[5], w[6], w[7]});
      ROS_INFO("controller: new MPC weights");
    } catch (const Error& e) {
      ROS_ERROR("controller: weights rejected: %s", e.what());
    }
  }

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
    const control::ControlOutput out = controller_->step(state, *reference_, now.toSec());
    parked_ = out.status == control::ControlStatus::kFinished && std::abs(state.vx_mps) < 0.05;
    cmd_pub_.publish(ros_bridge::to_msg(out.command, parked_ ? "PARKED" : "AUTO", now));
    publish_status(control::to_string(out.status));
    if (const auto* mpc = dynamic_cast<const control::MpcController*>(controller_.get())) {
      visualization_msgs::Marker m;
      m.header.frame_id = "map";
      m.header.stamp = now;
      m.ns = "mpc_prediction";
      m.type = visualization_msgs::Marker::LINE_STRIP;
      m.pose.orientation.w = 1.0;
      m.scale.x = 0.12;
      m.color.a = 1.0f, m.color.r = 1.0f, m.color.g = 0.1f, m.color.b = 0.8f;
      for (const Pose2& p : mpc->last_solution().predicted_poses) {
        geometry_msgs::Point g;
        g.x = p.x_m, g.y = p.y_m, g.z = 0.05;
        m.points.push_back(g);
      }
      prediction_pub_.publish(m);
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
  bool auto_mode_{true};  ///< from /hmi/mode; AUTO until an HMI says otherwise
  std::string last_status_;
  ros::Publisher cmd_pub_, status_pub_, prediction_pub_;
  ros::Subscriber path_sub_, odom_sub_, status_sub_, weights_sub_, mode_sub_;
};

}  // namespace

int main(int argc, char** argv) {
  return autodrive::ros_bridge::run_node(argc, argv, "controller", [](ros::NodeHandle& nh, ros::NodeHandle& pnh) {
    ControllerNode node(nh, pnh);
    ros::spin();
  });
}
