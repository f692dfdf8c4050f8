#include "heuristics.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <queue>
#include <tuple>
#include <utility>

#include "autodrive/map/keep_out.hpp"

namespace autodrive::planning::detail {

bool Lattice::cell_of(Point2 p, int& ix, int& iy) const noexcept {
  const double fx = (p.x_m - origin.x_m) / res, fy = (p.y_m - origin.y_m) / res;
  if (!(fx >= 0.0 && fy >= 0.0 && fx < nx && fy < ny)) return false;  // also false for NaN
  ix = static_cast<int>(fx);
  iy = static_cast<int>(fy);
  return true;
}

namespace {
// The nearest of `bins` headings k * 2 pi / bins, k in [0, bins).
int nearest_bin(double yaw, int bins) noexcept {
  const double two_pi = 2.0 * M_PI;
  double a = std::fmod(yaw, two_pi);
  if (a < 0.0) a += two_pi;
  const int b = static_cast<int>(std::lround(a / two_pi * bins));
  return b >= bins ? b - bins : b;
}
}  // namespace

int Lattice::heading_bin(double yaw) const noexcept {
  return nearest_bin(yaw, bins);
}

// ---------------------------------------------------------------------------
void CellMap::clear() {
  if (keys_.empty()) {
    keys_.assign(std::size_t{1} << 14, kEmpty);
    values_.assign(keys_.size(), -1);
  } else {
    std::fill(keys_.begin(), keys_.end(), kEmpty);
  }
  used_ = 0;
}

int CellMap::find(std::uint32_t key) const noexcept {
  for (std::size_t i = slot(key);; i = (i + 1) & (keys_.size() - 1)) {
    if (keys_[i] == key) return values_[i];
    if (keys_[i] == kEmpty) return -1;
  }
}

void CellMap::set(std::uint32_t key, int node) {
  if (2 * (used_ + 1) > keys_.size()) grow();
  for (std::size_t i = slot(key);; i = (i + 1) & (keys_.size() - 1)) {
    if (keys_[i] == key) {
      values_[i] = node;
      return;
    }
    if (keys_[i] == kEmpty) {
      keys_[i] = key;
      values_[i] = node;
      ++used_;
      return;
    }
  }
}

void CellMap::grow() {
  std::vector<std::uint32_t> keys(keys_.size() * 2, kEmpty);
  std::vector<int> values(keys.size(), -1);
  keys.swap(keys_);
  values.swap(values_);
  used_ = 0;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (keys[i] != kEmpty) set(keys[i], values[i]);
  }
}

// ---------------------------------------------------------------------------
namespace {

// Tables depend only on (turning radius, radius, spacing, bins): planners in
// one process share them.
struct TableKey {
  double turning_radius, radius, spacing;
  int bins;
  bool operator<(const TableKey& o) const noexcept {
    return std::tie(turning_radius, radius, spacing, bins) < std::tie(o.turning_radius, o.radius, o.spacing, o.bins);
  }
};

}  // namespace

