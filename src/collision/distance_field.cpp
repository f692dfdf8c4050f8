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
                             bool unknown_is_obstacle) {
  if (upsample < 1 || upsample > 50) {
    throw Error("distance_field_upsample", "expected 1..50, got " + std::to_string(upsample));
  }
  const double res = grid.resolution_m() / upsample;
  obstacles_ = map::OccupancyGrid(grid.width() * upsample, grid.height() * upsample, res, grid.origin());
  for (int iy = 0; iy < obstacles_.height(); ++iy) {
    for (int ix = 0; ix < obstacles_.width(); ++ix) {
      if (grid.is_obstacle(ix / upsample, iy / upsample, unknown_is_obstacle)) {
        obstacles_.set(ix, iy, map::OccupancyGrid::kOccupied);
      }
    }
  }
  for (const map::Polygon& p : polygons) obstacles_.fill_polygon(p, map::OccupancyGrid::kOccupied, true);
  compute();
}

void DistanceField::compute() {
  // One ring of obstacle cells around the grid: leaving the map is a collision.
  width_ = obstacles_.width() + 2;
  height_ = obstacles_.height() + 2;
  resolution_m_ = obstacles_.resolution_m();
  const float big = 1e20f;
  std::vector<float> f(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_), big);
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      const bool border = x == 0 || y == 0 || x == width_ - 1 || y == height_ - 1;
      if (border || obstacles_.is_obstacle(x - 1, y - 1)) f[static_cast<std::size_t>(y) * width_ + x] = 0.0f;
    }
  }
  const int n = std::max(width_, height_);
  std::vector<float> in(static_cast<std::size_t>(n)), out(static_cast<std::size_t>(n)),
      z(static_cast<std::size_t>(n) + 1);
  std::vector<int> v(static_cast<std::size_t>(n));
  for (int x = 0; x < width_; ++x) {  // columns
    for (int y = 0; y < height_; ++y) in[y] = f[static_cast<std::size_t>(y) * width_ + x];
    dt1d(in.data(), out.data(), height_, v, z);
    for (int y = 0; y < height_; ++y) f[static_cast<std::size_t>(y) * width_ + x] = out[y];
  }
  for (int y = 0; y < height_; ++y) {  // rows
    float* row = f.data() + static_cast<std::size_t>(y) * width_;
    std::copy(row, row + width_, in.begin());
    dt1d(in.data(), out.data(), width_, v, z);
    std::copy(out.begin(), out.begin() + width_, row);
  }
  dist_m_.resize(f.size());
  for (std::size_t i = 0; i < f.size(); ++i) dist_m_[i] = std::sqrt(f[i]) * static_cast<float>(resolution_m_);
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
