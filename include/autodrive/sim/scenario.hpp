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
#include "autodrive/vehicle/plant.hpp"

namespace autodrive::sim {

enum class ControllerType { kMpc, kPid, kPurePursuit };  ///< pure pursuit: the PID's config file, its lateral law

struct SafetyConfig {
  double emergency_decel_mps2{4.0};  ///< braking assumed for the stopping distance
  double stop_margin_m{1.5};         ///< added to the stopping distance
  double lookahead_m{15.0};          ///< the path is checked against what the sensors saw this far ahead
  double resume_delay_s{0.5};        ///< standstill after an emergency stop before re-planning
  double planning_margin_m{0.3};     ///< the planner's footprint is this much larger on every side
  void validate() const;
};

struct ParkedTolerance {
  double position_m{0.15};
  double yaw_rad{3.0 * M_PI / 180.0};
  double speed_mps{0.05};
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
};

struct Scenario {
  std::string name;
  std::string file;        ///< where it was loaded from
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
  SafetyConfig safety;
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

}  // namespace autodrive::sim
