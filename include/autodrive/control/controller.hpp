#pragma once
// The seam between the reference and the actuators: every controller (MPC,
// PID, ...) turns a state and a reference into a command, at the rate the
// caller drives it (10 Hz in the paper).

#include <chrono>
#include <string>

#include "autodrive/control/reference.hpp"
#include "autodrive/core/command.hpp"
#include "autodrive/core/state.hpp"

namespace autodrive::control {

enum class ControlStatus {
  kOk,        ///< the controller's own command
  kFallback,  ///< a solver failed; the shifted previous plan is used
  kStopping,  ///< repeated failures: a controlled stop
  kFinished,  ///< the reference is done; holding the brake
};

const char* to_string(ControlStatus s) noexcept;

struct ControlOutput {
  Command command;
  ControlStatus status{ControlStatus::kOk};
  Tracking tracking;            ///< where the vehicle was on the reference
  double compute_time_ms{0.0};  ///< wall time of step(), without waited_ms
  /// Wall time step() waited for an earlier step's late solve: what a host
  /// stepping faster than real time spends in place of the time between two
  /// real steps; not computation (MpcSolverOptions::deadline_s).
  double waited_ms{0.0};
};

class Controller {
 public:
  virtual ~Controller() = default;
  /// One control step at time t_s. Never throws: failures become a status.
  virtual ControlOutput step(const VehicleState& state, const ReferenceTrajectory& reference, double t_s) noexcept = 0;
  /// Forgets the internal state (integrators, warm starts, tracking).
  virtual void reset() noexcept = 0;
  /// A new reference replaces the old one while the vehicle drives on (a
  /// re-plan): forgets where it was on the old one; by default everything
  /// (reset()), the MPC keeps its last solution as the next warm start.
  virtual void new_reference() noexcept { reset(); }
  /// The host's control step began at this wall-clock time (before its
  /// sensing and perception): a controller with a step deadline counts it from
  /// here for the next step() (by default, from step()'s own start).
  virtual void begin_step(std::chrono::steady_clock::time_point /*started*/) noexcept {}
  virtual std::string name() const = 0;
};

}  // namespace autodrive::control
