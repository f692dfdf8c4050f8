#include "autodrive/planning/hybrid_astar.hpp"

#include <chrono>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "autodrive/core/error.hpp"
#include "autodrive/map/map_io.hpp"
#include "autodrive/map/parking_lot.hpp"
#include "autodrive/map/tpcap.hpp"
#include "autodrive/planning/config_io.hpp"
#include "autodrive/planning/reeds_shepp.hpp"

namespace autodrive::planning {
namespace {

const std::string kSource = AUTODRIVE_SOURCE_DIR;
const collision::Footprint kVan{4.569, 1.844, 1.048, 0.0};

PlannerConfig van_config() {
  PlannerConfig c;
  c.wheelbase_m = 2.472;
  c.max_steering_rad = 0.6;
  return c;
}

map::OccupancyGrid open_grid() {
  return map::OccupancyGrid(80, 80, 0.5, {0.0, 0.0});  // 40 x 40 m, no obstacles
}

struct Lot {
  map::ParkingLot lot = map::load_parking_lot(kSource + "/maps/parking_lot.lot.yaml");
  map::OccupancyGrid grid = map::load_map(lot.map_file);
};

const map::ParkingSpace& first_free(const map::ParkingLot& lot, char row) {
  for (const auto& s : lot.spaces) {
    if (!s.occupied && s.id[0] == row) return s;
  }
  throw Error("test", "no free space");
}

// Checks a solved path as a user would: exact goal, spacing, curvature,
// and every pose free of every obstacle by the exact checker.
void expect_usable(const PlanResult& r, const Pose2& goal, const HybridAStar& planner) {
  ASSERT_TRUE(r.solved()) << to_string(r.status) << ": " << r.message;
  ASSERT_GE(r.path.size(), 2u);
  EXPECT_LT(distance(r.path.back().pose, goal), 1e-6);
  EXPECT_LT(std::abs(angle_diff(r.path.back().pose.yaw_rad, goal.yaw_rad)), 1e-6);
  const PathCheck c = check_path(r.path, planner.checker(), true);
  EXPECT_TRUE(c.collision_free) << "pose " << c.first_collision;
  EXPECT_LE(c.max_spacing_m, planner.config().path_spacing_m + 1e-9);
  EXPECT_LE(c.max_curvature_1pm, std::tan(0.6) / 2.472 + 1e-9);
  for (std::size_t i = 1; i < r.path.size(); ++i) EXPECT_GE(r.path[i].s_m, r.path[i - 1].s_m);
}

TEST(HybridAStar, OnAnEmptyMapThePathIsTheReedsSheppOptimum) {
  PlannerConfig c = van_config();
  c.costs = {1.0, 0.0, 0.0, 0.0, 0.0, 1.0};  // pure length, as Reeds-Shepp
  c.heuristic_weight = 1.0;
  c.smooth = false;  // the search's own result
  HybridAStar planner(c, kVan, open_grid());
  const ReedsShepp rs(c.min_turning_radius_m());
  const std::vector<std::pair<Pose2, Pose2>> queries = {
      {{8, 20, 0}, {30, 24, M_PI / 2}}, {{10, 10, 0}, {14, 10, M_PI}}, {{20, 20, 0}, {16, 21, 0}}};
  for (const auto& [start, goal] : queries) {
    const PlanResult r = planner.plan(start, goal);
    expect_usable(r, goal, planner);
    const double step = std::sqrt(2.0) * 0.5;
    EXPECT_NEAR(r.path.length_m(), rs.distance(start, goal), step);
    EXPECT_GE(r.path.length_m(), rs.distance(start, goal) - 1e-6);
  }
}

TEST(HybridAStar, ARePlanOnTheMovePaysAGearSwitchToStartTheOtherWay) {
  // 6 m straight behind the van: reverse is the way, unless it is moving
  // forward, when reversing first costs a gear switch as well.
  PlannerConfig c = van_config();
  c.smooth = false;
  HybridAStar planner(c, kVan, open_grid());
  PlanRequest req;
  req.start = {20, 20, 0};
  req.goals = {{14, 20, 0}};
  const PlanResult still = planner.plan(req);
  expect_usable(still, req.goals[0], planner);
  EXPECT_EQ(still.path.front().direction, Direction::kReverse);
  req.moving = Direction::kReverse;
  const PlanResult reversing = planner.plan(req);
  expect_usable(reversing, req.goals[0], planner);
  EXPECT_NEAR(reversing.cost, still.cost, 1e-9);
  req.moving = Direction::kForward;
  const PlanResult forward = planner.plan(req);
  expect_usable(forward, req.goals[0], planner);
  EXPECT_GE(forward.cost, still.cost + 0.5 * c.costs.gear_switch_m);
}

TEST(HybridAStar, ParksReverseInWhenForcedAndEndsReversing) {
  Lot l;
  const PlannerConfig c = van_config();
  HybridAStar planner(c, kVan, l.grid);
  const map::ParkingSpace& space = first_free(l.lot, 'B');
  PlanRequest req;
  req.start = l.lot.entrance;
  req.goals = parking_goals(space, ParkingChoice::kReverseIn, kVan);
  const PlanResult r = planner.plan(req);
  expect_usable(r, req.goals[0], planner);
  EXPECT_NEAR(angle_diff(r.path.back().pose.yaw_rad, space.center.yaw_rad + M_PI), 0.0, 1e-6);
  EXPECT_EQ(r.path.back().direction, Direction::kReverse);
  EXPECT_GE(r.path.cusp_count(), 1u);
  // Segments: one per direction, alternating, covering the path.
  const auto segs = r.segments();
  EXPECT_EQ(segs.size(), r.path.cusp_count() + 1);
  for (std::size_t i = 1; i < segs.size(); ++i) EXPECT_NE(segs[i].front().direction, segs[i - 1].front().direction);
}

// A second try from beside the goal (the van stopped 0.1 m and 3.4 deg off):
// the plain plan is a short shuffle; with a final straight the van pulls out
// and comes back in along a segment of about that length.
TEST(HybridAStar, AFinalStraightEndsThePathWithALongMoveIntoTheGoal) {
  Lot l;
  HybridAStar planner(van_config(), kVan, l.grid);
  const map::ParkingSpace& space = first_free(l.lot, 'B');
  PlanRequest req;
  req.goals = parking_goals(space, ParkingChoice::kReverseIn, kVan);
  req.start = req.goals[0].compose({0.05, 0.1, 0.06});
  const PlanResult shuffle = planner.plan(req);
  expect_usable(shuffle, req.goals[0], planner);
  EXPECT_LT(shuffle.path.length_m(), 2.0);
  req.final_straight_m = 3.0;
  const PlanResult r = planner.plan(req);
  expect_usable(r, req.goals[0], planner);
  EXPECT_EQ(r.goal_index, 0);
  // (Out of the space and back, or back into the free space behind it and
  // forward again: at least half the straight either way.)
  EXPECT_GE(r.segments().back().length_m(), 1.5);
  EXPECT_GE(r.path.length_m(), 3.0);
  // A goal with no room for half of it ahead or behind is aimed at as it is.
  req.final_straight_m = 60.0;
  const PlanResult as_is = planner.plan(req);
  expect_usable(as_is, req.goals[0], planner);
  EXPECT_LT(as_is.path.length_m(), 2.0);
}

TEST(HybridAStar, SmoothingKeepsEndsCuspsAndLimits) {
  Lot l;
  HybridAStar planner(van_config(), kVan, l.grid);
  PlanRequest req;
  req.start = l.lot.entrance;
  req.goals = parking_goals(first_free(l.lot, 'B'), ParkingChoice::kReverseIn, kVan);
  const PlanResult r = planner.plan(req);
  expect_usable(r, req.goals[0], planner);  // collision-free, curvature and spacing within limits
  ASSERT_GE(r.stats.smoothed_segments, 1);
  EXPECT_EQ(r.path.cusp_count(), r.raw_path.cusp_count());
  EXPECT_EQ(distance(r.path.front().pose, r.raw_path.front().pose), 0.0);
  EXPECT_EQ(distance(r.path.back().pose, r.raw_path.back().pose), 0.0);
  // The search's path switches between full lock and straight; the smoothed
  // one changes its steering less in total.
  auto total_steering_change = [](const Path& p) {
    double t = 0.0;
    for (std::size_t i = 1; i < p.size(); ++i) t += std::abs(p[i].curvature_1pm - p[i - 1].curvature_1pm);
    return t;
  };
  EXPECT_LT(total_steering_change(r.path), total_steering_change(r.raw_path));
}

TEST(HybridAStar, ASteeringReserveKeepsThePathOffFullLock) {
  Lot l;
  PlannerConfig c = van_config();
  c.steering_reserve = 0.1;
  HybridAStar planner(c, kVan, l.grid);
  PlanRequest req;
  req.start = l.lot.entrance;
  req.goals = parking_goals(first_free(l.lot, 'B'), ParkingChoice::kReverseIn, kVan);
  const PlanResult r = planner.plan(req);
  expect_usable(r, req.goals[0], planner);
  const double kappa_path = std::tan(0.9 * 0.6) / 2.472;
  EXPECT_LE(check_path(r.path, planner.checker(), false).max_curvature_1pm, kappa_path + 1e-6);
  EXPECT_NEAR(c.min_turning_radius_m(), 1.0 / kappa_path, 1e-9);
  c.steering_reserve = 0.6;
  EXPECT_THROW(c.validate(), Error);
}

TEST(HybridAStar, AutoParkingPicksOneOfBothDirections) {
  Lot l;
  HybridAStar planner(van_config(), kVan, l.grid);
  const map::ParkingSpace& space = first_free(l.lot, 'C');
  PlanRequest req;
  req.start = l.lot.entrance;
  req.goals = parking_goals(space, ParkingChoice::kAuto, kVan);
  ASSERT_EQ(req.goals.size(), 2u);
  const PlanResult r = planner.plan(req);
  ASSERT_TRUE(r.solved()) << r.message;
  ASSERT_TRUE(r.goal_index == 0 || r.goal_index == 1);
  expect_usable(r, req.goals[static_cast<std::size_t>(r.goal_index)], planner);

  const map::ParkingSpace* taken = nullptr;
  for (const auto& s : l.lot.spaces) {
    if (s.occupied) taken = &s;
  }
  ASSERT_NE(taken, nullptr);
  EXPECT_THROW(parking_goals(*taken, ParkingChoice::kAuto, kVan), Error);
}

TEST(HybridAStar, AnEnclosedGoalIsNoPathWithoutSearching) {
  map::OccupancyGrid g = open_grid();
  for (int i = 40; i <= 70; ++i) {  // a closed box [20, 35] x [20, 35] m
    for (int w : {40, 70}) {
      g.set(i, w, map::OccupancyGrid::kOccupied);
      g.set(w, i, map::OccupancyGrid::kOccupied);
    }
  }
  HybridAStar planner(van_config(), kVan, g);
  const PlanResult r = planner.plan({5, 5, 0}, {27, 27, 0});
  EXPECT_EQ(r.status, PlanStatus::kNoPath);
  EXPECT_EQ(r.stats.expansions, 0);
  EXPECT_NE(r.message.find("corridor"), std::string::npos) << r.message;
}

TEST(HybridAStar, BadStartsAndGoalsAreOutcomesWithMessages) {
  Lot l;
  HybridAStar planner(van_config(), kVan, l.grid);
  const Pose2 ok = l.lot.entrance;
  const map::ParkingSpace* taken = nullptr;
  for (const auto& s : l.lot.spaces) {
    if (s.occupied) taken = &s;
  }
  const Pose2 in_car = map::parking_goal(*taken, map::ParkingDirection::kForwardIn, kVan.rear_axle_to_center_m());

  PlanResult r = planner.plan(ok, in_car);
  EXPECT_EQ(r.status, PlanStatus::kInvalidGoal);
  EXPECT_NE(r.message.find("collides"), std::string::npos) << r.message;
  r = planner.plan(ok, {500.0, 10.0, 0.0});
  EXPECT_EQ(r.status, PlanStatus::kInvalidGoal);
  EXPECT_NE(r.message.find("outside the map"), std::string::npos) << r.message;
  r = planner.plan({std::nan(""), 9.5, 0.0}, ok);
  EXPECT_EQ(r.status, PlanStatus::kInvalidStart);
  EXPECT_NE(r.message.find("not finite"), std::string::npos) << r.message;
  r = planner.plan(in_car, ok);
  EXPECT_EQ(r.status, PlanStatus::kInvalidStart);
  PlanRequest none;
  none.start = ok;
  EXPECT_EQ(planner.plan(none).status, PlanStatus::kInvalidGoal);
  // One bad candidate among good ones is skipped and reported.
  PlanRequest mixed;
  mixed.start = ok;
  mixed.goals = {in_car, parking_goals(first_free(l.lot, 'A'), ParkingChoice::kForwardIn, kVan)[0]};
  r = planner.plan(mixed);
  ASSERT_TRUE(r.solved()) << r.message;
  EXPECT_EQ(r.goal_index, 1);
  EXPECT_NE(r.message.find("goal 0"), std::string::npos) << r.message;
}

TEST(HybridAStar, ReplansAroundAnObstacleThatAppearsOnThePath) {
  Lot l;
  HybridAStar planner(van_config(), kVan, l.grid);
  const Pose2 goal = parking_goals(first_free(l.lot, 'B'), ParkingChoice::kForwardIn, kVan)[0];
  const Pose2 start{7.0, 9.5, 0.0};
  const PlanResult first = planner.plan(start, goal);
  ASSERT_TRUE(first.solved()) << first.message;

  // A 1.5 x 1.5 m box appears on the path, half way along.
  const PathPoint hit = first.path.interpolate(first.path.length_m() / 2.0);
  map::OccupancyGrid g = l.grid;
  std::vector<map::CellIndex> changed;
  const map::CellIndex c = g.cell_of(hit.pose.position());
  for (int dx = -1; dx <= 1; ++dx) {
    for (int dy = -1; dy <= 1; ++dy) {
      g.set(c.x + dx, c.y + dy, map::OccupancyGrid::kOccupied);
      changed.push_back({c.x + dx, c.y + dy});
    }
  }
  planner.update_grid(g, changed);
  EXPECT_FALSE(check_path(first.path, planner.checker()).collision_free);

  const Pose2 now = first.path.interpolate(first.path.length_m() / 8.0).pose;
  ASSERT_FALSE(planner.checker().in_collision(now));
  const PlanResult again = planner.plan(now, goal);
  expect_usable(again, goal, planner);
  EXPECT_TRUE(again.stats.heuristic_reused);  // only obstacles were added
  EXPECT_EQ(again.stats.heuristic_time_ms, 0.0) << "reused, so not computed again";
  EXPECT_FALSE(first.stats.heuristic_reused);

  // Removing the box again invalidates the cached heuristic: computed anew.
  for (const auto& cell : changed) g.set(cell.x, cell.y, map::OccupancyGrid::kFree);
  planner.update_grid(g, changed);
  const PlanResult third = planner.plan(now, goal);
  EXPECT_FALSE(third.stats.heuristic_reused);
  EXPECT_GT(third.stats.heuristic_time_ms, 0.0);
}

TEST(HybridAStar, IsDeterministic) {
  Lot l;
  const Pose2 goal = parking_goals(first_free(l.lot, 'D'), ParkingChoice::kReverseIn, kVan)[0];
  HybridAStar a(van_config(), kVan, l.grid), b(van_config(), kVan, l.grid);
  const PlanResult ra = a.plan(l.lot.entrance, goal), rb = b.plan(l.lot.entrance, goal),
                   ra2 = a.plan(l.lot.entrance, goal);
  ASSERT_TRUE(ra.solved());
  for (const PlanResult* r : {&rb, &ra2}) {
    ASSERT_EQ(r->path.size(), ra.path.size());
    EXPECT_EQ(r->stats.expansions, ra.stats.expansions);
    for (std::size_t i = 0; i < ra.path.size(); ++i) {
      EXPECT_EQ(r->path[i].pose.x_m, ra.path[i].pose.x_m);
      EXPECT_EQ(r->path[i].pose.y_m, ra.path[i].pose.y_m);
      EXPECT_EQ(r->path[i].pose.yaw_rad, ra.path[i].pose.yaw_rad);
    }
  }
}

TEST(HybridAStar, BudgetsAndCancellationStopTheSearch) {
  // Without its pull-out manoeuvres (escape_trigger_m 0) case 7's slot is
  // out of the search's reach: the search runs until a budget stops it.
  const map::TpcapCase tc = map::load_tpcap(kSource + "/maps/tpcap/Case7.csv");
  using V = map::TpcapVehicle;
  const auto fp =
      collision::Footprint::from_dimensions(V::kWheelbaseM, V::kFrontOverhangM, V::kRearOverhangM, V::kWidthM);
  PlannerConfig c;
  c.wheelbase_m = V::kWheelbaseM;
  c.max_steering_rad = 0.7;
  c.xy_resolution_m = 0.25;
  c.escape_trigger_m = 0.0;
  HybridAStar planner(c, fp, map::OccupancyGrid(), tc.obstacles);
  PlanRequest req;
  req.start = tc.start;
  req.goals = {tc.goal};
  req.max_time_ms = 50.0;
  const auto t0 = std::chrono::steady_clock::now();
  PlanResult r = planner.plan(req);
  const double wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(r.status, PlanStatus::kTimeout);
  EXPECT_LT(wall_ms, 2000.0);  // stops: generous for sanitizer builds, not a speed test
  int polls = 0;
  req.max_time_ms = -1.0;
  req.cancel = [&polls] { return ++polls >= 3; };
  r = planner.plan(req);
  EXPECT_EQ(r.status, PlanStatus::kCancelled);
  EXPECT_EQ(polls, 3);
}

// TPCAP cases the planner was not tuned on, checked by the exact polygon
// test of map/ (independent of the checker's own 2D and FCL tests) at every
// output pose. Time is the benchmark's business: no budget here.
TEST(HybridAStar, SolvesTpcapCasesExactlyAndCollisionFree) {
  using V = map::TpcapVehicle;
  const auto fp =
      collision::Footprint::from_dimensions(V::kWheelbaseM, V::kFrontOverhangM, V::kRearOverhangM, V::kWidthM);
  // Case 7: a parallel slot 0.46 m longer than the car, reached through the
  // pull-out manoeuvres of a hemmed-in goal (many cusps). Case 19: the van
  // reverses a 35 m aisle into a fan of angled slots (~12,700 expansions).
  for (const char* name : {"Case1", "Case4", "Case7", "Case12", "Case18", "Case19"}) {
    const map::TpcapCase tc = map::load_tpcap(kSource + "/maps/tpcap/" + name + ".csv");
    PlannerConfig c;
    c.wheelbase_m = V::kWheelbaseM;
    c.max_steering_rad = 0.7;
    c.xy_resolution_m = 0.25;
    c.max_time_ms = 1e6;  // the expansion limit ends a search
    HybridAStar planner(c, fp, map::OccupancyGrid(), tc.obstacles);
    const PlanResult r = planner.plan(tc.start, tc.goal);
    ASSERT_TRUE(r.solved()) << name << ": " << r.message;
    if (std::string(name) == "Case7") {
      EXPECT_GE(r.path.cusp_count(), 5u);
    }
    EXPECT_LT(distance(r.path.back().pose, tc.goal), 0.05) << name;
    EXPECT_LT(std::abs(angle_diff(r.path.back().pose.yaw_rad, tc.goal.yaw_rad)), M_PI / 180) << name;
    for (std::size_t i = 0; i < r.path.size(); ++i) {
      const map::Polygon body = fp.polygon(r.path[i].pose);
      for (const auto& ob : tc.obstacles) ASSERT_FALSE(map::polygons_intersect(body, ob)) << name << " pose " << i;
    }
  }
}

TEST(PlannerConfig, RejectsBadValuesNamingTheField) {
  PlannerConfig c;
  c.steering_samples = 4;
  try {
    c.validate();
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("steering_samples"), std::string::npos);
  }
  c = PlannerConfig{};
  c.path_spacing_m = 0.5;
  EXPECT_THROW(c.validate(), Error);
  c = PlannerConfig{};
  c.costs.reverse_factor = std::nan("");
  EXPECT_THROW(c.validate(), Error);
  EXPECT_THROW(HybridAStar(c, kVan, map::OccupancyGrid(), {}), Error);
}

TEST(PlannerConfig, LoadsTheShippedFileAndRejectsUnknownFields) {
  const PlannerConfig c = load_planner_config(kSource + "/config/planner.yaml");
  EXPECT_EQ(c.heading_bins, 72);
  EXPECT_EQ(c.steering_samples, 3);
  try {
    parse_planner_config("heading_bins: 72\ncosts:\n  reverse_penalty: 2\n", "mine.yaml");
    FAIL();
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("mine.yaml"), std::string::npos) << m;
    EXPECT_NE(m.find("costs.reverse_penalty"), std::string::npos) << m;
    EXPECT_NE(m.find("line 3"), std::string::npos) << m;
  }
  EXPECT_THROW(parse_planner_config("heading_bins: many\n", "x.yaml"), Error);
}

}  // namespace
}  // namespace autodrive::planning
