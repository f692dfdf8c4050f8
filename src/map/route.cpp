#include "autodrive/map/route.hpp"

#include <cmath>
#include <fstream>

#include "autodrive/core/error.hpp"

#include "util/yaml_fields.hpp"

namespace autodrive::map {
using util::as_bool;
using util::as_finite;
using util::as_string;
using util::require_field;

Path Route::to_path() const {
  std::vector<Pose2> poses;
  std::vector<Direction> dirs;
  const std::size_t n = points.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point2 a = points[i == 0 ? (closed ? n - 1 : 0) : i - 1];
    const Point2 b = points[i + 1 < n ? i + 1 : (closed ? 0 : n - 1)];
    poses.push_back({points[i].x_m, points[i].y_m, std::atan2(b.y_m - a.y_m, b.x_m - a.x_m)});
    dirs.push_back(Direction::kForward);
  }
  if (closed && n > 0) {
    poses.push_back(poses.front());
    dirs.push_back(Direction::kForward);
  }
  return Path::from_poses(poses, dirs);
}

Route load_route(const std::string& path) {
  const YAML::Node root = util::load_yaml_file(path, "route file");
  Route r;
  try {
    if (!root.IsMap()) throw Error("", "expected a YAML map with name, map, reference_speed_mps, points");
    r.name = as_string(require_field(root, "name", ""), "name");
    r.map_file = util::resolve_beside(path, as_string(require_field(root, "map", ""), "map"));
    r.reference_speed_mps = as_finite(require_field(root, "reference_speed_mps", ""), "reference_speed_mps");
    if (r.reference_speed_mps <= 0.0) throw Error("reference_speed_mps", "expected a speed > 0");
    r.closed = as_bool(require_field(root, "closed", ""), "closed");
    const YAML::Node pts = require_field(root, "points", "");
    if (!pts.IsSequence() || pts.size() < 2) {
      throw Error("points" + util::yaml_line(pts), "expected >= 2 points [x, y]");
    }
    for (std::size_t i = 0; i < pts.size(); ++i) {
      r.points.push_back(util::as_point(pts[i], "points[" + std::to_string(i) + "]"));
    }
    if (const YAML::Node cones = root["cones"]) {
      for (std::size_t i = 0; i < cones.size(); ++i) {
        const std::string w = "cones[" + std::to_string(i) + "]";
        if (!cones[i].IsSequence() || cones[i].size() != 3) {
          throw Error(w + util::yaml_line(cones[i]), "expected [x, y, radius]");
        }
        r.cones.push_back({{as_finite(cones[i][0], w + "[0]"), as_finite(cones[i][1], w + "[1]")},
                           as_finite(cones[i][2], w + "[2]")});
      }
    }
  } catch (const Error& e) {
    throw e.within(path);
  }
  return r;
}

void save_route(const Route& r, const std::string& path, const std::string& map_file_relative) {
  std::ofstream o(path);
  if (!o) throw Error(path, "cannot write");
  o.precision(10);
  o << "# Reference route of the rear axle (format: maps/README.md).\n";
  o << "name: " << r.name << "\nmap: " << map_file_relative << "\nreference_speed_mps: " << r.reference_speed_mps
    << "\nclosed: " << (r.closed ? "true" : "false") << "\npoints:\n";
  for (const Point2& p : r.points) o << "  - [" << p.x_m << ", " << p.y_m << "]\n";
  if (!r.cones.empty()) {
    o << "cones:  # [x, y, radius]\n";
    for (const Cone& c : r.cones) {
      o << "  - [" << c.position.x_m << ", " << c.position.y_m << ", " << c.radius_m << "]\n";
    }
  }
}

}  // namespace autodrive::map
