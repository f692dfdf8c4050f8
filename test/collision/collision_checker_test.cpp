#include "autodrive/collision/collision_checker.hpp"

#include <filesystem>
#include <random>

#include <gtest/gtest.h>

#include "autodrive/core/error.hpp"
#include "autodrive/map/map_io.hpp"
#include "autodrive/map/parking_lot.hpp"
#include "autodrive/map/tpcap.hpp"

namespace autodrive::collision {
namespace {

// 4 x 2 m footprint with the rear axle 1 m from the rear: at (x, y, 0) it
// covers [x - 1, x + 3] x [y - 1, y + 1].
const Footprint kBox{4.0, 2.0, 1.0, 0.0};
// The obstacle: the square [5, 7] x [-1, 1].
const map::Polygon kObstacle{{{5, -1}, {7, -1}, {7, 1}, {5, 1}}};

map::OccupancyGrid grid_with_obstacle_cells() {
  map::OccupancyGrid g(40, 40, 0.5, {-10.0, -10.0});
  for (int iy = 18; iy < 22; ++iy) {
    for (int ix = 30; ix < 34; ++ix) g.set(ix, iy, map::OccupancyGrid::kOccupied);
  }
  return g;
}

struct Probe {
  Pose2 pose;
  bool collision;
  double clearance_m;  // expected when free
};

// Hand-computed: touching, 1 cm away, rotated a quarter turn, rotated 45 deg.
std::vector<Probe> probes() {
  const double c45 = 2.0 * std::sqrt(2.0);  // x reach of the front-right corner at 45 deg
  return {
      {{2.0, 0.0, 0.0}, true, 0.0},     // front face on the obstacle's face
      {{1.99, 0.0, 0.0}, false, 0.01},  // 1 cm short
      {{1.0, 0.0, 0.0}, false, 1.0},
      {{6.0, -4.0, kPi / 2}, true, 0.0},  // nose up against the bottom face
      {{6.0, -4.01, kPi / 2}, false, 0.01},
      {{5.0 - c45 - 0.01, -std::sqrt(2.0), kPi / 4}, false, 0.01},  // corner 1 cm from the face
      {{5.0 - c45 + 0.001, -std::sqrt(2.0), kPi / 4}, true, 0.0},   // corner 1 mm in
      {{6.0, 0.0, 0.3}, true, 0.0},                                 // deep inside
  };
}

void check_probes(const FclCollisionChecker& checker, const char* world) {
  for (const Probe& p : probes()) {
    EXPECT_EQ(checker.in_collision_exact(p.pose), p.collision)
        << world << " pose " << p.pose.x_m << ", " << p.pose.y_m << ", " << p.pose.yaw_rad;
    EXPECT_EQ(checker.in_collision(p.pose), p.collision) << world;
    const double expected = p.collision ? 0.0 : p.clearance_m;
    EXPECT_NEAR(checker.clearance_m(p.pose), expected, 1e-4) << world << " " << p.pose.x_m;
  }
}

}  // namespace

TEST(FclCollisionChecker, HandComputedCasesAgainstAPolygon) {
  for (bool fcl : {false, true}) {
    CollisionOptions o;
    o.exact_through_fcl = fcl;
    const FclCollisionChecker checker(kBox, map::OccupancyGrid{}, {kObstacle}, o);
    check_probes(checker, fcl ? "polygon (FCL mesh)" : "polygon (2D test)");
    // A footprint entirely inside a large obstacle crosses no edge: still a collision.
    const FclCollisionChecker big(kBox, map::OccupancyGrid{}, {map::Polygon::rectangle({0, 0, 0}, 50, 50)}, o);
    EXPECT_TRUE(big.in_collision({0, 0, 0.2})) << fcl;
  }
}

TEST(FclCollisionChecker, The2dPolygonTestAgreesWithFclOnEveryTpcapCase) {
  // Random poses near each case's obstacles (a third or more of them in
  // contact): the planner's default 2D test and FCL's meshes must agree.
  const Footprint f = Footprint::from_dimensions(map::TpcapVehicle::kWheelbaseM, map::TpcapVehicle::kFrontOverhangM,
                                                 map::TpcapVehicle::kRearOverhangM, map::TpcapVehicle::kWidthM);
  CollisionOptions through_fcl;
  through_fcl.exact_through_fcl = true;
  int cases = 0, contacts = 0, poses = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(AUTODRIVE_SOURCE_DIR) + "/maps/tpcap")) {
    if (e.path().extension() != ".csv") continue;
    const map::TpcapCase c = map::load_tpcap(e.path().string());
    const FclCollisionChecker fast(f, map::OccupancyGrid{}, c.obstacles);
    const FclCollisionChecker ref(f, map::OccupancyGrid{}, c.obstacles, through_fcl);
    std::mt19937 rng(static_cast<unsigned>(100 + cases));
    std::uniform_real_distribution<double> u(-4.0, 4.0), uyaw(-kPi, kPi);
    std::uniform_int_distribution<std::size_t> pick(0, c.obstacles.size() - 1);
    for (int i = 0; i < 400; ++i) {
      const Point2 v = c.obstacles[pick(rng)].vertices.front();
      const Pose2 p{v.x_m + u(rng), v.y_m + u(rng), uyaw(rng)};
      const bool expected = ref.in_collision_exact(p);
      ASSERT_EQ(fast.in_collision_exact(p), expected)
          << c.name << " pose " << p.x_m << ", " << p.y_m << ", " << p.yaw_rad;
      contacts += expected;
      ++poses;
    }
    ++cases;
  }
  EXPECT_EQ(cases, 15);
  EXPECT_GT(contacts, poses / 3);
  EXPECT_LT(contacts, poses);
}

