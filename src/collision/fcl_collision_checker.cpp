// FCL and OctoMap stay private to this file (pimpl).

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/octree/octree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>
#include <octomap/OcTree.h>

#include "autodrive/collision/collision_checker.hpp"
#include "autodrive/core/error.hpp"
#include "autodrive/core/validate.hpp"

namespace autodrive::collision {

void CollisionOptions::validate() const {
  require::in_range(distance_field_resolution_m, 0.01, 10.0, "collision.distance_field_resolution_m");
  require::positive(distance_field_max_m, "collision.distance_field_max_m");
  if (covering_circles < 1 || covering_circles > 20) {
    throw Error("collision.covering_circles", "expected 1..20, got " + std::to_string(covering_circles));
  }
  require::non_negative(touch_tolerance_m, "collision.touch_tolerance_m");
  require::positive(obstacle_height_m, "collision.obstacle_height_m");
}

namespace {
int upsample_for(const map::OccupancyGrid& g, const CollisionOptions& o) {
  return std::clamp(static_cast<int>(std::lround(g.resolution_m() / o.distance_field_resolution_m)), 1, 50);
}
}  // namespace

struct FclCollisionChecker::Impl {
  // Grid obstacles in an octree whose frame is the grid's (origin at the
  // grid's lower-left corner), so that voxels and cells coincide.
  std::shared_ptr<octomap::OcTree> tree;
  std::shared_ptr<fcl::OcTreed> fcl_tree;
  std::unique_ptr<fcl::CollisionObjectd> tree_object;
  // Obstacle polygons as one extruded triangle mesh.
  std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> mesh;
  std::unique_ptr<fcl::CollisionObjectd> mesh_object;
  double box_height{1.0};

  void set_cell(const map::OccupancyGrid& g, int ix, int iy, bool occupied) {
    const double r = g.resolution_m();
    const octomap::point3d p(static_cast<float>((ix + 0.5) * r), static_cast<float>((iy + 0.5) * r),
                             static_cast<float>(0.5 * r));
    if (occupied) {
      tree->setNodeValue(p, tree->getClampingThresMaxLog(), true);
    } else {
      tree->setNodeValue(p, tree->getClampingThresMinLog(), true);  // free (see obstacle_layer.cpp)
    }
  }

  void rebuild_tree_object(const map::OccupancyGrid& g) {
    tree->updateInnerOccupancy();
    fcl_tree = std::make_shared<fcl::OcTreed>(tree);
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    tf.translation() = fcl::Vector3d(g.origin().x_m, g.origin().y_m, 0.0);
    tree_object = std::make_unique<fcl::CollisionObjectd>(fcl_tree, tf);
    tree_object->computeAABB();
  }

