#include "autodrive/map/parking_lot.hpp"

#include <cmath>
#include <fstream>
#include <set>

#include "autodrive/core/angles.hpp"
#include "autodrive/core/error.hpp"

#include "util/yaml_fields.hpp"

namespace autodrive::map {
using util::as_bool;
using util::as_finite;
using util::as_string;
using util::require_field;

const char* to_string(SpaceType t) noexcept {
  return t == SpaceType::kParallel ? "parallel" : "perpendicular";
}
const char* to_string(ParkingDirection d) noexcept {
  return d == ParkingDirection::kReverseIn ? "reverse_in" : "forward_in";
}

const char* to_string(SpaceCrossing c) noexcept {
  switch (c) {
    case SpaceCrossing::kForbid:
      return "forbid";
    case SpaceCrossing::kCost:
      return "cost";
    case SpaceCrossing::kAllow:
      return "allow";
  }
  return "forbid";
}

SpaceCrossing parse_space_crossing(const std::string& s, const std::string& where) {
  for (const SpaceCrossing c : {SpaceCrossing::kForbid, SpaceCrossing::kCost, SpaceCrossing::kAllow}) {
    if (s == to_string(c)) return c;
  }
  throw Error(where, "expected forbid, cost or allow, got '" + s + "'");
}

const ParkingSpace& ParkingLot::space(const std::string& id) const {
  for (const ParkingSpace& s : spaces) {
    if (s.id == id) return s;
  }
  throw Error(name.empty() ? "parking lot" : name, "unknown parking space '" + id + "'");
}

Pose2 parking_goal(const ParkingSpace& space, ParkingDirection dir, double rear_axle_to_center_m) noexcept {
  const double yaw =
      dir == ParkingDirection::kForwardIn ? space.center.yaw_rad : wrap_angle(space.center.yaw_rad + kPi);
  return {space.center.x_m - rear_axle_to_center_m * std::cos(yaw),
          space.center.y_m - rear_axle_to_center_m * std::sin(yaw), wrap_angle(yaw)};
}

namespace {
Pose2 read_pose(const YAML::Node& n, const std::string& where) {
  if (!n.IsMap()) throw Error(where + util::yaml_line(n), "expected {x, y, yaw}");
  return {as_finite(require_field(n, "x", where), where + ".x"), as_finite(require_field(n, "y", where), where + ".y"),
          as_finite(require_field(n, "yaw", where), where + ".yaw")};
}

double read_positive(const YAML::Node& parent, const std::string& key, const std::string& where) {
  const double v = as_finite(require_field(parent, key, where), where + "." + key);
  if (v <= 0.0) throw Error(where + "." + key, "expected a value > 0, got " + std::to_string(v));
  return v;
}
}  // namespace

ParkingLot load_parking_lot(const std::string& path) {
  const YAML::Node root = util::load_yaml_file(path, "parking-lot file");
  ParkingLot lot;
  try {
    if (!root.IsMap()) throw Error("", "expected a YAML map with name, map, entrance, aisles, spaces");
    lot.name = as_string(require_field(root, "name", ""), "name");
    lot.map_file = util::resolve_beside(path, as_string(require_field(root, "map", ""), "map"));
    lot.entrance = read_pose(require_field(root, "entrance", ""), "entrance");
    if (const YAML::Node c = root["space_crossing"]) {
      lot.space_crossing = parse_space_crossing(as_string(c, "space_crossing"), "space_crossing" + util::yaml_line(c));
    }
    if (root["neighbour_mouth_m"]) {
      lot.neighbour_mouth_m = as_finite(root["neighbour_mouth_m"], "neighbour_mouth_m");
      if (lot.neighbour_mouth_m < 0.0 || lot.neighbour_mouth_m > 10.0)
        throw Error("neighbour_mouth_m" + util::yaml_line(root["neighbour_mouth_m"]),
                    "expected 0 <= value <= 10 m, got " + std::to_string(lot.neighbour_mouth_m));
    }
    if (root["crossing_cost_per_m"]) {
      lot.crossing_cost_per_m = as_finite(root["crossing_cost_per_m"], "crossing_cost_per_m");
      if (lot.crossing_cost_per_m < 0.0)
        throw Error("crossing_cost_per_m" + util::yaml_line(root["crossing_cost_per_m"]),
                    "expected a value >= 0, got " + std::to_string(lot.crossing_cost_per_m));
    }
    if (const YAML::Node aisles = root["aisles"]) {
      if (!aisles.IsSequence()) throw Error("aisles" + util::yaml_line(aisles), "expected a list");
      for (std::size_t i = 0; i < aisles.size(); ++i) {
        const std::string w = "aisles[" + std::to_string(i) + "]";
        Aisle a;
        a.id = as_string(require_field(aisles[i], "id", w), w + ".id");
        a.width_m = read_positive(aisles[i], "width_m", w);
        const YAML::Node cl = require_field(aisles[i], "centerline", w);
        if (!cl.IsSequence() || cl.size() < 2) {
          throw Error(w + ".centerline" + util::yaml_line(cl), "expected >= 2 points");
        }
        for (std::size_t k = 0; k < cl.size(); ++k) {
          a.centerline.push_back(util::as_point(cl[k], w + ".centerline[" + std::to_string(k) + "]"));
        }
        lot.aisles.push_back(std::move(a));
      }
    }
    const YAML::Node spaces = require_field(root, "spaces", "");
    if (!spaces.IsSequence() || spaces.size() == 0) {
      throw Error("spaces" + util::yaml_line(spaces), "expected a non-empty list");
    }
    std::set<std::string> ids;
    for (std::size_t i = 0; i < spaces.size(); ++i) {
      const YAML::Node n = spaces[i];
      const std::string w = "spaces[" + std::to_string(i) + "]";
      ParkingSpace s;
      s.id = as_string(require_field(n, "id", w), w + ".id");
      if (!ids.insert(s.id).second) {
        throw Error(w + ".id" + util::yaml_line(n["id"]), "duplicate space id '" + s.id + "'");
      }
      const std::string type = as_string(require_field(n, "type", w), w + ".type");
      if (type == "perpendicular") {
        s.type = SpaceType::kPerpendicular;
      } else if (type == "parallel") {
        s.type = SpaceType::kParallel;
      } else {
        throw Error(w + ".type" + util::yaml_line(n["type"]), "expected perpendicular or parallel, got '" + type + "'");
      }
      s.center = {as_finite(require_field(n, "x", w), w + ".x"), as_finite(require_field(n, "y", w), w + ".y"),
                  as_finite(require_field(n, "yaw", w), w + ".yaw")};
      s.length_m = read_positive(n, "length_m", w);
      s.width_m = read_positive(n, "width_m", w);
      if (const YAML::Node occ = n["occupied"]) s.occupied = as_bool(occ, w + ".occupied");
      if (const YAML::Node pt = n["pull_through"]) s.pull_through = as_bool(pt, w + ".pull_through");
      lot.spaces.push_back(std::move(s));
    }
  } catch (const Error& e) {
    throw e.within(path);
  }
  return lot;
}

void save_parking_lot(const ParkingLot& lot, const std::string& path, const std::string& map_file_relative) {
  std::ofstream o(path);
  if (!o) throw Error(path, "cannot write");
  o.precision(10);
  o << "# Parking lot description (format: maps/README.md). Poses are of the rear axle;\n"
       "# a space's yaw is the heading of a van parked forward-in.\n";
  o << "name: " << lot.name << "\nmap: " << map_file_relative << "\n";
  o << "space_crossing: " << to_string(lot.space_crossing) << "\nneighbour_mouth_m: " << lot.neighbour_mouth_m
    << "\ncrossing_cost_per_m: " << lot.crossing_cost_per_m << "\n";
  o << "entrance: {x: " << lot.entrance.x_m << ", y: " << lot.entrance.y_m << ", yaw: " << lot.entrance.yaw_rad
    << "}\naisles:\n";
  for (const Aisle& a : lot.aisles) {
    o << "  - {id: " << a.id << ", width_m: " << a.width_m << ", centerline: [";
    for (std::size_t k = 0; k < a.centerline.size(); ++k) {
      o << (k ? ", " : "") << "[" << a.centerline[k].x_m << ", " << a.centerline[k].y_m << "]";
    }
    o << "]}\n";
  }
  o << "spaces:\n";
  for (const ParkingSpace& s : lot.spaces) {
    o << "  - {id: " << s.id << ", type: " << to_string(s.type) << ", x: " << s.center.x_m << ", y: " << s.center.y_m
      << ", yaw: " << s.center.yaw_rad << ", length_m: " << s.length_m << ", width_m: " << s.width_m
      << ", occupied: " << (s.occupied ? "true" : "false");
    if (s.pull_through) o << ", pull_through: true";
    o << "}\n";
  }
}

}  // namespace autodrive::map