TEST(FclCollisionChecker, HandComputedCasesAgainstGridCells) {
  for (bool fcl : {false, true}) {
    CollisionOptions o;
    o.exact_through_fcl = fcl;
    const FclCollisionChecker checker(kBox, grid_with_obstacle_cells(), {}, o);
    check_probes(checker, fcl ? "grid (FCL octree)" : "grid (2D rows)");
  }
}

TEST(FclCollisionChecker, The2dGridTestAgreesWithFclsOctreeOnTheLot) {
  // Random poses in the shipped lot (walls, parked cars, unknown cells
  // outside), with and without unknown-as-obstacle and a safety margin.
  const auto lot = map::load_parking_lot(std::string(AUTODRIVE_SOURCE_DIR) + "/maps/parking_lot.lot.yaml");
  map::OccupancyGrid grid = map::load_map(lot.map_file);
  for (int iy = 40; iy < 50; ++iy) {
    for (int ix = 60; ix < 64; ++ix) grid.set(ix, iy, map::OccupancyGrid::kUnknown);
  }
  for (bool unknown : {true, false}) {
    for (double margin : {0.0, 0.3}) {
      CollisionOptions o;
      o.unknown_is_obstacle = unknown;
      const Footprint f{4.569, 1.844, 1.048, margin};
      const FclCollisionChecker fast(f, grid, {}, o);
      o.exact_through_fcl = true;
      const FclCollisionChecker ref(f, grid, {}, o);
      std::mt19937 rng(7);
      std::uniform_real_distribution<double> ux(0.0, 65.0), uy(0.0, 45.0), uyaw(-kPi, kPi);
      int contacts = 0;
      const int n = 5000;
      for (int i = 0; i < n; ++i) {
        const Pose2 p{ux(rng), uy(rng), uyaw(rng)};
        const bool expected = ref.in_collision_exact(p);
        ASSERT_EQ(fast.in_collision_exact(p), expected) << "pose " << p.x_m << ", " << p.y_m << ", " << p.yaw_rad;
        contacts += expected;
      }
      EXPECT_GT(contacts, n / 5);
      EXPECT_LT(contacts, n - n / 5);
    }
  }
}

TEST(FclCollisionChecker, LeavingTheMapIsACollision) {
  const FclCollisionChecker checker(kBox, grid_with_obstacle_cells(), {});
  EXPECT_FALSE(checker.in_collision({-8.9, 0.0, 0.0}));  // rear at -9.9
  EXPECT_TRUE(checker.in_collision({-9.1, 0.0, 0.0}));   // rear at -10.1
  EXPECT_NEAR(checker.clearance_m({-8.9, 0.0, 0.0}), 0.1, 1e-9);
  EXPECT_TRUE(checker.in_collision({std::nan(""), 0.0, 0.0}));
}

