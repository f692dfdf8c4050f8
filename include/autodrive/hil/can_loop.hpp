#pragma once
// The closed loop through CAN: the controller's command goes through the
// drive-by-wire gate, is encoded as STEER_CMD / PEDAL_CMD / MODE_HEARTBEAT
// frames, crosses a transport to an emulator of the rig (EPS and pedal box),
// which decodes them into the command the plant receives and answers with
// EPS_STATUS / PEDAL_STATUS frames from the plant's actual state. With a
// driver at the rig (RigState::driver_present) the rig also reports the hand
// wheel (STEERING_WHEEL), and while the gate is in MANUAL the van is driven by
// what the car computer reads of the driver's wheel and pedals on the bus.
// Every frame is written to a candump log.

#include <fstream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "autodrive/core/command.hpp"
#include "autodrive/hil/gate.hpp"
#include "autodrive/hil/transport.hpp"

namespace autodrive::hil {

struct RigState {
  double steering_rad{0.0};  ///< the EPS's measured angle (the plant's)
  double steering_rate_radps{0.0};
  double driver_torque_nm{0.0};
  double driver_accel_pct{0.0};
  double driver_brake_pct{0.0};
  double driver_wheel_rad{0.0};  ///< the hand wheel, reported when a driver is present
  bool driver_present{false};    ///< a person (or the driver model) drives the van in MANUAL
};

/// Faults on the link from the car computer to the rig (fault injection).
struct LinkFault {
  bool drop{false};     ///< frames lost (not on the bus, not in the log)
  bool corrupt{false};  ///< one data bit flipped: the rig's CRC check rejects them
  double delay_s{0.0};  ///< frames held this long before they reach the bus, in order
};

class CanLoop {
 public:
  /// `log_file` may be empty (no log). `rig_timeout_s`: the rig's watchdog; with
  /// no valid command frame for this long it brakes and holds the wheel.
  /// Throws autodrive::Error.
  /// `steering_ratio`: hand-wheel angle per road-wheel angle (VehicleParams::steering.ratio).
  CanLoop(const DbcDatabase& db, const GateConfig& gate, const std::string& log_file, double rig_timeout_s = 0.25,
          double steering_ratio = 15.0);

  /// Asks the gate for AUTO after the rig reported once; false with gate().reason().
  bool engage(const RigState& rig, double t_s);

  /// One control step: `cmd` from the controller at t_s, the rig's state; returns
  /// the command the van gets: in AUTO (and stopping) what the rig's emulator
  /// decoded from the command frames; in MANUAL with a driver present, the
  /// driver's hand wheel (divided by the steering ratio) and pedals as the car
  /// computer decoded them from the rig's frames. The gear does not travel on
  /// this bus (no gear message): it is passed through from `cmd`.
  Command step(const Command& cmd, const RigState& rig, double t_s);

  const DriveByWireGate& gate() const noexcept { return gate_; }
  std::uint64_t frames() const noexcept { return frames_; }
  int rejected_by_rig() const noexcept { return rig_rejected_; }
  /// How often the rig's watchdog tripped (no valid command for rig_timeout_s).
  int rig_timeouts() const noexcept { return rig_timeouts_; }
  void set_link_fault(const LinkFault& f) noexcept { fault_ = f; }

 private:
  void send(CanTransport& from, const CanFrame& f, double t_s);
  void send_to_rig(CanFrame f, double t_s);
  void rig_report(const RigState& rig, double t_s);
  void deliver_to_gate(double t_s);

  std::shared_ptr<LoopbackBus> bus_;
  std::unique_ptr<CanTransport> computer_, rig_;
  DriveByWireGate gate_;
  Protocol computer_tx_, rig_protocol_;
  std::ofstream log_;
  std::uint64_t frames_{0};
  int rig_rejected_{0};
  int heartbeat_{0};
  Command applied_{};
  LinkFault fault_{};
  std::vector<std::pair<double, CanFrame>> held_;  ///< delayed frames and when they reach the bus
  double rig_timeout_s_{0.25};
  double steering_ratio_{15.0};
  double last_valid_steer_s_{-1.0}, last_valid_pedal_s_{-1.0};
  bool watchdog_tripped_{false};
  int rig_timeouts_{0};
};

}  // namespace autodrive::hil
