#pragma once
// The simulated world: the static map plus scripted obstacles (boxes that
// appear at a time or when the van comes near a point, static or moving), and
// the ray casting the sensors use to see it.

#include <optional>
#include <string>
#include <vector>

#include "autodrive/core/pose.hpp"
#include "autodrive/map/occupancy_grid.hpp"
#include "autodrive/map/polygon.hpp"

namespace autodrive::sim {

struct ScriptedObstacle {
  std::string id;
  Pose2 pose;            ///< centre of the box when it appears
  double length_m{1.0};  ///< along its yaw
  double width_m{1.0};
  double appear_at_s{0.0};              ///< appears at this time ...
  std::optional<Point2> trigger_point;  ///< ... or, if set, when the van's rear axle comes this close to here
  double trigger_radius_m{10.0};
  double vx_mps{0.0};  ///< moving obstacles: constant velocity in the map frame
  double vy_mps{0.0};
  double move_for_s{0.0};  ///< then stops (0: moves until the end)

  void validate(const std::string& where) const;
};

struct RayHit {
  bool hit{false};
  double range_m{0.0};
  Point2 point;
};

class World {
 public:
  World(map::OccupancyGrid static_map, std::vector<ScriptedObstacle> obstacles);

  /// Advances the scripts to time t_s with the van's rear axle at `van`
  /// (triggers fire once). Returns the ids of obstacles that appeared.
  std::vector<std::string> update(double t_s, Point2 van);

  /// The obstacles present now, as polygons.
  const std::vector<map::Polygon>& active_obstacles() const noexcept { return active_polygons_; }
  const std::vector<std::string>& active_ids() const noexcept { return active_ids_; }  ///< same order
  const map::OccupancyGrid& static_map() const noexcept { return static_map_; }

  /// The first obstacle (map cell or active obstacle) along a ray, up to max_range_m.
  RayHit cast(Point2 origin, double angle_rad, double max_range_m) const noexcept;

  /// True if the polygon overlaps an obstacle cell, an active obstacle or
  /// leaves the map (exact: polygon against cell squares).
  bool collides(const map::Polygon& body) const noexcept;
  /// Distance from the polygon to the nearest obstacle cell or active obstacle;
  /// 0 exactly when collides() (touching counts as colliding).
  double clearance_m(const map::Polygon& body, double search_radius_m = 3.0) const noexcept;

 private:
  map::OccupancyGrid static_map_;
  std::vector<ScriptedObstacle> scripts_;
  std::vector<bool> appeared_;
  std::vector<double> appeared_at_;
  std::vector<map::Polygon> active_polygons_;
  std::vector<std::string> active_ids_;
};

}  // namespace autodrive::sim
