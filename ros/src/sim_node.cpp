// sim: the simulated van of a scenario and its world (sim::SimulatedVan, the
// class `autodrive run` drives: plant, world, sensors, faults, driver model,
// and with a scenario's `can` section its CAN loop), stepped on a simulated
// clock (/clock, 10 ms ticks, optionally faster than real time). No part of
// the driving stack runs here: the sensors' raw outputs go out, /cmd comes in.
// In:  /cmd (autodrive/DriveCommand; mode MANUAL: the driver drives, or the van brakes)
// Out, once per control period (the scenario's control_dt_s), the sample that
//      `autodrive run` gives its stack (SimulatedVan::sense: its order, its
//      noise, its faults): /vehicle/status (actual steering and pedals),
//      /gps/pose (geometry_msgs/PoseStamped, map frame, when a fix is due and
//      no fault drops it), /lidar/points and /radar/points
//      (sensor_msgs/PointCloud2, map frame, when due and not dropped),
//      /vehicle/imu (sensor_msgs/Imu), then /vehicle/odometry (nav_msgs/Odometry:
//      wheel speed, yaw rate and the IMU's lateral velocity; the stack steps on
//      it; field use in conversions.hpp); at 50 Hz /sim/truth (nav_msgs/Odometry:
//      the true state, for evaluation; the plant moves a whole control period at
//      the period's start, as in autodrive run, so between periods it is the
//      state at the period's end); /vehicle/marker; /sim/events (std_msgs/String,
//      the line format of /stack/events: fault_start, fault_end,
//      obstacle_appeared, handover, gate, rig_watchdog, collision; after a
//      collision the van stays put); with the rig /sim/rig (command frames
//      accepted, rejected, watchdog trips).
// Faults (the scenario's faults:): as autodrive run injects them (gps_dropout,
//      gps_jump, lidar_miss, radar_miss, steering_rate_limit with magnitude 0 a
//      stuck actuator; the CAN link faults in a scenario's own CAN loop);
//      mpc_timeout (a fault of the car computer's MPC) is refused at start-up.
// MANUAL: a scenario with a `manual:` route has a driver (sim::DriverModel) who
//      drives the van down it while the commands say MANUAL (or none come),
//      stops at its end and says so on /sim/events (handover); then the
//      van stands braked until the commands of AUTO. With ~driver_presses_auto
//      the driver also sets AUTO on /hmi/set_mode then, before that period's
//      sample goes out (as autodrive run hands over in the step the driver stops).
// The rig (~rig_bus): the sim is also the emulator of the EPS and the pedal box
//      on a CAN bus (hil::RigEmulator): it reports the steering angle and the
//      pedals (and, while the driver drives, the hand wheel) every tick, and
//      out of MANUAL the van gets the steering and pedals it decoded from the
//      command frames (sent by the can_bridge node), not those of /cmd (whose
//      gear it takes: the bus has no gear message). Not with a scenario that
//      has its own CAN loop (a `can` section): refused.
// Parameters: ~scenario (file), ~real_time_factor (1.0), ~command_timeout_s (0.5),
//      ~lockstep (true: while commands come, each control period waits for
//      the command stamped with that period's time, for up to
//      ~lockstep_wait_s of wall time, so that a slow machine slows the
//      simulation instead of delaying the commands; with the rig also for
//      the command frames), ~rig_bus ("": no rig; socketcand://127.0.0.1:29536/can0),
//      ~hub_port (0: none; else a socketcand hub on 127.0.0.1 at this port, bus
//      can0, that the rig, the bridge and other tools join), ~rig_timeout_s (0.25),
//      ~driver_presses_auto (false).

#include <algorithm>
#include <cmath>
#include <memory>

#include <geometry_msgs/PoseStamped.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <std_msgs/String.h>

#include "autodrive/core/error.hpp"
#include "autodrive/hil/can_loop.hpp"
#include "autodrive/hil/transport.hpp"
#include "autodrive/map/map_io.hpp"
#include "autodrive/map/parking_lot.hpp"
#include "autodrive/sim/scenario.hpp"
#include "autodrive/sim/simulated_van.hpp"
#include "autodrive/stack/planner.hpp"

#include "conversions.hpp"
#include "node.hpp"

