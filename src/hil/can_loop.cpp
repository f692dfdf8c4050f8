#include "autodrive/hil/can_loop.hpp"

#include <algorithm>

#include "autodrive/core/error.hpp"
#include "autodrive/hil/candump.hpp"

namespace autodrive::hil {

CarComputerLink::CarComputerLink(const DbcDatabase& db, const GateConfig& gate, double steering_ratio)
    : gate_(db, gate), tx_(db), steering_ratio_(steering_ratio) {
  if (!(steering_ratio > 0.0)) throw Error("CAN link", "steering_ratio must be > 0");
}

bool CarComputerLink::engage(double t_s) {
  gate_.on_heartbeat(t_s);
  return gate_.request_auto(t_s);
}

std::array<CanFrame, 3> CarComputerLink::step(const Command& cmd, double t_s) {
  gate_.on_command(cmd, t_s);
  gate_.on_heartbeat(t_s);
  return frames(t_s);
}

std::array<CanFrame, 3> CarComputerLink::frames(double t_s) {
  const ActuatorRequest req = gate_.update(t_s);
  const BusMode mode = gate_.mode() == GateMode::kAuto       ? BusMode::kAuto
                       : gate_.mode() == GateMode::kStopping ? BusMode::kEmergencyStop
                                                             : BusMode::kManual;
  return {tx_.encode(req.steer), tx_.encode(req.pedals), tx_.encode(ModeHeartbeat{mode, heartbeat_++ & 0xFF})};
}

Command CarComputerLink::driver_command(Gear gear) const {
  const DriverInputs d = gate_.driver_inputs();
  return Command{d.wheel_rad / steering_ratio_, d.accel_pct, d.brake_pct, gear};
}

RigEmulator::RigEmulator(const DbcDatabase& db, double rig_timeout_s) : protocol_(db), timeout_s_(rig_timeout_s) {
  if (!(rig_timeout_s > 0.0)) throw Error("CAN rig", "rig_timeout_s must be > 0");
}

std::vector<CanFrame> RigEmulator::report(const RigState& rig) {
  std::vector<CanFrame> out{
      protocol_.encode(EpsStatus{rig.steering_rad, rig.steering_rate_radps, rig.driver_torque_nm, false, 0}),
      protocol_.encode(PedalStatus{rig.driver_accel_pct, rig.driver_accel_pct, rig.driver_brake_pct, 0})};
  if (rig.driver_present) out.push_back(protocol_.encode(SteeringWheel{rig.driver_wheel_rad}));
  return out;
}

void RigEmulator::on_frame(const CanFrame& f, const RigState& rig, double t_s) {
  if (f.id != Protocol::kSteerCmd && f.id != Protocol::kPedalCmd && f.id != Protocol::kModeHeartbeat) return;
  if (protocol_.check(f) != FrameCheck::kOk) {
    ++rejected_;
    return;
  }
  ++accepted_;
  if (f.id == Protocol::kSteerCmd) {
    last_valid_steer_s_ = t_s;
    const SteerCommand s = protocol_.steer_command(f);
    applied_.steering_rad = s.enable ? s.angle_rad : rig.steering_rad;
  } else if (f.id == Protocol::kPedalCmd) {
    last_valid_pedal_s_ = t_s;
    const PedalCommand p = protocol_.pedal_command(f);
    applied_.pedal_pct = p.enable ? p.accel_pct : rig.driver_accel_pct;
    applied_.brake_pct = p.enable ? p.brake_pct : rig.driver_brake_pct;
  }
}

Command RigEmulator::applied(const RigState& rig, Gear gear, double t_s) {
  applied_.gear = gear;
  // The watchdog: commands that stopped arriving (lost, corrupt, late) are
  // not held; the rig brakes and keeps the wheel where it is.
  if (last_valid_steer_s_ < 0.0) last_valid_steer_s_ = last_valid_pedal_s_ = t_s;  // the first step
  const bool stale = t_s - std::min(last_valid_steer_s_, last_valid_pedal_s_) > timeout_s_ + 1e-9;
  if (stale) {
    applied_.steering_rad = rig.steering_rad;
    applied_.pedal_pct = 0.0;
    applied_.brake_pct = 50.0;
  }
  if (stale && !tripped_) ++timeouts_;
  tripped_ = stale;
  return applied_;
}

CanLoop::CanLoop(const DbcDatabase& db, const GateConfig& gate, const std::string& log_file, double rig_timeout_s,
                 double steering_ratio)
    : bus_(std::make_shared<LoopbackBus>()),
      computer_end_(bus_->endpoint()),
      rig_end_(bus_->endpoint()),
      computer_(db, gate, steering_ratio),
      rig_(db, rig_timeout_s) {
  if (!log_file.empty()) {
    log_.open(log_file);
    if (!log_) throw Error(log_file, "cannot write the CAN log");
  }
}

void CanLoop::send(CanTransport& from, const CanFrame& f, double t_s) {
  from.send(f);
  ++frames_;
  if (log_.is_open()) log_ << candump_line(t_s, "can0", f) << '\n';
}

void CanLoop::send_to_rig(CanFrame f, double t_s) {
  if (fault_.drop) return;
  if (fault_.corrupt) f.data[0] ^= 0x01;
  if (fault_.delay_s > 0.0 || !held_.empty()) {  // behind what is already held: the order is kept
    held_.emplace_back(std::max(t_s + fault_.delay_s, held_.empty() ? t_s : held_.back().first), f);
    return;
  }
  send(*computer_end_, f, t_s);
}

void CanLoop::rig_report(const RigState& rig, double t_s) {
  for (const CanFrame& f : rig_.report(rig)) send(*rig_end_, f, t_s);
  CanFrame f;
  while (computer_end_->receive(f, 0.0)) computer_.on_frame(f, t_s);
}

bool CanLoop::engage(const RigState& rig, double t_s) {
  rig_report(rig, t_s);
  return computer_.engage(t_s);
}

Command CanLoop::step(const Command& cmd, const RigState& rig, double t_s) {
  // The rig reports, the gate reads; the controller's command goes through the gate.
  rig_report(rig, t_s);
  for (const CanFrame& f : computer_.step(cmd, t_s)) send_to_rig(f, t_s);
  std::size_t due = 0;
  while (due < held_.size() && held_[due].first <= t_s + 1e-9) send(*computer_end_, held_[due++].second, t_s);
  held_.erase(held_.begin(), held_.begin() + static_cast<std::ptrdiff_t>(due));

  // The rig: decodes what arrived and applies it (when enabled; the driver otherwise).
  CanFrame f;
  while (rig_end_->receive(f, 0.0)) rig_.on_frame(f, rig, t_s);
  const Command applied = rig_.applied(rig, cmd.gear, t_s);
  if (rig.driver_present && computer_.gate().mode() == GateMode::kManual) return computer_.driver_command(cmd.gear);
  return applied;
}

}  // namespace autodrive::hil