  fcl::CollisionObjectd box_at(const Footprint& fp, const Pose2& rear_axle, double inflate) const {
    const Pose2 c = fp.center_pose(rear_axle);
    auto box = std::make_shared<fcl::Boxd>(2.0 * fp.half_length_m() + 2.0 * inflate,
                                           2.0 * fp.half_width_m() + 2.0 * inflate, box_height);
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    tf.linear() = Eigen::AngleAxisd(c.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    tf.translation() = fcl::Vector3d(c.x_m, c.y_m, 0.5 * box_height);
    fcl::CollisionObjectd obj(box, tf);
    obj.computeAABB();
    return obj;
  }
};

FclCollisionChecker::FclCollisionChecker(const Footprint& footprint, const map::OccupancyGrid& grid,
                                         const std::vector<map::Polygon>& polygons, const CollisionOptions& options)
    : footprint_(footprint), options_(options), grid_(grid), polygons_(polygons), impl_(std::make_unique<Impl>()) {
  footprint_.validate();
  options_.validate();
  for (std::size_t i = 0; i < polygons_.size(); ++i) {
    polygons_[i].validate("obstacle " + std::to_string(i));
    polygon_boxes_.push_back(polygons_[i].bounds());
  }
  circles_ = footprint_.covering_circles(options_.covering_circles);
  impl_->box_height = 0.5 * options_.obstacle_height_m;

  if (grid_.width() > 0) {
    field_ = DistanceField(grid_, upsample_for(grid_, options_), polygons_, options_.unknown_is_obstacle,
                           options_.distance_field_max_m);
    impl_->tree = std::make_shared<octomap::OcTree>(grid_.resolution_m());
    for (int iy = 0; iy < grid_.height(); ++iy) {
      for (int ix = 0; ix < grid_.width(); ++ix) {
        if (grid_.is_obstacle(ix, iy, options_.unknown_is_obstacle)) impl_->set_cell(grid_, ix, iy, true);
      }
    }
    impl_->rebuild_tree_object(grid_);
  } else if (!polygons_.empty()) {
    // No map: a field over the polygons' extent (plus a margin) for the pre-check.
    map::BoundingBox b = polygons_.front().bounds();
    for (const auto& p : polygons_) {
      const auto q = p.bounds();
      b.min.x_m = std::min(b.min.x_m, q.min.x_m);
      b.min.y_m = std::min(b.min.y_m, q.min.y_m);
      b.max.x_m = std::max(b.max.x_m, q.max.x_m);
      b.max.y_m = std::max(b.max.y_m, q.max.y_m);
    }
    const double margin = 2.0 * footprint_.circumscribed_radius_m(), res = options_.distance_field_resolution_m;
    const int w = static_cast<int>(std::ceil((b.max.x_m - b.min.x_m + 2 * margin) / res));
    const int h = static_cast<int>(std::ceil((b.max.y_m - b.min.y_m + 2 * margin) / res));
    const map::OccupancyGrid empty(w, h, res, {b.min.x_m - margin, b.min.y_m - margin});
    field_ = DistanceField(empty, 1, polygons_, options_.unknown_is_obstacle, options_.distance_field_max_m);
  }

  if (!polygons_.empty()) {
    impl_->mesh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
    std::vector<fcl::Vector3d> verts;
    std::vector<fcl::Triangle> tris;
    const double h = options_.obstacle_height_m;
    for (const map::Polygon& p : polygons_) {
      const std::size_t base = verts.size(), n = p.vertices.size();
      for (const Point2& v : p.vertices) verts.emplace_back(v.x_m, v.y_m, 0.0);
      for (const Point2& v : p.vertices) verts.emplace_back(v.x_m, v.y_m, h);
      for (const auto& t : p.triangulate()) {
        tris.emplace_back(base + t[0], base + t[1], base + t[2]);
        tris.emplace_back(base + n + t[0], base + n + t[2], base + n + t[1]);
      }
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t j = (i + 1) % n;
        tris.emplace_back(base + i, base + j, base + n + j);
        tris.emplace_back(base + i, base + n + j, base + n + i);
      }
    }
    impl_->mesh->beginModel();
    impl_->mesh->addSubModel(verts, tris);
    impl_->mesh->endModel();
    impl_->mesh_object = std::make_unique<fcl::CollisionObjectd>(impl_->mesh, fcl::Transform3d::Identity());
    impl_->mesh_object->computeAABB();
  }
}

FclCollisionChecker::~FclCollisionChecker() = default;

bool FclCollisionChecker::precheck_free(const Pose2& rear_axle) const noexcept {
  if (field_.width() == 0) return false;
  for (const Circle& c : circles_) {
    if (field_.lower_bound_m(rear_axle.transform(c.center)) <= c.radius_m) return false;
  }
  return true;
}

double FclCollisionChecker::clearance_bound_m(const Pose2& rear_axle) const noexcept {
  if (field_.width() == 0 || !rear_axle.is_finite()) return 0.0;
  // The outline's nearest point to an obstacle is within h/2 of a sample.
  const double h = 0.5 * field_.resolution_m();
  const map::Polygon poly = footprint_.polygon(rear_axle);
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < poly.vertices.size(); ++i) {
    const Point2 a = poly.vertices[i], b = poly.vertices[(i + 1) % poly.vertices.size()];
    const double len = std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
    const int n = std::max(1, static_cast<int>(std::ceil(len / h)));
    for (int k = 0; k < n; ++k) {
      const double u = static_cast<double>(k) / n;
      nearest = std::min(nearest, field_.lower_bound_m({a.x_m + u * (b.x_m - a.x_m), a.y_m + u * (b.y_m - a.y_m)}));
    }
  }
  return std::max(0.0, nearest - 0.5 * h);
}

