#include "autodrive/collision/distance_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "autodrive/core/error.hpp"

namespace autodrive::collision {
namespace {

// 1D squared distance transform of Felzenszwalb and Huttenlocher, "Distance
// Transforms of Sampled Functions", Theory of Computing 8 (2012): f holds 0 at
// obstacles and a large value elsewhere; d receives min_q (p - q)^2 + f(q).
void dt1d(const float* f, float* d, int n, std::vector<int>& v, std::vector<float>& z) {
  const float inf = std::numeric_limits<float>::infinity();
  int k = 0;
  v[0] = 0;
  z[0] = -inf;
  z[1] = inf;
  auto intersect = [&](int q, int r) {
    return ((f[q] + static_cast<float>(q) * q) - (f[r] + static_cast<float>(r) * r)) /
           (2.0f * static_cast<float>(q - r));
  };
  for (int q = 1; q < n; ++q) {
    float s = intersect(q, v[k]);
    while (s <= z[k]) {  // z[0] = -inf ends the loop at k = 0
      --k;
      s = intersect(q, v[k]);
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = inf;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < static_cast<float>(q)) ++k;
    const float dq = static_cast<float>(q - v[k]);
    d[q] = dq * dq + f[v[k]];
  }
}

}  // namespace

DistanceField::DistanceField(const map::OccupancyGrid& grid, int upsample, const std::vector<map::Polygon>& polygons,
                             bool unknown_is_obstacle, double max_distance_m)
    : upsample_(upsample), max_distance_m_(max_distance_m) {
  if (upsample < 1 || upsample > 50) {
    throw Error("distance_field_upsample", "expected 1..50, got " + std::to_string(upsample));
  }
  if (!(max_distance_m > 0.0)) {
    throw Error("distance_field_max_distance_m", "expected > 0, got " + std::to_string(max_distance_m));
  }
  const double res = grid.resolution_m() / upsample;
  obstacles_ = map::OccupancyGrid(grid.width() * upsample, grid.height() * upsample, res, grid.origin());
  rasterise(grid, polygons, unknown_is_obstacle);
  // One ring of obstacle cells around the grid: leaving the map is a collision.
  width_ = obstacles_.width() + 2;
  height_ = obstacles_.height() + 2;
  resolution_m_ = res;
  dist_m_.assign(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_), 0.0f);
  compute(0, 0, width_, height_, 0, 0, width_, height_);
}

void DistanceField::rasterise(const map::OccupancyGrid& grid, const std::vector<map::Polygon>& polygons,
                              bool unknown_is_obstacle) {
  for (int iy = 0; iy < obstacles_.height(); ++iy) {
    for (int ix = 0; ix < obstacles_.width(); ++ix) {
      const bool obstacle = grid.is_obstacle(ix / upsample_, iy / upsample_, unknown_is_obstacle);
      obstacles_.set(ix, iy, obstacle ? map::OccupancyGrid::kOccupied : map::OccupancyGrid::kFree);
    }
  }
  for (const map::Polygon& p : polygons) obstacles_.fill_polygon(p, map::OccupancyGrid::kOccupied, true);
}

