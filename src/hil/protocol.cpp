#include "autodrive/hil/protocol.hpp"

#include <algorithm>
#include <cmath>

#include "autodrive/core/error.hpp"

namespace autodrive::hil {

const char* to_string(FrameCheck c) noexcept {
  switch (c) {
    case FrameCheck::kOk:
      return "ok";
    case FrameCheck::kUnknownId:
      return "unknown_id";
    case FrameCheck::kBadLength:
      return "bad_length";
    case FrameCheck::kBadCrc:
      return "bad_crc";
    case FrameCheck::kBadCounter:
      return "bad_counter";
  }
  return "?";
}

Protocol::Protocol(DbcDatabase db) : db_(std::move(db)) {
  std::fill(std::begin(rx_counter_), std::end(rx_counter_), static_cast<std::int16_t>(-1));
  // The database must define the protocol's messages, each with a 4-bit
  // counter and the CRC in its last byte (what check() relies on).
  for (const char* name :
       {"STEER_CMD", "EPS_STATUS", "PEDAL_CMD", "PEDAL_STATUS", "STEERING_WHEEL", "MODE_HEARTBEAT"}) {
    const DbcMessage& m = db_.message(name);
    const DbcSignal& crc = m.signal("Crc");
    if (m.dlc != 8 || crc.start_bit != 56 || crc.length != 8 || m.signal("Counter").length != 4) {
      throw Error(std::string("CAN database: ") + name, "expected 8 bytes, a 4-bit Counter and an 8-bit Crc at bit 56");
    }
  }
}

CanFrame Protocol::finish(const std::string& message, SignalValues v) {
  const DbcMessage& m = db_.message(message);
  std::uint8_t& c = tx_counter_[m.id];
  v["Counter"] = c;
  v["Crc"] = 0.0;
  c = static_cast<std::uint8_t>((c + 1) & 0x0F);
  CanFrame f = db_.encode(message, v);
  f.data[7] = crc8_j1850(f.data.data(), 7);
  return f;
}

CanFrame Protocol::encode(const SteerCommand& m) {
  return finish("STEER_CMD",
                {{"SteerAngleCmd", m.angle_rad}, {"SteerRateLimit", m.rate_limit_radps}, {"Enable", m.enable ? 1 : 0}});
}
CanFrame Protocol::encode(const EpsStatus& m) {
  return finish("EPS_STATUS", {{"SteerAngle", m.angle_rad},
                               {"SteerRate", m.rate_radps},
                               {"DriverTorque", m.driver_torque_nm},
                               {"Override", m.override_active ? 1 : 0},
                               {"Fault", m.fault}});
}
CanFrame Protocol::encode(const PedalCommand& m) {
  return finish("PEDAL_CMD", {{"AccelCmd", m.accel_pct}, {"BrakeCmd", m.brake_pct}, {"Enable", m.enable ? 1 : 0}});
}
CanFrame Protocol::encode(const PedalStatus& m) {
  return finish("PEDAL_STATUS",
                {{"Accel1", m.accel1_pct}, {"Accel2", m.accel2_pct}, {"Brake", m.brake_pct}, {"Fault", m.fault}});
}
CanFrame Protocol::encode(const SteeringWheel& m) {
  return finish("STEERING_WHEEL", {{"WheelAngle", m.angle_rad}});
}
CanFrame Protocol::encode(const ModeHeartbeat& m) {
  return finish("MODE_HEARTBEAT", {{"Mode", static_cast<int>(m.mode)}, {"Heartbeat", m.heartbeat & 0xFF}});
}

FrameCheck Protocol::check(const CanFrame& f) {
  const DbcMessage* m = f.id < 0x800 ? db_.find(f.id) : nullptr;
  if (m == nullptr) return FrameCheck::kUnknownId;
  if (f.dlc != m->dlc) return FrameCheck::kBadLength;
  if (crc8_j1850(f.data.data(), 7) != f.data[7]) return FrameCheck::kBadCrc;
  const DbcSignal& cs = m->signal("Counter");  // where the DBC puts it
  std::uint64_t bits = 0;
  for (int i = 0; i < 8; ++i) bits |= static_cast<std::uint64_t>(f.data[static_cast<std::size_t>(i)]) << (8 * i);
  const int counter = static_cast<int>((bits >> cs.start_bit) & ((1u << cs.length) - 1));
  std::int16_t& last = rx_counter_[f.id];
  const bool ok = last < 0 || counter == ((last + 1) & 0x0F);
  last = static_cast<std::int16_t>(counter);
  return ok ? FrameCheck::kOk : FrameCheck::kBadCounter;
}

namespace {
SignalValues decode_as(const DbcDatabase& db, const CanFrame& f, std::uint32_t id, const char* name) {
  if (f.id != id)
    throw Error(std::string("decode ") + name, "frame id " + std::to_string(f.id) + " is not this message");
  return db.decode(f);
}
}  // namespace

SteerCommand Protocol::steer_command(const CanFrame& f) const {
  const SignalValues v = decode_as(db_, f, kSteerCmd, "STEER_CMD");
  return {v.at("SteerAngleCmd"), v.at("SteerRateLimit"), v.at("Enable") != 0.0};
}
EpsStatus Protocol::eps_status(const CanFrame& f) const {
  const SignalValues v = decode_as(db_, f, kEpsStatus, "EPS_STATUS");
  return {v.at("SteerAngle"), v.at("SteerRate"), v.at("DriverTorque"), v.at("Override") != 0.0,
          static_cast<int>(v.at("Fault"))};
}
PedalCommand Protocol::pedal_command(const CanFrame& f) const {
  const SignalValues v = decode_as(db_, f, kPedalCmd, "PEDAL_CMD");
  return {v.at("AccelCmd"), v.at("BrakeCmd"), v.at("Enable") != 0.0};
}
PedalStatus Protocol::pedal_status(const CanFrame& f) const {
  const SignalValues v = decode_as(db_, f, kPedalStatus, "PEDAL_STATUS");
  return {v.at("Accel1"), v.at("Accel2"), v.at("Brake"), static_cast<int>(v.at("Fault"))};
}
SteeringWheel Protocol::steering_wheel(const CanFrame& f) const {
  return {decode_as(db_, f, kSteeringWheel, "STEERING_WHEEL").at("WheelAngle")};
}
ModeHeartbeat Protocol::mode_heartbeat(const CanFrame& f) const {
  const SignalValues v = decode_as(db_, f, kModeHeartbeat, "MODE_HEARTBEAT");
  return {static_cast<BusMode>(static_cast<int>(v.at("Mode"))), static_cast<int>(v.at("Heartbeat"))};
}

}  // namespace autodrive::hil
