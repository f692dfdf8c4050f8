// OctoMap stays private to this file (pimpl).

#include "autodrive/collision/obstacle_layer.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include <octomap/OcTree.h>

#include "autodrive/core/error.hpp"
#include "autodrive/core/validate.hpp"

namespace autodrive::collision {

void ObstacleLayerOptions::validate() const {
  require::positive(max_range_m, "obstacle_layer.max_range_m");
  require::in_range(hit_probability, 0.5, 1.0, "obstacle_layer.hit_probability");
  require::in_range(miss_probability, 0.0, 0.5, "obstacle_layer.miss_probability");
  require::non_negative(decay_time_s, "obstacle_layer.decay_time_s");
  require::finite(sensor_height_m, "obstacle_layer.sensor_height_m");
  require::in_range(occluded_depth_m, 0.0, 10.0, "obstacle_layer.occluded_depth_m");
}

struct ObstacleLayer::Impl {
  ObstacleLayerOptions options;
  map::OccupancyGrid frame;  // size, resolution, origin (values unused)
  octomap::OcTree tree;
  std::unordered_map<octomap::OcTreeKey, double, octomap::OcTreeKey::KeyHash> last_hit_s;
  std::vector<std::uint8_t> previous;  // combined obstacle mask of the last projection
  bool projected{false};

  Impl(const map::OccupancyGrid& f, const ObstacleLayerOptions& o) : options(o), frame(f), tree(f.resolution_m()) {
    tree.setProbHit(o.hit_probability);
    tree.setProbMiss(o.miss_probability);
  }

