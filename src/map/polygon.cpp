#include "autodrive/map/polygon.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "autodrive/core/error.hpp"

namespace autodrive::map {
namespace {
double cross(Point2 o, Point2 a, Point2 b) noexcept {
  return (a.x_m - o.x_m) * (b.y_m - o.y_m) - (a.y_m - o.y_m) * (b.x_m - o.x_m);
}

// Proper or touching intersection of segments ab and cd.
bool segments_intersect(Point2 a, Point2 b, Point2 c, Point2 d) noexcept {
  const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  auto on_segment = [](Point2 p, Point2 q, Point2 r) {
    return std::min(p.x_m, q.x_m) <= r.x_m && r.x_m <= std::max(p.x_m, q.x_m) && std::min(p.y_m, q.y_m) <= r.y_m &&
           r.y_m <= std::max(p.y_m, q.y_m);
  };
  if (d1 == 0 && on_segment(c, d, a)) return true;
  if (d2 == 0 && on_segment(c, d, b)) return true;
  if (d3 == 0 && on_segment(a, b, c)) return true;
  if (d4 == 0 && on_segment(a, b, d)) return true;
  return false;
}
}  // namespace

double segment_distance(Point2 p, Point2 a, Point2 b) noexcept {
  const double vx = b.x_m - a.x_m, vy = b.y_m - a.y_m;
  const double len2 = vx * vx + vy * vy;
  double t = len2 > 0.0 ? ((p.x_m - a.x_m) * vx + (p.y_m - a.y_m) * vy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x_m - (a.x_m + t * vx), p.y_m - (a.y_m + t * vy));
}

void Polygon::validate(const std::string& where) const {
  if (vertices.size() < 3) {
    throw Error(where, "expected a polygon with at least 3 vertices, got " + std::to_string(vertices.size()));
  }
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    if (!std::isfinite(vertices[i].x_m) || !std::isfinite(vertices[i].y_m)) {
      throw Error(where + ": vertex " + std::to_string(i), "expected finite coordinates");
    }
  }
  if (std::abs(signed_area()) < 1e-12) throw Error(where, "polygon has zero area");
}

double Polygon::signed_area() const noexcept {
  double a = 0.0;
  for (std::size_t i = 0, n = vertices.size(); i < n; ++i) {
    const Point2& p = vertices[i];
    const Point2& q = vertices[(i + 1) % n];
    a += p.x_m * q.y_m - q.x_m * p.y_m;
  }
  return 0.5 * a;
}

BoundingBox Polygon::bounds() const noexcept {
  BoundingBox b{{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()},
                {-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()}};
  for (const Point2& p : vertices) {
    b.min.x_m = std::min(b.min.x_m, p.x_m);
    b.min.y_m = std::min(b.min.y_m, p.y_m);
    b.max.x_m = std::max(b.max.x_m, p.x_m);
    b.max.y_m = std::max(b.max.y_m, p.y_m);
  }
  return b;
}

bool Polygon::contains(Point2 p) const noexcept {
  bool inside = false;
  for (std::size_t i = 0, n = vertices.size(), j = n - 1; i < n; j = i++) {
    const Point2& a = vertices[i];
    const Point2& b = vertices[j];
    if (segment_distance(p, a, b) == 0.0) return true;
    if ((a.y_m > p.y_m) != (b.y_m > p.y_m) && p.x_m < (b.x_m - a.x_m) * (p.y_m - a.y_m) / (b.y_m - a.y_m) + a.x_m) {
      inside = !inside;
    }
  }
  return inside;
}

double Polygon::boundary_distance(Point2 p) const noexcept {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0, n = vertices.size(); i < n; ++i) {
    d = std::min(d, segment_distance(p, vertices[i], vertices[(i + 1) % n]));
  }
  return d;
}

double Polygon::signed_distance(Point2 p) const noexcept {
  const double d = boundary_distance(p);
  return contains(p) ? -d : d;
}

bool Polygon::is_convex() const noexcept {
  const std::size_t n = vertices.size();
  if (n < 3) return false;
  int sign = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double c = cross(vertices[i], vertices[(i + 1) % n], vertices[(i + 2) % n]);
    if (c == 0.0) continue;
    const int s = c > 0 ? 1 : -1;
    if (sign == 0) sign = s;
    if (s != sign) return false;
  }
  return true;
}

std::vector<std::array<int, 3>> Polygon::triangulate() const {
  std::vector<int> idx(vertices.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = static_cast<int>(i);
  if (signed_area() < 0) std::reverse(idx.begin(), idx.end());
  std::vector<std::array<int, 3>> tris;
  std::size_t guard = 0;
  while (idx.size() > 3 && guard++ < 10 * vertices.size() * vertices.size()) {
    bool clipped = false;
    for (std::size_t i = 0; i < idx.size(); ++i) {
      const int ia = idx[(i + idx.size() - 1) % idx.size()], ib = idx[i], ic = idx[(i + 1) % idx.size()];
      const Point2 a = vertices[ia], b = vertices[ib], c = vertices[ic];
      if (cross(a, b, c) <= 0) continue;  // reflex or degenerate
      bool ear = true;
      for (int j : idx) {
        if (j == ia || j == ib || j == ic) continue;
        const Point2 p = vertices[j];
        if (cross(a, b, p) >= 0 && cross(b, c, p) >= 0 && cross(c, a, p) >= 0) {
          ear = false;
          break;
        }
      }
      if (!ear) continue;
      tris.push_back({ia, ib, ic});
      idx.erase(idx.begin() + static_cast<std::ptrdiff_t>(i));
      clipped = true;
      break;
    }
    if (!clipped) break;  // degenerate input: fall back to a fan below
  }
  for (std::size_t i = 1; i + 1 < idx.size(); ++i) tris.push_back({idx[0], idx[i], idx[i + 1]});
  return tris;
}

std::array<Point2, 4> rectangle_corners(const Pose2& c, double length_m, double width_m) noexcept {
  const double hl = 0.5 * length_m, hw = 0.5 * width_m;
  return {c.transform({hl, hw}), c.transform({-hl, hw}), c.transform({-hl, -hw}), c.transform({hl, -hw})};
}

Polygon Polygon::rectangle(const Pose2& c, double length_m, double width_m) {
  const std::array<Point2, 4> k = rectangle_corners(c, length_m, width_m);
  return Polygon{{k.begin(), k.end()}};
}

bool polygons_intersect(const Polygon& a, const Polygon& b) noexcept {
  const auto ba = a.bounds(), bb = b.bounds();
  if (ba.max.x_m < bb.min.x_m || bb.max.x_m < ba.min.x_m || ba.max.y_m < bb.min.y_m || bb.max.y_m < ba.min.y_m) {
    return false;
  }
  for (std::size_t i = 0, n = a.vertices.size(); i < n; ++i) {
    for (std::size_t j = 0, m = b.vertices.size(); j < m; ++j) {
      if (segments_intersect(a.vertices[i], a.vertices[(i + 1) % n], b.vertices[j], b.vertices[(j + 1) % m])) {
        return true;
      }
    }
  }
  return a.contains(b.vertices.front()) || b.contains(a.vertices.front());
}

double polygon_distance(const Polygon& a, const Polygon& b) noexcept {
  if (polygons_intersect(a, b)) return 0.0;
  double d = std::numeric_limits<double>::infinity();
  for (const Point2& p : a.vertices) d = std::min(d, b.boundary_distance(p));
  for (const Point2& p : b.vertices) d = std::min(d, a.boundary_distance(p));
  return d;
}

}  // namespace autodrive::map
