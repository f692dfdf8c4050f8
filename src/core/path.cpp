#include "autodrive/core/path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "autodrive/core/error.hpp"

namespace autodrive {

Path Path::from_poses(const std::vector<Pose2>& poses, const std::vector<Direction>& directions) {
  if (poses.size() != directions.size()) {
    throw Error("Path::from_poses", "got " + std::to_string(poses.size()) + " poses but " +
                                        std::to_string(directions.size()) + " directions");
  }
  std::vector<PathPoint> pts(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (!poses[i].is_finite()) throw Error("Path::from_poses: pose " + std::to_string(i), "not finite");
    pts[i].pose = poses[i];
    pts[i].direction = directions[i];
    if (i > 0) pts[i].s_m = pts[i - 1].s_m + distance(poses[i - 1], poses[i]);
  }
  // Curvature of the driven curve: d(yaw)/ds, signed by the travel direction
  // (reversing with the wheel turned left draws a right-hand curve).
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const std::size_t a = i == 0 ? 0 : i - 1;
    const std::size_t b = std::min(i + 1, pts.size() - 1);
    const double ds = pts[b].s_m - pts[a].s_m;
    if (ds > 1e-9) {
      pts[i].curvature_1pm = angle_diff(pts[b].pose.yaw_rad, pts[a].pose.yaw_rad) / ds;
    }
  }
  return Path(std::move(pts));
}

std::size_t Path::cusp_count() const noexcept {
  std::size_t n = 0;
  for (std::size_t i = 1; i < points_.size(); ++i) {
    if (points_[i].direction != points_[i - 1].direction) ++n;
  }
  return n;
}

std::vector<Path> Path::split_at_cusps() const {
  std::vector<Path> out;
  if (points_.empty()) return out;
  std::vector<PathPoint> seg{points_.front()};
  for (std::size_t i = 1; i < points_.size(); ++i) {
    if (points_[i].direction != points_[i - 1].direction) {
      out.emplace_back(std::move(seg));
      PathPoint cusp = points_[i - 1];
      cusp.direction = points_[i].direction;
      seg = {cusp};
    }
    seg.push_back(points_[i]);
  }
  out.emplace_back(std::move(seg));
  for (auto& p : out) {
    const double s0 = p.points_.front().s_m;
    for (auto& q : p.points_) q.s_m -= s0;
  }
  return out;
}

std::size_t Path::nearest_index(Point2 p, std::size_t begin, std::size_t end) const noexcept {
  if (end == 0 || end > points_.size()) end = points_.size();
  std::size_t best = begin;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (std::size_t i = begin; i < end; ++i) {
    const double dx = points_[i].pose.x_m - p.x_m, dy = points_[i].pose.y_m - p.y_m;
    const double d2 = dx * dx + dy * dy;
    if (d2 < best_d2) {
      best_d2 = d2;
      best = i;
    }
  }
  return best;
}

PathPoint Path::interpolate(double s_m) const {
  AUTODRIVE_CHECK(!points_.empty(), "interpolate on an empty path");
  if (s_m <= points_.front().s_m) return points_.front();
  if (s_m >= points_.back().s_m) return points_.back();
  const auto it =
      std::upper_bound(points_.begin(), points_.end(), s_m, [](double s, const PathPoint& q) { return s < q.s_m; });
  const PathPoint& b = *it;
  const PathPoint& a = *(it - 1);
  const double ds = b.s_m - a.s_m;
  const double t = ds > 0.0 ? (s_m - a.s_m) / ds : 0.0;
  PathPoint r = a;
  r.s_m = s_m;
  r.pose.x_m = a.pose.x_m + t * (b.pose.x_m - a.pose.x_m);
  r.pose.y_m = a.pose.y_m + t * (b.pose.y_m - a.pose.y_m);
  r.pose.yaw_rad = angle_lerp(a.pose.yaw_rad, b.pose.yaw_rad, t);
  r.curvature_1pm = a.curvature_1pm + t * (b.curvature_1pm - a.curvature_1pm);
  return r;
}

}  // namespace autodrive
