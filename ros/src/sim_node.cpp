// sim: the simulated van of a scenario and its world: plant, world, sensors,
// faults, the driver model and the rig emulator, stepped on a simulated clock
// (published on /clock, optionally faster than real time). No part of the
// driving stack runs here: the sensors' raw outputs go out, /cmd comes in.
// In:  /cmd (autodrive/DriveCommand; mode MANUAL: the driver drives, or the van brakes)
// Out, once per control period (the scenario's control_dt_s), the sample that
//      `autodrive run` gives its stack, in its order and with its noise:
//      /vehicle/status (actual steering and pedals), /gps/pose
//      (geometry_msgs/PoseStamped, map frame, when a fix is due and no fault
//      drops it), /lidar/points and /radar/points (sensor_msgs/PointCloud2,
//      map frame, when due), /vehicle/imu (sensor_msgs/Imu), then
//      /vehicle/odometry (nav_msgs/Odometry: wheel speed, yaw rate and the IMU's
//      lateral velocity; the stack steps on it; field use in conversions.hpp);
//      at 50 Hz /sim/truth (nav_msgs/Odometry: the true state, for evaluation);
//      /vehicle/marker; /sim/events (std_msgs/String: obstacle_appeared ID,
//      fault_start TYPE, fault_end TYPE, handover: ..., collision: ...; after a
//      collision the van stays put); with the rig /sim/rig (command frames
//      accepted, rejected, watchdog trips).
// Faults (the scenario's faults:): gps_dropout, gps_jump, lidar_miss,
//      radar_miss and steering_rate_limit as `autodrive run` injects them
//      (magnitude 0: a stuck steering actuator); mpc_timeout (car-side) and the
//      CAN link faults are refused at start-up.
// MANUAL: a scenario with a `manual:` route has a driver (sim::DriverModel) who
//      drives the van down it while the commands say MANUAL (or none come),
//      stops at its end and says so on /sim/events ("handover: ..."); then the
//      van stands braked until the commands of AUTO.
// The rig (~rig_bus): the sim is also the emulator of the EPS and the pedal box
//      on a CAN bus (hil::RigEmulator): it reports the steering angle and the
//      pedals (and, while the driver drives, the hand wheel) every tick, and
//      out of MANUAL the van gets the steering and pedals it decoded from the
//      command frames (sent by the can_bridge node), not those of /cmd (whose
//      gear it takes: the bus has no gear message).
// Parameters: ~scenario (file), ~real_time_factor (1.0), ~command_timeout_s (0.5),
//      ~lockstep (true: while commands come, each control period waits for
//      the command stamped with that period's time, for up to
//      ~lockstep_wait_s of wall time, so that a slow machine slows the
//      simulation instead of delaying the commands; with the rig also for
//      the command frames), ~rig_bus ("": no rig; socketcand://127.0.0.1:29536/can0),
//      ~hub_port (0: none; else a socketcand hub on 127.0.0.1 at this port, bus
//      can0, that the rig, the bridge and other tools join), ~rig_timeout_s (0.25).

#include <memory>

#include <algorithm>

#include <geometry_msgs/PoseStamped.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <std_msgs/String.h>

#include "autodrive/core/error.hpp"
#include "autodrive/hil/can_loop.hpp"
#include "autodrive/hil/transport.hpp"
#include "autodrive/map/map_io.hpp"
#include "autodrive/map/parking_lot.hpp"
#include "autodrive/sim/driver_model.hpp"
#include "autodrive/sim/scenario.hpp"
#include "autodrive/sim/sensors.hpp"
#include "autodrive/sim/world.hpp"
#include "autodrive/stack/planner.hpp"
#include "autodrive/vehicle/plant.hpp"

#include "conversions.hpp"
#include "node.hpp"