std::size_t DistanceField::update(const map::OccupancyGrid& grid, const std::vector<map::CellIndex>& changed,
                                  const std::vector<map::Polygon>& polygons, bool unknown_is_obstacle) {
  if (grid.width() * upsample_ != obstacles_.width() || grid.height() * upsample_ != obstacles_.height()) {
    throw Error("DistanceField::update", "the grid must have the size the field was built for");
  }
  if (changed.empty()) return 0;
  const bool windowed = max_distance_m_ < kNoCap && polygons.empty();
  if (!windowed) {
    rasterise(grid, polygons, unknown_is_obstacle);
    compute(0, 0, width_, height_, 0, 0, width_, height_);
    return static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
  }
  int lo_x = width_, lo_y = height_, hi_x = -1, hi_y = -1;  // changed samples, field coordinates
  for (const map::CellIndex& c : changed) {
    if (!grid.in_bounds(c.x, c.y)) continue;
    const bool obstacle = grid.is_obstacle(c.x, c.y, unknown_is_obstacle);
    for (int dy = 0; dy < upsample_; ++dy) {
      for (int dx = 0; dx < upsample_; ++dx) {
        obstacles_.set(c.x * upsample_ + dx, c.y * upsample_ + dy,
                       obstacle ? map::OccupancyGrid::kOccupied : map::OccupancyGrid::kFree);
      }
    }
    lo_x = std::min(lo_x, c.x * upsample_ + 1);
    lo_y = std::min(lo_y, c.y * upsample_ + 1);
    hi_x = std::max(hi_x, (c.x + 1) * upsample_ + 1);
    hi_y = std::max(hi_y, (c.y + 1) * upsample_ + 1);
  }
  if (hi_x < 0) return 0;
  // A sample's capped distance depends only on obstacles within the cap: the
  // samples within the cap of a change are recomputed, from the obstacles
  // within the cap of those.
  const int reach = static_cast<int>(std::ceil(max_distance_m_ / resolution_m_)) + 1;
  auto clamp_x = [&](int x) { return std::clamp(x, 0, width_); };
  auto clamp_y = [&](int y) { return std::clamp(y, 0, height_); };
  const int x0 = clamp_x(lo_x - reach), x1 = clamp_x(hi_x + reach);
  const int y0 = clamp_y(lo_y - reach), y1 = clamp_y(hi_y + reach);
  compute(x0, y0, x1, y1, clamp_x(x0 - reach), clamp_y(y0 - reach), clamp_x(x1 + reach), clamp_y(y1 + reach));
  return static_cast<std::size_t>(x1 - x0) * static_cast<std::size_t>(y1 - y0);
}

void DistanceField::compute(int x0, int y0, int x1, int y1, int sx0, int sy0, int sx1, int sy1) {
  const int w = sx1 - sx0, h = sy1 - sy0;
  const float big = 1e20f;
  std::vector<float> f(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), big);
  for (int y = sy0; y < sy1; ++y) {
    for (int x = sx0; x < sx1; ++x) {
      const bool border = x == 0 || y == 0 || x == width_ - 1 || y == height_ - 1;
      if (border || obstacles_.is_obstacle(x - 1, y - 1)) {
        f[static_cast<std::size_t>(y - sy0) * w + static_cast<std::size_t>(x - sx0)] = 0.0f;
      }
    }
  }
  const int n = std::max(w, h);
  std::vector<float> in(static_cast<std::size_t>(n)), out(static_cast<std::size_t>(n)),
      z(static_cast<std::size_t>(n) + 1);
  std::vector<int> v(static_cast<std::size_t>(n));
  for (int x = 0; x < w; ++x) {  // columns
    for (int y = 0; y < h; ++y) in[y] = f[static_cast<std::size_t>(y) * w + x];
    dt1d(in.data(), out.data(), h, v, z);
    for (int y = 0; y < h; ++y) f[static_cast<std::size_t>(y) * w + x] = out[y];
  }
  for (int y = y0 - sy0; y < y1 - sy0; ++y) {  // rows: only those of the target window
    float* row = f.data() + static_cast<std::size_t>(y) * w;
    std::copy(row, row + w, in.begin());
    dt1d(in.data(), out.data(), w, v, z);
    std::copy(out.begin(), out.begin() + w, row);
  }
  const float cap = static_cast<float>(max_distance_m_);  // kNoCap fits a float
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      const float sq = f[static_cast<std::size_t>(y - sy0) * w + static_cast<std::size_t>(x - sx0)];
      dist_m_[static_cast<std::size_t>(y) * width_ + x] =
          std::min(std::sqrt(sq) * static_cast<float>(resolution_m_), cap);
    }
  }
}

double DistanceField::distance_m(Point2 p) const noexcept {
  const map::CellIndex c = obstacles_.cell_of(p);
  if (!obstacles_.in_bounds(c.x, c.y)) return 0.0;
  return dist_m_[static_cast<std::size_t>(c.y + 1) * width_ + static_cast<std::size_t>(c.x + 1)];
}

double DistanceField::lower_bound_m(Point2 p) const noexcept {
  return distance_m(p) - resolution_m_ * std::sqrt(2.0);
}

}  // namespace autodrive::collision
