#pragma once
// Simple polygons in the plane (obstacles, parking-space outlines, footprints).

#include <array>
#include <string>
#include <vector>

#include "autodrive/core/pose.hpp"

namespace autodrive::map {

struct BoundingBox {
  Point2 min;
  Point2 max;
};

struct Polygon {
  std::vector<Point2> vertices;  ///< not closed (first != last), either orientation

  /// Throws autodrive::Error at `where` unless there are >= 3 finite vertices
  /// enclosing a non-zero area.
  void validate(const std::string& where) const;

  double signed_area() const noexcept;  ///< > 0 counter-clockwise
  BoundingBox bounds() const noexcept;
  bool contains(Point2 p) const noexcept;             ///< even-odd rule; boundary counts as inside
  double boundary_distance(Point2 p) const noexcept;  ///< distance to the nearest edge
  /// Signed distance: negative inside, positive outside.
  double signed_distance(Point2 p) const noexcept;
  bool is_convex() const noexcept;
  /// The same vertices, exactly, in the same order (a cache's key).
  bool operator==(const Polygon& o) const noexcept {
    if (vertices.size() != o.vertices.size()) return false;
    for (std::size_t i = 0; i < vertices.size(); ++i) {
      if (vertices[i].x_m != o.vertices[i].x_m || vertices[i].y_m != o.vertices[i].y_m) return false;
    }
    return true;
  }

  /// Ear-clipping triangulation (indices into vertices, counter-clockwise).
  std::vector<std::array<int, 3>> triangulate() const;

  /// Rectangle of the given size centred on `centre`, rotated by its yaw.
  static Polygon rectangle(const Pose2& centre, double length_m, double width_m);
};

/// Corners of a rectangle of the given size centred on `centre`, rotated by
/// its yaw (front-left, rear-left, rear-right, front-right), without a
/// Polygon's allocation: for hot paths.
std::array<Point2, 4> rectangle_corners(const Pose2& centre, double length_m, double width_m) noexcept;

/// Distance from p to the segment ab.
double segment_distance(Point2 p, Point2 a, Point2 b) noexcept;

/// True if the two polygons overlap or touch (exact, edge tests + containment).
bool polygons_intersect(const Polygon& a, const Polygon& b) noexcept;

/// Smallest distance between two polygons, 0 if they intersect.
double polygon_distance(const Polygon& a, const Polygon& b) noexcept;

}  // namespace autodrive::map