namespace {

using namespace autodrive;

// The scenario's faults that the sim injects, and which of them is active.
// mpc_timeout is the car computer's (its MPC), the CAN link faults need a
// lossy link the rig path does not have: refused, never silently ignored.
class Faults {
 public:
  /// `file`: the scenario's, for the messages.
  Faults(const std::vector<sim::Fault>& faults, const std::string& file) : faults_(faults), on_(faults.size(), false) {
    for (const sim::Fault& f : faults_) {
      switch (f.type) {
        case sim::FaultType::kMpcTimeout:
          throw Error(file + ": faults", "mpc_timeout is a fault of the car computer's MPC, not of the simulated van: "
                                           "the sim node cannot inject it (autodrive run can)");
        case sim::FaultType::kCanLoss:
        case sim::FaultType::kCanCorrupt:
        case sim::FaultType::kCanDelay:
          throw Error(file + ": faults", std::string(sim::to_string(f.type)) +
                                               ": the sim node's CAN path has no link faults (autodrive run injects them)");
        default:
          break;
      }
    }
  }
  const sim::Fault* active(sim::FaultType type, double t) const {
    for (const sim::Fault& f : faults_) {
      if (f.type == type && f.active(t)) return &f;
    }
    return nullptr;
  }
  /// The starts and ends at t, as "fault_start TYPE" / "fault_end TYPE".
  std::vector<std::string> update(double t) {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < faults_.size(); ++i) {
      const bool on = faults_[i].active(t);
      if (on == on_[i]) continue;
      out.push_back(std::string(on ? "fault_start " : "fault_end ") + sim::to_string(faults_[i].type));
      on_[i] = on;
    }
    return out;
  }

 private:
  std::vector<sim::Fault> faults_;
  std::vector<bool> on_;
};

class SimNode {
 public:
  SimNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : sc_(sim::load_scenario(ros_bridge::required_string(pnh, "scenario"))),
        params_(vehicle::load_vehicle_params(sc_.vehicle_file)),
        lot_(map::load_parking_lot(sc_.lot_file.empty() ? throw Error("~scenario", "the sim node needs a lot (map:)")
                                                        : sc_.lot_file)),
        plant_(params_, sc_.plant, initial_state()),
        world_(map::load_map(lot_.map_file), sc_.obstacles),
        sensors_(sc_.gps, sc_.odometry, sim::radar_config(sc_, params_), sc_.lidar, sc_.seed),
        footprint_(stack::van_footprint(params_)),
        faults_(sc_.faults, sc_.file) {
    double rtf = 1.0;
    pnh.param("real_time_factor", rtf, 1.0);
    pnh.param("command_timeout_s", command_timeout_s_, 0.5);
    if (!(rtf > 0.0 && rtf <= 100.0)) throw Error(pnh.resolveName("real_time_factor"), "expected 0 < value <= 100");
    if (!(command_timeout_s_ > 0.0)) throw Error(pnh.resolveName("command_timeout_s"), "expected a positive time");
    pnh.param("lockstep", lockstep_, true);
    pnh.param("lockstep_wait_s", lockstep_wait_s_, 1.0);
    if (!(lockstep_wait_s_ > 0.0)) throw Error(pnh.resolveName("lockstep_wait_s"), "expected a positive time");
    if (!sc_.manual_route.empty()) {
      driver_ = std::make_unique<sim::DriverModel>(sc_.manual_route, params_.geometry.wheelbase_m,
                                                   params_.steering.max_angle_rad, sc_.driver);
    }
    open_rig(pnh);
    period_ = kTick / rtf;
    substeps_ = static_cast<int>(std::lround(kTick / sc_.plant_dt_s));
    ticks_per_control_ = std::max(1L, std::lround(sc_.control_dt_s / kTick));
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
    cmd_sub_ = nh.subscribe("cmd", 10, &SimNode::on_command, this);
    ROS_INFO("sim: scenario %s, start (%.2f, %.2f, %.2f), %.1fx real time, %zu faults", sc_.name.c_str(), start_.x_m,
             start_.y_m, start_.yaw_rad, rtf, sc_.faults.size());
  }

