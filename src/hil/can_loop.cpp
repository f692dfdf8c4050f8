#include "autodrive/hil/can_loop.hpp"

#include "autodrive/core/error.hpp"
#include "autodrive/hil/candump.hpp"

namespace autodrive::hil {

CanLoop::CanLoop(const DbcDatabase& db, const GateConfig& gate, const std::string& log_file)
    : bus_(std::make_shared<LoopbackBus>()),
      computer_(bus_->endpoint()),
      rig_(bus_->endpoint()),
      gate_(db, gate),
      computer_tx_(db),
      rig_protocol_(db) {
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

void CanLoop::rig_report(const RigState& rig, double t_s) {
  send(*rig_,
       rig_protocol_.encode(EpsStatus{rig.steering_rad, rig.steering_rate_radps, rig.driver_torque_nm, false, 0}), t_s);
  send(*rig_, rig_protocol_.encode(PedalStatus{rig.driver_accel_pct, rig.driver_accel_pct, rig.driver_brake_pct, 0}),
       t_s);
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
  send(*computer_, computer_tx_.encode(req.steer), t_s);
  send(*computer_, computer_tx_.encode(req.pedals), t_s);
  send(*computer_, computer_tx_.encode(ModeHeartbeat{mode, heartbeat_++ & 0xFF}), t_s);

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
      const SteerCommand s = rig_protocol_.steer_command(f);
      applied_.steering_rad = s.enable ? s.angle_rad : rig.steering_rad;
    } else if (f.id == Protocol::kPedalCmd) {
      const PedalCommand p = rig_protocol_.pedal_command(f);
      applied_.pedal_pct = p.enable ? p.accel_pct : rig.driver_accel_pct;
      applied_.brake_pct = p.enable ? p.brake_pct : rig.driver_brake_pct;
    }
  }
  return applied_;
}

}  // namespace autodrive::hil