bool FclCollisionChecker::in_collision_exact(const Pose2& rear_axle) const noexcept {
  if (!rear_axle.is_finite()) return true;
  if (grid_.width() > 0) {
    // Leaving the map is a collision (the footprint is convex: check corners).
    const double x0 = grid_.origin().x_m, y0 = grid_.origin().y_m;
    const double x1 = x0 + grid_.width_m(), y1 = y0 + grid_.height_m();
    for (const Point2& v : footprint_.polygon(rear_axle).vertices) {
      if (v.x_m < x0 || v.y_m < y0 || v.x_m > x1 || v.y_m > y1) return true;
    }
  }
  if (!options_.exact_through_fcl) return cells_in_contact(rear_axle) || polygons_in_contact(rear_axle);
  const bool mesh = static_cast<bool>(impl_->mesh_object);
  if (mesh) {
    // A footprint entirely inside an obstacle polygon crosses no mesh triangle.
    const Point2 corner = footprint_.polygon(rear_axle).vertices.front();
    for (std::size_t i = 0; i < polygons_.size(); ++i) {
      const map::BoundingBox& b = polygon_boxes_[i];
      if (corner.x_m < b.min.x_m || corner.y_m < b.min.y_m || corner.x_m > b.max.x_m || corner.y_m > b.max.y_m) {
        continue;
      }
      if (polygons_[i].contains(corner)) return true;
    }
  }
  const fcl::CollisionObjectd box = impl_->box_at(footprint_, rear_axle, options_.touch_tolerance_m);
  fcl::CollisionRequestd req;
  if (impl_->tree_object) {
    fcl::CollisionResultd res;
    if (fcl::collide(&box, impl_->tree_object.get(), req, res) > 0) return true;
  }
  if (mesh) {
    fcl::CollisionResultd res;
    if (fcl::collide(&box, impl_->mesh_object.get(), req, res) > 0) return true;
  }
  return false;
}

namespace {
// Segment pq against the box [-a, a] x [-b, b] (separating axes: x, y and
// the segment's normal); touching counts.
bool segment_meets_box(Point2 p, Point2 q, double a, double b) noexcept {
  if (std::max(p.x_m, q.x_m) < -a || std::min(p.x_m, q.x_m) > a) return false;
  if (std::max(p.y_m, q.y_m) < -b || std::min(p.y_m, q.y_m) > b) return false;
  const double nx = p.y_m - q.y_m, ny = q.x_m - p.x_m;   // normal of pq
  const double d = nx * p.x_m + ny * p.y_m;              // the segment's offset along it
  const double r = a * std::abs(nx) + b * std::abs(ny);  // the box's half extent along it
  return std::abs(d) <= r;
}
}  // namespace

bool FclCollisionChecker::cells_in_contact(const Pose2& rear_axle) const noexcept {
  if (grid_.width() == 0) return false;
  // Row by row: the footprint's x-extent within the row's band of y, then
  // the cells of the row under it (a convex shape meets every cell of a band
  // that overlaps its extent there).
  const double t = options_.touch_tolerance_m;
  const Pose2 c = footprint_.center_pose(rear_axle);
  const double a = footprint_.half_length_m() + t, b = footprint_.half_width_m() + t;
  const std::array<Point2, 4> corner = map::rectangle_corners(c, 2.0 * a, 2.0 * b);
  double y_lo = corner[0].y_m, y_hi = corner[0].y_m;
  for (const Point2& p : corner) {
    y_lo = std::min(y_lo, p.y_m);
    y_hi = std::max(y_hi, p.y_m);
  }
  const double r = grid_.resolution_m(), ox = grid_.origin().x_m, oy = grid_.origin().y_m;
  const int w = grid_.width(), h = grid_.height();
  const int row0 = std::max(0, static_cast<int>(std::floor((y_lo - oy) / r)));
  const int row1 = std::min(h - 1, static_cast<int>(std::floor((y_hi - oy) / r)));
  const std::int8_t* cells = grid_.data().data();
  const bool unknown = options_.unknown_is_obstacle;
  for (int iy = row0; iy <= row1; ++iy) {
    const double b0 = oy + iy * r, b1 = b0 + r;
    double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo;
    for (int e = 0; e < 4; ++e) {
      const Point2 p = corner[e], q = corner[(e + 1) % 4];
      const double dy = q.y_m - p.y_m;
      double s0 = 0.0, s1 = 1.0;  // the part of pq inside the band
      if (dy == 0.0) {
        if (p.y_m < b0 || p.y_m > b1) continue;
      } else {
        s0 = (b0 - p.y_m) / dy;
        s1 = (b1 - p.y_m) / dy;
        if (s0 > s1) std::swap(s0, s1);
        s0 = std::max(s0, 0.0);
        s1 = std::min(s1, 1.0);
        if (s0 > s1) continue;
      }
      const double dx = q.x_m - p.x_m;
      x_lo = std::min({x_lo, p.x_m + s0 * dx, p.x_m + s1 * dx});
      x_hi = std::max({x_hi, p.x_m + s0 * dx, p.x_m + s1 * dx});
    }
    if (x_lo > x_hi) continue;
    const int col0 = std::max(0, static_cast<int>(std::floor((x_lo - ox) / r)));
    const int col1 = std::min(w - 1, static_cast<int>(std::floor((x_hi - ox) / r)));
    const std::int8_t* row = cells + static_cast<std::ptrdiff_t>(iy) * w;
    for (int ix = col0; ix <= col1; ++ix) {
      const std::int8_t v = row[ix];
      if (v >= map::OccupancyGrid::kObstacleThreshold || (v < 0 && unknown)) return true;
    }
  }
  return false;
}

