#include "autodrive/stack/perception.hpp"

#include <algorithm>
#include <cmath>

namespace autodrive::stack {
namespace {

collision::ObstacleLayerOptions layer_options(const SafetyConfig& safety) {
  collision::ObstacleLayerOptions o;
  o.occluded_depth_m = safety.assumed_obstacle_depth_m;
  return o;
}

// At about 0.1 m, so that a return's distance to the map's obstacles is
// measured, not its cell's.
int field_upsample(const map::OccupancyGrid& m) {
  return std::max(1, static_cast<int>(std::lround(m.resolution_m() / 0.1)));
}

}  // namespace

Perception::Perception(const map::OccupancyGrid& static_map, const SafetyConfig& safety, double range_noise_m)
    : static_map_(static_map),
      layer_(static_map_, layer_options(safety)),
      static_field_(static_map_, field_upsample(static_map_)),
      // 1.5 field cells plus four sigma of range noise.
      explained_m_(1.5 * static_field_.resolution_m() + 4.0 * range_noise_m),
      perceived_(static_map_) {}

void Perception::insert(const Scan& scan, double t_s) {
  std::vector<Point2> unexplained;
  for (const Point2& h : scan.hits) {
    if (static_field_.distance_m(h) > explained_m_) unexplained.push_back(h);
  }
  layer_.insert_scan(scan.origin, unexplained, t_s);
}

std::vector<map::CellIndex> Perception::project(const map::Polygon* body) {
  return layer_.project(static_map_, &perceived_, body);
}

}  // namespace autodrive::stack
