#pragma once
// Template members of OccupancyGrid.

#include <algorithm>
#include <cmath>

#include "autodrive/map/occupancy_grid.hpp"

namespace autodrive::map {

template <typename PolygonT>
void OccupancyGrid::fill_polygon(const PolygonT& poly, std::int8_t value, bool conservative) {
  const auto box = poly.bounds();
  const double half_diag = resolution_m_ * std::sqrt(0.5);
  const double limit = conservative ? half_diag : 0.0;
  const CellIndex lo = cell_of({box.min.x_m - half_diag, box.min.y_m - half_diag});
  const CellIndex hi = cell_of({box.max.x_m + half_diag, box.max.y_m + half_diag});
  for (int iy = std::max(lo.y, 0); iy <= std::min(hi.y, height_ - 1); ++iy) {
    for (int ix = std::max(lo.x, 0); ix <= std::min(hi.x, width_ - 1); ++ix) {
      if (poly.signed_distance(cell_center(ix, iy)) <= limit) set(ix, iy, value);
    }
  }
}

}  // namespace autodrive::map