  // The octree works in the grid's frame so that voxels and cells coincide;
  // z is the middle of the first voxel layer.
  octomap::point3d to_tree(Point2 p) const {
    return {static_cast<float>(p.x_m - frame.origin().x_m), static_cast<float>(p.y_m - frame.origin().y_m),
            static_cast<float>(0.5 * frame.resolution_m())};
  }
};

ObstacleLayer::ObstacleLayer(const map::OccupancyGrid& frame, const ObstacleLayerOptions& options) {
  options.validate();
  if (frame.width() <= 0) throw Error("ObstacleLayer", "needs a non-empty grid frame");
  impl_ = std::make_unique<Impl>(frame, options);
}

ObstacleLayer::~ObstacleLayer() = default;

void ObstacleLayer::insert_scan(Point2 sensor, const std::vector<Point2>& hits, double t_s) {
  if (!std::isfinite(sensor.x_m) || !std::isfinite(sensor.y_m)) {
    skipped_points_ += hits.size();
    return;
  }
  octomap::Pointcloud cloud;
  cloud.reserve(hits.size());
  const octomap::point3d origin = impl_->to_tree(sensor);
  for (const Point2& h : hits) {
    if (!std::isfinite(h.x_m) || !std::isfinite(h.y_m) || !impl_->frame.contains(h)) {
      ++skipped_points_;
      continue;
    }
    if (distance(h, sensor) > impl_->options.max_range_m) continue;
    cloud.push_back(impl_->to_tree(h));
  }
  octomap::OcTree& tree = impl_->tree;
  tree.insertPointCloud(cloud, origin, impl_->options.max_range_m, false, true);
  for (const octomap::point3d& p : cloud) {
    octomap::OcTreeKey key;
    if (tree.coordToKeyChecked(p, key)) impl_->last_hit_s[key] = t_s;
  }
  // The hidden back: unknown voxels behind each hit, along its ray.
  const double depth = impl_->options.occluded_depth_m, step = 0.5 * impl_->frame.resolution_m();
  if (depth <= 0.0) return;
  for (const octomap::point3d& p : cloud) {
    octomap::point3d dir = p - origin;
    dir.z() = 0.0f;
    if (dir.norm() < 1e-6) continue;
    dir.normalize();
    for (double d = step; d <= depth + 1e-9; d += step) {
      octomap::OcTreeKey key;
      const octomap::point3d q = p + dir * static_cast<float>(d);
      if (!impl_->frame.contains({q.x() + impl_->frame.origin().x_m, q.y() + impl_->frame.origin().y_m})) break;
      if (!tree.coordToKeyChecked(q, key) || tree.search(key) != nullptr) continue;  // seen (free or hit)
      tree.updateNode(key, true);
      impl_->last_hit_s[key] = t_s;
    }
  }
}

void ObstacleLayer::decay(double now_s) {
  if (impl_->options.decay_time_s <= 0.0) return;
  for (auto it = impl_->last_hit_s.begin(); it != impl_->last_hit_s.end();) {
    if (now_s - it->second > impl_->options.decay_time_s) {
      // Mark free rather than deleteNode(): deleting a leaf of a pruned
      // branch trips an assertion in OctoMap 1.9.
      impl_->tree.setNodeValue(it->first, impl_->tree.getClampingThresMinLog());
      it = impl_->last_hit_s.erase(it);
    } else {
      ++it;
    }
  }
}

std::vector<map::CellIndex> ObstacleLayer::project(const map::OccupancyGrid& static_map, map::OccupancyGrid* out,
                                                   const map::Polygon* keep_free) {
  const map::OccupancyGrid& f = impl_->frame;
  if (static_map.width() != f.width() || static_map.height() != f.height() ||
      static_map.resolution_m() != f.resolution_m()) {
    throw Error("ObstacleLayer::project", "the static map must match the layer's grid");
  }
  *out = static_map;
  for (auto it = impl_->tree.begin_leafs(), end = impl_->tree.end_leafs(); it != end; ++it) {
    if (!impl_->tree.isNodeOccupied(*it)) continue;
    // A leaf may be larger than one cell after pruning: cover its extent.
    const double half = 0.5 * it.getSize();
    const double cx = it.getX() + f.origin().x_m, cy = it.getY() + f.origin().y_m;
    const map::CellIndex lo = f.cell_of({cx - half + 1e-9, cy - half + 1e-9});
    const map::CellIndex hi = f.cell_of({cx + half - 1e-9, cy + half - 1e-9});
    for (int iy = lo.y; iy <= hi.y; ++iy) {
      for (int ix = lo.x; ix <= hi.x; ++ix) {
        if (out->in_bounds(ix, iy)) out->set(ix, iy, map::OccupancyGrid::kOccupied);
      }
    }
  }
  if (keep_free != nullptr && keep_free->vertices.size() >= 3) {
    // The cells the body overlaps go back to the static map's state.
    const map::BoundingBox b = keep_free->bounds();
    const map::CellIndex lo = f.cell_of(b.min), hi = f.cell_of(b.max);
    const double r = f.resolution_m();
    for (int iy = std::max(lo.y, 0); iy <= std::min(hi.y, f.height() - 1); ++iy) {
      for (int ix = std::max(lo.x, 0); ix <= std::min(hi.x, f.width() - 1); ++ix) {
        if (static_map.is_obstacle(ix, iy) || !out->is_obstacle(ix, iy)) continue;
        const Point2 c = f.cell_center(ix, iy);
        const map::Polygon cell = map::Polygon::rectangle({c.x_m, c.y_m, 0.0}, r, r);
        if (map::polygons_intersect(cell, *keep_free)) out->set(ix, iy, static_map.at(ix, iy));
      }
    }
  }
  std::vector<map::CellIndex> changed;
  const std::size_t n = static_cast<std::size_t>(f.width()) * static_cast<std::size_t>(f.height());
  if (!impl_->projected) {
    impl_->previous.assign(n, 0);
    for (int iy = 0; iy < f.height(); ++iy) {
      for (int ix = 0; ix < f.width(); ++ix) {
        impl_->previous[static_cast<std::size_t>(iy) * f.width() + ix] = static_map.is_obstacle(ix, iy) ? 1 : 0;
      }
    }
    impl_->projected = true;
  }
  for (int iy = 0; iy < f.height(); ++iy) {
    for (int ix = 0; ix < f.width(); ++ix) {
      const std::size_t k = static_cast<std::size_t>(iy) * f.width() + ix;
      const std::uint8_t now = out->is_obstacle(ix, iy) ? 1 : 0;
      if (now != impl_->previous[k]) changed.push_back({ix, iy});
      impl_->previous[k] = now;
    }
  }
  return changed;
}

std::size_t ObstacleLayer::occupied_cells() const {
  std::size_t n = 0;
  for (auto it = impl_->tree.begin_leafs(), end = impl_->tree.end_leafs(); it != end; ++it) {
    if (impl_->tree.isNodeOccupied(*it)) ++n;
  }
  return n;
}

void ObstacleLayer::clear() {
  impl_->tree.clear();
  impl_->last_hit_s.clear();
}

}  // namespace autodrive::collision
