#pragma once
// Reeds-Shepp curves (Reeds and Shepp, 1990) through OMPL's
// ReedsSheppStateSpace, with the OMPL types kept out of this header; and the
// exact circular-arc motion that both the motion primitives and the curves are
// made of.

#include <memory>
#include <vector>

#include "autodrive/core/path.hpp"
#include "autodrive/core/pose.hpp"

namespace autodrive::planning {

/// One piece of constant steering: the rear axle drives `length_m` (signed:
/// negative is reverse) with d(yaw)/d(signed s) = steering_curvature_1pm.
struct ArcSegment {
  double steering_curvature_1pm{0.0};
  double length_m{0.0};
  Direction direction() const noexcept { return length_m < 0.0 ? Direction::kReverse : Direction::kForward; }
};

/// The pose after driving `signed_length_m` from `from` with constant
/// steering curvature (exact arc; a straight line when the curvature is 0).
Pose2 drive_arc(const Pose2& from, double steering_curvature_1pm, double signed_length_m) noexcept;

class ReedsShepp {
 public:
  /// Throws autodrive::Error unless the radius is finite and positive.
  explicit ReedsShepp(double turning_radius_m);
  ~ReedsShepp();
  ReedsShepp(ReedsShepp&&) noexcept;
  ReedsShepp& operator=(ReedsShepp&&) noexcept;

  double turning_radius_m() const noexcept { return radius_m_; }
  /// Length [m] of the shortest Reeds-Shepp curve (obstacles ignored).
  double distance(const Pose2& from, const Pose2& to) const noexcept;
  /// The shortest curve as arcs and lines (empty when from == to); driving
  /// them with drive_arc from `from` ends at `to` up to rounding.
  std::vector<ArcSegment> path(const Pose2& from, const Pose2& to) const;

 private:
  struct Impl;
  double radius_m_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace autodrive::planning
