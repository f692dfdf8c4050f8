#pragma once
// A path of the rear-axle centre, as the planner produces it and the
// controllers track it.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "autodrive/core/pose.hpp"

namespace autodrive {

enum class Direction : std::int8_t { kReverse = -1, kForward = 1 };

constexpr double direction_sign(Direction d) noexcept {
  return d == Direction::kForward ? 1.0 : -1.0;
}

struct PathPoint {
  Pose2 pose;                 ///< rear-axle pose; yaw is the vehicle heading (not the travel direction)
  double s_m{0.0};            ///< arc length from the path start, non-decreasing
  double curvature_1pm{0.0};  ///< signed curvature of the driven curve, + left turn
  Direction direction{Direction::kForward};

  /// Curvature a kinematic bicycle steers to follow this point,
  /// tan(delta) / L = d(yaw)/d(signed s): the driven curvature times the
  /// direction sign.
  double steering_curvature_1pm() const noexcept { return direction_sign(direction) * curvature_1pm; }
};

/// A sequence of path points. Invariants established by the functions below:
/// s is non-decreasing and starts at 0.
class Path {
 public:
  Path() = default;
  explicit Path(std::vector<PathPoint> points) : points_(std::move(points)) {}

  /// Builds a path from poses and directions, computing arc length and
  /// curvature (by the change of heading over arc length). Throws
  /// autodrive::Error if sizes differ or a pose is not finite.
  static Path from_poses(const std::vector<Pose2>& poses, const std::vector<Direction>& directions);

  const std::vector<PathPoint>& points() const noexcept { return points_; }
  std::size_t size() const noexcept { return points_.size(); }
  bool empty() const noexcept { return points_.empty(); }
  const PathPoint& operator[](std::size_t i) const { return points_[i]; }
  const PathPoint& front() const { return points_.front(); }
  const PathPoint& back() const { return points_.back(); }

  double length_m() const noexcept { return points_.empty() ? 0.0 : points_.back().s_m; }

  /// Number of direction changes (cusps) along the path.
  std::size_t cusp_count() const noexcept;

  /// Splits the path at cusps into single-direction segments. Each segment's
  /// arc length starts at 0; the cusp point ends one segment and starts the next.
  std::vector<Path> split_at_cusps() const;

  /// Index of the point nearest to `p` among [begin, end); end = size() if 0.
  std::size_t nearest_index(Point2 p, std::size_t begin = 0, std::size_t end = 0) const noexcept;

  /// The pose at arc length s (clamped to the path), interpolated linearly in
  /// position and along the shorter arc in yaw.
  PathPoint interpolate(double s_m) const;

 private:
  std::vector<PathPoint> points_;
};

}  // namespace autodrive
