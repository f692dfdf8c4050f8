#pragma once
// The van's simulated sensors (the paper's PreScan models): GPS, wheel
// odometry, a forward radar and a 2D lidar, each at its own rate with seeded
// Gaussian noise, so that a run is reproducible.

#include <cstdint>
#include <random>
#include <vector>

#include "autodrive/core/pose.hpp"
#include "autodrive/core/state.hpp"
#include "autodrive/sim/world.hpp"
#include "autodrive/stack/measurements.hpp"

namespace autodrive::sim {

struct GpsConfig {
  double rate_hz{10.0};
  double position_noise_m{0.02};  ///< standard deviation per axis (RTK-class)
  double yaw_noise_rad{0.005};
  /// Weight of a fix against the dead-reckoned estimate: 1 takes each fix as
  /// it is (the seed paper's set-up, and the default); less is a steady-state
  /// Kalman filter. Measured on dlc_mpc_60 (seed 1): raw fixes leave the
  /// estimate 0.020 m / 0.0046 rad RMS off the truth, 0.2 / 0.1 give 0.012 m /
  /// 0.0015 rad. The lane-change scenarios use 0.2 / 0.1 (README: 60 km/h
  /// passes on 20 of 20 seeds, 16 of 20 with raw fixes); the energy study
  /// keeps raw fixes (with the filter its pedal-weight effect flattens out).
  double position_gain{1.0};
  double yaw_gain{1.0};
  void validate() const;
};

struct OdometryConfig {
  double speed_noise_mps{0.01};
  double yaw_rate_noise_radps{0.002};
  void validate() const;
};

struct RangeSensorConfig {
  bool enabled{true};
  double rate_hz{10.0};
  double range_m{30.0};
  double fov_rad{0.5};  ///< total field of view, centred on the mount's heading
  int beams{31};
  double range_noise_m{0.02};
  Pose2 mount;  ///< in the rear-axle frame
  void validate(const char* name) const;
};

/// A forward radar (front bumper, narrow sector) and a 360-degree lidar (roof).
RangeSensorConfig default_radar(double front_bumper_x_m);
RangeSensorConfig default_lidar();

using stack::Scan;

class Sensors {
 public:
  Sensors(const GpsConfig& gps, const OdometryConfig& odom, const RangeSensorConfig& radar,
          const RangeSensorConfig& lidar, std::uint32_t seed);

  /// A GPS fix when one is due at t_s (rate), else false.
  bool gps(double t_s, const Pose2& truth, Pose2& fix);
  /// Odometry every step: measured speed and yaw rate.
  void odometry(const VehicleState& truth, double& speed_mps, double& yaw_rate_radps);
  bool radar(double t_s, const Pose2& van, const World& world, Scan& scan);
  bool lidar(double t_s, const Pose2& van, const World& world, Scan& scan);

 private:
  bool due(double t_s, double rate_hz, double& next_s) const noexcept;
  void range_scan(const RangeSensorConfig& c, const Pose2& van, const World& world, Scan& scan);

  GpsConfig gps_;
  OdometryConfig odom_;
  RangeSensorConfig radar_, lidar_;
  std::mt19937 rng_;
  std::normal_distribution<double> unit_{0.0, 1.0};
  double next_gps_{0.0}, next_radar_{0.0}, next_lidar_{0.0};
};

}  // namespace autodrive::sim