namespace {

using namespace autodrive;

// The scenario as the sim node runs it: validated for what it cannot do here.
sim::Scenario load_for_ros(const std::string& file) {
  sim::Scenario sc = sim::load_scenario(file);
  for (const sim::Fault& f : sc.faults) {
    if (f.type == sim::FaultType::kMpcTimeout) {
      throw Error(sc.file + ": faults",
                  "mpc_timeout is a fault of the car computer's MPC, not of the simulated van: "
                  "the sim node cannot inject it (autodrive run can)");
    }
  }
  if (sc.lot_file.empty()) throw Error(sc.file, "the sim node needs a lot (map:)");
  return sc;
}

class SimNode {
 public:
  SimNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : sc_(load_for_ros(ros_bridge::required_string(pnh, "scenario"))),
        params_(vehicle::load_vehicle_params(sc_.vehicle_file)),
        lot_(map::load_parking_lot(sc_.lot_file)),
        static_map_(map::load_map(lot_.map_file)),
        drawn_(draw()),
        radar_mount_(sim::radar_config(drawn_, params_).mount),
        van_(drawn_, params_, static_map_, start_, stack::gate_config(sim::stack_config(sc_)), ""),
        footprint_(stack::van_footprint(params_)) {
    double rtf = 1.0;
    pnh.param("real_time_factor", rtf, 1.0);
    pnh.param("command_timeout_s", command_timeout_s_, 0.5);
    if (!(rtf > 0.0 && rtf <= 100.0)) throw Error(pnh.resolveName("real_time_factor"), "expected 0 < value <= 100");
    if (!(command_timeout_s_ > 0.0)) throw Error(pnh.resolveName("command_timeout_s"), "expected a positive time");
    pnh.param("lockstep", lockstep_, true);
    pnh.param("lockstep_wait_s", lockstep_wait_s_, 1.0);
    if (!(lockstep_wait_s_ > 0.0)) throw Error(pnh.resolveName("lockstep_wait_s"), "expected a positive time");
    has_driver_ = !drawn_.manual_route.empty();
    pnh.param("driver_presses_auto", driver_presses_auto_, false);
    if (driver_presses_auto_) set_mode_pub_ = nh.advertise<std_msgs::String>("hmi/set_mode", 1);
    open_rig(pnh);
    period_ = kTick / rtf;
    ticks_per_control_ = std::max(1L, std::lround(drawn_.control_dt_s / kTick));
    clock_pub_ = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
    wheels_pub_ = nh.advertise<nav_msgs::Odometry>("vehicle/odometry", 10);
    imu_pub_ = nh.advertise<sensor_msgs::Imu>("vehicle/imu", 10);
    gps_pub_ = nh.advertise<geometry_msgs::PoseStamped>("gps/pose", 10);
    truth_pub_ = nh.advertise<nav_msgs::Odometry>("sim/truth", 10);
    status_pub_ = nh.advertise<autodrive::DriveCommand>("vehicle/status", 10);
    lidar_pub_ = nh.advertise<sensor_msgs::PointCloud2>("lidar/points", 2);
    radar_pub_ = nh.advertise<sensor_msgs::PointCloud2>("radar/points", 2);
    events_pub_ = nh.advertise<std_msgs::String>("sim/events", 20);
    marker_pub_ = nh.advertise<visualization_msgs::Marker>("vehicle/marker", 2);
    cmd_sub_ = nh.subscribe("cmd", 10, &SimNode::on_command, this, ros::TransportHints().tcpNoDelay());
    // With its own CAN loop the scenario's gate engages at once when no driver drives first (as autodrive run).
    std::vector<stack::Event> events;
    van_.start(!has_driver_, events);
    publish(events);
    if (van_.gate_refused()) throw Error(sc_.file, "the scenario's CAN gate refused AUTO at the start");
    ROS_INFO("sim: scenario %s, start (%.2f, %.2f, %.2f), %.1fx real time, %zu faults%s", sc_.name.c_str(), start_.x_m,
             start_.y_m, start_.yaw_rad, rtf, sc_.faults.size(), van_.has_can() ? ", its own CAN loop" : "");
  }

