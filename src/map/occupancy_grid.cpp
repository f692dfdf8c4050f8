#include "autodrive/map/occupancy_grid.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "autodrive/core/error.hpp"

namespace autodrive::map {

OccupancyGrid::OccupancyGrid(int width, int height, double resolution_m, Point2 origin, std::int8_t fill)
    : width_(width), height_(height), resolution_m_(resolution_m), origin_(origin) {
  if (width <= 0 || height <= 0) {
    throw Error("OccupancyGrid",
                "expected a positive size, got " + std::to_string(width) + " x " + std::to_string(height));
  }
  if (static_cast<long long>(width) * height > 400'000'000LL) {
    throw Error("OccupancyGrid",
                "size " + std::to_string(width) + " x " + std::to_string(height) + " exceeds the limit of 4e8 cells");
  }
  if (!std::isfinite(resolution_m) || resolution_m <= 0.0) {
    throw Error("OccupancyGrid", "expected a resolution > 0 m/cell, got " + std::to_string(resolution_m));
  }
  if (!std::isfinite(origin.x_m) || !std::isfinite(origin.y_m)) throw Error("OccupancyGrid", "origin not finite");
  data_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), fill);
}

bool OccupancyGrid::contains(Point2 p) const noexcept {
  return p.x_m >= origin_.x_m && p.y_m >= origin_.y_m && p.x_m < origin_.x_m + width_m() &&
         p.y_m < origin_.y_m + height_m();
}

CellIndex OccupancyGrid::cell_of(Point2 p) const noexcept {
  const double fx = std::floor((p.x_m - origin_.x_m) / resolution_m_);
  const double fy = std::floor((p.y_m - origin_.y_m) / resolution_m_);
  // Clamp far-away points so that the int conversion is defined.
  const double lim = 1e9;
  return {static_cast<int>(std::clamp(fx, -lim, lim)), static_cast<int>(std::clamp(fy, -lim, lim))};
}

Point2 OccupancyGrid::cell_center(int ix, int iy) const noexcept {
  return {origin_.x_m + (ix + 0.5) * resolution_m_, origin_.y_m + (iy + 0.5) * resolution_m_};
}

bool OccupancyGrid::is_obstacle(int ix, int iy, bool unknown_is_obstacle) const noexcept {
  if (!in_bounds(ix, iy)) return true;
  const std::int8_t v = at(ix, iy);
  if (v < 0) return unknown_is_obstacle;
  return v >= kObstacleThreshold;
}

std::size_t OccupancyGrid::count(std::int8_t value) const noexcept {
  return static_cast<std::size_t>(std::count(data_.begin(), data_.end(), value));
}

}  // namespace autodrive::map
