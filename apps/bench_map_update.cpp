#include "bench_map_update.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <random>

#include <nlohmann/json.hpp>

#include "autodrive/collision/collision_checker.hpp"
#include "autodrive/collision/distance_field.hpp"
#include "autodrive/core/stats.hpp"
#include "autodrive/planning/hybrid_astar.hpp"

#include "planning_setup.hpp"

namespace autodrive::apps {
namespace {

struct Figures {
  std::string name;
  std::vector<double> ms;
  double median() const { return at(0.5); }
  double at(double q) const { return percentile(ms, 100.0 * q); }
};

double time_ms(const std::function<void()>& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int run_bench_map_update(const BenchMapUpdateOptions& opt) {
  const PlanningWorld w =
      lot_world(opt.source_dir + "/maps/parking_lot.lot.yaml", opt.source_dir + "/config/evan.yaml", "");
  map::OccupancyGrid grid = w.grid;
  const collision::CollisionOptions co;
  const int upsample = std::max(1, static_cast<int>(std::lround(grid.resolution_m() / co.distance_field_resolution_m)));
  collision::DistanceField field(grid, upsample, {}, co.unknown_is_obstacle, co.distance_field_max_m);
  collision::FclCollisionChecker checker(w.footprint, grid, {}, co);
  planning::HybridAStar planner(w.config, w.footprint, grid);

  // Boxes of 1.0 x 1.5 m (the soak's) at random free places of the lot.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(0.0, grid.width_m()), uy(0.0, grid.height_m());
  Figures full{"distance field, rebuilt whole", {}}, windowed{"distance field, updated around the change", {}};
  Figures one{"one collision checker (octree + field)", {}}, plan{"planner (its checker + heuristic)", {}};
  std::size_t cells = 0;
  for (int k = 0; k < opt.updates; ++k) {
    const Point2 c{grid.origin().x_m + ux(rng), grid.origin().y_m + uy(rng)};
    const map::CellIndex lo = grid.cell_of({c.x_m - 0.5, c.y_m - 0.75}), hi = grid.cell_of({c.x_m + 0.5, c.y_m + 0.75});
    std::vector<map::CellIndex> changed;
    for (int y = lo.y; y <= hi.y; ++y) {
      for (int x = lo.x; x <= hi.x; ++x) {
        if (grid.in_bounds(x, y) && !grid.is_obstacle(x, y)) changed.push_back({x, y});
      }
    }
    if (changed.empty()) {
      --k;
      continue;
    }
    for (const std::int8_t v : {map::OccupancyGrid::kOccupied, map::OccupancyGrid::kFree}) {  // appears, then goes
      for (const auto& cell : changed) grid.set(cell.x, cell.y, v);
      cells += changed.size();
      full.ms.push_back(time_ms([&] {
        const collision::DistanceField f(grid, upsample, {}, co.unknown_is_obstacle, co.distance_field_max_m);
      }));
      windowed.ms.push_back(time_ms([&] { field.update(grid, changed); }));
      one.ms.push_back(time_ms([&] { checker.update_grid(grid, changed); }));
      plan.ms.push_back(time_ms([&] { planner.update_grid(grid, changed); }));
    }
  }
  const std::vector<const Figures*> rows = {&full, &windowed, &one, &plan};
  if (opt.json) {
    nlohmann::json j;
    j["map"] = {{"width", grid.width()}, {"height", grid.height()}, {"resolution_m", grid.resolution_m()}};
    j["updates"] = full.ms.size();
    for (const Figures* r : rows)
      j["ms"][r->name] = {{"median", r->median()}, {"p90", r->at(0.9)}, {"max", r->at(1.0)}};
    j["field_speedup_median"] = full.median() / windowed.median();
    std::printf("%s\n", j.dump(2).c_str());
    return 0;
  }
  std::printf("map %d x %d cells of %.2f m, distance field %.2f m capped at %.1f m; %zu updates of %.1f cells each\n",
              grid.width(), grid.height(), grid.resolution_m(), field.resolution_m(), field.max_distance_m(),
              full.ms.size(), static_cast<double>(cells) / static_cast<double>(full.ms.size()));
  std::printf("%-46s %10s %10s %10s\n", "per update [ms]", "median", "p90", "max");
  for (const Figures* r : rows) {
    std::printf("%-46s %10.3f %10.3f %10.3f\n", r->name.c_str(), r->median(), r->at(0.9), r->at(1.0));
  }
  std::printf("distance field: update %.1fx faster than a rebuild (medians)\n", full.median() / windowed.median());
  return 0;
}

}  // namespace autodrive::apps
