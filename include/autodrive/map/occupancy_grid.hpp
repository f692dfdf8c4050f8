#pragma once
// A 2D occupancy grid in the nav_msgs/OccupancyGrid convention: row-major,
// row 0 at the lowest y, values 0 (free) .. 100 (occupied), -1 unknown.

#include <cstdint>
#include <vector>

#include "autodrive/core/pose.hpp"

namespace autodrive::map {

struct CellIndex {
  int x{0};
  int y{0};
  bool operator==(const CellIndex& o) const noexcept { return x == o.x && y == o.y; }
};

class OccupancyGrid {
 public:
  static constexpr std::int8_t kFree = 0;
  static constexpr std::int8_t kOccupied = 100;
  static constexpr std::int8_t kUnknown = -1;
  /// Values at or above this count as obstacles (map_server's trinary output is 0/100/-1).
  static constexpr std::int8_t kObstacleThreshold = 50;

  OccupancyGrid() = default;
  /// Throws autodrive::Error if the size or resolution is not positive or finite.
  OccupancyGrid(int width, int height, double resolution_m, Point2 origin, std::int8_t fill = kFree);

  int width() const noexcept { return width_; }
  int height() const noexcept { return height_; }
  double resolution_m() const noexcept { return resolution_m_; }
  Point2 origin() const noexcept { return origin_; }  ///< lower-left corner of cell (0, 0)
  double width_m() const noexcept { return width_ * resolution_m_; }
  double height_m() const noexcept { return height_ * resolution_m_; }

  bool in_bounds(int ix, int iy) const noexcept { return ix >= 0 && iy >= 0 && ix < width_ && iy < height_; }
  bool contains(Point2 p) const noexcept;
  /// Cell containing p (may be out of bounds).
  CellIndex cell_of(Point2 p) const noexcept;
  Point2 cell_center(int ix, int iy) const noexcept;

  std::int8_t at(int ix, int iy) const noexcept { return data_[index(ix, iy)]; }
  void set(int ix, int iy, std::int8_t v) noexcept { data_[index(ix, iy)] = v; }
  /// Obstacle: occupied, or unknown when `unknown_is_obstacle`; outside the grid is an obstacle.
  bool is_obstacle(int ix, int iy, bool unknown_is_obstacle = true) const noexcept;

  const std::vector<std::int8_t>& data() const noexcept { return data_; }
  std::size_t count(std::int8_t value) const noexcept;

  /// Marks cells of a polygon with `value`: when `conservative`, every cell
  /// the polygon may overlap (centre within half a cell diagonal of it), else
  /// the cells whose centre lies inside.
  template <typename PolygonT>
  void fill_polygon(const PolygonT& poly, std::int8_t value, bool conservative = true);

 private:
  std::size_t index(int ix, int iy) const noexcept {
    return static_cast<std::size_t>(iy) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(ix);
  }
  int width_{0};
  int height_{0};
  double resolution_m_{1.0};
  Point2 origin_{};
  std::vector<std::int8_t> data_;
};

}  // namespace autodrive::map

#include "autodrive/map/occupancy_grid_inl.hpp"