ReedsSheppTable::ReedsSheppTable(const ReedsShepp& rs, double radius_m, double spacing_m, int bins)
    : radius_m_(radius_m), spacing_m_(spacing_m), bins_(bins) {
  static std::mutex mutex;
  static std::map<TableKey, std::weak_ptr<std::vector<std::atomic<float>>>> cache;
  const auto t0 = std::chrono::steady_clock::now();
  n_ = static_cast<int>(std::floor(radius_m / spacing_m)) + 1;
  const TableKey key{rs.turning_radius_m(), radius_m, spacing_m, bins};
  std::lock_guard<std::mutex> lock(mutex);
  table_ = cache[key].lock();
  if (!table_) {
    auto table = std::make_shared<std::vector<std::atomic<float>>>(static_cast<std::size_t>(n_) * n_ * bins_);
    for (auto& v : *table) v.store(kUnset, std::memory_order_relaxed);
    table_ = table;
    cache[key] = table_;
  }
  build_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

double ReedsSheppTable::distance(const Pose2& p, const ReedsShepp& rs) const noexcept {
  double x = p.x_m, y = p.y_m, yaw = p.yaw_rad;
  // Fold into the tabulated quadrant; each reflection negates the heading.
  if (x < 0.0) {
    x = -x;
    yaw = -yaw;
  }
  if (y < 0.0) {
    y = -y;
    yaw = -yaw;
  }
  const int ix = static_cast<int>(std::lround(x / spacing_m_));
  const int iy = static_cast<int>(std::lround(y / spacing_m_));
  // Beyond the table the 2D heuristic dominates; the straight line is a
  // lower bound of the Reeds-Shepp length at a fraction of OMPL's cost.
  if (!table_) return rs.distance(p, Pose2{});
  if (ix >= n_ || iy >= n_) return std::hypot(p.x_m, p.y_m);
  const int b = nearest_bin(yaw, bins_);
  std::atomic<float>& entry = (*table_)[(static_cast<std::size_t>(ix) * n_ + iy) * bins_ + b];
  float d = entry.load(std::memory_order_relaxed);
  if (d == kUnset) {
    // Filled on first use (the same value whichever planner or thread gets
    // here first): a search reads a few thousand of the entries.
    d = static_cast<float>(rs.distance(Pose2{ix * spacing_m_, iy * spacing_m_, 2.0 * M_PI * b / bins_}, Pose2{}));
    entry.store(d, std::memory_order_relaxed);
  }
  return d;
}

// ---------------------------------------------------------------------------
void ObstacleHeuristic::compute(const Lattice& l, const std::vector<Pose2>& g, const collision::DistanceField& field,
                                double axle_clearance_m, bool bounded_world, const std::vector<map::Polygon>& zones) {
  lattice = l;
  goals = g;
  keep_out = zones;
  const std::size_t n = l.cells();
  dist_m.assign(n, std::numeric_limits<float>::infinity());
  blocked.assign(n, 0);

  // A cell is blocked when no point in it can hold the rear axle: even its
  // farthest point from the obstacles (an upper bound of the distance) is
  // closer than the axle's clearance inside the footprint.
  const double slack = (l.res + field.resolution_m()) * std::sqrt(0.5);
  const auto& raster = field.obstacles();
  const double fx0 = raster.origin().x_m, fy0 = raster.origin().y_m;
  const double fx1 = fx0 + raster.width_m(), fy1 = fy0 + raster.height_m();
  for (int iy = 0; iy < l.ny; ++iy) {
    for (int ix = 0; ix < l.nx; ++ix) {
      const Point2 c = l.cell_center(ix, iy);
      const double d = field.distance_m(c);
      bool free = d + slack >= axle_clearance_m;
      if (!free && !bounded_world) {
        // Beyond the polygons the field's border is not an obstacle: a
        // distance explained by the border says nothing.
        const double border = std::min({c.x_m - fx0, fx1 - c.x_m, c.y_m - fy0, fy1 - c.y_m});
        free = border <= d + field.resolution_m();
      }
      blocked[static_cast<std::size_t>(iy) * l.nx + ix] = free ? 0 : 1;
    }
  }

  // Keep-out zones: the body holds the disc of the axle's clearance round
  // the axle, so an axle nearer a zone than that puts the body in it. A cell
  // is blocked when even its farthest point is that near (its centre nearer
  // by half the cell's diagonal).
  const double reach = axle_clearance_m - l.res * std::sqrt(0.5);
  for (const map::Polygon& z : zones) {
    if (reach <= 0.0) break;
    const map::BoundingBox box = z.bounds();
    const int x0 = std::max(0, static_cast<int>(std::floor((box.min.x_m - reach - l.origin.x_m) / l.res)));
    const int y0 = std::max(0, static_cast<int>(std::floor((box.min.y_m - reach - l.origin.y_m) / l.res)));
    const int x1 = std::min(l.nx - 1, static_cast<int>(std::floor((box.max.x_m + reach - l.origin.x_m) / l.res)));
    const int y1 = std::min(l.ny - 1, static_cast<int>(std::floor((box.max.y_m + reach - l.origin.y_m) / l.res)));
    for (int iy = y0; iy <= y1; ++iy) {
      for (int ix = x0; ix <= x1; ++ix) {
        if (map::convex_distance(z.vertices, l.cell_center(ix, iy)) < reach - 1e-6) {
          blocked[static_cast<std::size_t>(iy) * l.nx + ix] = 1;
        }
      }
    }
  }

  using Item = std::pair<float, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  for (const Pose2& goal : g) {
    int ix = 0, iy = 0;
    if (!l.cell_of(goal.position(), ix, iy)) continue;
    const int c = iy * l.nx + ix;
    dist_m[c] = 0.0f;
    open.emplace(0.0f, c);
  }
  const float straight = static_cast<float>(l.res), diagonal = static_cast<float>(l.res * std::sqrt(2.0));
  constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  while (!open.empty()) {
    const auto [d, c] = open.top();
    open.pop();
    if (d > dist_m[c]) continue;
    const int cx = c % l.nx, cy = c / l.nx;
    for (int k = 0; k < 8; ++k) {
      const int x = cx + kDx[k], y = cy + kDy[k];
      if (x < 0 || y < 0 || x >= l.nx || y >= l.ny) continue;
      const int nc = y * l.nx + x;
      if (blocked[nc]) continue;
      const float nd = d + (k < 4 ? straight : diagonal);
      if (nd < dist_m[nc]) {
        dist_m[nc] = nd;
        open.emplace(nd, nc);
      }
    }
  }
}

double ObstacleHeuristic::at(Point2 p) const noexcept {
  int ix = 0, iy = 0;
  if (!lattice.cell_of(p, ix, iy)) return std::numeric_limits<double>::infinity();
  const double d = dist_m[static_cast<std::size_t>(iy) * lattice.nx + ix];
  // The start and the goal are anywhere in their cells, up to half a
  // diagonal from the centres the distance was measured between.
  return std::max(0.0, d - lattice.res * std::sqrt(2.0));
}

bool ObstacleHeuristic::valid_for(const Lattice& l, const std::vector<Pose2>& g,
                                  const std::vector<map::Polygon>& zones) const noexcept {
  if (!(lattice == l) || g.size() != goals.size() || dist_m.empty() || !(zones == keep_out)) return false;
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (g[i].x_m != goals[i].x_m || g[i].y_m != goals[i].y_m || g[i].yaw_rad != goals[i].yaw_rad) return false;
  }
  return true;
}

}  // namespace autodrive::planning::detail
