#include "autodrive/sim/sensors.hpp"

#include <cmath>

#include "autodrive/core/error.hpp"
#include "autodrive/core/validate.hpp"

namespace autodrive::sim {

void GpsConfig::validate() const {
  require::in_range(rate_hz, 0.1, 1000.0, "gps.rate_hz");
  require::non_negative(position_noise_m, "gps.position_noise_m");
  require::non_negative(yaw_noise_rad, "gps.yaw_noise_rad");
  require::in_range(position_gain, 0.01, 1.0, "gps.position_gain");
  require::in_range(yaw_gain, 0.01, 1.0, "gps.yaw_gain");
}

void OdometryConfig::validate() const {
  require::non_negative(speed_noise_mps, "odometry.speed_noise_mps");
  require::non_negative(yaw_rate_noise_radps, "odometry.yaw_rate_noise_radps");
}

void RangeSensorConfig::validate(const char* name) const {
  const std::string n = name;
  require::in_range(rate_hz, 0.1, 1000.0, n + ".rate_hz");
  require::in_range(range_m, 0.5, 500.0, n + ".range_m");
  require::in_range(fov_rad, 0.01, 2.0 * M_PI, n + ".fov_rad");
  if (beams < 1 || beams > 10000) throw Error(n + ".beams", "is " + std::to_string(beams) + ", expected 1..10000");
  require::non_negative(range_noise_m, n + ".range_noise_m");
  if (!mount.is_finite()) throw Error(n + ".mount", "not finite");
}

RangeSensorConfig default_radar(double front_bumper_x_m) {
  RangeSensorConfig r;
  r.range_m = 30.0;
  r.fov_rad = 0.35;  // about 20 degrees
  r.beams = 21;
  r.range_noise_m = 0.05;
  r.mount = {front_bumper_x_m, 0.0, 0.0};
  return r;
}

RangeSensorConfig default_lidar() {
  RangeSensorConfig l;
  l.range_m = 25.0;
  l.fov_rad = 2.0 * M_PI;
  l.beams = 360;
  l.range_noise_m = 0.02;
  l.mount = {1.2, 0.0, 0.0};
  return l;
}

Sensors::Sensors(const GpsConfig& gps, const OdometryConfig& odom, const RangeSensorConfig& radar,
                 const RangeSensorConfig& lidar, std::uint32_t seed)
    : gps_(gps), odom_(odom), radar_(radar), lidar_(lidar), rng_(seed) {
  gps_.validate();
  odom_.validate();
  radar_.validate("radar");
  lidar_.validate("lidar");
}

bool Sensors::due(double t_s, double rate_hz, double& next_s) const noexcept {
  if (t_s + 1e-9 < next_s) return false;
  next_s += 1.0 / rate_hz;
  if (next_s <= t_s) next_s = t_s + 1.0 / rate_hz;  // after a gap, do not catch up
  return true;
}

bool Sensors::gps(double t_s, const Pose2& truth, Pose2& fix) {
  if (!due(t_s, gps_.rate_hz, next_gps_)) return false;
  fix = {truth.x_m + gps_.position_noise_m * unit_(rng_), truth.y_m + gps_.position_noise_m * unit_(rng_),
         wrap_angle(truth.yaw_rad + gps_.yaw_noise_rad * unit_(rng_))};
  return true;
}

void Sensors::odometry(const VehicleState& truth, double& speed_mps, double& yaw_rate_radps) {
  speed_mps = truth.vx_mps + odom_.speed_noise_mps * unit_(rng_);
  yaw_rate_radps = truth.yaw_rate_radps + odom_.yaw_rate_noise_radps * unit_(rng_);
}

void Sensors::range_scan(const RangeSensorConfig& c, const Pose2& van, const World& world, Scan& scan) {
  const Pose2 s = van.compose(c.mount);
  scan.origin = s.position();
  scan.hits.clear();
  const bool full = c.fov_rad >= 2.0 * M_PI - 1e-9;
  for (int i = 0; i < c.beams; ++i) {
    const double frac = c.beams == 1 ? 0.5 : static_cast<double>(i) / (full ? c.beams : c.beams - 1);
    const double a = s.yaw_rad + (full ? frac * 2.0 * M_PI : (frac - 0.5) * c.fov_rad);
    const RayHit h = world.cast(scan.origin, a, c.range_m);
    const double noise = c.range_noise_m * unit_(rng_);  // drawn for every beam: the stream stays aligned
    if (!h.hit) continue;
    const double r = std::max(0.0, h.range_m + noise);
    scan.hits.push_back({scan.origin.x_m + r * std::cos(a), scan.origin.y_m + r * std::sin(a)});
  }
}

bool Sensors::radar(double t_s, const Pose2& van, const World& world, Scan& scan) {
  if (!radar_.enabled || !due(t_s, radar_.rate_hz, next_radar_)) return false;
  range_scan(radar_, van, world, scan);
  return true;
}

bool Sensors::lidar(double t_s, const Pose2& van, const World& world, Scan& scan) {
  if (!lidar_.enabled || !due(t_s, lidar_.rate_hz, next_lidar_)) return false;
  range_scan(lidar_, van, world, scan);
  return true;
}

}  // namespace autodrive::sim
