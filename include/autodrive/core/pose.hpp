#pragma once
// Planar pose in a fixed frame (REP-103: x forward/east, y left/north, yaw
// counter-clockwise from x).

#include <cmath>

#include "autodrive/core/angles.hpp"

namespace autodrive {

struct Point2 {
  double x_m{0.0};
  double y_m{0.0};
};

struct Pose2 {
  double x_m{0.0};
  double y_m{0.0};
  double yaw_rad{0.0};

  Point2 position() const noexcept { return {x_m, y_m}; }

  /// Maps a point given in this pose's body frame into the parent frame.
  Point2 transform(Point2 body) const noexcept {
    const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
    return {x_m + c * body.x_m - s * body.y_m, y_m + s * body.x_m + c * body.y_m};
  }

  /// Maps a point of the parent frame into this pose's body frame.
  Point2 inverse_transform(Point2 p) const noexcept {
    const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
    const double dx = p.x_m - x_m, dy = p.y_m - y_m;
    return {c * dx + s * dy, -s * dx + c * dy};
  }

  /// This pose followed by `rel` (expressed in this pose's frame).
  Pose2 compose(const Pose2& rel) const noexcept {
    const Point2 p = transform({rel.x_m, rel.y_m});
    return {p.x_m, p.y_m, wrap_angle(yaw_rad + rel.yaw_rad)};
  }

  /// The pose of `other` expressed in this pose's frame.
  Pose2 relative(const Pose2& other) const noexcept {
    const Point2 p = inverse_transform({other.x_m, other.y_m});
    return {p.x_m, p.y_m, angle_diff(other.yaw_rad, yaw_rad)};
  }

  bool is_finite() const noexcept { return std::isfinite(x_m) && std::isfinite(y_m) && std::isfinite(yaw_rad); }
};

inline double distance(Point2 a, Point2 b) noexcept {
  return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m);
}
inline double distance(const Pose2& a, const Pose2& b) noexcept {
  return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m);
}

}  // namespace autodrive
