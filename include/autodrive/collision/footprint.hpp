#pragma once
// The van's footprint: a rectangle referenced to the rear-axle centre.

#include <vector>

#include "autodrive/core/pose.hpp"
#include "autodrive/map/polygon.hpp"

namespace autodrive::collision {

struct Circle {
  Point2 center;  ///< body frame (x forward from the rear axle) or world, as the function says
  double radius_m{0.0};
};

struct Footprint {
  double length_m{4.569};
  double width_m{1.844};
  double rear_overhang_m{1.048};  ///< rear bumper to rear axle
  double margin_m{0.0};           ///< safety margin added on every side

  /// From a vehicle's dimensions (e.g. VehicleParams::geometry or TPCAP's).
  static Footprint from_dimensions(double wheelbase_m, double front_overhang_m, double rear_overhang_m, double width_m,
                                   double margin_m = 0.0) noexcept {
    return {wheelbase_m + front_overhang_m + rear_overhang_m, width_m, rear_overhang_m, margin_m};
  }

  /// Throws autodrive::Error unless the sizes are finite and positive and the
  /// margin non-negative.
  void validate() const;

  double half_length_m() const noexcept { return 0.5 * length_m + margin_m; }
  double half_width_m() const noexcept { return 0.5 * width_m + margin_m; }
  /// Distance from the rear axle forward to the centre of the rectangle.
  double rear_axle_to_center_m() const noexcept { return 0.5 * length_m - rear_overhang_m; }
  /// Pose of the rectangle's centre for a rear-axle pose.
  Pose2 center_pose(const Pose2& rear_axle) const noexcept {
    return rear_axle.compose({rear_axle_to_center_m(), 0.0, 0.0});
  }
  /// The (inflated) rectangle at a rear-axle pose, counter-clockwise.
  map::Polygon polygon(const Pose2& rear_axle) const {
    return map::Polygon::rectangle(center_pose(rear_axle), 2.0 * half_length_m(), 2.0 * half_width_m());
  }
  double circumscribed_radius_m() const noexcept;
  double inscribed_radius_m() const noexcept { return half_width_m(); }

  /// n equal circles along the axis whose union covers the inflated
  /// rectangle; centres in the body frame of the rear axle.
  std::vector<Circle> covering_circles(int n) const;
};

}  // namespace autodrive::collision
