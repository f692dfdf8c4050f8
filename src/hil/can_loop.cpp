#include "autodrive/hil/can_loop.hpp"

#include <algorithm>

#include "autodrive/core/error.hpp"
#include "autodrive/hil/candump.hpp"

namespace autodrive::hil {

CanLoop::CanLoop(const DbcDatabase& db, const GateConfig& gate, const std::string& log_file, double rig_timeout_s,
                 double steering_ratio)
    : bus_(std::make_shared<LoopbackBus>()),
      computer_(bus_->endpoint()),
      rig_(bus_->endpoint()),
      gate_(db, gate),
      computer_tx_(db),
      rig_protocol_(db),
      rig_timeout_s_(rig_timeout_s),
      steering_ratio_(steering_ratio) {
  if (!(rig_timeout_s > 0.0)) throw Error("CAN loop", "rig_timeout_s must be > 0");
  if (!(steering_ratio > 0.0)) throw Error("CAN loop", "steering_ratio must be > 0");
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
  send(*computer_, f, t_s);
}

void CanLoop::rig_report(const RigState& rig, double t_s) {
  send(*rig_,
       rig_protocol_.encode(EpsStatus{rig.steering_rad, rig.steering_rate_radps, rig.driver_torque_nm, false, 0}), t_s);
  send(*rig_, rig_protocol_.encode(PedalStatus{rig.driver_accel_pct, rig.driver_accel_pct, rig.driver_brake_pct, 0}),
       t_s);
  if (rig.driver_present) send(*rig_, rig_protocol_.encode(SteeringWheel{rig.driver_wheel_rad}), t_s);
}

void CanLoop::deliver_to_gate(double t_s) {
  CanFrame f;
  while (computer_->receive(f, 0.0)) gate_.on_frame(f, t_s);
}

bool CanLoop::engage(const RigState& rig, double t_s) {
  rig_report(rig, t_s);
  deliver_to_gate(t_s);
  gate_.on_heartbeat(t_s);
  return gate_.request_auto(t_s);
}

Command CanLoop::step(const Command& cmd, const RigState& rig, double t_s) {
  // The rig reports, the gate reads; the controller's command goes through the gate.
  rig_report(rig, t_s);
  deliver_to_gate(t_s);
  gate_.on_command(cmd, t_s);
  gate_.on_heartbeat(t_s);
  const ActuatorRequest req = gate_.update(t_s);
  const BusMode mode = gate_.mode() == GateMode::kAuto       ? BusMode::kAuto
                       : gate_.mode() == GateMode::kStopping ? BusMode::kEmergencyStop
                                                             : BusMode::kManual;
  send_to_rig(computer_tx_.encode(req.steer), t_s);
  send_to_rig(computer_tx_.encode(req.pedals), t_s);
  send_to_rig(computer_tx_.encode(ModeHeartbeat{mode, heartbeat_++ & 0xFF}), t_s);
  std::size_t due = 0;
  while (due < held_.size() && held_[due].first <= t_s + 1e-9) send(*computer_, held_[due++].second, t_s);
  held_.erase(held_.begin(), held_.begin() + static_cast<std::ptrdiff_t>(due));

  // The rig: decodes what arrived and applies it (when enabled; the driver otherwise).
  CanFrame f;
  applied_.gear = cmd.gear;
  while (rig_->receive(f, 0.0)) {
    if (f.id != Protocol::kSteerCmd && f.id != Protocol::kPedalCmd && f.id != Protocol::kModeHeartbeat) continue;
    if (rig_protocol_.check(f) != FrameCheck::kOk) {
      ++rig_rejected_;
      continue;
    }
    if (f.id == Protocol::kSteerCmd) {
      last_valid_steer_s_ = t_s;
      const SteerCommand s = rig_protocol_.steer_command(f);
      applied_.steering_rad = s.enable ? s.angle_rad : rig.steering_rad;
    } else if (f.id == Protocol::kPedalCmd) {
      last_valid_pedal_s_ = t_s;
      const PedalCommand p = rig_protocol_.pedal_command(f);
      applied_.pedal_pct = p.enable ? p.accel_pct : rig.driver_accel_pct;
      applied_.brake_pct = p.enable ? p.brake_pct : rig.driver_brake_pct;
    }
  }
  // The rig's watchdog: commands that stopped arriving (lost, corrupt, late)
  // are not held; the rig brakes and keeps the wheel where it is.
  if (last_valid_steer_s_ < 0.0) last_valid_steer_s_ = last_valid_pedal_s_ = t_s;  // the first step
  const bool stale = t_s - std::min(last_valid_steer_s_, last_valid_pedal_s_) > rig_timeout_s_ + 1e-9;
  if (stale) {
    applied_.steering_rad = rig.steering_rad;
    applied_.pedal_pct = 0.0;
    applied_.brake_pct = 50.0;
  }
  if (stale && !watchdog_tripped_) ++rig_timeouts_;
  watchdog_tripped_ = stale;
  if (rig.driver_present && gate_.mode() == GateMode::kManual) {
    const DriverInputs d = gate_.driver_inputs();
    return Command{d.wheel_rad / steering_ratio_, d.accel_pct, d.brake_pct, cmd.gear};
  }
  return applied_;
}

}  // namespace autodrive::hil
