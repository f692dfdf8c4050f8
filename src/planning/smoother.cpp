#include "smoother.hpp"

#include <algorithm>
#include <cmath>

namespace autodrive::planning::detail {
namespace {

// A clamped cubic spline y(u) through (u_i, y_i) with given end slopes.
struct Spline {
  std::vector<double> u, a, b, c, d;  // on [u_i, u_i+1]: a + b t + c t^2 + d t^3, t = u - u_i

  Spline(const std::vector<double>& knots, const std::vector<double>& y, double slope0, double slope1) : u(knots) {
    const std::size_t n = u.size();
    std::vector<double> h(n - 1), alpha(n), l(n), mu(n), z(n);
    for (std::size_t i = 0; i + 1 < n; ++i) h[i] = u[i + 1] - u[i];
    alpha[0] = 3.0 * (y[1] - y[0]) / h[0] - 3.0 * slope0;
    alpha[n - 1] = 3.0 * slope1 - 3.0 * (y[n - 1] - y[n - 2]) / h[n - 2];
    for (std::size_t i = 1; i + 1 < n; ++i) {
      alpha[i] = 3.0 / h[i] * (y[i + 1] - y[i]) - 3.0 / h[i - 1] * (y[i] - y[i - 1]);
    }
    // Tridiagonal solve for the second-derivative coefficients c.
    l[0] = 2.0 * h[0];
    mu[0] = 0.5;
    z[0] = alpha[0] / l[0];
    for (std::size_t i = 1; i + 1 < n; ++i) {
      l[i] = 2.0 * (u[i + 1] - u[i - 1]) - h[i - 1] * mu[i - 1];
      mu[i] = h[i] / l[i];
      z[i] = (alpha[i] - h[i - 1] * z[i - 1]) / l[i];
    }
    l[n - 1] = h[n - 2] * (2.0 - mu[n - 2]);
    z[n - 1] = (alpha[n - 1] - h[n - 2] * z[n - 2]) / l[n - 1];
    c.assign(n, 0.0);
    c[n - 1] = z[n - 1];
    a = y;
    b.assign(n - 1, 0.0);
    d.assign(n - 1, 0.0);
    for (std::size_t j = n - 1; j-- > 0;) {
      c[j] = z[j] - mu[j] * c[j + 1];
      b[j] = (y[j + 1] - y[j]) / h[j] - h[j] * (c[j + 1] + 2.0 * c[j]) / 3.0;
      d[j] = (c[j + 1] - c[j]) / (3.0 * h[j]);
    }
  }

