#include "autodrive/stack/planner.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "autodrive/map/map_io.hpp"
#include "autodrive/map/parking_lot.hpp"
#include "autodrive/sim/scenario.hpp"
#include "autodrive/vehicle/params.hpp"

namespace autodrive::stack {
namespace {

// A 40 x 20 m lot with a parked car's side (a wall of cells) along y = 10.
struct Lot {
  map::OccupancyGrid grid{80, 40, 0.5, {0.0, 0.0}};
  collision::Footprint body = collision::Footprint::from_dimensions(3.0, 0.9, 1.0, 2.0);
  Lot() {
    for (int x = 30; x < 40; ++x) grid.set(x, 20, map::OccupancyGrid::kOccupied);  // x in [15, 20) m
  }
};

// A straight forward path along y = y0 from x = 2 to x = 35.
Path straight(double y0) {
  std::vector<Pose2> poses;
  for (int i = 0; i <= 330; ++i) poses.push_back({2.0 + 0.1 * i, y0, 0.0});
  return Path::from_poses(poses, std::vector<Direction>(poses.size(), Direction::kForward));
}

}  // namespace

TEST(Planner, APathPastAnObstacleIsSlowWhereTheBodyComesClose) {
  Lot lot;
  const collision::FclCollisionChecker checker(lot.body, lot.grid, {});
  SafetyConfig safety;  // 0.7 m/s at contact up to the cruise speed at 0.6 m
  // The car's cells span y in [10, 10.5); the body's left side is at y0 + 1.
  const Path close = straight(10.0 - 1.0 - 0.2);  // 0.2 m from the car
  const std::vector<double> caps = close_speed_caps(close, checker, safety, 2.0);
  ASSERT_EQ(caps.size(), close.size());
  const double beside = caps[static_cast<std::size_t>((17.0 - 2.0) / 0.1)];  // the car is beside the body
  // The clearance is read from the distance field: at most 0.2 m below the truth.
  EXPECT_LE(beside, 0.7 + (2.0 - 0.7) * 0.2 / 0.6 + 1e-9);
  EXPECT_GE(beside, 0.7 + (2.0 - 0.7) * 0.0 / 0.6);
  EXPECT_NEAR(checker.clearance_bound_m(close[150].pose), checker.clearance_m(close[150].pose), 0.2);
  EXPECT_DOUBLE_EQ(caps.front(), 2.0);  // far from the car
  EXPECT_DOUBLE_EQ(caps.back(), 2.0);
  // Far from everything: no caps at all; caps off: none either.
  EXPECT_TRUE(close_speed_caps(straight(4.0), checker, safety, 2.0).empty());
  safety.close_clearance_m = 0.0;
  EXPECT_TRUE(close_speed_caps(close, checker, safety, 2.0).empty());
}

// Leaving space D13 (reverse-in, between two parked vans) for P4 in the
// soak: with the planning margin (0.3 m) there is no way out, and that search
// ran to its budget (100,000 expansions, 5-7 s) before the thin margin found
// a path in about seventy. Side by side, the wide search stops at the race's
// bound and the thin margin's path is taken; the outcome repeats exactly.
TEST(Planner, WhereThePlanningMarginLeavesNoWayOutTheThinMarginsPathComesAfterABoundedSearch) {
  const sim::Scenario sc = sim::load_scenario(std::string(AUTODRIVE_SOURCE_DIR) + "/config/scenarios/soak.yaml");
  const StackConfig config = sim::stack_config(sc);
  const map::ParkingLot lot = map::load_parking_lot(sc.lot_file);
  MarginPlanner planner(config, map::load_map(lot.map_file));
  planning::PlanRequest req;
  req.start = {40.2447, 35.0079, -1.5517};
  req.goals = space_goals(config, lot, "P4", planning::ParkingChoice::kForwardIn);
  const MarginPlanner::Outcome a = planner.plan(req);
  ASSERT_TRUE(a.result.solved()) << a.result.message;
  EXPECT_DOUBLE_EQ(a.margin_m, config.safety.blocked_margin_m);
  const long long bound =
      std::max(MarginPlanner::kRaceFloorExpansions, MarginPlanner::kRaceRatio * a.result.stats.expansions);
  EXPECT_NE(a.note.find("no path within " + std::to_string(bound) + " expansions"), std::string::npos) << a.note;
  for (int i = 0; i < 3; ++i) {
    const MarginPlanner::Outcome b = planner.plan(req);
    EXPECT_EQ(b.note, a.note);
    EXPECT_EQ(b.result.stats.expansions, a.result.stats.expansions);
    ASSERT_EQ(b.result.path.size(), a.result.path.size());
    EXPECT_EQ(b.result.path.back().pose.x_m, a.result.path.back().pose.x_m);
  }
  // From the entrance to B05, reverse-in, the planning margin has room: its path.
  // (To P4 it has none: from the entrance too the planning margin's search
  // ran to its budget, 5.8 s, where the thin margin's took 4,884 expansions.)
  req.start = lot.entrance;
  req.goals = space_goals(config, lot, "B05", planning::ParkingChoice::kReverseIn);
  const MarginPlanner::Outcome c = planner.plan(req);
  ASSERT_TRUE(c.result.solved()) << c.result.message;
  EXPECT_DOUBLE_EQ(c.margin_m, config.safety.planning_margin_m);
  EXPECT_EQ(c.note, "");
}

}  // namespace autodrive::stack
