#pragma once
// A reference route on a map (route-tracking and lane-change experiments):
// a polyline of the rear axle, a reference speed, and cones that must not be
// touched.

#include <string>
#include <vector>

#include "autodrive/core/path.hpp"
#include "autodrive/core/pose.hpp"

namespace autodrive::map {

struct Cone {
  Point2 position;
  double radius_m{0.15};
};

struct Route {
  std::string name;
  std::string map_file;  ///< resolved path of the occupancy-grid YAML
  double reference_speed_mps{0.0};
  bool closed{false};
  std::vector<Point2> points;  ///< rear-axle reference, forward direction
  std::vector<Cone> cones;

  /// The route as a forward path with headings along the polyline.
  Path to_path() const;
};

Route load_route(const std::string& path);
void save_route(const Route& route, const std::string& path, const std::string& map_file_relative);

}  // namespace autodrive::map
