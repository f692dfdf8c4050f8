#pragma once
// Euclidean distance field of a grid's obstacles: the cheap pre-check in
// front of the exact collision checker, and a clearance estimate.

#include <vector>

#include "autodrive/map/occupancy_grid.hpp"
#include "autodrive/map/polygon.hpp"

namespace autodrive::collision {

class DistanceField {
 public:
  DistanceField() = default;

  /// Exact Euclidean distance transform (Felzenszwalb and Huttenlocher, 2012)
  /// of the obstacle cells of `grid`, optionally resampled `upsample` times
  /// finer, plus `polygons` rasterised conservatively. Everything outside the
  /// grid counts as an obstacle.
  DistanceField(const map::OccupancyGrid& grid, int upsample, const std::vector<map::Polygon>& polygons = {},
                bool unknown_is_obstacle = true);

  /// Distance [m] from the centre of the sample cell containing p to the
  /// nearest obstacle cell centre; 0 outside the grid.
  double distance_m(Point2 p) const noexcept;

  /// A guaranteed lower bound of the distance from p to any obstacle (cells
  /// are squares, p is anywhere in its cell): distance_m(p) - resolution * sqrt(2).
  double lower_bound_m(Point2 p) const noexcept;

  double resolution_m() const noexcept { return resolution_m_; }
  int width() const noexcept { return width_; }
  int height() const noexcept { return height_; }
  const map::OccupancyGrid& obstacles() const noexcept { return obstacles_; }

 private:
  void compute();

  map::OccupancyGrid obstacles_;  ///< the resampled obstacle raster
  int width_{0};
  int height_{0};
  double resolution_m_{1.0};
  std::vector<float> dist_m_;
};

}  // namespace autodrive::collision
