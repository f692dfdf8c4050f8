// can_bridge: the car computer's end of the drive-by-wire link on a CAN bus
// (hil::CarComputerLink: the safety gate and the frames of config/evan.dbc).
// In:  /cmd (autodrive/DriveCommand, the controller's), ~engage (std_msgs/Empty:
//      ask for AUTO again after a driver override or a cleared fault).
// Bus: STEER_CMD, PEDAL_CMD and MODE_HEARTBEAT for each command, and every
//      control period while the controller is silent (the gate's command
//      timeout and heartbeat loss apply); reads EPS_STATUS, PEDAL_STATUS and
//      STEERING_WHEEL (the driver's hand wheel).
// The gate engages when the controller's mode turns AUTO (and on ~engage),
//      not again by itself after a driver took over.
// Out: /can/gate (std_msgs/String, latched: MANUAL, AUTO or STOPPING, ": reason"
//      when the gate gave one), /can/driver (autodrive/DriveCommand, 20 Hz:
//      the driver's wheel over the steering ratio and pedals as read on the bus),
//      /diagnostics ("can_bridge: drive-by-wire gate": mode, faults, frames).
// Parameters: ~stack (a stack file: the van's steering limits and ratio, the
//      control period, the DBC of its can: section, or evan.dbc beside its vehicle file),
//      ~bus (socketcand://127.0.0.1:29536/can0, or socketcan://can0 for a real rig),
//      ~connect_timeout_s (10: wall seconds to wait for the bus to come up).

#include <memory>

#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>
#include <std_msgs/Empty.h>
#include <std_msgs/String.h>

#include "autodrive/core/error.hpp"
#include "autodrive/hil/can_loop.hpp"
#include "autodrive/hil/transport.hpp"
#include "autodrive/stack/config.hpp"
#include "autodrive/stack/config_io.hpp"

#include "conversions.hpp"
#include "node.hpp"

namespace {

using namespace autodrive;

// Connects, retrying while the bus (a hub started beside this node) is not up yet.
std::unique_ptr<hil::CanTransport> connect(const std::string& url, double timeout_s) {
  const hil::BusAddress address = hil::parse_bus_address(url);  // a malformed address fails at once
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(timeout_s);
  for (;;) {
    try {
      return hil::open_bus(address);
    } catch (const Error& e) {
      if (ros::WallTime::now() > until || !ros::ok()) throw;
      ROS_INFO_THROTTLE(2.0, "can_bridge: waiting for the bus: %s", e.what());
    }
    ros::WallDuration(0.2).sleep();
  }
}

class CanBridgeNode {
 public:
  CanBridgeNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : config_(stack::load_stack_config(ros_bridge::required_string(pnh, "stack"))),
        link_(hil::DbcDatabase::load(config_.can_dbc), stack::gate_config(config_), config_.vehicle.steering.ratio) {
    const std::string url = ros_bridge::required_string(pnh, "bus");
    double connect_timeout_s = 10.0;
    pnh.param("connect_timeout_s", connect_timeout_s, connect_timeout_s);
    if (!(connect_timeout_s > 0.0)) throw Error(pnh.resolveName("connect_timeout_s"), "expected a positive time");
    bus_ = connect(url, connect_timeout_s);
    gate_pub_ = nh.advertise<std_msgs::String>("can/gate", 5, true);
    driver_pub_ = nh.advertise<autodrive::DriveCommand>("can/driver", 5);
    cmd_sub_ = nh.subscribe("cmd", 10, &CanBridgeNode::on_command, this);
    engage_sub_ = pnh.subscribe("engage", 1, &CanBridgeNode::on_engage, this);
    // The bus is read every 2 ms of wall time; the silent-controller frames
    // and /can/driver run on the (simulated) control clock.
    read_timer_ = nh.createWallTimer(ros::WallDuration(0.002), [this](const ros::WallTimerEvent&) { drain(); });
    bus_timer_ = nh.createTimer(ros::Duration(config_.control_dt_s), [this](const ros::TimerEvent&) { on_bus_tick(); });
    driver_timer_ = nh.createTimer(ros::Duration(0.05), [this](const ros::TimerEvent&) { publish_driver(); });
    diagnostics_.setHardwareID("autodrive van");
    diagnostics_.add("drive-by-wire gate", this, &CanBridgeNode::diagnose);
    diagnostics_timer_ = nh.createTimer(ros::Duration(1.0), [this](const ros::TimerEvent&) { diagnostics_.update(); });
    publish_gate();
    ROS_INFO("can_bridge: on %s, DBC %s, command timeout %.2f s", url.c_str(), config_.can_dbc.c_str(),
             stack::gate_config(config_).command_timeout_s);
  }

