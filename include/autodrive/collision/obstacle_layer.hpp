#pragma once
// What the sensors see: an OctoMap occupancy octree fed with sensor points
// (ray casting clears the free space between the sensor and each hit),
// decayed over time, and projected into the 2D grid the planner uses.

#include <memory>
#include <vector>

#include "autodrive/core/pose.hpp"
#include "autodrive/map/occupancy_grid.hpp"
#include "autodrive/map/polygon.hpp"

namespace autodrive::collision {

struct ObstacleLayerOptions {
  double max_range_m{40.0};     ///< hits beyond are ignored (rays still clear up to this range)
  double hit_probability{0.7};  ///< OctoMap sensor model
  double miss_probability{0.4};
  double decay_time_s{0.0};     ///< cells not seen occupied for this long are removed; 0 keeps them
  double sensor_height_m{0.5};  ///< height of the scan plane
  /// Space behind a hit that no ray has seen yet, up to this depth along the
  /// ray, counts as occupied (an object has a back side the sensor cannot
  /// see); rays that later pass through it clear it. 0 = only the hit cells.
  double occluded_depth_m{0.0};

  void validate() const;
};

class ObstacleLayer {
 public:
  /// The layer covers the same cells as `frame` (size, resolution, origin).
  ObstacleLayer(const map::OccupancyGrid& frame, const ObstacleLayerOptions& options = {});
  ~ObstacleLayer();
  ObstacleLayer(const ObstacleLayer&) = delete;
  ObstacleLayer& operator=(const ObstacleLayer&) = delete;

  /// Inserts one scan taken at time t_s from `sensor` (map frame): each hit
  /// marks its cell occupied, the ray to it free. Non-finite points are skipped
  /// and counted.
  void insert_scan(Point2 sensor, const std::vector<Point2>& hits, double t_s);

  /// Removes cells not confirmed occupied within decay_time before now_s.
  void decay(double now_s);

  /// Writes static ∪ layer into `out` (a copy of `static_map` with the
  /// layer's occupied cells set) and returns the cells whose obstacle state
  /// changed since the previous projection. `keep_free`, if given (the
  /// vehicle's body where it stands: space known to be free), is never
  /// marked by the layer: a 0.5 m cell holding an obstacle's face a few
  /// centimetres from the body would otherwise cover part of the body, and no
  /// plan could start from there, not even the bare body's.
  std::vector<map::CellIndex> project(const map::OccupancyGrid& static_map, map::OccupancyGrid* out,
                                      const map::Polygon* keep_free = nullptr);

  std::size_t occupied_cells() const;
  std::size_t skipped_points() const noexcept { return skipped_points_; }
  void clear();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::size_t skipped_points_{0};
};

}  // namespace autodrive::collision
