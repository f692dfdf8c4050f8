#pragma once
// The maps shipped in maps/, generated from their descriptions so that they
// can be regenerated and checked (autodrive make-maps).

#include <string>

#include "autodrive/map/occupancy_grid.hpp"
#include "autodrive/map/parking_lot.hpp"
#include "autodrive/map/route.hpp"

namespace autodrive::map {

struct GeneratedLot {
  OccupancyGrid grid;
  ParkingLot lot;
};

struct GeneratedCourse {
  OccupancyGrid grid;
  Route route;
};

/// A 65 x 45 m lot at 0.5 m modelled on the paper's test field (sec. 5): an
/// approach road and an entrance on the west side, a connector aisle along
/// each end, two 7 m two-way aisles between four rows of 2.5 x 5.5 m
/// perpendicular spaces, a one-way lane with parallel spaces along the north
/// wall, and parked cars in a fixed pattern of spaces.
GeneratedLot make_parking_lot();

/// The route-tracking loop (like the paper's Fig. 10): a 7 m road around a
/// block with four corners and an S-bend, about 330 m long, 10 km/h.
GeneratedCourse make_route_course();

/// The ISO 3888-2 double lane change for a vehicle of width w: sections of
/// 12 / 13.5 / 11 / 12.5 / 12 m, lanes 1.1w + 0.25, w + 1 and 1.3w + 0.25
/// (at least 3 m) wide, lane 3 offset 1 m to the left of lane 1's left edge;
/// cones on the lane edges are obstacles in the grid (0.1 m cells).
GeneratedCourse make_dlc_course(double vehicle_width_m, double entry_speed_mps);

/// Writes all shipped maps into `dir` (file names as in maps/README.md).
void write_shipped_maps(const std::string& dir, double vehicle_width_m);

}  // namespace autodrive::map