  // Value, first and second derivative at v.
  void eval(double v, double& f, double& f1, double& f2) const {
    std::size_t i = static_cast<std::size_t>(std::upper_bound(u.begin(), u.end(), v) - u.begin());
    i = std::min(std::max<std::size_t>(i, 1), u.size() - 1) - 1;
    const double t = v - u[i];
    f = a[i] + t * (b[i] + t * (c[i] + t * d[i]));
    f1 = b[i] + t * (2.0 * c[i] + 3.0 * t * d[i]);
    f2 = 2.0 * c[i] + 6.0 * t * d[i];
  }
};

std::vector<PathPoint> spline_candidate(const std::vector<PathPoint>& seg, double waypoint_spacing,
                                        const SmoothingLimits& lim, bool& ok) {
  ok = false;
  const double dir = direction_sign(seg.front().direction);
  // Waypoints: every point about waypoint_spacing apart by arc length, both ends kept.
  std::vector<std::size_t> idx{0};
  for (std::size_t i = 1; i + 1 < seg.size(); ++i) {
    if (seg[i].s_m - seg[idx.back()].s_m >= waypoint_spacing && seg.back().s_m - seg[i].s_m >= 0.5 * waypoint_spacing) {
      idx.push_back(i);
    }
  }
  idx.push_back(seg.size() - 1);
  if (idx.size() < 3) return {};  // nothing to smooth

  std::vector<double> u{0.0}, xs, ys;
  for (std::size_t k = 0; k < idx.size(); ++k) {
    const Pose2& p = seg[idx[k]].pose;
    if (k > 0) u.push_back(u.back() + distance(seg[idx[k - 1]].pose, p));
    xs.push_back(p.x_m);
    ys.push_back(p.y_m);
  }
  for (std::size_t k = 1; k < u.size(); ++k) {
    if (u[k] - u[k - 1] < 1e-6) return {};
  }
  // End slopes: the travel direction (heading, or heading + pi in reverse).
  const double h0 = seg.front().pose.yaw_rad, h1 = seg.back().pose.yaw_rad;
  const Spline sx(u, xs, dir * std::cos(h0), dir * std::cos(h1));
  const Spline sy(u, ys, dir * std::sin(h0), dir * std::sin(h1));

  const double total = u.back();
  // The spline's parameter is the chord length between waypoints; its arc is
  // a little longer, so sample 15 % denser and check the spacing below.
  const int n = std::max(1, static_cast<int>(std::ceil(1.15 * total / lim.spacing_m)));
  std::vector<PathPoint> out;
  out.reserve(static_cast<std::size_t>(n) + 1);
  for (int i = 0; i <= n; ++i) {
    const double v = total * i / n;
    double x, x1, x2, y, y1, y2;
    sx.eval(v, x, x1, x2);
    sy.eval(v, y, y1, y2);
    const double speed2 = x1 * x1 + y1 * y1;
    if (speed2 < 1e-12) return {};
    const double kappa = (x1 * y2 - y1 * x2) / (speed2 * std::sqrt(speed2));  // of the traced curve
    if (std::abs(kappa) > lim.max_curvature_1pm) return {};
    PathPoint q;
    q.direction = seg.front().direction;
    q.pose = {x, y, wrap_angle(std::atan2(y1, x1) + (dir < 0 ? M_PI : 0.0))};
    q.curvature_1pm = kappa;
    if (i == 0) q.pose = seg.front().pose;  // exact ends
    if (i == n) q.pose = seg.back().pose;
    if (lim.in_collision(q.pose)) return {};
    if (!out.empty()) {
      const double ds = distance(out.back().pose, q.pose);
      if (ds > lim.spacing_m) return {};
      q.s_m = out.back().s_m + ds;
    }
    out.push_back(q);
  }
  ok = true;
  return out;
}

}  // namespace

namespace {

// Splines over the stretches between fixed points; a stretch keeps its
// searched points when no spline passes.
std::vector<PathPoint> smooth_free_runs(const std::vector<PathPoint>& seg, const std::vector<bool>& fixed,
                                        const SmoothingLimits& limits, const std::vector<double>& spacings,
                                        bool& smoothed) {
  const std::size_t n = seg.size();
  std::vector<PathPoint> out{seg.front()};
  for (std::size_t i = 1; i < n;) {
    if (fixed[i]) {
      out.push_back(seg[i++]);
      continue;
    }
    // A free run from the last kept point a to the next fixed point b.
    const std::size_t a = i - 1;
    std::size_t b = i;
    while (b < n - 1 && !fixed[b]) ++b;
    const std::vector<PathPoint> run(seg.begin() + static_cast<std::ptrdiff_t>(a),
                                     seg.begin() + static_cast<std::ptrdiff_t>(b) + 1);
    std::vector<PathPoint> repl;
    for (double spacing : spacings) {
      bool ok = false;
      repl = spline_candidate(run, spacing, limits, ok);
      if (ok) break;
      repl.clear();
    }
    if (repl.empty()) {
      out.insert(out.end(), run.begin() + 1, run.end());
    } else {
      smoothed = true;
      out.insert(out.end(), repl.begin() + 1, repl.end());
    }
    i = b + 1;
  }
  return out;
}

}  // namespace

std::vector<PathPoint> smooth_segment(const std::vector<PathPoint>& seg, const SmoothingLimits& limits,
                                      bool& smoothed) {
  smoothed = false;
  if (seg.size() < 3) return seg;
  // Kept as searched: the first and last metre (the start, the cusps and the
  // goal with their headings).
  const std::size_t n = seg.size();
  const double end_zone = 1.0, lock_run = 1.5, total = seg.back().s_m - seg.front().s_m;
  std::vector<bool> fixed(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    const double s = seg[i].s_m - seg.front().s_m;
    fixed[i] = s <= end_zone || total - s <= end_zone;
  }
  // First the whole stretch between the ends with coarse waypoints: this
  // straightens the search's S-bends (full lock left, then right) where the
  // space allows.
  std::vector<double> coarse;
  for (double sp : limits.waypoint_spacings_m) coarse.push_back(2.0 * sp);
  bool whole = false;
  std::vector<PathPoint> out = smooth_free_runs(seg, fixed, limits, {coarse.front()}, whole);
  if (whole) {
    smoothed = true;
    return out;
  }
  // Else also keep stretches at full lock (a spline through an arc of the
  // minimum radius overshoots the curvature limit) and spline between them.
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    while (j < n && std::abs(seg[j].curvature_1pm) >= 0.95 * limits.max_curvature_1pm) ++j;
    if (j > i && seg[j - 1].s_m - seg[i].s_m >= lock_run) {
      for (std::size_t k = i; k < j; ++k) fixed[k] = true;
    }
    i = std::max(j, i + 1);
  }
  return smooth_free_runs(seg, fixed, limits, limits.waypoint_spacings_m, smoothed);
}

int smooth_path(Path& path, const SmoothingLimits& limits) {
  if (path.size() < 3) return 0;
  int count = 0;
  std::vector<PathPoint> all;
  for (const Path& seg : path.split_at_cusps()) {
    bool smoothed = false;
    std::vector<PathPoint> pts = smooth_segment(seg.points(), limits, smoothed);
    count += smoothed ? 1 : 0;
    // The cusp point ends one segment and starts the next: keep it once, with
    // the direction of the segment it ends (as the planner emits it).
    std::size_t first = 0;
    if (!all.empty()) first = 1;
    for (std::size_t i = first; i < pts.size(); ++i) {
      PathPoint q = pts[i];
      q.s_m = all.empty() ? 0.0 : all.back().s_m + distance(all.back().pose, q.pose);
      all.push_back(q);
    }
  }
  path = Path(std::move(all));
  return count;
}

}  // namespace autodrive::planning::detail