  /// Runs until shutdown: one tick per kTick / real_time_factor of wall time.
  void spin() {
    control_tick(plant_.snapshot(), cmd_.gear, ros::Time(t_));  // t = 0: the first sample, the driver's first command
    ros::WallTime next = ros::WallTime::now();
    while (ros::ok()) {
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

  // The start, and the scenario's Monte Carlo draw from its seed (`randomize`:
  // start and obstacles moved), as `autodrive run` draws them.
  VehicleState initial_state() {
    start_ = sc_.start ? *sc_.start : lot_.entrance;
    sc_ = sim::randomized(sc_, &start_);
    VehicleState s;
    s.pose = start_;
    return s;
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
    const vehicle::PlantSnapshot snap = plant_.snapshot();
    hil::RigState r;
    r.steering_rad = snap.state.steering_rad;
    r.driver_present = driver_ && !handed_over_;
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

  // Lockstep: a controller that answered the last period gets this one's
  // command in before the plant moves on.
  void wait_for_command() {
    const bool active = last_cmd_t_ >= 0.0 && t_ - last_cmd_t_ <= 2.0 * sc_.control_dt_s + 1e-9;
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
                          "sim: no command frames on the bus for the controller's command at t = %.2f s (%d rejected): "
                          "is the can_bridge running?",
                          t_, rig_->rejected());
      }
      rig_frames_seen_ = rig_->accepted();
    }
  }

  void event(const std::string& text) {
    std_msgs::String m;
    m.data = text;
    events_pub_.publish(m);
    ROS_INFO("sim: t = %.2f s: %s", t_, text.c_str());
  }

  // The commands are fresh and not MANUAL: the stack drives.
  bool stack_drives() const {
    return last_cmd_t_ >= 0.0 && t_ - last_cmd_t_ <= command_timeout_s_ && mode_ != "MANUAL";
  }

  void tick() {
    // MANUAL (or no fresh command): the driver drives while there is one with
    // a route left, else the van brakes.
    Command applied = cmd_;
    if (!stack_drives()) {
      applied = Command{plant_.snapshot().state.steering_rad, 0.0, 100.0, cmd_.gear};
      if (driver_ && !handed_over_) applied = driver_cmd_;
    }
    if (rig_) {
      const hil::RigState r = rig_state();
      for (const hil::CanFrame& f : rig_->report(r)) bus_->send(f);
      drain_rig(r);
      // Out of MANUAL the actuators do what the rig decoded from the bus.
      if (stack_drives()) applied = rig_->applied(r, cmd_.gear, t_);
    }
    // A weak (magnitude 0: stuck) steering actuator, whichever way the command came.
    if (const sim::Fault* weak = faults_.active(sim::FaultType::kSteeringRateLimit, t_)) {
      const double step_rad = weak->magnitude * kTick;
      applied.steering_rad =
          applied_steering_ + std::clamp(applied.steering_rad - applied_steering_, -step_rad, step_rad);
    }
    applied_steering_ = applied.steering_rad;
    // After a collision the van stays where it hit (as a run of autodrive run ends there).
    if (!crashed_) {
      for (int i = 0; i < substeps_; ++i) plant_.step(applied, sc_.plant_dt_s);
    }
    ++ticks_;
    t_ = static_cast<double>(ticks_) / kTicksPerSecond;  // exact at each control period (8.0, not 7.9999...)
    const ros::Time now(t_);
    rosgraph_msgs::Clock clock;
    clock.clock = now;
    clock_pub_.publish(clock);

    const vehicle::PlantSnapshot snap = plant_.snapshot();
    if (ticks_ % 2 == 0) truth_pub_.publish(ros_bridge::to_odometry(snap.state, "map", "base_link", now));
    if (ticks_ % 10 == 0) marker_pub_.publish(van_marker(snap.state.pose, now));
    if (rig_ && ticks_ % 100 == 0) {
      std_msgs::String m;
      m.data = "accepted " + std::to_string(rig_->accepted()) + ", rejected " + std::to_string(rig_->rejected()) +
               ", watchdog trips " + std::to_string(rig_->timeouts());
      rig_pub_.publish(m);
    }
    const bool hit = world_.collides(footprint_.polygon(snap.state.pose));
    if (hit && !crashed_) event("collision: the van stops here");
    crashed_ = crashed_ || hit;
    if (ticks_ % ticks_per_control_ == 0) control_tick(snap, applied.gear, now);
  }

  // The start of a control period: the sample, the driver's next command, and
  // (lockstep) the wait for the stack's command of this period.
  void control_tick(const vehicle::PlantSnapshot& snap, Gear gear, const ros::Time& now) {
    sample(snap, gear, now);
    if (driver_ && !handed_over_ && !stack_drives()) {
      driver_cmd_ = driver_->step(snap.state, sc_.control_dt_s);
      if (driver_->arrived(snap.state)) {
        handed_over_ = true;
        event("handover: the driver stopped at the end of the manual route");
      }
    }
    wait_for_command();
  }

