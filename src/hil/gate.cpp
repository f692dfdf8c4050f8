#include "autodrive/hil/gate.hpp"

#include <algorithm>
#include <cmath>

#include "autodrive/core/error.hpp"
#include "autodrive/core/validate.hpp"

namespace autodrive::hil {

void GateConfig::validate() const {
  require::positive(command_timeout_s, "gate.command_timeout_s");
  require::positive(heartbeat_timeout_s, "gate.heartbeat_timeout_s");
  if (max_bad_frames < 1) throw Error("gate.max_bad_frames", "must be at least 1");
  require::positive(override_torque_nm, "gate.override_torque_nm");
  require::non_negative(override_time_s, "gate.override_time_s");
  require::in_range(override_brake_pct, 0.0, 100.0, "gate.override_brake_pct");
  require::positive(max_steer_rate_radps, "gate.max_steer_rate_radps");
  require::positive(max_pedal_rate_pctps, "gate.max_pedal_rate_pctps");
  require::positive(max_steer_rad, "gate.max_steer_rad");
  require::in_range(stop_brake_pct, 0.0, 100.0, "gate.stop_brake_pct");
}

const char* to_string(GateMode m) noexcept {
  switch (m) {
    case GateMode::kManual:
      return "MANUAL";
    case GateMode::kAuto:
      return "AUTO";
    case GateMode::kStopping:
      return "STOPPING";
  }
  return "?";
}

DriveByWireGate::DriveByWireGate(DbcDatabase db, const GateConfig& config) : c_(config), protocol_(std::move(db)) {
  c_.validate();
}

void DriveByWireGate::disengage(GateMode to, const std::string& why) {
  mode_ = to;
  reason_ = why;
}

bool DriveByWireGate::request_auto(double t_s) {
  if (faults_ != kFaultNone) {
    reason_ = "enable refused: a fault is latched (clear it first)";
    return false;
  }
  const bool driver_active = std::abs(driver_torque_) > c_.override_torque_nm || driver_brake_ > c_.override_brake_pct;
  if (driver_active) {
    reason_ = "enable refused: the driver is steering or braking";
    return false;
  }
  override_latched_ = false;  // released, and asked for again
  mode_ = GateMode::kAuto;
  // Bumpless: the rate limits start from where the wheel and the pedals are.
  last_.steer.angle_rad = measured_steer_;
  last_.pedals = {driver_accel_, driver_brake_, false};
  last_t_ = t_s;
  reason_.clear();
  heartbeat_t_ = std::max(heartbeat_t_, t_s);  // a fresh start for the timeouts
  return true;
}

void DriveByWireGate::request_manual() {
  disengage(GateMode::kManual, "driver request");
}

void DriveByWireGate::clear_faults() {
  faults_ = kFaultNone;
  bad_in_row_ = 0;
}

void DriveByWireGate::on_command(const Command& cmd, double t_s) {
  cmd_ = cmd;
  cmd_t_ = t_s;
}

void DriveByWireGate::on_heartbeat(double t_s) {
  heartbeat_t_ = t_s;
}

void DriveByWireGate::on_frame(const CanFrame& f, double t_s) {
  if (f.id != Protocol::kEpsStatus && f.id != Protocol::kPedalStatus && f.id != Protocol::kSteeringWheel) {
    return;  // not ours to check
  }
  const FrameCheck ch = protocol_.check(f);
  if (ch != FrameCheck::kOk) {
    ++rejected_;
    if (++bad_in_row_ >= c_.max_bad_frames && (faults_ & kFaultBus) == 0) {
      faults_ |= kFaultBus;
      disengage(GateMode::kManual, std::string("bus fault: ") + std::to_string(bad_in_row_) +
                                       " bad frames in a row (last: " + to_string(ch) + ")");
    }
    return;
  }
  bad_in_row_ = 0;
  if (f.id == Protocol::kEpsStatus) {
    const EpsStatus s = protocol_.eps_status(f);
    driver_torque_ = s.driver_torque_nm;
    measured_steer_ = s.angle_rad;
    if (s.fault != 0) {
      faults_ |= kFaultEps;
      disengage(GateMode::kManual, "EPS fault " + std::to_string(s.fault));
    }
    if (std::abs(s.driver_torque_nm) > c_.override_torque_nm || s.override_active) {
      if (torque_since_ < 0.0) torque_since_ = t_s;
      if ((t_s - torque_since_ >= c_.override_time_s || s.override_active) && mode_ != GateMode::kManual) {
        override_latched_ = true;
        disengage(GateMode::kManual, "driver override (steering torque)");
      }
    } else {
      torque_since_ = -1.0;
    }
  } else if (f.id == Protocol::kSteeringWheel) {
    driver_wheel_ = protocol_.steering_wheel(f).angle_rad;
  } else {
    const PedalStatus s = protocol_.pedal_status(f);
    driver_accel_ = std::min(s.accel1_pct, s.accel2_pct);
    driver_brake_ = s.brake_pct;
    if (s.fault != 0 || std::abs(s.accel1_pct - s.accel2_pct) > 5.0) {
      faults_ |= kFaultPedals;
      disengage(GateMode::kManual, "pedal fault (channels disagree or fault reported)");
    }
    if (s.brake_pct > c_.override_brake_pct && mode_ != GateMode::kManual) {
      override_latched_ = true;
      disengage(GateMode::kManual, "driver override (brake)");
    }
  }
}

ActuatorRequest DriveByWireGate::update(double t_s) {
  if (mode_ == GateMode::kAuto) {
    if (t_s - heartbeat_t_ > c_.heartbeat_timeout_s) {
      disengage(GateMode::kStopping, "heartbeat lost: controlled stop");
    } else if (t_s - cmd_t_ > c_.command_timeout_s) {
      disengage(GateMode::kManual, "command older than the timeout: disengaged");
    }
  }
  ActuatorRequest want;
  switch (mode_) {
    case GateMode::kAuto:
      want.steer = {std::clamp(cmd_.steering_rad, -c_.max_steer_rad, c_.max_steer_rad), c_.max_steer_rate_radps, true};
      want.pedals = {std::clamp(cmd_.pedal_pct, 0.0, 100.0), std::clamp(cmd_.brake_pct, 0.0, 100.0), true};
      break;
    case GateMode::kStopping:
      want.steer = {last_.steer.angle_rad, c_.max_steer_rate_radps, true};  // hold the wheel
      want.pedals = {0.0, c_.stop_brake_pct, true};
      break;
    case GateMode::kManual:
      // The actuators are passive; the pedal request is never below what the
      // driver presses, so the driver always has at least their own pedal.
      want.steer = {last_.steer.angle_rad, c_.max_steer_rate_radps, false};
      want.pedals = {driver_accel_, driver_brake_, false};
      break;
  }
  // Rate limits from the last request.
  if (last_t_ >= 0.0 && t_s > last_t_) {
    const double dt = t_s - last_t_;
    const double ds = c_.max_steer_rate_radps * dt, dp = c_.max_pedal_rate_pctps * dt;
    want.steer.angle_rad = std::clamp(want.steer.angle_rad, last_.steer.angle_rad - ds, last_.steer.angle_rad + ds);
    if (mode_ != GateMode::kManual) {
      want.pedals.accel_pct =
          std::clamp(want.pedals.accel_pct, last_.pedals.accel_pct - dp, last_.pedals.accel_pct + dp);
      want.pedals.brake_pct =
          std::clamp(want.pedals.brake_pct, last_.pedals.brake_pct - dp, last_.pedals.brake_pct + dp);
      // A limited brake release must not drop below the driver's own brake.
      want.pedals.brake_pct = std::max(want.pedals.brake_pct, driver_brake_);
    }
  }
  last_ = want;
  last_t_ = t_s;
  return want;
}

}  // namespace autodrive::hil
