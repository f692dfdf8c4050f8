// Benchmarks of the map / collision layer. Run:
//   build/bench/bench_collision --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <cmath>
#include <random>

#include <benchmark/benchmark.h>

#include "autodrive/collision/collision_checker.hpp"
#include "autodrive/collision/obstacle_layer.hpp"
#include "autodrive/map/map_io.hpp"
#include "autodrive/map/parking_lot.hpp"
#include "autodrive/map/tpcap.hpp"

namespace ad = autodrive;
using ad::collision::FclCollisionChecker;
using ad::collision::Footprint;

namespace {
const std::string kSource = AUTODRIVE_SOURCE_DIR;

const ad::map::OccupancyGrid& lot_grid() {
  static const ad::map::OccupancyGrid g =
      ad::map::load_map(ad::map::load_parking_lot(kSource + "/maps/parking_lot.lot.yaml").map_file);
  return g;
}

const Footprint kVan{4.569, 1.844, 1.048, 0.0};

const FclCollisionChecker& lot_checker() {
  static const FclCollisionChecker c(kVan, lot_grid(), {});
  return c;
}

// Poses in the middle of aisle 1 (free, the pre-check settles them).
void BM_FootprintCheck_FreeAisle(benchmark::State& state) {
  const auto& c = lot_checker();
  double x = 20.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(c.in_collision({x, 9.5, 0.05}));
    x = x > 40.0 ? 20.0 : x + 0.37;
  }
}
BENCHMARK(BM_FootprintCheck_FreeAisle);

// Backing into space B05 between parked cars: the pre-check cannot decide,
// FCL checks the box against the octree of occupied cells.
void BM_FootprintCheck_NearObstacle(benchmark::State& state) {
  const auto& c = lot_checker();
  const ad::map::ParkingSpace s = ad::map::load_parking_lot(kSource + "/maps/parking_lot.lot.yaml").space("B05");
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> d(-0.3, 0.3);
  std::vector<ad::Pose2> poses;
  for (int i = 0; i < 256; ++i) {
    poses.push_back({s.center.x_m + d(rng), s.center.y_m + 1.2 + 3 * d(rng), s.center.yaw_rad + 0.3 * d(rng)});
  }
  std::size_t i = 0;
  const auto before = c.stats();
  for (auto _ : state) benchmark::DoNotOptimize(c.in_collision(poses[i++ & 255]));
  const auto after = c.stats();
  state.counters["exact_share"] = static_cast<double>(after.exact - before.exact) /
                                  static_cast<double>(std::max<std::uint64_t>(1, after.queries - before.queries));
}
BENCHMARK(BM_FootprintCheck_NearObstacle);

// The exact check alone (no pre-check) against the lot's cells, anywhere in
// the lot: arg 0 = the 2D row test (the default), 1 = FCL's octree.
void BM_FootprintCheck_GridExact(benchmark::State& state) {
  ad::collision::CollisionOptions o;
  o.exact_through_fcl = state.range(0) != 0;
  const FclCollisionChecker c(kVan, lot_grid(), {}, o);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> ux(8.0, 60.0), uy(2.0, 42.0), uyaw(-3.1, 3.1);
  std::vector<ad::Pose2> poses;
  for (int i = 0; i < 256; ++i) poses.push_back({ux(rng), uy(rng), uyaw(rng)});
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(c.in_collision_exact(poses[i++ & 255]));
}
BENCHMARK(BM_FootprintCheck_GridExact)->Arg(0)->Arg(1);

// Exact check against a TPCAP case's polygons: arg 0 = the 2D test (the
// default), 1 = FCL's extruded meshes; poses within 4 m of an obstacle vertex.
void BM_FootprintCheck_PolygonsExact(benchmark::State& state, const std::string& name) {
  const auto tc = ad::map::load_tpcap(kSource + "/maps/tpcap/" + name + ".csv");
  ad::collision::CollisionOptions o;
  o.exact_through_fcl = state.range(0) != 0;
  const FclCollisionChecker c(Footprint::from_dimensions(2.8, 0.96, 0.929, 1.942), ad::map::OccupancyGrid{},
                              tc.obstacles, o);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-4.0, 4.0), uyaw(-3.1, 3.1);
  std::uniform_int_distribution<std::size_t> pick(0, tc.obstacles.size() - 1);
  std::vector<ad::Pose2> poses;
  for (int i = 0; i < 256; ++i) {
    const auto v = tc.obstacles[pick(rng)].vertices.front();
    poses.push_back({v.x_m + u(rng), v.y_m + u(rng), uyaw(rng)});
  }
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(c.in_collision_exact(poses[i++ & 255]));
}
BENCHMARK_CAPTURE(BM_FootprintCheck_PolygonsExact, Case1, std::string("Case1"))->Arg(0)->Arg(1);
BENCHMARK_CAPTURE(BM_FootprintCheck_PolygonsExact, Case19, std::string("Case19"))->Arg(0)->Arg(1);

void BM_Clearance_Lot(benchmark::State& state) {
  const auto& c = lot_checker();
  for (auto _ : state) benchmark::DoNotOptimize(c.clearance_m({30.0, 9.5, 0.1}));
}
BENCHMARK(BM_Clearance_Lot);

// Distance field of the 65 x 45 m lot, resampled to 0.1 m (650 x 450 cells).
void BM_DistanceFieldBuild_Lot(benchmark::State& state) {
  for (auto _ : state) {
    ad::collision::DistanceField f(lot_grid(), 5);
    benchmark::DoNotOptimize(f.distance_m({30.0, 9.5}));
  }
}
BENCHMARK(BM_DistanceFieldBuild_Lot)->Unit(benchmark::kMillisecond);

// One 360-degree lidar scan (720 beams, 0.5 deg) of the lot from aisle 1:
// insertion with ray clearing, then projection into the planner's grid.
void BM_ObstacleLayerUpdate_LidarScan(benchmark::State& state) {
  const auto& g = lot_grid();
  const ad::Point2 sensor{30.0, 9.5};
  std::vector<ad::Point2> hits;
  for (int i = 0; i < 720; ++i) {
    const double a = i * ad::kTwoPi / 720.0;
    double r = 0.2;
    for (; r < 30.0; r += 0.05) {  // ray cast against the static grid
      const auto c = g.cell_of({sensor.x_m + r * std::cos(a), sensor.y_m + r * std::sin(a)});
      if (g.is_obstacle(c.x, c.y)) break;
    }
    if (r < 30.0) hits.push_back({sensor.x_m + r * std::cos(a), sensor.y_m + r * std::sin(a)});
  }
  ad::collision::ObstacleLayer layer(g);
  ad::map::OccupancyGrid combined;
  double t = 0.0;
  for (auto _ : state) {
    layer.insert_scan(sensor, hits, t);
    benchmark::DoNotOptimize(layer.project(g, &combined).size());
    t += 0.1;
  }
  state.counters["points"] = static_cast<double>(hits.size());
}
BENCHMARK(BM_ObstacleLayerUpdate_LidarScan)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
