#pragma once
// What the sensors add to the static map: returns the map does not explain go
// into the OctoMap obstacle layer, which is projected onto a copy of the static map.

#include <vector>

#include "autodrive/collision/distance_field.hpp"
#include "autodrive/collision/obstacle_layer.hpp"
#include "autodrive/map/occupancy_grid.hpp"
#include "autodrive/stack/config.hpp"
#include "autodrive/stack/measurements.hpp"

namespace autodrive::stack {

class Perception {
 public:
  /// `range_noise_m`: the larger range noise of the sensors (lidar, radar).
  Perception(const map::OccupancyGrid& static_map, const SafetyConfig& safety, double range_noise_m);

  /// One scan at t_s. Returns that the static map explains (within
  /// explained_m() of one of its obstacles, or outside the map) are dropped:
  /// the layer is for what the map does not know. Without this, returns on a
  /// parked car's face fall into the free cell in front of it as often as
  /// into the car's own cell.
  void insert(const Scan& scan, double t_s);
  /// Writes the static map with the layer's obstacles into perceived(); the
  /// cells that changed since the last call (for the planners' update_grid).
  /// `body`: the van's body where it stands, which no perceived cell may
  /// cover (ObstacleLayer::project's keep_free).
  std::vector<map::CellIndex> project(const map::Polygon* body = nullptr);

  const map::OccupancyGrid& perceived() const noexcept { return perceived_; }
  const map::OccupancyGrid& static_map() const noexcept { return static_map_; }
  double explained_m() const noexcept { return explained_m_; }

 private:
  map::OccupancyGrid static_map_;
  collision::ObstacleLayer layer_;
  collision::DistanceField static_field_;
  double explained_m_;
  map::OccupancyGrid perceived_;
};

}  // namespace autodrive::stack
