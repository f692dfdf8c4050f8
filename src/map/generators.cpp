#include "autodrive/map/generators.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>

#include "autodrive/core/angles.hpp"
#include "autodrive/map/map_io.hpp"

namespace autodrive::map {
namespace {

Polygon box(double x0, double y0, double x1, double y1) {
  return Polygon{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
}

Polygon circle(Point2 c, double r, int n = 12) {
  Polygon p;
  for (int i = 0; i < n; ++i) {
    const double a = kTwoPi * i / n;
    p.vertices.push_back({c.x_m + r * std::cos(a), c.y_m + r * std::sin(a)});
  }
  return p;
}

// A small deterministic generator (no global state, same on every platform).
struct Lcg {
  std::uint32_t s;
  double next() {
    s = s * 1664525u + 1013904223u;
    return (s >> 8) / 16777216.0;
  }
};

void append_line(std::vector<Point2>& pts, Point2 a, Point2 b, double step) {
  const double len = distance(a, b);
  const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
  for (int i = 0; i < n; ++i) pts.push_back({a.x_m + (b.x_m - a.x_m) * i / n, a.y_m + (b.y_m - a.y_m) * i / n});
}

void append_arc(std::vector<Point2>& pts, Point2 c, double r, double a0, double a1, double step) {
  const int n = std::max(1, static_cast<int>(std::ceil(std::abs(a1 - a0) * r / step)));
  for (int i = 0; i < n; ++i) {
    const double a = a0 + (a1 - a0) * i / n;
    pts.push_back({c.x_m + r * std::cos(a), c.y_m + r * std::sin(a)});
  }
}

}  // namespace

GeneratedLot make_parking_lot() {
  constexpr double kRes = 0.5, kW = 65.0, kH = 45.0;
  constexpr double kWall = 0.5, kWestWallX = 6.0;
  constexpr double kSpaceL = 5.5, kSpaceW = 2.5, kFirstSpaceX = 14.0;
  constexpr int kSpacesPerRow = 17;
  GeneratedLot out{OccupancyGrid(static_cast<int>(kW / kRes), static_cast<int>(kH / kRes), kRes, {0.0, 0.0}), {}};
  OccupancyGrid& g = out.grid;
  ParkingLot& lot = out.lot;
  lot.name = "parking_lot";
  // The van keeps to the aisles (docs/planning.md#keeping-to-the-aisles).
  lot.space_crossing = SpaceCrossing::kForbid;

  // Walls: south, north, east; the west wall has the entrance gap at aisle 1.
  const double aisle1_lo = 6.0, aisle1_hi = 13.0;
  for (const Polygon& w :
       {box(kWestWallX, 0.0, kW, kWall), box(kWestWallX, kH - kWall, kW, kH), box(kW - kWall, 0.0, kW, kH),
        box(kWestWallX, 0.0, kWestWallX + kWall, aisle1_lo), box(kWestWallX, aisle1_hi, kWestWallX + kWall, kH)}) {
    g.fill_polygon(w, OccupancyGrid::kOccupied, false);
  }
  lot.entrance = {7.0, 0.5 * (aisle1_lo + aisle1_hi), 0.0};
  lot.aisles = {
      {"approach_road", {{3.0, kH - 2.0}, {3.0, 9.5}, {kWestWallX, 9.5}}, 6.0},
      {"aisle_1", {{kWestWallX, 9.5}, {61.0, 9.5}}, 7.0},
      {"aisle_2", {{10.0, 27.5}, {61.0, 27.5}}, 7.0},
      {"north_lane", {{10.0, 39.25}, {61.0, 39.25}}, 5.5},
      {"west_connector", {{10.0, 0.5}, {10.0, 44.5}}, 7.0},
      {"east_connector", {{61.0, 0.5}, {61.0, 44.5}}, 7.0},
  };

  struct Row {
    char name;
    double y_center;
    double yaw;
  };
  // Rows of perpendicular spaces (yaw: heading of a van parked forward-in).
  const Row rows[] = {{'A', 0.5 + kSpaceL / 2, -kPi / 2},
                      {'B', 13.0 + kSpaceL / 2, kPi / 2},
                      {'C', 18.5 + kSpaceL / 2, -kPi / 2},
                      {'D', 31.0 + kSpaceL / 2, kPi / 2}};
  for (const Row& r : rows) {
    for (int i = 0; i < kSpacesPerRow; ++i) {
      ParkingSpace s;
      char id[16];
      std::snprintf(id, sizeof id, "%c%02d", r.name, i + 1);
      s.id = id;
      s.type = SpaceType::kPerpendicular;
      s.center = {kFirstSpaceX + (i + 0.5) * kSpaceW, r.y_center, r.yaw};
      s.length_m = kSpaceL;
      s.width_m = kSpaceW;
      lot.spaces.push_back(s);
    }
  }
  for (int i = 0; i < 7; ++i) {
    ParkingSpace s;
    s.id = "P" + std::to_string(i + 1);
    s.type = SpaceType::kParallel;
    s.center = {kFirstSpaceX + (i + 0.5) * 6.0, 42.0 + kSpaceW / 2, 0.0};
    s.length_m = 6.0;
    s.width_m = kSpaceW;
    lot.spaces.push_back(s);
  }

  // Parked cars (4.5 x 1.8 m) in about 40 % of the spaces, fixed pattern;
  // the spaces the experiments use stay free.
  const std::vector<std::string> keep_free = {"A06", "A10", "B05", "B07", "B12", "C04", "C08",
                                              "C12", "D03", "D09", "D14", "P2",  "P4",  "P6"};
  Lcg rng{2447u};  // the paper's article number
  for (ParkingSpace& s : lot.spaces) {
    const double u = rng.next(), dx = rng.next() - 0.5, dy = rng.next() - 0.5;
    if (std::find(keep_free.begin(), keep_free.end(), s.id) != keep_free.end() || u > 0.4) continue;
    s.occupied = true;
    const Pose2 car = s.center.compose({0.3 * dx, 0.2 * dy, 0.04 * (u - 0.2)});
    g.fill_polygon(Polygon::rectangle(car, 4.5, 1.8), OccupancyGrid::kOccupied, true);
  }
  return out;
}

GeneratedCourse make_route_course() {
  constexpr double kRes = 0.5, kStep = 0.5, kR = 10.0;
  GeneratedCourse out{OccupancyGrid(280, 180, kRes, {-15.0, -15.0}), {}};
  Route& r = out.route;
  r.name = "route_loop";
  r.reference_speed_mps = kph_to_mps(10.0);
  r.closed = true;
  std::vector<Point2>& p = r.points;
  // Counter-clockwise loop: 90 m east, 40 m north, west with an outward
  // S-bend, south; four 10 m corners.
  append_line(p, {10.0, 0.0}, {100.0, 0.0}, kStep);
  append_arc(p, {100.0, 10.0}, kR, -kPi / 2, 0.0, kStep);
  append_line(p, {110.0, 10.0}, {110.0, 50.0}, kStep);
  append_arc(p, {100.0, 50.0}, kR, 0.0, kPi / 2, kStep);
  append_line(p, {100.0, 60.0}, {75.0, 60.0}, kStep);
  for (double x = 75.0; x > 35.0; x -= kStep) {  // S-bend: 4 m outward and back over 40 m
    const double t = (75.0 - x) / 40.0;
    p.push_back({x, 60.0 + 4.0 * std::sin(kPi * t) * std::sin(kPi * t)});
  }
  append_line(p, {35.0, 60.0}, {10.0, 60.0}, kStep);
  append_arc(p, {10.0, 50.0}, kR, kPi / 2, kPi, kStep);
  append_line(p, {0.0, 50.0}, {0.0, 10.0}, kStep);
  append_arc(p, {10.0, 10.0}, kR, kPi, 1.5 * kPi, kStep);
  // The block inside the loop (buildings) and the outer boundary are obstacles.
  out.grid.fill_polygon(box(7.0, 7.0, 103.0, 53.0), OccupancyGrid::kOccupied, false);
  for (const Polygon& w : {box(-15.0, -15.0, 125.0, -14.0), box(-15.0, 74.0, 125.0, 75.0),
                           box(-15.0, -15.0, -14.0, 75.0), box(124.0, -15.0, 125.0, 75.0)}) {
    out.grid.fill_polygon(w, OccupancyGrid::kOccupied, false);
  }
  return out;
}

GeneratedCourse make_dlc_course(double w, double entry_speed_mps) {
  constexpr double kRes = 0.1, kConeR = 0.15, kStep = 0.25;
  const double l1 = 1.1 * w + 0.25, l3 = w + 1.0, l5 = std::max(1.3 * w + 0.25, 3.0);
  const double x1 = 0.0, x2 = 12.0, x3 = 25.5, x4 = 36.5, x5 = 49.0, x6 = 61.0;  // section limits
  const double right1 = -0.5 * l1, left1 = 0.5 * l1;
  const double right3 = left1 + 1.0, left3 = right3 + l3;
  const double right5 = right1, left5 = right1 + l5;  // lane 5 shares lane 1's right edge
  GeneratedCourse out{OccupancyGrid(1400, 160, kRes, {-40.0, -6.0}), {}};
  Route& r = out.route;
  char name[64];
  std::snprintf(name, sizeof name, "iso3888_2_w%.3f", w);
  r.name = name;
  r.reference_speed_mps = entry_speed_mps;
  r.closed = false;
  auto cones_along = [&](double xa, double xb, double y_edge, double side) {
    for (int i = 0; i <= 4; ++i) {
      const double x = xa + (xb - xa) * i / 4.0;
      r.cones.push_back({{x, y_edge + side * kConeR}, kConeR});  // inner face on the lane edge
    }
  };
  cones_along(x1, x2, right1, -1.0);
  cones_along(x1, x2, left1, +1.0);
  cones_along(x3, x4, right3, -1.0);
  cones_along(x3, x4, left3, +1.0);
  cones_along(x5, x6, right5, -1.0);
  cones_along(x5, x6, left5, +1.0);
  // Cells whose centre is in a cone (not every touched cell: that would grow
  // each cone by up to a cell into the lanes, which have 0.22 m to spare).
  for (const Cone& c : r.cones) out.grid.fill_polygon(circle(c.position, c.radius_m), OccupancyGrid::kOccupied, false);
  // Reference: a line through the gates, not the lane centres (those, joined
  // within sections 2 and 4, need 0.097 1/m: 27 m/s^2 at 60 km/h). Two quintic
  // smooth steps (zero slope and curvature at both ends, so the steering starts
  // and ends without a jump) that overlap in section 3; their levels (offsets
  // from the lane centres) and extents were found by scripts/dlc_line_search.py:
  // the least peak curvature with the van's footprint 0.05 m clear of every cone
  // as rasterised (radius 0.15 m + 0.04 m for the cells). Peak 0.0298 1/m, i.e.
  // 8.3 m/s^2 at 60 km/h (near the tyres' 9.8), 3.7 m/s^2 at 40 km/h.
  const double c1 = 0.5 * (right1 + left1), c3 = 0.5 * (right3 + left3), c5 = 0.5 * (right5 + left5);
  const double y1 = c1 - 0.125, y3 = c3 + 0.268, y5 = c5 - 0.162;
  auto step = [](double x, double from, double length) {
    const double t = std::clamp((x - from) / length, 0.0, 1.0);
    return t * t * t * (10.0 - 15.0 * t + 6.0 * t * t);
  };
  auto y_ref = [&](double x) { return y1 + (y3 - y1) * step(x, 6.386, 27.386) + (y5 - y3) * step(x, 30.766, 26.27); };
  // To x = 90: the van stops before the end of the map (x = 100).
  for (double x = -38.0; x <= 90.0 + 1e-9; x += kStep) r.points.push_back({x, y_ref(x)});
  return out;
}

void write_shipped_maps(const std::string& dir, double vehicle_width_m) {
  namespace fs = std::filesystem;
  fs::create_directories(dir);
  const GeneratedLot lot = make_parking_lot();
  save_map(lot.grid, (fs::path(dir) / "parking_lot.yaml").string());
  save_parking_lot(lot.lot, (fs::path(dir) / "parking_lot.lot.yaml").string(), "parking_lot.yaml");
  const GeneratedCourse route = make_route_course();
  save_map(route.grid, (fs::path(dir) / "route_loop.yaml").string());
  save_route(route.route, (fs::path(dir) / "route_loop.route.yaml").string(), "route_loop.yaml");
  const GeneratedCourse dlc = make_dlc_course(vehicle_width_m, kph_to_mps(60.0));
  save_map(dlc.grid, (fs::path(dir) / "dlc.yaml").string());
  save_route(dlc.route, (fs::path(dir) / "dlc.route.yaml").string(), "dlc.yaml");
}

}  // namespace autodrive::map