  /// Runs until shutdown: one tick per kTick / real_time_factor of wall time;
  /// each control period starts with the van's sample and the command for it.
  void spin() {
    ros::WallTime next = ros::WallTime::now();
    while (ros::ok()) {
      if (ticks_ % ticks_per_control_ == 0) control_period();
      ++ticks_;
      t_ = static_cast<double>(ticks_) / kTicksPerSecond;  // exact at each control period (8.0, not 7.9999...)
      tick();
      ros::spinOnce();
      next += ros::WallDuration(period_);
      const ros::WallTime now = ros::WallTime::now();
      if (next > now) {
        (next - now).sleep();
      } else {
        next = now;  // behind: do not try to catch up in a burst
      }
    }
  }

 private:
  static constexpr double kTicksPerSecond = 100.0;
  static constexpr double kTick = 1.0 / kTicksPerSecond;  // simulated seconds per timer tick (= /clock resolution)

  // The scenario's Monte Carlo draw from its seed (`randomize`: start and
  // obstacles moved), as `autodrive run` draws it.
  sim::Scenario draw() {
    start_ = sc_.start ? *sc_.start : lot_.entrance;
    return sim::randomized(sc_, &start_);
  }

  void open_rig(ros::NodeHandle& pnh) {
    int hub_port = 0;
    pnh.param("hub_port", hub_port, 0);
    if (hub_port < 0 || hub_port > 65535) throw Error(pnh.resolveName("hub_port"), "expected 0 (none) or a TCP port");
    if (hub_port > 0) {
      hub_ = std::make_unique<hil::CanHub>("127.0.0.1", hub_port, "can0");
      ROS_INFO("sim: CAN hub (socketcand) on 127.0.0.1:%d, bus can0", hub_->port());
    }
    std::string url;
    pnh.param("rig_bus", url, url);
    if (url.empty()) return;
    if (van_.has_can()) {
      throw Error(pnh.resolveName("rig_bus"),
                  sc_.file + " has its own CAN loop (a can: section): no rig on a bus beside it");
    }
    double timeout_s = 0.25;
    pnh.param("rig_timeout_s", timeout_s, timeout_s);
    const std::string dbc = sim::can_dbc_file(sc_);
    rig_ = std::make_unique<hil::RigEmulator>(hil::DbcDatabase::load(dbc), timeout_s);
    bus_ = hil::open_bus(url);
    rig_pub_ = ros::NodeHandle().advertise<std_msgs::String>("sim/rig", 2, true);
    ROS_INFO("sim: the rig (EPS, pedals, hand wheel) on %s, DBC %s", url.c_str(), dbc.c_str());
  }

  // What the rig's sensors report: the EPS's angle, the pedals, and while the
  // driver drives, the hand wheel (the road-wheel angle times the steering ratio).
  hil::RigState rig_state() const {
    hil::RigState r;
    r.steering_rad = van_.final_state().state.steering_rad;
    r.driver_present = has_driver_ && !handed_over_;
    if (r.driver_present) {
      r.driver_wheel_rad = driver_cmd_.steering_rad * params_.steering.ratio;
      r.driver_accel_pct = driver_cmd_.pedal_pct;
      r.driver_brake_pct = driver_cmd_.brake_pct;
    }
    return r;
  }

  // The command frames that have arrived, into the rig.
  void drain_rig(const hil::RigState& r, double wait_s = 0.0) {
    hil::CanFrame f;
    while (bus_->receive(f, wait_s)) {
      rig_->on_frame(f, r, t_);
      wait_s = 0.0;
    }
  }

  void on_command(const autodrive::DriveCommand& m) {
    cmd_ = ros_bridge::to_command(m);
    mode_ = m.mode;
    last_cmd_t_ = t_;
    last_cmd_stamp_ = m.header.stamp.toSec();
  }

  // The commands are fresh and not MANUAL: the stack drives.
  bool stack_drives() const {
    return last_cmd_t_ >= 0.0 && t_ - last_cmd_t_ <= command_timeout_s_ && mode_ != "MANUAL";
  }

