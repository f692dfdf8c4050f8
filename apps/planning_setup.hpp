#pragma once
// Planning problems for the CLI's `plan` and `bench planner`: a parking lot
// with the van, or a TPCAP case with the benchmark's vehicle.

#include <memory>
#include <string>
#include <vector>

#include "autodrive/map/occupancy_grid.hpp"
#include "autodrive/map/parking_lot.hpp"
#include "autodrive/map/tpcap.hpp"
#include "autodrive/planning/hybrid_astar.hpp"

namespace autodrive::apps {

struct PlanningWorld {
  std::string name;
  planning::PlannerConfig config;
  collision::Footprint footprint;
  map::OccupancyGrid grid;             ///< empty for TPCAP
  std::vector<map::Polygon> polygons;  ///< TPCAP obstacles (local frame)
  Point2 offset;                       ///< local frame -> input frame (TPCAP)
  map::ParkingLot lot;                 ///< for lot worlds

  Pose2 to_input(const Pose2& p) const noexcept { return {p.x_m + offset.x_m, p.y_m + offset.y_m, p.yaw_rad}; }
  Pose2 to_local(const Pose2& p) const noexcept { return {p.x_m - offset.x_m, p.y_m - offset.y_m, p.yaw_rad}; }
};

/// The van (vehicle file) on a lot file; `config_file` may be empty (defaults).
PlanningWorld lot_world(const std::string& lot_file, const std::string& vehicle_file, const std::string& config_file);
/// A TPCAP case with the benchmark's vehicle and the given steering limit; the
/// case's start and goal are returned through `tc`.
PlanningWorld tpcap_world(const std::string& case_file, double steering_limit_rad, const std::string& config_file,
                          map::TpcapCase& tc);

/// The planner's defaults for TPCAP cases: a finer lattice than the lot's.
planning::PlannerConfig tpcap_defaults();

}  // namespace autodrive::apps
