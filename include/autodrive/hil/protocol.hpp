#pragma once
// The e-van's drive-by-wire messages (config/evan.dbc) as typed values, with
// the rolling counter and CRC-8 that every frame carries.

#include <cstdint>
#include <string>

#include "autodrive/hil/dbc.hpp"

namespace autodrive::hil {

struct SteerCommand {
  double angle_rad{0.0};
  double rate_limit_radps{0.6};
  bool enable{false};
};
struct EpsStatus {
  double angle_rad{0.0};
  double rate_radps{0.0};
  double driver_torque_nm{0.0};
  bool override_active{false};
  int fault{0};  ///< 0 none, 1 motor, 2 sensor, 3 timeout
};
struct PedalCommand {
  double accel_pct{0.0};
  double brake_pct{0.0};
  bool enable{false};
};
struct PedalStatus {
  double accel1_pct{0.0};  ///< two redundant accelerator channels
  double accel2_pct{0.0};
  double brake_pct{0.0};
  int fault{0};
};
/// The hand wheel's angle (manual driving on the rig: the person's steering).
struct SteeringWheel {
  double angle_rad{0.0};
};
enum class BusMode : int { kManual = 0, kAuto = 1, kEmergencyStop = 2 };
struct ModeHeartbeat {
  BusMode mode{BusMode::kManual};
  int heartbeat{0};  ///< 0..255, +1 per frame
};

/// Why a received frame was not accepted.
enum class FrameCheck { kOk, kUnknownId, kBadLength, kBadCrc, kBadCounter };
const char* to_string(FrameCheck c) noexcept;

/// Encodes and decodes the typed messages; tracks the counter of each
/// message sent and checks CRC and counter of each message received.
class Protocol {
 public:
  explicit Protocol(DbcDatabase db);

  CanFrame encode(const SteerCommand& m);
  CanFrame encode(const EpsStatus& m);
  CanFrame encode(const PedalCommand& m);
  CanFrame encode(const PedalStatus& m);
  CanFrame encode(const SteeringWheel& m);
  CanFrame encode(const ModeHeartbeat& m);

  /// Checks a received frame (CRC over bytes 0-6 in byte 7; the counter must
  /// advance by one per id, the first frame of an id sets it). Does not throw.
  FrameCheck check(const CanFrame& f);
  /// Decodes a frame that passed check(); throws autodrive::Error otherwise.
  SteerCommand steer_command(const CanFrame& f) const;
  EpsStatus eps_status(const CanFrame& f) const;
  PedalCommand pedal_command(const CanFrame& f) const;
  PedalStatus pedal_status(const CanFrame& f) const;
  SteeringWheel steering_wheel(const CanFrame& f) const;
  ModeHeartbeat mode_heartbeat(const CanFrame& f) const;

  const DbcDatabase& database() const noexcept { return db_; }
  static constexpr std::uint32_t kSteerCmd = 0x100, kEpsStatus = 0x101, kPedalCmd = 0x110, kPedalStatus = 0x111,
                                 kSteeringWheel = 0x120, kModeHeartbeat = 0x130;

 private:
  CanFrame finish(const std::string& message, SignalValues v);
  DbcDatabase db_;
  std::uint8_t tx_counter_[0x800] = {};
  std::int16_t rx_counter_[0x800];
};

}  // namespace autodrive::hil