  // Lockstep: a stack that answered the last period gets this one's command
  // in before the plant moves on.
  void wait_for_command() {
    const bool active = last_cmd_t_ >= 0.0 && t_ - last_cmd_t_ <= 2.0 * drawn_.control_dt_s + 1e-9;
    if (!lockstep_ || !active) return;
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(lockstep_wait_s_);
    while (ros::ok() && last_cmd_stamp_ + 1e-6 < t_ && ros::WallTime::now() < deadline) {
      ros::spinOnce();
      ros::WallDuration(0.0002).sleep();
    }
    // With the rig: the bridge's three frames for that command, too.
    if (rig_) {
      const hil::RigState r = rig_state();
      while (ros::ok() && rig_->accepted() < rig_frames_seen_ + 3 && ros::WallTime::now() < deadline) {
        drain_rig(r, 0.0005);
      }
      if (rig_->accepted() < rig_frames_seen_ + 3) {
        ROS_WARN_THROTTLE(5.0,
                          "sim: no command frames on the bus for the stack's command at t = %.2f s (%d rejected): "
                          "is the can_bridge running?",
                          t_, rig_->rejected());
      }
      rig_frames_seen_ = rig_->accepted();
    }
  }

  void publish(const std::vector<stack::Event>& events) {
    for (const stack::Event& e : events) {
      std_msgs::String m;
      m.data = ros_bridge::to_line(e);
      events_pub_.publish(m);
      ROS_INFO("sim: %s", m.data.c_str());
    }
  }

  // A control period at t_, as sim::run_scenario steps one: the sample, the
  // collision check, the driver (MANUAL), the stack's command (lockstep), and
  // the plant moved one period under the command.
  void control_period() {
    const ros::Time now(t_);
    std::vector<stack::Event> events;
    const stack::Measurements m = van_.sense(t_, events);
    const vehicle::PlantSnapshot& snap = van_.truth();
    if (!crashed_ && van_.world().collides(footprint_.polygon(snap.state.pose))) {
      crashed_ = true;  // the van stays where it hit (as a run of autodrive run ends there)
      events.push_back({t_, "collision", "the van stops here"});
    }
    if (has_driver_ && !handed_over_ && !stack_drives()) {
      bool handed_over = false;
      driver_cmd_ = van_.drive(t_, handed_over, events);
      handed_over_ = handed_over;
      if (handed_over_ && driver_presses_auto_) {  // the driver presses the HMI's AUTO as they stop
        std_msgs::String a;
        a.data = "AUTO";
        set_mode_pub_.publish(a);
      }
    }
    publish(events);
    events.clear();
    publish_sample(m, snap, now);  // after the handover's AUTO: the stack steps on the sample's odometry
    wait_for_command();

    // Out of MANUAL the stack's command (through the rig: what it decoded);
    // else the driver's while there is one with a route left, else the brake.
    const bool manual = !stack_drives();
    Command cmd = cmd_;
    if (manual) {
      cmd = has_driver_ && !handed_over_ ? driver_cmd_ : Command{snap.state.steering_rad, 0.0, 100.0, cmd_.gear};
    } else if (rig_) {
      const hil::RigState r = rig_state();
      drain_rig(r);
      cmd = rig_->applied(r, cmd_.gear, t_);
    }
    gear_ = cmd.gear;
    if (!crashed_) van_.actuate(cmd, manual, t_, events);
    publish(events);
  }

  // The sample in the order the stack reads it; the wheel odometry last.
  void publish_sample(const stack::Measurements& m, const vehicle::PlantSnapshot& snap, const ros::Time& now) {
    const Command actual{snap.state.steering_rad, snap.pedal_pct, snap.brake_pct, gear_};
    status_pub_.publish(ros_bridge::to_msg(actual, mode_, now));
    if (m.gps) {
      geometry_msgs::PoseStamped g;
      g.header.frame_id = "map";
      g.header.stamp = now;
      g.pose = ros_bridge::to_msg(*m.gps);
      gps_pub_.publish(g);
    }
    // Which sensor a scan is from: its origin is where that sensor sits on the true van.
    const Point2 radar_at = snap.state.pose.compose(radar_mount_).position();
    for (const stack::Scan& scan : m.scans) {
      const bool radar = std::hypot(scan.origin.x_m - radar_at.x_m, scan.origin.y_m - radar_at.y_m) < 1e-9;
      (radar ? radar_pub_ : lidar_pub_).publish(ros_bridge::to_cloud(scan, "map", now));
    }
    imu_pub_.publish(ros_bridge::to_imu(m.motion, now));
    wheels_pub_.publish(ros_bridge::to_wheel_odometry(m.speed_mps, m.yaw_rate_radps, m.lateral_mps, now));
  }

