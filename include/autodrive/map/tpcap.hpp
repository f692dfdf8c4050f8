#pragma once
// Cases of the TPCAP automated-parking benchmark (Trajectory Planning
// Competition for Automated Parking, IEEE IV 2022, Bai Li et al.; format at
// tpcap.github.io/benchmarks): one comma-separated vector with start, goal and
// obstacle polygons. Poses are of the rear-axle midpoint.

#include <string>
#include <vector>

#include "autodrive/core/pose.hpp"
#include "autodrive/map/polygon.hpp"

namespace autodrive::map {

struct TpcapCase {
  std::string name;
  /// Everything below is in a local frame: the input minus `offset`, so that
  /// cases 4.5e9 m from the origin keep millimetre precision in double.
  Point2 offset;
  Pose2 start;  ///< yaw wrapped to [-pi, pi)
  Pose2 goal;
  std::vector<Polygon> obstacles;

  Point2 to_input(Point2 local) const noexcept { return {local.x_m + offset.x_m, local.y_m + offset.y_m}; }
  Pose2 to_input(const Pose2& local) const noexcept {
    return {local.x_m + offset.x_m, local.y_m + offset.y_m, local.yaw_rad};
  }
};

/// The benchmark's vehicle.
struct TpcapVehicle {
  static constexpr double kWheelbaseM = 2.8;
  static constexpr double kFrontOverhangM = 0.96;
  static constexpr double kRearOverhangM = 0.929;
  static constexpr double kWidthM = 1.942;
  static constexpr double kLengthM = kWheelbaseM + kFrontOverhangM + kRearOverhangM;
};

/// Parses a case. Throws autodrive::Error naming the file and the index (1-based,
/// as in the format's description) when a value is not a finite number, the
/// obstacle or vertex counts are impossible, or the length does not match.
TpcapCase parse_tpcap(const std::string& text, const std::string& origin);
TpcapCase load_tpcap(const std::string& path);

}  // namespace autodrive::map
