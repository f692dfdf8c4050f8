#include "autodrive/sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "autodrive/core/error.hpp"
#include "autodrive/core/validate.hpp"

namespace autodrive::sim {

void ScriptedObstacle::validate(const std::string& where) const {
  if (!pose.is_finite()) throw Error(where + ".pose", "not finite");
  require::positive(length_m, where + ".length_m");
  require::positive(width_m, where + ".width_m");
  require::non_negative(appear_at_s, where + ".appear_at_s");
  if (trigger_point) {
    require::finite(trigger_point->x_m, where + ".trigger.x");
    require::finite(trigger_point->y_m, where + ".trigger.y");
    require::positive(trigger_radius_m, where + ".trigger.radius_m");
  }
  require::finite(vx_mps, where + ".vx_mps");
  require::finite(vy_mps, where + ".vy_mps");
  require::non_negative(move_for_s, where + ".move_for_s");
}

World::World(map::OccupancyGrid static_map, std::vector<ScriptedObstacle> obstacles)
    : static_map_(std::move(static_map)), scripts_(std::move(obstacles)) {
  for (std::size_t i = 0; i < scripts_.size(); ++i) scripts_[i].validate("obstacles[" + std::to_string(i) + "]");
  appeared_.assign(scripts_.size(), false);
  appeared_at_.assign(scripts_.size(), 0.0);
}

std::vector<std::string> World::update(double t_s, Point2 van) {
  std::vector<std::string> appeared;
  active_polygons_.clear();
  active_ids_.clear();
  for (std::size_t i = 0; i < scripts_.size(); ++i) {
    const ScriptedObstacle& o = scripts_[i];
    if (!appeared_[i]) {
      const bool due = o.trigger_point ? distance(van, *o.trigger_point) <= o.trigger_radius_m : t_s >= o.appear_at_s;
      if (!due) continue;
      appeared_[i] = true;
      appeared_at_[i] = t_s;
      appeared.push_back(o.id);
    }
    double moving = t_s - appeared_at_[i];
    if (o.move_for_s > 0.0) moving = std::min(moving, o.move_for_s);
    const Pose2 c{o.pose.x_m + o.vx_mps * moving, o.pose.y_m + o.vy_mps * moving, o.pose.yaw_rad};
    active_polygons_.push_back(map::Polygon::rectangle(c, o.length_m, o.width_m));
    active_ids_.push_back(o.id);
  }
  return appeared;
}

namespace {

// Distance along the ray (origin + t * dir, |dir| = 1) to segment ab, or inf.
double ray_segment(Point2 o, Point2 d, Point2 a, Point2 b) noexcept {
  const double ex = b.x_m - a.x_m, ey = b.y_m - a.y_m;
  const double den = d.x_m * ey - d.y_m * ex;
  if (std::abs(den) < 1e-12) return std::numeric_limits<double>::infinity();
  const double wx = a.x_m - o.x_m, wy = a.y_m - o.y_m;
  const double t = (wx * ey - wy * ex) / den;
  const double u = (wx * d.y_m - wy * d.x_m) / den;
  if (t < 0.0 || u < 0.0 || u > 1.0) return std::numeric_limits<double>::infinity();
  return t;
}

}  // namespace

RayHit World::cast(Point2 origin, double angle_rad, double max_range_m) const noexcept {
  const Point2 d{std::cos(angle_rad), std::sin(angle_rad)};
  double best = max_range_m;
  bool hit = false;
  // Grid: Amanatides-Woo traversal of the cells along the ray.
  const map::OccupancyGrid& g = static_map_;
  if (g.width() > 0) {
    const double res = g.resolution_m();
    const double fx = (origin.x_m - g.origin().x_m) / res, fy = (origin.y_m - g.origin().y_m) / res;
    int ix = static_cast<int>(std::floor(fx)), iy = static_cast<int>(std::floor(fy));
    const int sx = d.x_m > 0 ? 1 : -1, sy = d.y_m > 0 ? 1 : -1;
    const double inf = std::numeric_limits<double>::infinity();
    const double dtx = d.x_m != 0.0 ? res / std::abs(d.x_m) : inf, dty = d.y_m != 0.0 ? res / std::abs(d.y_m) : inf;
    double tx = d.x_m != 0.0 ? ((sx > 0 ? (ix + 1 - fx) : (fx - ix)) * res) / std::abs(d.x_m) : inf;
    double ty = d.y_m != 0.0 ? ((sy > 0 ? (iy + 1 - fy) : (fy - iy)) * res) / std::abs(d.y_m) : inf;
    double t = 0.0;
    while (t <= best) {
      if (!g.in_bounds(ix, iy) || g.is_obstacle(ix, iy)) {
        if (g.in_bounds(ix, iy) || t > 0.0) {  // the map's edge counts as a wall
          best = std::min(best, t);
          hit = true;
        }
        break;
      }
      if (tx < ty) {
        t = tx;
        tx += dtx;
        ix += sx;
      } else {
        t = ty;
        ty += dty;
        iy += sy;
      }
    }
  }
  for (const map::Polygon& p : active_polygons_) {
    for (std::size_t i = 0, n = p.vertices.size(); i < n; ++i) {
      const double t = ray_segment(origin, d, p.vertices[i], p.vertices[(i + 1) % n]);
      if (t < best) {
        best = t;
        hit = true;
      }
    }
  }
  return {hit, best, {origin.x_m + best * d.x_m, origin.y_m + best * d.y_m}};
}

bool World::collides(const map::Polygon& body) const noexcept {
  const map::BoundingBox b = body.bounds();
  const map::OccupancyGrid& g = static_map_;
  if (g.width() > 0) {
    const Point2 o = g.origin();
    if (b.min.x_m < o.x_m || b.min.y_m < o.y_m || b.max.x_m > o.x_m + g.width_m() || b.max.y_m > o.y_m + g.height_m()) {
      return true;
    }
    const map::CellIndex lo = g.cell_of(b.min), hi = g.cell_of(b.max);
    for (int iy = std::max(0, lo.y); iy <= std::min(g.height() - 1, hi.y); ++iy) {
      for (int ix = std::max(0, lo.x); ix <= std::min(g.width() - 1, hi.x); ++ix) {
        if (!g.is_obstacle(ix, iy)) continue;
        const Point2 c = g.cell_center(ix, iy);
        if (map::polygons_intersect(body,
                                    map::Polygon::rectangle({c.x_m, c.y_m, 0.0}, g.resolution_m(), g.resolution_m()))) {
          return true;
        }
      }
    }
  }
  for (const map::Polygon& p : active_polygons_) {
    if (map::polygons_intersect(body, p)) return true;
  }
  return false;
}

double World::clearance_m(const map::Polygon& body, double search_radius_m) const noexcept {
  if (collides(body)) return 0.0;
  double best = search_radius_m;
  map::BoundingBox b = body.bounds();
  b.min = {b.min.x_m - search_radius_m, b.min.y_m - search_radius_m};
  b.max = {b.max.x_m + search_radius_m, b.max.y_m + search_radius_m};
  const map::OccupancyGrid& g = static_map_;
  if (g.width() > 0) {
    const map::CellIndex lo = g.cell_of(b.min), hi = g.cell_of(b.max);
    for (int iy = std::max(0, lo.y); iy <= std::min(g.height() - 1, hi.y); ++iy) {
      for (int ix = std::max(0, lo.x); ix <= std::min(g.width() - 1, hi.x); ++ix) {
        if (!g.is_obstacle(ix, iy)) continue;
        const Point2 c = g.cell_center(ix, iy);
        best = std::min(best, map::polygon_distance(body, map::Polygon::rectangle({c.x_m, c.y_m, 0.0}, g.resolution_m(),
                                                                                  g.resolution_m())));
      }
    }
  }
  for (const map::Polygon& p : active_polygons_) best = std::min(best, map::polygon_distance(body, p));
  return best;
}

}  // namespace autodrive::sim