  // Between control periods: the clock, the truth, the rig's reports.
  void tick() {
    const ros::Time now(t_);
    rosgraph_msgs::Clock clock;
    clock.clock = now;
    clock_pub_.publish(clock);
    const vehicle::PlantSnapshot snap = van_.final_state();
    if (ticks_ % 2 == 0) truth_pub_.publish(ros_bridge::to_odometry(snap.state, "map", "base_link", now));
    if (ticks_ % 10 == 0) marker_pub_.publish(van_marker(snap.state.pose, now));
    if (rig_) {
      const hil::RigState r = rig_state();
      for (const hil::CanFrame& f : rig_->report(r)) bus_->send(f);
      drain_rig(r);
      if (ticks_ % 100 == 0) {
        std_msgs::String m;
        m.data = "accepted " + std::to_string(rig_->accepted()) + ", rejected " + std::to_string(rig_->rejected()) +
                 ", watchdog trips " + std::to_string(rig_->timeouts());
        rig_pub_.publish(m);
      }
    }
  }

  // The van's body as a box (frame map: RViz needs no tf for it).
  visualization_msgs::Marker van_marker(const Pose2& rear_axle, const ros::Time& stamp) const {
    const collision::Footprint& fp = footprint_;
    visualization_msgs::Marker m;
    m.header.frame_id = "map";
    m.header.stamp = stamp;
    m.ns = "van";
    m.type = visualization_msgs::Marker::CUBE;
    m.pose = ros_bridge::to_msg(fp.center_pose(rear_axle));
    m.pose.position.z = 0.9;
    m.scale.x = 2.0 * fp.half_length_m();
    m.scale.y = 2.0 * fp.half_width_m();
    m.scale.z = 1.8;
    m.color.a = 0.9f, m.color.r = 0.1f, m.color.g = 0.3f, m.color.b = 1.0f;
    return m;
  }

  sim::Scenario sc_;
  vehicle::VehicleParams params_;
  map::ParkingLot lot_;
  map::OccupancyGrid static_map_;
  Pose2 start_;
  sim::Scenario drawn_;  ///< sc_ with its Monte Carlo draw (the van keeps a reference)
  Pose2 radar_mount_;
  sim::SimulatedVan van_;
  collision::Footprint footprint_;
  bool has_driver_{false}, handed_over_{false}, crashed_{false};
  bool driver_presses_auto_{false};  ///< the driver sets AUTO on /hmi/set_mode at the handover
  ros::Publisher set_mode_pub_;
  Command driver_cmd_{0.0, 0.0, 100.0, Gear::kDrive};
  Command cmd_{0.0, 0.0, 100.0, Gear::kDrive};
  Gear gear_{Gear::kDrive};
  std::string mode_{"MANUAL"};
  double t_{0.0}, last_cmd_t_{-1.0}, last_cmd_stamp_{-1.0}, command_timeout_s_{0.5};
  double period_{0.01}, lockstep_wait_s_{1.0};
  bool lockstep_{true};
  long ticks_{0}, ticks_per_control_{10};
  std::unique_ptr<hil::CanHub> hub_;       ///< ~hub_port: the bus the rig and the bridge share
  std::unique_ptr<hil::RigEmulator> rig_;  ///< ~rig_bus: the sim is the rig
  std::unique_ptr<hil::CanTransport> bus_;
  std::uint64_t rig_frames_seen_{0};
  ros::Publisher rig_pub_;  ///< sim/rig: the rig's counts of command frames, each simulated second
  ros::Publisher clock_pub_, wheels_pub_, imu_pub_, gps_pub_, truth_pub_, status_pub_, lidar_pub_, radar_pub_,
      events_pub_, marker_pub_;
  ros::Subscriber cmd_sub_;
};

}  // namespace

int main(int argc, char** argv) {
  return autodrive::ros_bridge::run_node(argc, argv, "sim", [](ros::NodeHandle& nh, ros::NodeHandle& pnh) {
    SimNode node(nh, pnh);
    node.spin();
  });
}
