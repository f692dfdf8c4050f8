#include "autodrive/collision/distance_field.hpp"

#include <random>

#include <gtest/gtest.h>

#include "autodrive/core/error.hpp"

namespace autodrive::collision {

TEST(DistanceField, MatchesBruteForceIncludingTheMapEdge) {
  std::mt19937 rng(5);
  map::OccupancyGrid g(37, 23, 0.25, {-2.0, 1.0});
  std::bernoulli_distribution occ(0.04);
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      if (occ(rng)) g.set(x, y, map::OccupancyGrid::kOccupied);
    }
  }
  const DistanceField f(g, 1);
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      // Nearest obstacle cell centre, the ring outside the grid included.
      double best = 1e9;
      for (int oy = -1; oy <= g.height(); ++oy) {
        for (int ox = -1; ox <= g.width(); ++ox) {
          if (g.is_obstacle(ox, oy)) best = std::min(best, std::hypot(ox - x, oy - y) * 0.25);
        }
      }
      ASSERT_NEAR(f.distance_m(g.cell_center(x, y)), best, 1e-5) << x << ", " << y;
    }
  }
  EXPECT_EQ(f.distance_m({-100.0, 0.0}), 0.0);
}

TEST(DistanceField, LowerBoundNeverExceedsTheTrueDistanceToAnObstacleSquare) {
  map::OccupancyGrid g(40, 40, 0.5, {0.0, 0.0});
  g.set(20, 20, map::OccupancyGrid::kOccupied);
  for (int up : {1, 5}) {
    const DistanceField f(g, up);
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u(0.0, 20.0);
    for (int i = 0; i < 20000; ++i) {
      const Point2 p{u(rng), u(rng)};
      // True distance to the occupied square [10, 10.5]^2 and to the map edge.
      const double dx = std::max({10.0 - p.x_m, 0.0, p.x_m - 10.5});
      const double dy = std::max({10.0 - p.y_m, 0.0, p.y_m - 10.5});
      const double edge = std::min({p.x_m, p.y_m, 20.0 - p.x_m, 20.0 - p.y_m});
      const double truth = std::min(std::hypot(dx, dy), edge);
      ASSERT_LE(f.lower_bound_m(p), truth + 1e-9) << p.x_m << ", " << p.y_m << " upsample " << up;
    }
  }
}

TEST(DistanceField, PolygonsAreRasterisedConservatively) {
  const map::OccupancyGrid g(100, 100, 0.1, {0.0, 0.0});
  const map::Polygon square{{{4.03, 4.03}, {5.97, 4.03}, {5.97, 5.97}, {4.03, 5.97}}};
  const DistanceField f(g, 1, {square});
  EXPECT_EQ(f.distance_m({5.0, 5.0}), 0.0);
  EXPECT_EQ(f.distance_m({4.02, 5.0}), 0.0);  // the cell straddling the edge is marked
  EXPECT_GT(f.distance_m({3.0, 5.0}), 0.8);
}

TEST(DistanceField, AnUpdateAroundTheChangedCellsEqualsANewFieldOfTheMap) {
  // Boxes appear and go, one update at a time, on a grid upsampled as the
  // checker does it; after each, every sample equals a field built anew.
  std::mt19937 rng(11);
  map::OccupancyGrid g(60, 40, 0.5, {-3.0, 2.0});
  for (int x = 0; x < 60; ++x) g.set(x, 20, map::OccupancyGrid::kOccupied);  // a wall
  const double cap = 2.0;
  DistanceField incremental(g, 5, {}, true, cap);
  std::uniform_int_distribution<int> ux(0, 57), uy(0, 37);
  std::size_t recomputed = 0, total = 0;
  for (int round = 0; round < 12; ++round) {
    std::vector<map::CellIndex> changed;
    const int bx = ux(rng), by = uy(rng);
    const std::int8_t v = round % 3 == 2 ? map::OccupancyGrid::kFree : map::OccupancyGrid::kOccupied;
    for (int dy = 0; dy < 3; ++dy) {
      for (int dx = 0; dx < 2; ++dx) {
        g.set(bx + dx, by + dy, v);
        changed.push_back({bx + dx, by + dy});
      }
    }
    if (round == 5) changed.push_back({-1, 3});  // out of the grid: ignored
    recomputed += incremental.update(g, changed);
    const DistanceField fresh(g, 5, {}, true, cap);
    total += static_cast<std::size_t>(fresh.width()) * static_cast<std::size_t>(fresh.height());
    for (int y = 0; y < fresh.height() - 2; ++y) {
      for (int x = 0; x < fresh.width() - 2; ++x) {
        const Point2 p = fresh.obstacles().cell_center(x, y);
        ASSERT_EQ(incremental.distance_m(p), fresh.distance_m(p)) << "round " << round << " at " << x << ", " << y;
        ASSERT_LE(fresh.distance_m(p), cap);
      }
    }
  }
  EXPECT_LT(recomputed, total / 4);  // the point of the cap: a fraction of the map per update
}

TEST(DistanceField, UpdateRejectsAGridOfAnotherSize) {
  map::OccupancyGrid g(10, 10, 0.5, {0.0, 0.0});
  DistanceField f(g, 2, {}, true, 1.0);
  const map::OccupancyGrid other(11, 10, 0.5, {0.0, 0.0});
  EXPECT_THROW(f.update(other, {{1, 1}}), Error);
  EXPECT_THROW(DistanceField(g, 2, {}, true, 0.0), Error);
}

}  // namespace autodrive::collision
