#include "autodrive/control/reference.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "autodrive/core/angles.hpp"
#include "autodrive/core/error.hpp"
#include "autodrive/core/validate.hpp"

namespace autodrive::control {

void SpeedProfileConfig::validate() const {
  require::positive(max_speed_mps, "speed_profile.max_speed_mps");
  require::positive(max_lat_accel_mps2, "speed_profile.max_lat_accel_mps2");
  require::positive(max_accel_mps2, "speed_profile.max_accel_mps2");
  require::positive(max_decel_mps2, "speed_profile.max_decel_mps2");
  require::in_range(min_speed_mps, 0.0, max_speed_mps, "speed_profile.min_speed_mps");
  require::positive(stop_tolerance_m, "speed_profile.stop_tolerance_m");
  require::positive(stopped_speed_mps, "speed_profile.stopped_speed_mps");
  require::non_negative(max_steering_rate_radps, "speed_profile.max_steering_rate_radps");
  require::positive(wheelbase_m, "speed_profile.wheelbase_m");
  require::in_range(standstill_steering_tolerance_rad, 0.0, 1.0, "speed_profile.standstill_steering_tolerance_rad");
}

ReferenceTrajectory::ReferenceTrajectory(Path path, const SpeedProfileConfig& config,
                                         const std::vector<double>& speed_caps_mps, double initial_speed_mps)
    : path_(std::move(path)), config_(config) {
  config_.validate();
  if (path_.size() < 2) {
    throw Error("reference", "expected a path of at least 2 points, got " + std::to_string(path_.size()));
  }
  if (!speed_caps_mps.empty() && speed_caps_mps.size() != path_.size()) {
    throw Error("reference.speed_caps", "expected one per path point (" + std::to_string(path_.size()) + "), got " +
                                            std::to_string(speed_caps_mps.size()));
  }
  if (!(initial_speed_mps >= 0.0) || !std::isfinite(initial_speed_mps)) {
    throw Error("reference.initial_speed_mps",
                "expected a finite speed >= 0, got " + std::to_string(initial_speed_mps));
  }
  for (std::size_t i = 0; i < speed_caps_mps.size(); ++i) {
    if (!(speed_caps_mps[i] > 0.0)) {  // NaN too
      throw Error("reference.speed_caps[" + std::to_string(i) + "]",
                  "expected > 0, got " + std::to_string(speed_caps_mps[i]));
    }
  }
  const auto& pts = path_.points();
  std::size_t begin = 0;
  for (std::size_t i = 1; i < pts.size(); ++i) {
    if (pts[i].direction != pts[i - 1].direction) {
      segments_.push_back({begin, i - 1});
      begin = i - 1;  // the cusp point ends one segment and starts the next
    }
  }
  segments_.push_back({begin, pts.size() - 1});

  speed_.assign(pts.size(), config_.max_speed_mps);
  for (std::size_t i = 0; i < speed_caps_mps.size(); ++i) speed_[i] = std::min(speed_[i], speed_caps_mps[i]);
  for (std::size_t si = 0; si < segments_.size(); ++si) {
    const Segment& seg = segments_[si];
    const bool stop_here = si + 1 < segments_.size() || config_.stop_at_end;
    for (std::size_t i = seg.begin; i <= seg.end; ++i) {
      const double k = std::abs(pts[i].curvature_1pm);
      if (k > 1e-9) speed_[i] = std::min(speed_[i], std::sqrt(config_.max_lat_accel_mps2 / k));
      const double from_start = pts[i].s_m - pts[seg.begin].s_m;
      const double to_end = pts[seg.end].s_m - pts[i].s_m;
      const double v0 = si == 0 ? std::max(config_.min_speed_mps, initial_speed_mps) : config_.min_speed_mps;
      speed_[i] = std::min(speed_[i], std::sqrt(v0 * v0 + 2.0 * config_.max_accel_mps2 * from_start));
      if (stop_here) speed_[i] = std::min(speed_[i], std::sqrt(2.0 * config_.max_decel_mps2 * to_end));
    }
    if (config_.max_steering_rate_radps > 0.0) {
      // Steering change over +-0.5 m around each point.
      constexpr double kHalf = 0.5;
      auto delta = [&](std::size_t i) { return std::atan(config_.wheelbase_m * pts[i].steering_curvature_1pm()); };
      std::size_t lo = seg.begin, hi = seg.begin;
      for (std::size_t i = seg.begin; i <= seg.end; ++i) {
        while (pts[i].s_m - pts[lo].s_m > kHalf) ++lo;
        while (hi < seg.end && pts[hi + 1].s_m - pts[i].s_m <= kHalf) ++hi;
        double dmin = delta(i), dmax = dmin;
        for (std::size_t k = lo; k <= hi; ++k) {
          dmin = std::min(dmin, delta(k));
          dmax = std::max(dmax, delta(k));
        }
        const double change = dmax - dmin;  // over about 2 kHalf metres
        if (change > 1e-6) speed_[i] = std::min(speed_[i], 2.0 * kHalf * config_.max_steering_rate_radps / change);
      }
    }
    if (config_.max_steering_rate_radps > 0.0 || !speed_caps_mps.empty()) {
      // The ramps between the limits: forward (acceleration), backward (braking).
      for (std::size_t i = seg.begin + 1; i <= seg.end; ++i) {
        const double ds = pts[i].s_m - pts[i - 1].s_m;
        speed_[i] = std::min(speed_[i], std::sqrt(speed_[i - 1] * speed_[i - 1] + 2.0 * config_.max_accel_mps2 * ds));
      }
      for (std::size_t i = seg.end; i-- > seg.begin;) {
        const double ds = pts[i + 1].s_m - pts[i].s_m;
        speed_[i] = std::min(speed_[i], std::sqrt(speed_[i + 1] * speed_[i + 1] + 2.0 * config_.max_decel_mps2 * ds));
      }
    }
  }
}

ReferenceTrajectory ReferenceTrajectory::constant_speed(Path path, double speed_mps) {
  SpeedProfileConfig c;
  c.max_speed_mps = speed_mps;
  c.max_lat_accel_mps2 = 1e6;
  c.max_accel_mps2 = 1e6;
  c.max_decel_mps2 = 1.0;
  c.min_speed_mps = std::min(0.3, speed_mps);
  c.stop_at_end = false;
  c.stop_tolerance_m = 0.5;
  return ReferenceTrajectory(std::move(path), c);
}

Tracking ReferenceTrajectory::track(const VehicleState& state, const Tracking& previous) const noexcept {
  Tracking t = previous;
  if (path_.empty()) return t;
  t.segment = std::min(t.segment, segments_.size() - 1);
  const auto& pts = path_.points();
  for (;;) {
    const Segment& seg = segments_[t.segment];
    std::size_t from = std::max(seg.begin, std::min(t.index, seg.end));
    // Allow a little slack backwards (noise), search a bounded distance ahead.
    const double s_prev = pts[from].s_m;
    while (from > seg.begin && s_prev - pts[from - 1].s_m < 1.0) --from;
    std::size_t best = from;
    double best_d2 = std::numeric_limits<double>::infinity();
    for (std::size_t i = from; i <= seg.end && pts[i].s_m - s_prev < 20.0; ++i) {
      const double dx = state.pose.x_m - pts[i].pose.x_m, dy = state.pose.y_m - pts[i].pose.y_m;
      const double d2 = dx * dx + dy * dy;
      if (d2 < best_d2) {
        best_d2 = d2;
        best = i;
      }
    }
    t.index = best;
    // Project onto the path line at the nearest point.
    const Pose2& p = pts[best].pose;
    const double dx = state.pose.x_m - p.x_m, dy = state.pose.y_m - p.y_m;
    const double c = std::cos(p.yaw_rad), s = std::sin(p.yaw_rad);
    const double along = c * dx + s * dy;
    // Along the heading; a reversing segment runs against it.
    const double sign = direction_sign(pts[std::min(best + 1, seg.end)].direction);
    t.s_m = std::clamp(pts[best].s_m + sign * along, pts[seg.begin].s_m, pts[seg.end].s_m);
    t.cross_track_m = -s * dx + c * dy;
    t.heading_error_rad = angle_diff(state.pose.yaw_rad, p.yaw_rad);
    // Remaining: from the projection to the segment end, and not less than the
    // straight distance to the end point (so a vehicle beside the end is not "there").
    const Pose2& e = pts[seg.end].pose;
    t.remaining_in_segment_m =
        std::max(pts[seg.end].s_m - t.s_m, std::hypot(state.pose.x_m - e.x_m, state.pose.y_m - e.y_m));
    const bool last = t.segment + 1 == segments_.size();
    const bool must_stop = !last || config_.stop_at_end;
    // A vehicle that overshot a cusp (ahead of it in the travel direction,
    // near the path) is done with the segment too, or it would creep on; so is
    // one that drives through the end of a path it need not stop at (at road
    // speed a control step is longer than the tolerance). Where it must stop at
    // the end of the path, arriving is judged by the distance alone.
    const double ex = state.pose.x_m - e.x_m, ey = state.pose.y_m - e.y_m;
    const double end_sign = direction_sign(pts[seg.end].direction);
    const double past_end = end_sign * (std::cos(e.yaw_rad) * ex + std::sin(e.yaw_rad) * ey);
    const double beside_end = std::abs(-std::sin(e.yaw_rad) * ex + std::cos(e.yaw_rad) * ey);
    const bool near_end_along = pts[seg.end].s_m - t.s_m <= config_.stop_tolerance_m;  // not a loop's start
    const bool last_segment = t.segment + 1 == segments_.size();
    const bool at_end = t.remaining_in_segment_m <= config_.stop_tolerance_m ||
                        ((!last_segment || !must_stop) && near_end_along && past_end > 0.0 &&
                         beside_end <= 4.0 * config_.stop_tolerance_m);
    const bool done = at_end && (!must_stop || std::abs(state.vx_mps) <= config_.stopped_speed_mps);
    if (done && t.segment + 1 < segments_.size()) {
      ++t.segment;
      t.index = segments_[t.segment].begin;
      continue;
    }
    t.finished = done && t.segment + 1 == segments_.size();
    return t;
  }
}

ReferencePoint ReferenceTrajectory::point_at(double s_m, std::size_t segment) const {
  const Segment& seg = segments_[segment];
  const auto& pts = path_.points();
  s_m = std::clamp(s_m, pts[seg.begin].s_m, pts[seg.end].s_m);
  // Interpolate within the segment's own points (cusp points share s).
  // The last point i in [begin, end) with s_i <= s (s is non-decreasing): a
  // binary search, since the window asks 4 N times per control step.
  std::size_t i = seg.begin;
  if (seg.end > seg.begin + 1) {
    const auto first = pts.begin() + static_cast<std::ptrdiff_t>(seg.begin + 1);
    const auto last = pts.begin() + static_cast<std::ptrdiff_t>(seg.end);
    const auto it = std::upper_bound(first, last, s_m, [](double s, const PathPoint& q) { return s < q.s_m; });
    i = static_cast<std::size_t>(it - pts.begin()) - 1;
  }
  const std::size_t j = std::min(i + 1, seg.end);
  const double ds = pts[j].s_m - pts[i].s_m;
  const double t = ds > 1e-12 ? std::clamp((s_m - pts[i].s_m) / ds, 0.0, 1.0) : 0.0;
  const Direction dir = pts[std::min(seg.begin + 1, seg.end)].direction;
  ReferencePoint r;
  r.pose.x_m = pts[i].pose.x_m + t * (pts[j].pose.x_m - pts[i].pose.x_m);
  r.pose.y_m = pts[i].pose.y_m + t * (pts[j].pose.y_m - pts[i].pose.y_m);
  r.pose.yaw_rad = angle_lerp(pts[i].pose.yaw_rad, pts[j].pose.yaw_rad, t);
  r.direction = dir;
  r.s_m = s_m;
  const double k = pts[i].curvature_1pm + t * (pts[j].curvature_1pm - pts[i].curvature_1pm);
  r.steering_curvature_1pm = direction_sign(dir) * k;
  const double v = speed_[i] + t * (speed_[j] - speed_[i]);
  r.v_mps = direction_sign(dir) * v;
  return r;
}

std::vector<ReferencePoint> ReferenceTrajectory::window(const Tracking& tracking, int n, double dt_s) const {
  std::vector<ReferencePoint> out;
  out.reserve(static_cast<std::size_t>(std::max(n, 0)));
  const std::size_t segment = std::min(tracking.segment, segments_.size() - 1);
  const double s_end = path_.points()[segments_[segment].end].s_m;
  double s = tracking.s_m;
  constexpr int kSubsteps = 4;
  for (int k = 0; k < n; ++k) {
    for (int q = 0; q < kSubsteps; ++q) {
      const double v = std::max(std::abs(point_at(s, segment).v_mps), config_.min_speed_mps);
      s = std::min(s + v * dt_s / kSubsteps, s_end);
    }
    ReferencePoint p = point_at(s, segment);
    const bool stops = segment + 1 < segments_.size() || config_.stop_at_end;
    if (stops && s >= s_end - 1e-9) p.v_mps = 0.0;  // the reference stops at the end of the segment
    out.push_back(p);
  }
  return out;
}

std::optional<double> ReferenceTrajectory::steer_before_moving(Tracking& tracking,
                                                               const VehicleState& state) const noexcept {
  if (config_.standstill_steering_tolerance_rad <= 0.0 || tracking.finished || path_.empty()) return std::nullopt;
  const std::size_t segment = std::min(tracking.segment, segments_.size() - 1);
  if (tracking.steered_segment == segment) return std::nullopt;
  const double s_begin = path_.points()[segments_[segment].begin].s_m;
  if (tracking.s_m - s_begin > config_.stop_tolerance_m || std::abs(state.vx_mps) > config_.stopped_speed_mps) {
    return std::nullopt;
  }
  // The steering the wheel has to reach: the path's, 0.2 m ahead.
  const ReferencePoint r = point_at(std::min(tracking.s_m + 0.2, path_.points()[segments_[segment].end].s_m), segment);
  const double delta = std::atan(config_.wheelbase_m * r.steering_curvature_1pm);
  if (std::abs(state.steering_rad - delta) <= config_.standstill_steering_tolerance_rad) {
    tracking.steered_segment = segment;
    return std::nullopt;
  }
  return delta;
}

}  // namespace autodrive::control
