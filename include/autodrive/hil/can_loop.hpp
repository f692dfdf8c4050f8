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

#include <array>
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

/// The car computer's end of the link: the rig's status frames into the
/// gate, the controller's command through the gate into STEER_CMD /
/// PEDAL_CMD / MODE_HEARTBEAT frames. Used in one process by CanLoop and,
/// across a real bus, by the ROS can_bridge node.
class CarComputerLink {
 public:
  /// `steering_ratio`: hand-wheel angle per road-wheel angle. Throws autodrive::Error.
  CarComputerLink(const DbcDatabase& db, const GateConfig& gate, double steering_ratio = 15.0);

  /// A frame from the bus (the rig's status frames; others are ignored by the gate).
  void on_frame(const CanFrame& f, double t_s) { gate_.on_frame(f, t_s); }
  /// Asks the gate for AUTO (the planner and controller are alive); false with gate().reason().
  bool engage(double t_s);
  /// One control step: `cmd` from the controller at t_s through the gate;
  /// returns the three frames to send, in order.
  std::array<CanFrame, 3> step(const Command& cmd, double t_s);
  /// The frames for t_s without a new command or heartbeat (a bus that keeps
  /// its rate while the controller is silent: the gate's timeouts apply).
  std::array<CanFrame, 3> frames(double t_s);
  /// What the driver does at the rig as the car computer read it: the hand
  /// wheel over the steering ratio and the pedals (for MANUAL).
  Command driver_command(Gear gear) const;

  const DriveByWireGate& gate() const noexcept { return gate_; }
  DriveByWireGate& gate() noexcept { return gate_; }

 private:
  DriveByWireGate gate_;
  Protocol tx_;
  double steering_ratio_{15.0};
  int heartbeat_{0};
};

/// The rig's end (an emulator of the EPS and the pedal box): decodes the
/// command frames, checks them (CRC, counter), keeps a watchdog, and reports
/// the rig's state in EPS_STATUS / PEDAL_STATUS (and STEERING_WHEEL with a
/// driver). Used by CanLoop and by the ROS sim node acting as the rig.
class RigEmulator {
 public:
  /// `rig_timeout_s`: with no valid command frame for this long the rig brakes
  /// (50 %) and holds the wheel. Throws autodrive::Error.
  RigEmulator(const DbcDatabase& db, double rig_timeout_s = 0.25);

  /// The status frames for `rig` (two, or three with a driver present).
  std::vector<CanFrame> report(const RigState& rig);
  /// A frame from the bus: command frames are checked and taken, others ignored.
  void on_frame(const CanFrame& f, const RigState& rig, double t_s);
  /// What the actuators do at t_s: the last enabled command (the driver's
  /// pedals and the wheel where it is when not enabled), or the watchdog's
  /// brake. The gear is not on this bus: `gear` is passed through.
  Command applied(const RigState& rig, Gear gear, double t_s);

  int rejected() const noexcept { return rejected_; }
  /// Command frames that passed the checks.
  std::uint64_t accepted() const noexcept { return accepted_; }
  /// How often the watchdog tripped.
  int timeouts() const noexcept { return timeouts_; }

 private:
  Protocol protocol_;
  Command applied_{};
  double timeout_s_{0.25};
  double last_valid_steer_s_{-1.0}, last_valid_pedal_s_{-1.0};
  bool tripped_{false};
  int rejected_{0}, timeouts_{0};
  std::uint64_t accepted_{0};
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

  const DriveByWireGate& gate() const noexcept { return computer_.gate(); }
  std::uint64_t frames() const noexcept { return frames_; }
  int rejected_by_rig() const noexcept { return rig_.rejected(); }
  /// How often the rig's watchdog tripped (no valid command for rig_timeout_s).
  int rig_timeouts() const noexcept { return rig_.timeouts(); }
  void set_link_fault(const LinkFault& f) noexcept { fault_ = f; }

 private:
  void send(CanTransport& from, const CanFrame& f, double t_s);
  void send_to_rig(CanFrame f, double t_s);
  void rig_report(const RigState& rig, double t_s);

  std::shared_ptr<LoopbackBus> bus_;
  std::unique_ptr<CanTransport> computer_end_, rig_end_;
  CarComputerLink computer_;
  RigEmulator rig_;
  std::ofstream log_;
  std::uint64_t frames_{0};
  LinkFault fault_{};
  std::vector<std::pair<double, CanFrame>> held_;  ///< delayed frames and when they reach the bus
};

}  // namespace autodrive::hil
