#include "autodrive/sim/simulated_van.hpp"

#include <algorithm>
#include <cmath>

namespace autodrive::sim {

namespace {

VehicleState initial_state(const Pose2& start, double speed_mps) {
  VehicleState s;
  s.pose = start;
  s.vx_mps = speed_mps;
  return s;
}

}  // namespace

SimulatedVan::SimulatedVan(const Scenario& drawn, const vehicle::VehicleParams& params,
                           const map::OccupancyGrid& static_map, const Pose2& start, const hil::GateConfig& gate,
                           const std::string& can_log)
    : sc_(drawn),
      params_(params),
      plant_(params, drawn.plant, initial_state(start, drawn.start_speed_mps)),
      snap_(plant_.snapshot()),
      world_(static_map, drawn.obstacles),
      sensors_(drawn.gps, drawn.odometry, radar_config(drawn, params), drawn.lidar, drawn.seed),
      fault_was_active_(drawn.faults.size(), false),
      applied_steering_(snap_.state.steering_rad),
      substeps_(static_cast<int>(std::lround(drawn.control_dt_s / drawn.plant_dt_s))) {
  if (!drawn.manual_route.empty()) {
    driver_ = std::make_unique<DriverModel>(drawn.manual_route, params.geometry.wheelbase_m,
                                            params.steering.max_angle_rad, drawn.driver);
  }
  if (!drawn.can_dbc.empty()) {
    can_ = std::make_unique<hil::CanLoop>(hil::DbcDatabase::load(drawn.can_dbc), gate, can_log, 0.25,
                                          params.steering.ratio);
  }
}

const Fault* SimulatedVan::fault(FaultType type, double t) const noexcept {
  for (const Fault& f : sc_.faults) {
    if (f.type == type && f.active(t)) return &f;
  }
  return nullptr;
}

stack::Measurements SimulatedVan::sense(double t, std::vector<stack::Event>& events) {
  for (std::size_t i = 0; i < sc_.faults.size(); ++i) {
    const bool on = sc_.faults[i].active(t);
    if (on == fault_was_active_[i]) continue;
    events.push_back({t, on ? "fault_start" : "fault_end", to_string(sc_.faults[i].type)});
    faults_injected_ += on ? 1 : 0;
    fault_was_active_[i] = on;
  }
  snap_ = plant_.snapshot();
  const VehicleState& truth = snap_.state;
  for (const std::string& id : world_.update(t, truth.pose.position())) events.push_back({t, "obstacle_appeared", id});

  stack::Measurements m;
  m.t_s = t;
  sensors_.odometry(truth, m.speed_mps, m.yaw_rate_radps);
  m.lateral_mps = truth.vy_mps - params_.geometry.lr_m * truth.yaw_rate_radps;  // the IMU's
  m.motion = truth;  // the IMU and the EPS's angle sensor, noise-free
  Pose2 fix;
  if (sensors_.gps(t, truth.pose, fix) && fault(FaultType::kGpsDropout, t) == nullptr) {
    if (const Fault* jump = fault(FaultType::kGpsJump, t)) fix.x_m += jump->magnitude;
    m.gps = fix;
  }
  Scan scan;
  if (sensors_.lidar(t, truth.pose, world_, scan) && fault(FaultType::kLidarMiss, t) == nullptr) {
    m.scans.push_back(scan);
  }
  if (sensors_.radar(t, truth.pose, world_, scan) && fault(FaultType::kRadarMiss, t) == nullptr) {
    m.scans.push_back(scan);
  }
  return m;
}

void SimulatedVan::start(bool in_auto, std::vector<stack::Event>& events) {
  if (!can_) return;
  // With a driver the gate stays in MANUAL (the driver drives through the
  // rig's wheel and pedals) until the handover engages it.
  if (in_auto) engage_gate(0.0, events);
  gate_mode_ = can_->gate().mode();
  events.push_back({0.0, "gate", hil::to_string(gate_mode_)});
}

bool SimulatedVan::engage_gate(double t, std::vector<stack::Event>& events) {
  if (!can_) return true;
  hil::RigState rig;
  rig.steering_rad = plant_.snapshot().state.steering_rad;
  if (!can_->engage(rig, t)) {
    events.push_back({t, "gate", can_->gate().reason()});
    gate_refused_ = true;
    return false;
  }
  return true;
}

Command SimulatedVan::drive(double t, bool& handed_over, std::vector<stack::Event>& events) {
  handed_over = false;
  if (!driver_) return Command{};
  const Command c = driver_->step(snap_.state, sc_.control_dt_s);
  if (driver_->arrived(snap_.state)) {
    // The driver stopped at the entrance and hands over: the space was
    // picked; the driver lets go of the wheel and the pedals, the gate engages.
    events.push_back({t, "handover", "driver stopped at the end of the manual route"});
    handed_over = engage_gate(t, events);
  }
  return c;
}

void SimulatedVan::actuate(const Command& cmd, bool manual, double t, std::vector<stack::Event>& events) {
  Command applied = cmd;
  if (can_) {
    hil::RigState rig;
    rig.steering_rad = snap_.state.steering_rad;
    if (manual) {  // the driver model at the rig's wheel and pedals
      rig.driver_present = true;
      rig.driver_wheel_rad = cmd.steering_rad * params_.steering.ratio;
      rig.driver_accel_pct = cmd.pedal_pct;
      rig.driver_brake_pct = cmd.brake_pct;
    }
    const Fault* delay = fault(FaultType::kCanDelay, t);
    can_->set_link_fault({fault(FaultType::kCanLoss, t) != nullptr, fault(FaultType::kCanCorrupt, t) != nullptr,
                          delay ? delay->magnitude : 0.0});
    const int watchdog = can_->rig_timeouts();
    applied = can_->step(cmd, rig, t);
    if (can_->rig_timeouts() != watchdog) {
      events.push_back({t, "rig_watchdog", "no valid command frame for 0.25 s: the rig brakes"});
    }
    if (can_->gate().mode() != gate_mode_) {
      gate_mode_ = can_->gate().mode();
      events.push_back({t, "gate", std::string(hil::to_string(gate_mode_)) + ": " + can_->gate().reason()});
    }
  }
  // A weak EPS limits what the actuator does, whichever way the command
  // reached it (directly or through the CAN loop's rig).
  if (const Fault* weak = fault(FaultType::kSteeringRateLimit, t)) {
    const double step_rad = weak->magnitude * sc_.control_dt_s;
    applied.steering_rad =
        applied_steering_ + std::clamp(applied.steering_rad - applied_steering_, -step_rad, step_rad);
  }
  applied_steering_ = applied.steering_rad;
  for (int i = 0; i < substeps_; ++i) plant_.step(applied, sc_.plant_dt_s);
}

}  // namespace autodrive::sim
