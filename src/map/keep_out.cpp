#include "autodrive/map/keep_out.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace autodrive::map {
namespace {

double aisle_distance(const ParkingLot& lot, Point2 p) noexcept {
  double d = std::numeric_limits<double>::infinity();
  for (const Aisle& a : lot.aisles) {
    for (std::size_t i = 0; i + 1 < a.centerline.size(); ++i) {
      d = std::min(d, segment_distance(p, a.centerline[i], a.centerline[i + 1]));
    }
  }
  return d;
}

Point2 along(const Pose2& c, double fwd, double left) noexcept {
  const double cy = std::cos(c.yaw_rad), sy = std::sin(c.yaw_rad);
  return {c.x_m + fwd * cy - left * sy, c.y_m + fwd * sy + left * cy};
}

// The extent of a polygon's vertices on an axis.
void project(const Point2* v, std::size_t n, double ax, double ay, double& lo, double& hi) noexcept {
  lo = std::numeric_limits<double>::infinity();
  hi = -lo;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = v[i].x_m * ax + v[i].y_m * ay;
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
}

// True when an edge normal of `e` separates a and b (their overlap on it at most tol).
bool separated_on_edges(const Point2* e, std::size_t ne, const Point2* a, std::size_t na, const Point2* b,
                        std::size_t nb, double tol) noexcept {
  for (std::size_t i = 0; i < ne; ++i) {
    const Point2 p = e[i], q = e[(i + 1) % ne];
    double ax = -(q.y_m - p.y_m), ay = q.x_m - p.x_m;
    const double len = std::hypot(ax, ay);
    if (len <= 0.0) continue;
    ax /= len;
    ay /= len;
    double alo = 0, ahi = 0, blo = 0, bhi = 0;
    project(a, na, ax, ay, alo, ahi);
    project(b, nb, ax, ay, blo, bhi);
    if (std::min(ahi, bhi) - std::max(alo, blo) <= tol) return true;
  }
  return false;
}

}  // namespace

SpaceMouth space_mouth(const ParkingLot& lot, const ParkingSpace& space) {
  const Pose2& c = space.center;
  const double hl = 0.5 * space.length_m, hw = 0.5 * space.width_m;
  struct Side {
    Point2 a, b;
    Point2 inward;
    double extent;
  };
  const double cy = std::cos(c.yaw_rad), sy = std::sin(c.yaw_rad);
  const Point2 fwd{cy, sy}, left{-sy, cy};
  // Perpendicular: the rear end (a forward-in van enters there) and the
  // front; parallel: the right-hand side and the left.
  Side first, second;
  if (space.type == SpaceType::kPerpendicular) {
    first = {along(c, -hl, -hw), along(c, -hl, hw), fwd, space.length_m};
    second = {along(c, hl, hw), along(c, hl, -hw), {-fwd.x_m, -fwd.y_m}, space.length_m};
  } else {
    first = {along(c, hl, -hw), along(c, -hl, -hw), left, space.width_m};
    second = {along(c, -hl, hw), along(c, hl, hw), {-left.x_m, -left.y_m}, space.width_m};
  }
  auto mid = [](const Side& s) { return Point2{0.5 * (s.a.x_m + s.b.x_m), 0.5 * (s.a.y_m + s.b.y_m)}; };
  const Side& pick = aisle_distance(lot, mid(second)) < aisle_distance(lot, mid(first)) ? second : first;
  return {pick.a, pick.b, pick.inward, pick.extent};
}

double depth_from_mouth(const SpaceMouth& m, Point2 p) noexcept {
  return (p.x_m - m.a.x_m) * m.inward.x_m + (p.y_m - m.a.y_m) * m.inward.y_m;
}

std::vector<Point2> keep_out_zone(const ParkingLot& lot, const ParkingSpace& space, double mouth_m) {
  const SpaceMouth m = space_mouth(lot, space);
  if (mouth_m >= m.extent_m) return {};
  const Point2 shift{m.inward.x_m * mouth_m, m.inward.y_m * mouth_m};
  const Point2 far{m.inward.x_m * m.extent_m, m.inward.y_m * m.extent_m};
  return {{m.a.x_m + shift.x_m, m.a.y_m + shift.y_m},
          {m.b.x_m + shift.x_m, m.b.y_m + shift.y_m},
          {m.b.x_m + far.x_m, m.b.y_m + far.y_m},
          {m.a.x_m + far.x_m, m.a.y_m + far.y_m}};
}

std::vector<Polygon> keep_out_zones(const ParkingLot& lot, const std::vector<std::string>& exempt) {
  std::vector<Polygon> zones;
  if (lot.space_crossing == SpaceCrossing::kAllow) return zones;
  for (const ParkingSpace& s : lot.spaces) {
    if (s.pull_through || std::find(exempt.begin(), exempt.end(), s.id) != exempt.end()) continue;
    std::vector<Point2> z = keep_out_zone(lot, s, lot.neighbour_mouth_m);
    if (!z.empty()) zones.push_back(Polygon{std::move(z)});
  }
  return zones;
}

double convex_distance(const std::vector<Point2>& v, Point2 p) noexcept {
  const std::size_t n = v.size();
  double area = 0.0;
  for (std::size_t i = 0; i < n; ++i) area += v[i].x_m * v[(i + 1) % n].y_m - v[(i + 1) % n].x_m * v[i].y_m;
  const double orient = area >= 0.0 ? 1.0 : -1.0;
  bool inside = true;
  double d2 = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const Point2 a = v[i], b = v[(i + 1) % n];
    const double ex = b.x_m - a.x_m, ey = b.y_m - a.y_m, px = p.x_m - a.x_m, py = p.y_m - a.y_m;
    if (orient * (ex * py - ey * px) < 0.0) inside = false;
    const double len2 = ex * ex + ey * ey;
    const double t = len2 > 0.0 ? std::clamp((px * ex + py * ey) / len2, 0.0, 1.0) : 0.0;
    const double dx = px - t * ex, dy = py - t * ey;
    d2 = std::min(d2, dx * dx + dy * dy);
  }
  return inside ? 0.0 : std::sqrt(d2);
}

bool convex_overlap(const Point2* a, std::size_t na, const Point2* b, std::size_t nb, double tolerance_m) noexcept {
  return !separated_on_edges(a, na, a, na, b, nb, tolerance_m) && !separated_on_edges(b, nb, a, na, b, nb, tolerance_m);
}

bool convex_overlap(const Polygon& a, const Polygon& b, double tolerance_m) noexcept {
  return convex_overlap(a.vertices.data(), a.vertices.size(), b.vertices.data(), b.vertices.size(), tolerance_m);
}

std::vector<std::string> spaces_overlapped(const ParkingLot& lot, const Polygon& body) {
  std::vector<std::string> ids;
  for (const ParkingSpace& s : lot.spaces) {
    if (convex_overlap(s.outline(), body)) ids.push_back(s.id);
  }
  return ids;
}

}  // namespace autodrive::map
