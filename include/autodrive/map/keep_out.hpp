#pragma once
// Lot semantics for planning: a driver keeps to the aisles and out of other
// parking spaces. Every space but the ones exempted (the target, where the
// van stands) and pull-through bays is keep-out beyond its mouth strip: the
// van's body may sweep `neighbour_mouth_m` deep into a neighbour from the
// side that opens on the aisle (turning in from a 7 m aisle needs that), no
// deeper. The planner takes them with each request (PlanRequest::keep_out):
// its motion checks, shots, smoother, escape search and 2D heuristic all
// keep the van's body out of them.

#include <cstddef>
#include <string>
#include <vector>

#include "autodrive/map/parking_lot.hpp"
#include "autodrive/map/polygon.hpp"

namespace autodrive::map {

/// The side of a space that opens on the aisle.
struct SpaceMouth {
  Point2 a, b;      ///< the mouth's edge
  Point2 inward;    ///< unit normal from the mouth into the space
  double extent_m;  ///< the space's size from the mouth inward
};

/// The mouth of `space`: of the two ends (perpendicular) or the two long
/// sides (parallel), the one whose midpoint is nearest to an aisle's centre
/// line; without aisles, the end a van parked forward-in entered by (the
/// rear end), or a parallel space's right-hand side of its traffic direction.
SpaceMouth space_mouth(const ParkingLot& lot, const ParkingSpace& space);

/// How far [m] `p` lies inward from the mouth's line (negative: outside, on the aisle's side).
double depth_from_mouth(const SpaceMouth& mouth, Point2 p) noexcept;

/// The keep-out zone of a space: its rectangle beyond `mouth_m` of its mouth
/// (empty when the strip covers the whole space).
std::vector<Point2> keep_out_zone(const ParkingLot& lot, const ParkingSpace& space, double mouth_m);

/// The keep-out zones of `lot` (none with SpaceCrossing::kAllow): every space
/// not in `exempt` and not pull-through.
std::vector<Polygon> keep_out_zones(const ParkingLot& lot, const std::vector<std::string>& exempt);

/// The ids of the spaces whose rectangle `body` (convex) overlaps by more than a touch.
std::vector<std::string> spaces_overlapped(const ParkingLot& lot, const Polygon& body);

/// True when the convex polygons' interiors overlap by more than `tolerance_m`
/// (separating-axis test; shapes that only touch do not).
bool convex_overlap(const Polygon& a, const Polygon& b, double tolerance_m = 1e-6) noexcept;
/// Distance [m] from `p` to the convex polygon `v` (0 inside or on it).
double convex_distance(const std::vector<Point2>& v, Point2 p) noexcept;
/// The same on vertex arrays (no allocation: the planner's inner loop).
bool convex_overlap(const Point2* a, std::size_t na, const Point2* b, std::size_t nb,
                    double tolerance_m = 1e-6) noexcept;

}  // namespace autodrive::map
