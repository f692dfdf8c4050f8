#pragma once
// A parking lot next to its occupancy grid: the entrance, the driving aisles
// and the spaces (oriented rectangles with ids), and the goal poses a van
// parks at, forward-in or reverse-in.

#include <string>
#include <vector>

#include "autodrive/core/pose.hpp"
#include "autodrive/map/polygon.hpp"

namespace autodrive::map {

enum class SpaceType { kPerpendicular, kParallel };
enum class ParkingDirection { kForwardIn, kReverseIn };

const char* to_string(SpaceType t) noexcept;
const char* to_string(ParkingDirection d) noexcept;

struct ParkingSpace {
  std::string id;
  SpaceType type{SpaceType::kPerpendicular};
  /// Centre of the space; yaw is the heading of a van parked forward-in (for
  /// a parallel space: the traffic direction of its lane).
  Pose2 center;
  double length_m{5.5};
  double width_m{2.5};
  bool occupied{false};  ///< a parked car stands in it (and is drawn into the map)
  /// A bay meant to be driven through: never keep-out (see keep_out.hpp).
  bool pull_through{false};

  Polygon outline() const { return Polygon::rectangle(center, length_m, width_m); }
};

struct Aisle {
  std::string id;
  std::vector<Point2> centerline;
  double width_m{7.0};
};

/// Whether the planner may drive through parking spaces other than its
/// target: never (`forbid`, the default: the van keeps to the aisles), at a
/// cost per metre (`cost`), or as through any free ground (`allow`).
enum class SpaceCrossing { kForbid, kCost, kAllow };
const char* to_string(SpaceCrossing c) noexcept;
/// "forbid", "cost" or "allow"; anything else throws autodrive::Error at `where`.
SpaceCrossing parse_space_crossing(const std::string& s, const std::string& where);

struct ParkingLot {
  std::string name;
  std::string map_file;  ///< resolved path of the occupancy-grid YAML
  Pose2 entrance;        ///< rear-axle pose where self-driving starts
  std::vector<Aisle> aisles;
  std::vector<ParkingSpace> spaces;
  SpaceCrossing space_crossing{SpaceCrossing::kForbid};
  /// How deep [m] the van's body may sweep into a neighbouring space from its
  /// mouth (the side that opens on the aisle) while it turns in or out.
  double neighbour_mouth_m{1.0};
  /// With SpaceCrossing::kCost: the extra cost per metre that the van's
  /// wheelbase centre drives inside another space (the planner's unit: a
  /// metre of forward driving).
  double crossing_cost_per_m{10.0};

  /// Throws autodrive::Error ("unknown parking space 'X'") if absent.
  const ParkingSpace& space(const std::string& id) const;
};

/// The rear-axle pose of a van parked in `space` with its footprint centred:
/// heading = space yaw (forward-in) or yaw + pi (reverse-in).
/// `rear_axle_to_center_m` is the distance from the rear axle to the centre
/// of the footprint, (wheelbase + front overhang - rear overhang) / 2.
Pose2 parking_goal(const ParkingSpace& space, ParkingDirection dir, double rear_axle_to_center_m) noexcept;

/// Loads a lot file (YAML; format in maps/README.md). Throws autodrive::Error
/// naming the file, the field or space index, and what was expected.
ParkingLot load_parking_lot(const std::string& path);
void save_parking_lot(const ParkingLot& lot, const std::string& path, const std::string& map_file_relative);

}  // namespace autodrive::map
