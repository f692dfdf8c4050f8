#pragma once
// The drive-by-wire safety gate between the controller and the CAN bus: it
// decides when the actuators may follow the computer, and what they do when
// something is wrong. Time is injected (t_s of each call).

#include <cstdint>
#include <string>

#include "autodrive/core/command.hpp"
#include "autodrive/hil/protocol.hpp"

namespace autodrive::hil {

struct GateConfig {
  double command_timeout_s{0.1};     ///< older commands disengage to MANUAL
  double heartbeat_timeout_s{0.5};   ///< planner/controller heartbeat lost: controlled stop
  int max_bad_frames{5};             ///< in a row (CRC or counter): latched fault
  double override_torque_nm{3.0};    ///< driver torque above this ...
  double override_time_s{0.1};       ///< ... for this long: driver override
  double override_brake_pct{10.0};   ///< driver brake above this: override at once
  double max_steer_rate_radps{0.6};  ///< output steering rate clamp
  double max_pedal_rate_pctps{200.0};
  double max_steer_rad{0.6};
  double stop_brake_pct{31.25};  ///< controlled stop: 2.5 m/s^2 of the van's 8 m/s^2 at 100 %
  void validate() const;
};

enum class GateMode { kManual, kAuto, kStopping };
const char* to_string(GateMode m) noexcept;

enum GateFault : std::uint32_t {
  kFaultNone = 0,
  kFaultBus = 1u << 0,     ///< too many bad frames in a row
  kFaultEps = 1u << 1,     ///< the EPS reported a fault
  kFaultPedals = 1u << 2,  ///< the pedal box reported a fault or its channels disagree
};

/// What goes to the actuators this cycle.
struct ActuatorRequest {
  SteerCommand steer;
  PedalCommand pedals;
};

/// What the driver does on the rig, as last read from the bus.
struct DriverInputs {
  double wheel_rad{0.0};  ///< hand-wheel angle (STEERING_WHEEL)
  double accel_pct{0.0};  ///< the lower of the two accelerator channels (PEDAL_STATUS)
  double brake_pct{0.0};
};

class DriveByWireGate {
 public:
  DriveByWireGate(DbcDatabase db, const GateConfig& config = {});

  /// The driver (or the HMI) asks for AUTO; refused (false, with `reason()`)
  /// while a fault is latched, the driver overrides, or the override has not
  /// been released since.
  bool request_auto(double t_s);
  void request_manual();
  void clear_faults();

  /// The controller's command and the planner/controller heartbeat.
  void on_command(const Command& cmd, double t_s);
  void on_heartbeat(double t_s);
  /// A frame from the bus (EPS, pedal or hand-wheel status). Bad frames are counted.
  void on_frame(const CanFrame& f, double t_s);

  /// The request for this cycle (call at the bus rate); applies timeouts.
  ActuatorRequest update(double t_s);

  GateMode mode() const noexcept { return mode_; }
  std::uint32_t faults() const noexcept { return faults_; }
  const std::string& reason() const noexcept { return reason_; }
  int rejected_frames() const noexcept { return rejected_; }
  bool override_latched() const noexcept { return override_latched_; }
  DriverInputs driver_inputs() const noexcept { return {driver_wheel_, driver_accel_, driver_brake_}; }
  Protocol& protocol() noexcept { return protocol_; }

 private:
  void disengage(GateMode to, const std::string& why);
  GateConfig c_;
  Protocol protocol_;
  GateMode mode_{GateMode::kManual};
  std::uint32_t faults_{kFaultNone};
  std::string reason_;
  int bad_in_row_{0};
  int rejected_{0};
  Command cmd_{};
  double cmd_t_{-1e9};
  double heartbeat_t_{-1e9};
  double torque_since_{-1.0};
  bool override_latched_{false};
  double driver_torque_{0.0};
  double measured_steer_{0.0};
  double driver_accel_{0.0};
  double driver_brake_{0.0};
  double driver_wheel_{0.0};
  ActuatorRequest last_{};
  double last_t_{-1.0};
};

}  // namespace autodrive::hil