bool FclCollisionChecker::polygons_in_contact(const Pose2& rear_axle) const noexcept {
  if (polygons_.empty()) return false;
  // In the body's frame the footprint (grown by the tolerance) is the box
  // [-a, a] x [-b, b]: it meets a polygon if an edge meets the box or the
  // polygon contains the box (then also its centre).
  const double t = options_.touch_tolerance_m;
  const double a = footprint_.half_length_m() + t, b = footprint_.half_width_m() + t;
  const Pose2 c = footprint_.center_pose(rear_axle);
  const double cs = std::cos(c.yaw_rad), sn = std::sin(c.yaw_rad), reach = std::hypot(a, b);
  auto local = [&](Point2 v) {
    const double dx = v.x_m - c.x_m, dy = v.y_m - c.y_m;
    return Point2{cs * dx + sn * dy, -sn * dx + cs * dy};
  };
  for (std::size_t i = 0; i < polygons_.size(); ++i) {
    const map::BoundingBox& bb = polygon_boxes_[i];
    if (c.x_m + reach < bb.min.x_m || c.x_m - reach > bb.max.x_m || c.y_m + reach < bb.min.y_m ||
        c.y_m - reach > bb.max.y_m) {
      continue;
    }
    const std::vector<Point2>& v = polygons_[i].vertices;
    const Point2 first = local(v.front());
    Point2 prev = first;
    for (std::size_t j = 1; j <= v.size(); ++j) {
      const Point2 cur = j < v.size() ? local(v[j]) : first;
      if (segment_meets_box(prev, cur, a, b)) return true;
      prev = cur;
    }
    if (polygons_[i].contains(c.position())) return true;
  }
  return false;
}

bool FclCollisionChecker::in_collision(const Pose2& rear_axle) const noexcept {
  queries_.fetch_add(1, std::memory_order_relaxed);
  if (precheck_free(rear_axle)) {
    precheck_free_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  exact_.fetch_add(1, std::memory_order_relaxed);
  return in_collision_exact(rear_axle);
}

double FclCollisionChecker::clearance_m(const Pose2& rear_axle) const noexcept {
  if (in_collision_exact(rear_axle)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  const map::Polygon poly = footprint_.polygon(rear_axle);
  if (grid_.width() > 0) {
    const double x0 = grid_.origin().x_m, y0 = grid_.origin().y_m;
    const double x1 = x0 + grid_.width_m(), y1 = y0 + grid_.height_m();
    for (const Point2& v : poly.vertices) {
      best = std::min({best, v.x_m - x0, v.y_m - y0, x1 - v.x_m, y1 - v.y_m});
    }
  }
  const fcl::CollisionObjectd box = impl_->box_at(footprint_, rear_axle, 0.0);
  fcl::DistanceRequestd req;
  if (impl_->tree_object && impl_->tree->size() > 0) {
    fcl::DistanceResultd res;
    fcl::distance(&box, impl_->tree_object.get(), req, res);
    if (res.min_distance >= 0.0) best = std::min(best, res.min_distance);
  }
  if (impl_->mesh_object) {
    fcl::DistanceResultd res;
    fcl::distance(&box, impl_->mesh_object.get(), req, res);
    if (res.min_distance >= 0.0) best = std::min(best, res.min_distance);
  }
  return std::max(best, 0.0);
}

void FclCollisionChecker::update_grid(const map::OccupancyGrid& grid, const std::vector<map::CellIndex>& changed) {
  if (grid.width() != grid_.width() || grid.height() != grid_.height() || grid.resolution_m() != grid_.resolution_m() ||
      grid.origin().x_m != grid_.origin().x_m || grid.origin().y_m != grid_.origin().y_m) {
    throw Error("FclCollisionChecker::update_grid", "the new grid must have the same size, resolution and origin");
  }
  grid_ = grid;
  for (const map::CellIndex& c : changed) {
    if (!grid_.in_bounds(c.x, c.y)) continue;
    impl_->set_cell(grid_, c.x, c.y, grid_.is_obstacle(c.x, c.y, options_.unknown_is_obstacle));
  }
  impl_->rebuild_tree_object(grid_);
  field_.update(grid_, changed, polygons_, options_.unknown_is_obstacle);
}

CollisionStats FclCollisionChecker::stats() const noexcept {
  return {queries_.load(std::memory_order_relaxed), precheck_free_.load(std::memory_order_relaxed),
          exact_.load(std::memory_order_relaxed)};
}

}  // namespace autodrive::collision
