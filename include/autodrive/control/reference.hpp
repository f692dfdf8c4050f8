#pragma once
// The reference a controller tracks: a path with a speed profile, a tracker
// that follows the vehicle's progress segment by segment (stopping and
// switching direction at cusps), and the window of the next N points
// resampled in time (the paper's "20-40 waypoints ahead", sec. 5).

#include <cstddef>
#include <optional>
#include <vector>

#include "autodrive/core/path.hpp"
#include "autodrive/core/state.hpp"

namespace autodrive::control {

struct SpeedProfileConfig {
  double max_speed_mps{10.0 / 3.6};  ///< cruise speed (the paper drives under 10 km/h in the lot)
  double max_lat_accel_mps2{1.5};    ///< comfort limit in curves: v <= sqrt(a / |kappa|)
  double max_accel_mps2{0.8};
  double max_decel_mps2{0.8};     ///< to the stop at a cusp or at the end
  double min_speed_mps{0.3};      ///< creep speed near a stop, so that the stop is reached in finite time
  double stop_tolerance_m{0.25};  ///< a segment is done when this close to its end and nearly stopped
  double stopped_speed_mps{0.1};
  bool stop_at_end{true};  ///< false: hold the speed to the end (route tracking, lane change)
  /// Steering-rate limit: where the path's steering angle atan(L kappa)
  /// changes by d over a metre, v <= rate / d, so that the EPS can follow
  /// (a planner's path may switch from full left to full right within
  /// centimetres; a driver slows down there too). 0 = off.
  double max_steering_rate_radps{0.0};
  double wheelbase_m{2.472};  ///< for the steering angle of the rate limit and of the hold below
  /// Steer before moving: at the start of a segment (after a cusp, or at the
  /// start), a stopped vehicle whose steering differs from the path's by more
  /// than this turns the wheel first (a driver does the same). 0 = off.
  double standstill_steering_tolerance_rad{0.0};

  void validate() const;
};

struct ReferencePoint {
  Pose2 pose;                          ///< rear axle; yaw is the vehicle heading
  double v_mps{0.0};                   ///< signed: negative when reversing
  double steering_curvature_1pm{0.0};  ///< tan(delta) / L of a kinematic bicycle following the path
  Direction direction{Direction::kForward};
  double s_m{0.0};  ///< arc length along the whole path
};

/// Where the vehicle is relative to the reference.
struct Tracking {
  std::size_t segment{0};         ///< current single-direction segment
  std::size_t index{0};           ///< nearest point, index into the whole path
  double s_m{0.0};                ///< arc length of the nearest point (projected)
  double cross_track_m{0.0};      ///< + when the vehicle is left of the path
  double heading_error_rad{0.0};  ///< vehicle yaw - path yaw
  double remaining_in_segment_m{0.0};
  bool finished{false};  ///< last segment done: arrived and stopped
  /// The segment whose start the wheel was turned for (steer_before_moving):
  /// from then on the controller steers it, however the wheel moves.
  std::size_t steered_segment{static_cast<std::size_t>(-1)};
};

class ReferenceTrajectory {
 public:
  ReferenceTrajectory() = default;
  /// A path and its speed profile: within each segment, the lowest of the
  /// cruise speed, the lateral-acceleration limit, the acceleration ramp from
  /// the segment's start and the braking ramp to its end, and
  /// `speed_caps_mps[i]` at point i where given (one per point, > 0; e.g.
  /// slower where the path passes close to obstacles), with the ramps
  /// between the limits. `initial_speed_mps`: the vehicle's speed at the
  /// path's start when it already moves in the first segment's direction (a
  /// re-plan on the move): the acceleration ramp starts there, not at the
  /// creep speed. Throws autodrive::Error for an empty path, an invalid
  /// config or caps that do not fit the path.
  ReferenceTrajectory(Path path, const SpeedProfileConfig& config, const std::vector<double>& speed_caps_mps = {},
                      double initial_speed_mps = 0.0);

  /// A reference at one constant speed to the end of the path (route
  /// tracking, lane change): no ramps except to stops at cusps.
  static ReferenceTrajectory constant_speed(Path path, double speed_mps);

  const Path& path() const noexcept { return path_; }
  const SpeedProfileConfig& config() const noexcept { return config_; }
  std::size_t segment_count() const noexcept { return segments_.size(); }
  /// Profile speed (magnitude) at path point i.
  double speed_at(std::size_t i) const noexcept { return speed_[i]; }

  /// Updates the tracking state for a new vehicle state: the nearest point
  /// within the current segment (never moving backwards), then advances to
  /// the next segment when the current one is done.
  Tracking track(const VehicleState& state, const Tracking& previous) const noexcept;

  /// n points starting at the tracked position, dt_s apart in time, following
  /// the speed profile (at least min_speed) and never beyond the end of the
  /// current segment (the reference stops at cusps).
  std::vector<ReferencePoint> window(const Tracking& tracking, int n, double dt_s) const;

  /// The path's steering angle atan(L kappa) to turn the wheel to before
  /// moving off (standstill_steering_tolerance_rad above), or nothing: the
  /// vehicle may drive. Once the wheel got there the segment is marked in
  /// `tracking` and not held again: the controller's own steering at
  /// standstill may differ from the path's by more than the tolerance, and
  /// turning back to it on every other step held the van on the brake.
  std::optional<double> steer_before_moving(Tracking& tracking, const VehicleState& state) const noexcept;

 private:
  struct Segment {
    std::size_t begin, end;  ///< [begin, end] inclusive indices into path_
  };
  ReferencePoint point_at(double s_m, std::size_t segment) const;

  Path path_;
  SpeedProfileConfig config_;
  std::vector<Segment> segments_;
  std::vector<double> speed_;
};

}  // namespace autodrive::control
