#pragma once
// A scenario: everything one closed-loop run needs, from one YAML file
// (format: config/scenarios/README.md). Loading validates every field.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "autodrive/control/reference.hpp"
#include "autodrive/core/pose.hpp"
#include "autodrive/planning/hybrid_astar.hpp"
#include "autodrive/sim/driver_model.hpp"
#include "autodrive/sim/sensors.hpp"
#include "autodrive/sim/world.hpp"
#include "autodrive/stack/config.hpp"
#include "autodrive/vehicle/plant.hpp"

namespace autodrive::sim {

// The stack's sections of a scenario (stack::StackConfig, see stack_config()).
using stack::ControllerType;
using stack::ParkedTolerance;
using stack::SafetyConfig;

/// A fault injected into a run (the reliability issue's fault matrix).
enum class FaultType {
  kGpsDropout,         ///< no GPS fixes
  kGpsJump,            ///< every fix offset by `magnitude` metres along x
  kRadarMiss,          ///< radar scans lost
  kLidarMiss,          ///< lidar scans lost
  kMpcTimeout,         ///< every MPC solve exceeds its time cap (forced by its configuration)
  kSteeringRateLimit,  ///< the steering actuator turns at most `magnitude` rad/s
  kCanLoss,            ///< command frames to the rig lost (needs the `can` section)
  kCanCorrupt,         ///< command frames to the rig corrupted (CRC fails)
  kCanDelay,           ///< command frames to the rig delayed by `magnitude` s
};
const char* to_string(FaultType t) noexcept;

struct Fault {
  FaultType type{FaultType::kGpsDropout};
  double start_s{0.0};
  double duration_s{1.0};
  double magnitude{0.0};
  bool active(double t_s) const noexcept { return t_s >= start_s && t_s < start_s + duration_s; }
};

/// KPI thresholds a scenario test asserts (`autodrive run --check`).
struct KpiChecks {
  std::optional<bool> parked;
  std::optional<int> emergency_stops;
  std::optional<int> replans;
  std::optional<int> collisions;
  std::optional<double> max_cross_track_m;
  std::optional<double> min_clearance_m;
  std::optional<std::string> end_reason;  ///< e.g. finished (a route's end), parked
  std::optional<std::string> space;       ///< RunSummary::space: where the van ended up aiming
};

/// Seeded perturbations for Monte Carlo runs: each run draws, from its seed,
/// offsets uniform in [-a, a] for every amplitude a here (0 = fixed).
struct Randomization {
  double start_xy_m{0.0};          ///< start position, both axes
  double start_yaw_rad{0.0};       ///< start heading
  double obstacle_xy_m{0.0};       ///< each scripted obstacle's position, both axes
  double obstacle_trigger_m{0.0};  ///< each trigger's radius
  double obstacle_time_s{0.0};     ///< each timed obstacle's appearance (not before t = 0)
  void validate() const;
  bool any() const noexcept {
    return start_xy_m > 0.0 || start_yaw_rad > 0.0 || obstacle_xy_m > 0.0 || obstacle_trigger_m > 0.0 ||
           obstacle_time_s > 0.0;
  }
};

struct Scenario {
  std::string name;
  std::string file;  ///< where it was loaded from
  /// Non-empty: the stack's sections (vehicle, planner, controller, speed,
  /// safety, parked, supervisor, the GPS gains, the control period) came from
  /// this stack file (stack::parse_stack_file), as the van's computer loads them.
  std::string stack_file;
  std::string lot_file;    ///< a parking lot (`map:`): plan to a space, park
  std::string route_file;  ///< or a route (`route:`): follow it to its end (route tracking, lane change)
  std::string vehicle_file;
  std::string planner_file;  ///< may be empty: defaults
  ControllerType controller{ControllerType::kMpc};
  std::string controller_file;
  vehicle::BodyModel plant{vehicle::BodyModel::kFourWheel};
  std::optional<Pose2> start;   ///< default: the lot's entrance, or the route's first pose
  double start_speed_mps{0.0};  ///< forward speed at t = 0 (a lane change is entered at speed)
  std::string target_space;
  planning::ParkingChoice target_direction{planning::ParkingChoice::kAuto};
  /// The spaces the operator picks in turn, in the same direction, when the
  /// stack gives up on its target (stack::End::kBlocked: the only way crosses
  /// other spaces); `target.alternatives`.
  std::vector<std::string> target_alternatives;
  std::optional<Pose2> target_pose;
  control::SpeedProfileConfig speed;
  double duration_s{120.0};
  double plant_dt_s{0.002};
  double control_dt_s{0.1};
  std::uint32_t seed{1};
  GpsConfig gps;
  OdometryConfig odometry;
  std::optional<RangeSensorConfig> radar;  ///< default: default_radar() at the van's front bumper
  RangeSensorConfig lidar{default_lidar()};
  std::vector<ScriptedObstacle> obstacles;
  std::vector<Fault> faults;
  Randomization randomize;
  SafetyConfig safety;
  stack::SupervisorConfig supervisor;
  /// Non-empty: commands go through the drive-by-wire gate and a CAN bus
  /// (this DBC) to an emulator of the rig; the run folder gets can.log.
  std::string can_dbc;
  /// Non-empty: the run starts in MANUAL, a driver model follows this route
  /// from the start, and AUTO takes over where it stops (the lot's entrance).
  std::vector<Point2> manual_route;
  DriverModelConfig driver;
  ParkedTolerance parked;
  KpiChecks checks;

  void validate() const;
};

/// Throws autodrive::Error naming the file, the field and the line.
Scenario load_scenario(const std::string& path);

/// The driving stack's configuration in this scenario: its vehicle, planner
/// and controller files loaded, with `overrides` applied. Throws
/// autodrive::Error for a file that cannot be loaded or a bad value.
stack::StackConfig stack_config(const Scenario& sc, const stack::ControllerOverrides& overrides = {});

/// The scenario's radar, or the default one at the van's front bumper.
RangeSensorConfig radar_config(const Scenario& sc, const vehicle::VehicleParams& params);

/// The scenario's DBC (`can: {dbc: ...}`), or config/evan.dbc beside its vehicle file.
std::string can_dbc_file(const Scenario& sc);

/// The scenario with its `randomize` offsets drawn from its seed applied to
/// `start` (the resolved start pose) and the obstacles; the same seed gives
/// the same draw. Without randomisation: unchanged.
Scenario randomized(const Scenario& sc, Pose2* start);

}  // namespace autodrive::sim