  // One control period's sample, as sim::run_scenario takes it: the faults'
  // changes, the world, then odometry, GPS, lidar and radar in that order
  // (every sensor sampled even when a fault drops its output, so that the
  // noise sequence stays that of a run without the fault). The wheel
  // odometry goes out last: the stack steps on it.
  void sample(const vehicle::PlantSnapshot& snap, Gear gear, const ros::Time& now) {
    const VehicleState& truth = snap.state;
    for (const std::string& e : faults_.update(t_)) event(e);
    for (const std::string& id : world_.update(t_, truth.pose.position())) event("obstacle_appeared " + id);
    double speed = 0.0, yaw_rate = 0.0;
    sensors_.odometry(truth, speed, yaw_rate);
    const double lateral = truth.vy_mps - params_.geometry.lr_m * truth.yaw_rate_radps;  // the IMU's
    const Command actual{truth.steering_rad, snap.pedal_pct, snap.brake_pct, gear};
    status_pub_.publish(ros_bridge::to_msg(actual, mode_, now));
    Pose2 fix;
    if (sensors_.gps(t_, truth.pose, fix) && !faults_.active(sim::FaultType::kGpsDropout, t_)) {
      if (const sim::Fault* jump = faults_.active(sim::FaultType::kGpsJump, t_)) fix.x_m += jump->magnitude;
      geometry_msgs::PoseStamped g;
      g.header.frame_id = "map";
      g.header.stamp = now;
      g.pose = ros_bridge::to_msg(fix);
      gps_pub_.publish(g);
    }
    stack::Scan scan;
    if (sensors_.lidar(t_, truth.pose, world_, scan) && !faults_.active(sim::FaultType::kLidarMiss, t_)) {
      lidar_pub_.publish(ros_bridge::to_cloud(scan, "map", now));
    }
    if (sensors_.radar(t_, truth.pose, world_, scan) && !faults_.active(sim::FaultType::kRadarMiss, t_)) {
      radar_pub_.publish(ros_bridge::to_cloud(scan, "map", now));
    }
    imu_pub_.publish(ros_bridge::to_imu(truth, now));
    wheels_pub_.publish(ros_bridge::to_wheel_odometry(speed, yaw_rate, lateral, now));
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
  Pose2 start_;
  vehicle::VehiclePlant plant_;
  sim::World world_;
  sim::Sensors sensors_;
  collision::Footprint footprint_;
  Faults faults_;
  double applied_steering_{0.0};
  std::unique_ptr<sim::DriverModel> driver_;  ///< MANUAL: the scenario's driver, if it has a route
  Command driver_cmd_{0.0, 0.0, 100.0, Gear::kDrive};
  bool handed_over_{false};
  Command cmd_{0.0, 0.0, 100.0, Gear::kDrive};
  std::string mode_{"MANUAL"};
  double t_{0.0}, last_cmd_t_{-1.0}, last_cmd_stamp_{-1.0}, command_timeout_s_{0.5};
  double period_{0.01}, lockstep_wait_s_{1.0};
  bool lockstep_{true};
  long ticks_{0}, ticks_per_control_{10};
  int substeps_{5};
  bool crashed_{false};
  std::unique_ptr<hil::CanHub> hub_;       ///< ~hub_port: the bus the rig and the bridge share
  std::unique_ptr<hil::RigEmulator> rig_;  ///< ~rig_bus: the sim is the rig
  std::unique_ptr<hil::CanTransport> bus_;
  std::uint64_t rig_frames_seen_{0};
  ros::Publisher rig_pub_;  ///< sim/rig: the rig's counts of command frames, each simulated second
  ros::Publisher clock_pub_, wheels_pub_, imu_pub_, gps_pub_, truth_pub_, status_pub_, lidar_pub_, radar_pub_, events_pub_, marker_pub_;
  ros::Subscriber cmd_sub_;
};

}  // namespace

int main(int argc, char** argv) {
  return autodrive::ros_bridge::run_node(argc, argv, "sim", [](ros::NodeHandle& nh, ros::NodeHandle& pnh) {
    SimNode node(nh, pnh);
    node.spin();
  });
}