 private:
  static double now() { return ros::Time::now().toSec(); }

  void drain() {
    hil::CanFrame f;
    const double t = now();
    try {
      while (bus_->receive(f, 0.0)) {
        link_.on_frame(f, t);
        ++received_;
      }
    } catch (const Error& e) {
      ROS_FATAL("can_bridge: %s", e.what());  // the bus is gone: nothing safe to do but stop
      ros::shutdown();
    }
    publish_gate();
  }

  void send(const std::array<hil::CanFrame, 3>& frames) {
    try {
      for (const hil::CanFrame& f : frames) bus_->send(f);
      sent_ += frames.size();
    } catch (const Error& e) {
      ROS_FATAL("can_bridge: %s", e.what());
      ros::shutdown();
    }
  }

  void on_command(const autodrive::DriveCommand& m) {
    drain();
    const double t = now();
    const bool auto_now = m.mode == "AUTO";
    if (auto_now && !controller_auto_ && link_.gate().mode() == hil::GateMode::kManual) engage(t, "the controller");
    controller_auto_ = auto_now;
    const Command cmd = ros_bridge::to_command(m);
    gear_ = cmd.gear;
    send(link_.step(cmd, t));
    last_cmd_t_ = t;
    publish_gate();
  }

  void on_engage(const std_msgs::Empty&) {
    drain();
    engage(now(), "~engage");
  }

  void engage(double t, const char* who) {
    if (link_.engage(t)) {
      ROS_INFO("can_bridge: AUTO (asked by %s)", who);
    } else {
      ROS_WARN("can_bridge: AUTO refused (asked by %s): %s", who, link_.gate().reason().c_str());
    }
    publish_gate();
  }

  void on_bus_tick() {
    const double t = now();
    if (last_cmd_t_ >= 0.0 && t - last_cmd_t_ < 1.5 * config_.control_dt_s) return;  // the commands keep the rate
    send(link_.frames(t));
    publish_gate();
  }

  void publish_driver() {
    driver_pub_.publish(ros_bridge::to_msg(link_.driver_command(gear_), "MANUAL", ros::Time::now()));
  }

  void publish_gate() {
    const hil::DriveByWireGate& g = link_.gate();
    std::string text = hil::to_string(g.mode());
    if (!g.reason().empty()) text += ": " + g.reason();
    if (text == gate_text_) return;
    gate_text_ = text;
    std_msgs::String m;
    m.data = text;
    gate_pub_.publish(m);
    ROS_INFO("can_bridge: gate %s", text.c_str());
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& d) {
    const hil::DriveByWireGate& g = link_.gate();
    if (g.faults() != hil::kFaultNone) {
      d.summary(diagnostic_msgs::DiagnosticStatus::ERROR, "fault latched: " + g.reason());
    } else if (g.mode() == hil::GateMode::kStopping) {
      d.summary(diagnostic_msgs::DiagnosticStatus::WARN, "controlled stop: " + g.reason());
    } else {
      d.summary(diagnostic_msgs::DiagnosticStatus::OK, hil::to_string(g.mode()));
    }
    d.add("mode", hil::to_string(g.mode()));
    d.add("reason", g.reason());
    d.add("faults", g.faults());
    d.add("override latched", g.override_latched());
    d.add("rejected frames", g.rejected_frames());
    d.add("frames sent", sent_);
    d.add("frames received", received_);
  }

  stack::StackConfig config_;
  hil::CarComputerLink link_;
  std::unique_ptr<hil::CanTransport> bus_;
  Gear gear_{Gear::kDrive};
  bool controller_auto_{false};
  double last_cmd_t_{-1.0};
  std::uint64_t sent_{0}, received_{0};
  std::string gate_text_;
  ros::Publisher gate_pub_, driver_pub_;
  ros::Subscriber cmd_sub_, engage_sub_;
  ros::WallTimer read_timer_;
  ros::Timer bus_timer_, driver_timer_, diagnostics_timer_;
  diagnostic_updater::Updater diagnostics_;
};

}  // namespace

int main(int argc, char** argv) {
  return autodrive::ros_bridge::run_node(argc, argv, "can_bridge", [](ros::NodeHandle& nh, ros::NodeHandle& pnh) {
    CanBridgeNode node(nh, pnh);
    ros::spin();
  });
}
