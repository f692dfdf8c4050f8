#pragma once
// The van and its world as a host of the driving stack simulates them: the
// plant, the world's scripted obstacles, the sensors, the scenario's faults,
// the driver of a MANUAL phase and, with a `can` section, the CAN loop to an
// emulated rig. A host reads measurements from it and gives it commands; its
// true state is for the KPIs and the run's records only.

#include <memory>
#include <string>
#include <vector>

#include "autodrive/hil/can_loop.hpp"
#include "autodrive/sim/driver_model.hpp"
#include "autodrive/sim/scenario.hpp"
#include "autodrive/sim/sensors.hpp"
#include "autodrive/sim/world.hpp"
#include "autodrive/stack/measurements.hpp"
#include "autodrive/stack/supervisor.hpp"
#include "autodrive/vehicle/plant.hpp"

namespace autodrive::sim {

class SimulatedVan {
 public:
  /// `drawn`: the scenario with its Monte Carlo draw applied (randomized());
  /// `start`: the resolved start pose. `gate` and `can_log` are used with a
  /// `can` section only (can_log empty: no log).
  SimulatedVan(const Scenario& drawn, const vehicle::VehicleParams& params, const map::OccupancyGrid& static_map,
               const Pose2& start, const hil::GateConfig& gate, const std::string& can_log);

  /// The step at t: the faults turn on or off, the world's scripts advance,
  /// and the sensors measure (a fault drops or offsets their output; every
  /// sensor is sampled anyway, so the noise sequence stays the same).
  /// Appends what happened to `events`.
  stack::Measurements sense(double t, std::vector<stack::Event>& events);
  /// MANUAL: the driver's command this step. When the driver has stopped at
  /// the end of the route, `handed_over` is set (with the CAN loop, only if
  /// the gate engaged; else the run cannot go on: gate_refused()).
  Command drive(double t, bool& handed_over, std::vector<stack::Event>& events);
  /// At the start: with the CAN loop, asks the gate for AUTO when the run
  /// starts in AUTO, and says the gate's mode (events).
  void start(bool in_auto, std::vector<stack::Event>& events);
  /// Asks the gate for AUTO (the CAN loop only; true without it).
  bool engage_gate(double t, std::vector<stack::Event>& events);
  /// The command of this step to the actuators, for one control period:
  /// through the gate, the bus and the rig with the CAN loop (in MANUAL the
  /// driver at the rig's wheel and pedals), a weak EPS, then the plant.
  void actuate(const Command& cmd, bool manual, double t, std::vector<stack::Event>& events);

  /// The true state at the start of the step (after sense()).
  const vehicle::PlantSnapshot& truth() const noexcept { return snap_; }
  vehicle::PlantSnapshot final_state() const noexcept { return plant_.snapshot(); }
  const World& world() const noexcept { return world_; }
  /// The scenario's fault of this type active at t, or null.
  const Fault* fault(FaultType type, double t) const noexcept;
  int faults_injected() const noexcept { return faults_injected_; }
  bool gate_refused() const noexcept { return gate_refused_; }
  bool has_can() const noexcept { return can_ != nullptr; }

 private:
  const Scenario& sc_;
  const vehicle::VehicleParams& params_;
  vehicle::VehiclePlant plant_;
  vehicle::PlantSnapshot snap_;
  World world_;
  Sensors sensors_;
  std::unique_ptr<DriverModel> driver_;
  std::unique_ptr<hil::CanLoop> can_;
  hil::GateMode gate_mode_{hil::GateMode::kManual};
  std::vector<bool> fault_was_active_;
  int faults_injected_{0};
  bool gate_refused_{false};
  double applied_steering_{0.0};
  int substeps_{1};
};

}  // namespace autodrive::sim
