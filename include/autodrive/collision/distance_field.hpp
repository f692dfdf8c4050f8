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
  /// grid counts as an obstacle. Distances are capped at `max_distance_m`
  /// (> 0; infinity = none): a finite cap lets update() recompute only the
  /// neighbourhood of the cells that changed.
  DistanceField(const map::OccupancyGrid& grid, int upsample, const std::vector<map::Polygon>& polygons = {},
                bool unknown_is_obstacle = true, double max_distance_m = kNoCap);

  static constexpr double kNoCap = 1e30;

  /// The grid changed in `changed` cells (same size, resolution and origin
  /// as at construction; the polygons are those given then): with a finite
  /// cap, only the cells within the cap of a changed cell are recomputed, and
  /// the result equals a new field of `grid` exactly. Without a cap, or with
  /// polygons, the whole field is recomputed.
  /// Returns the number of sample cells recomputed.
  std::size_t update(const map::OccupancyGrid& grid, const std::vector<map::CellIndex>& changed,
                     const std::vector<map::Polygon>& polygons = {}, bool unknown_is_obstacle = true);

  /// Distance [m] from the centre of the sample cell containing p to the
  /// nearest obstacle cell centre, at most the cap; 0 outside the grid.
  double distance_m(Point2 p) const noexcept;

  /// A guaranteed lower bound of the distance from p to any obstacle (cells
  /// are squares, p is anywhere in its cell): distance_m(p) - resolution * sqrt(2).
  double lower_bound_m(Point2 p) const noexcept;

  double resolution_m() const noexcept { return resolution_m_; }
  double max_distance_m() const noexcept { return max_distance_m_; }
  int width() const noexcept { return width_; }
  int height() const noexcept { return height_; }
  const map::OccupancyGrid& obstacles() const noexcept { return obstacles_; }

 private:
  void rasterise(const map::OccupancyGrid& grid, const std::vector<map::Polygon>& polygons, bool unknown_is_obstacle);
  /// Recomputes the field in [x0, x1) x [y0, y1) (field coordinates, with the
  /// border ring) from the obstacles in [sx0, sx1) x [sy0, sy1).
  void compute(int x0, int y0, int x1, int y1, int sx0, int sy0, int sx1, int sy1);

  map::OccupancyGrid obstacles_;  ///< the resampled obstacle raster
  int upsample_{1};
  int width_{0};
  int height_{0};
  double resolution_m_{1.0};
  double max_distance_m_{kNoCap};
  std::vector<float> dist_m_;
};

}  // namespace autodrive::collision