TEST(FclCollisionChecker, SafetyMarginInflatesTheFootprint) {
  Footprint inflated = kBox;
  inflated.margin_m = 0.2;
  const FclCollisionChecker checker(inflated, map::OccupancyGrid{}, {kObstacle});
  EXPECT_TRUE(checker.in_collision({1.85, 0.0, 0.0}));
  EXPECT_FALSE(checker.in_collision({1.75, 0.0, 0.0}));
  EXPECT_NEAR(checker.clearance_m({1.75, 0.0, 0.0}), 0.05, 1e-4);
}

TEST(FclCollisionChecker, PrecheckNeverSaysFreeWhereTheExactCheckFindsACollision) {
  // Property test over random poses in the shipped parking lot, with and
  // without a safety margin.
  const auto lot = map::load_parking_lot(std::string(AUTODRIVE_SOURCE_DIR) + "/maps/parking_lot.lot.yaml");
  const map::OccupancyGrid grid = map::load_map(lot.map_file);
  for (double margin : {0.0, 0.3}) {
    const FclCollisionChecker checker(Footprint{4.569, 1.844, 1.048, margin}, grid, {});
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> ux(0.0, 65.0), uy(0.0, 45.0), uyaw(-kPi, kPi);
    int free_by_precheck = 0, collisions = 0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
      const Pose2 p{ux(rng), uy(rng), uyaw(rng)};
      const bool exact = checker.in_collision_exact(p);
      collisions += exact;
      if (checker.precheck_free(p)) {
        ++free_by_precheck;
        ASSERT_FALSE(exact) << "pre-check said free at " << p.x_m << ", " << p.y_m << ", " << p.yaw_rad;
      }
    }
    // The pre-check must also be useful: it settles a good share of the free poses.
    EXPECT_GT(free_by_precheck, (n - collisions) / 3) << "margin " << margin;
  }
}

TEST(FclCollisionChecker, ClearanceAgreesWithAnIndependentPolygonDistance) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-3.0, 3.0), uyaw(-kPi, kPi);
  const map::Polygon tri{{{4, -2}, {8, 0}, {4, 3}}};
  const FclCollisionChecker checker(kBox, map::OccupancyGrid{}, {kObstacle, tri});
  for (int i = 0; i < 300; ++i) {
    const Pose2 p{u(rng) - 2.0, 3.0 * u(rng), uyaw(rng)};
    const map::Polygon fp = kBox.polygon(p);
    const double truth = std::min(map::polygon_distance(fp, kObstacle), map::polygon_distance(fp, tri));
    EXPECT_EQ(checker.in_collision(p), truth == 0.0) << i;
    EXPECT_NEAR(checker.clearance_m(p), truth, 1e-6) << i;
  }
}

TEST(FclCollisionChecker, EveryTpcapStartAndGoalIsCollisionFree) {
  const Footprint f = Footprint::from_dimensions(map::TpcapVehicle::kWheelbaseM, map::TpcapVehicle::kFrontOverhangM,
                                                 map::TpcapVehicle::kRearOverhangM, map::TpcapVehicle::kWidthM);
  int cases = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(AUTODRIVE_SOURCE_DIR) + "/maps/tpcap")) {
    if (e.path().extension() != ".csv") continue;
    const map::TpcapCase c = map::load_tpcap(e.path().string());
    const FclCollisionChecker checker(f, map::OccupancyGrid{}, c.obstacles);
    for (const Pose2& p : {c.start, c.goal}) {
      EXPECT_FALSE(checker.in_collision(p)) << c.name;
      for (const map::Polygon& o : c.obstacles) EXPECT_FALSE(map::polygons_intersect(f.polygon(p), o)) << c.name;
      EXPECT_GT(checker.clearance_m(p), 0.0) << c.name;
    }
    ++cases;
  }
  EXPECT_EQ(cases, 15);
}

TEST(FclCollisionChecker, RejectsBadOptionsAndPolygons) {
  CollisionOptions o;
  o.covering_circles = 0;
  EXPECT_THROW(FclCollisionChecker(kBox, map::OccupancyGrid{}, {kObstacle}, o), Error);
  EXPECT_THROW(FclCollisionChecker(kBox, map::OccupancyGrid{}, {map::Polygon{{{0, 0}, {1, 1}}}}), Error);
  EXPECT_THROW(FclCollisionChecker(Footprint{0.0, 2.0, 1.0, 0.0}, map::OccupancyGrid{}, {kObstacle}), Error);
}

}  // namespace autodrive::collision
