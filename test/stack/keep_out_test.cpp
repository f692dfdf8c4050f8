// The stack's planner on the shipped lot keeps to the aisles: over every free
// space, forward-in and reverse-in, from the entrance, no pose of the path
// puts the van's wheelbase centre in another space, and the van's body enters
// no other space deeper than the lot's neighbour_mouth_m from its mouth.
// Checked with polygons of their own (the spaces' rectangles, the body's
// outline clipped to them), not with the planner's grid.

#include "autodrive/map/keep_out.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "autodrive/map/map_io.hpp"
#include "autodrive/map/parking_lot.hpp"
#include "autodrive/sim/scenario.hpp"
#include "autodrive/stack/planner.hpp"

namespace autodrive::stack {
namespace {

// Sutherland-Hodgman: `subject` clipped to the convex polygon `clip`.
std::vector<Point2> clip_convex(std::vector<Point2> subject, const std::vector<Point2>& clip) {
  double area = 0.0;
  for (std::size_t i = 0; i < clip.size(); ++i) {
    const Point2 a = clip[i], b = clip[(i + 1) % clip.size()];
    area += a.x_m * b.y_m - b.x_m * a.y_m;
  }
  const double orient = area > 0.0 ? 1.0 : -1.0;
  for (std::size_t i = 0; i < clip.size() && !subject.empty(); ++i) {
    const Point2 a = clip[i], b = clip[(i + 1) % clip.size()];
    auto side = [&](Point2 p) {
      return orient * ((b.x_m - a.x_m) * (p.y_m - a.y_m) - (b.y_m - a.y_m) * (p.x_m - a.x_m));
    };
    std::vector<Point2> out;
    for (std::size_t k = 0; k < subject.size(); ++k) {
      const Point2 p = subject[k], q = subject[(k + 1) % subject.size()];
      const double sp = side(p), sq = side(q);
      if (sp >= 0.0) out.push_back(p);
      if ((sp >= 0.0) != (sq >= 0.0)) {
        const double t = sp / (sp - sq);
        out.push_back({p.x_m + t * (q.x_m - p.x_m), p.y_m + t * (q.y_m - p.y_m)});
      }
    }
    subject = std::move(out);
  }
  return subject;
}

struct Crossing {
  int centre_in_other_space{0};  ///< poses with the wheelbase centre inside another space
  double deepest_m{0.0};         ///< deepest the body reaches into another space from its mouth
  std::string where;
};

Crossing crossings(const map::ParkingLot& lot, const Path& path, const collision::Footprint& body, double wheelbase_m,
                   const std::vector<std::string>& own) {
  Crossing c;
  for (const PathPoint& p : path.points()) {
    const Point2 centre = p.pose.transform({0.5 * wheelbase_m, 0.0});
    const std::vector<Point2> outline = body.polygon(p.pose).vertices;
    for (const map::ParkingSpace& s : lot.spaces) {
      if (std::find(own.begin(), own.end(), s.id) != own.end()) continue;
      const map::Polygon rect = s.outline();
      if (rect.signed_distance(centre) < -1e-9) {
        ++c.centre_in_other_space;
        c.where = s.id + " (centre)";
      }
      const std::vector<Point2> inside = clip_convex(outline, rect.vertices);
      const map::SpaceMouth mouth = map::space_mouth(lot, s);
      for (const Point2& q : inside) {
        const double d = map::depth_from_mouth(mouth, q);
        if (d > c.deepest_m) {
          c.deepest_m = d;
          c.where = s.id;
        }
      }
    }
  }
  return c;
}

// The shipped lot with `rule`, and planners of the stack's config on it.
struct Shipped {
  sim::Scenario sc = sim::load_scenario(std::string(AUTODRIVE_SOURCE_DIR) + "/config/scenarios/reverse_parking.yaml");
  StackConfig config = sim::stack_config(sc);
  map::ParkingLot lot = map::load_parking_lot(sc.lot_file);
  collision::Footprint body = van_footprint(config.vehicle);
  explicit Shipped(map::SpaceCrossing rule) { lot.space_crossing = rule; }
  MarginPlanner planner(const map::OccupancyGrid& grid) const {
    MarginPlannerOptions options;
    options.lot = lot;
    return MarginPlanner(config, grid, options);
  }
  MarginPlanner planner() const { return planner(map::load_map(lot.map_file)); }
  planning::PlanRequest from_entrance(const std::string& space, planning::ParkingChoice dir) const {
    planning::PlanRequest req;
    req.start = lot.entrance;
    req.goals = space_goals(config, lot, space, dir);
    return req;
  }
  /// `own`: the target and the spaces the van may use (where it stands).
  Crossing crossings_of(const Path& path, const std::vector<std::string>& own) const {
    return crossings(lot, path, body, config.vehicle.geometry.wheelbase_m, own);
  }
};

}  // namespace

TEST(KeepOut, OnEveryQueryOfTheLotTheVanKeepsToTheAislesAndOutOfOtherSpaces) {
  const Shipped w(map::SpaceCrossing::kForbid);  // the shipped lot allows crossing
  MarginPlanner planner = w.planner();
  int queries = 0, solved = 0;
  double deepest = 0.0;
  std::vector<double> times;
  for (const map::ParkingSpace& s : w.lot.spaces) {
    if (s.occupied) continue;
    for (const auto dir : {planning::ParkingChoice::kForwardIn, planning::ParkingChoice::kReverseIn}) {
      ++queries;
      const MarginPlanner::Outcome o = planner.plan(w.from_entrance(s.id, dir));
      const std::string q = s.id + (dir == planning::ParkingChoice::kForwardIn ? " forward" : " reverse");
      EXPECT_TRUE(o.result.solved()) << q << ": " << o.result.message;
      if (!o.result.solved()) continue;
      ++solved;
      times.push_back(o.time_ms);
      const Crossing c = w.crossings_of(o.result.path, {s.id});
      EXPECT_EQ(c.centre_in_other_space, 0) << q << ": the wheelbase centre in " << c.where;
      EXPECT_LE(c.deepest_m, w.lot.neighbour_mouth_m + 1e-6) << q << ": " << c.deepest_m << " m into " << c.where;
      deepest = std::max(deepest, c.deepest_m);
    }
  }
  EXPECT_EQ(queries, 88);
  std::sort(times.begin(), times.end());
  std::printf(
      "keep-out: %d of %d queries solved; deepest into a neighbour %.3f m (limit %.2f m); plan median %.1f ms\n",
      solved, queries, deepest, w.lot.neighbour_mouth_m, times.empty() ? 0.0 : times[times.size() / 2]);
}

// The same queries with space_crossing: allow are the planner as it was: many
// of its paths cut across rows of spaces (the check above must be able to fail).
TEST(KeepOut, WithCrossingAllowedPathsCutThroughSpaces) {
  const Shipped w(map::SpaceCrossing::kAllow);
  MarginPlanner planner = w.planner();
  int crossing = 0;
  for (const std::string id : {"C11", "C08", "C09"}) {
    const MarginPlanner::Outcome o = planner.plan(w.from_entrance(id, planning::ParkingChoice::kForwardIn));
    ASSERT_TRUE(o.result.solved()) << id << ": " << o.result.message;
    if (w.crossings_of(o.result.path, {id}).centre_in_other_space > 0) ++crossing;
  }
  EXPECT_GE(crossing, 2);
}

// Both connectors walled off between the rows: from the entrance, aisle 2 is
// reachable only across rows B and C. forbid: no plan, and the planner says
// why (the stack then waits for the aisle to clear); cost: the way through
// the spaces, noted; allow: the same way, silently.
TEST(KeepOut, WhenTheOnlyWayCrossesOtherSpacesThePlannerSaysSoOrPaysForIt) {
  map::OccupancyGrid grid = map::load_map(Shipped(map::SpaceCrossing::kAllow).lot.map_file);
  for (const double x0 : {6.0, 57.0}) {  // the west and east connectors, at y = 20 m
    for (double x = x0; x < x0 + 8.0; x += 0.25) {
      const map::CellIndex c = grid.cell_of({x, 20.0});
      grid.set(c.x, c.y, map::OccupancyGrid::kOccupied);
    }
  }
  auto plan_with = [&](map::SpaceCrossing rule) {
    const Shipped w(rule);
    MarginPlanner planner = w.planner(grid);
    return planner.plan(w.from_entrance("C11", planning::ParkingChoice::kReverseIn));
  };
  const MarginPlanner::Outcome forbid = plan_with(map::SpaceCrossing::kForbid);
  EXPECT_EQ(forbid.result.status, planning::PlanStatus::kNoPath);
  EXPECT_EQ(forbid.result.message.rfind(MarginPlanner::kBlockedBySpaces, 0), 0u) << forbid.result.message;
  EXPECT_NE(forbid.result.message.find("crosses B"), std::string::npos) << forbid.result.message;
  const MarginPlanner::Outcome cost = plan_with(map::SpaceCrossing::kCost);
  ASSERT_TRUE(cost.result.solved()) << cost.result.message;
  EXPECT_NE(cost.note.find("through spaces"), std::string::npos) << cost.note;
  const MarginPlanner::Outcome allow = plan_with(map::SpaceCrossing::kAllow);
  ASSERT_TRUE(allow.result.solved()) << allow.result.message;
  EXPECT_EQ(allow.note.find("through spaces"), std::string::npos) << allow.note;
  std::printf("walled connectors: forbid '%s'; cost %.1f m; allow %.1f m\n", forbid.result.message.c_str(),
              cost.result.path.length_m(), allow.result.path.length_m());
}

// With cost, a crossing is taken only where it saves more than it costs: on
// the open lot, C11 (41 m through B11, 53 m along the aisles) is reached
// along the aisles at 10 per metre.
TEST(KeepOut, AtACostPerMetreTheAislesWinWhereTheDetourIsShort) {
  const Shipped w(map::SpaceCrossing::kCost);
  MarginPlanner planner = w.planner();
  const MarginPlanner::Outcome o = planner.plan(w.from_entrance("C11", planning::ParkingChoice::kAuto));
  ASSERT_TRUE(o.result.solved()) << o.result.message;
  const Crossing c = w.crossings_of(o.result.path, {"C11"});
  EXPECT_EQ(c.centre_in_other_space, 0) << c.where;
  EXPECT_EQ(o.note.find("through spaces"), std::string::npos) << o.note;
}

// Parked reverse-in in P2 with 0.7 m to each neighbour, every first move of
// the lattice reaches a neighbour's zone: the van leaves over the
// neighbours' ends, and then keeps to the aisles.
TEST(KeepOut, AVanHemmedInABayLeavesOverItsNeighboursEnds) {
  const Shipped w(map::SpaceCrossing::kForbid);
  MarginPlanner planner = w.planner();
  planning::PlanRequest req;
  req.start = {24.242, 43.293, -3.1038};  // where a soak leg ended in P2
  req.goals = space_goals(w.config, w.lot, "A10", planning::ParkingChoice::kForwardIn);
  const MarginPlanner::Outcome o = planner.plan(req);
  ASSERT_TRUE(o.result.solved()) << o.result.message << o.note;
  EXPECT_NE(o.note.find("leaving over the neighbours"), std::string::npos) << o.note;
  // Over P2 and its neighbours on the way out, through no other space.
  const Crossing c = w.crossings_of(o.result.path, {"A10", "P1", "P2", "P3"});
  EXPECT_EQ(c.centre_in_other_space, 0) << c.where;
  EXPECT_LE(c.deepest_m, w.lot.neighbour_mouth_m + 1e-6) << c.where;
}

// The integral test on the shipped lot: the van stopped 2.6 m before the box
// (where seed 7 puts it: x 18.14-19.14, y 8.67-10.17). From 25 poses around
// the stop (0.3 m along, 0.15 rad of heading: where a run with another
// planning latency or GPS noise stands) the planning margin's path passes
// the box inside aisle 1 and reverses into B05: at most two cusps, through
// no other space. With the three full-lock arcs alone (no finer steering
// near the start) 13 of the 25 were detours of 3-4 cusps through the west
// connector, up to 18,847 expansions, one with the thin margin only.
// (The stack steers finer near the start of its re-plans only: its first
// plans start in an open aisle or a space.)
TEST(KeepOut, StoppedBeforeTheIntegralTestsBoxTheVanSwervesPastItInTheAisle) {
  const Shipped w(map::SpaceCrossing::kForbid);
  ASSERT_GT(w.config.planner.start_steering_samples, w.config.planner.steering_samples);
  map::OccupancyGrid grid = map::load_map(w.lot.map_file);
  for (double x = 18.14; x <= 19.14 + 1e-9; x += 0.1) {
    for (double y = 8.67; y <= 10.17 + 1e-9; y += 0.1) {
      const map::CellIndex c = grid.cell_of({x, y});
      grid.set(c.x, c.y, map::OccupancyGrid::kOccupied);
    }
  }
  MarginPlanner planner = w.planner(grid);
  long long most = 0;
  double longest = 0.0;
  for (int i = 0; i < 5; ++i) {
    for (int k = 0; k < 5; ++k) {
      planning::PlanRequest req;
      req.start = {12.3 + 0.07 * i, 10.19, 0.08 + 0.03 * k};  // stopped at (12.51, 10.19, 0.147)
      req.fine_start = true;                                  // a re-plan, as the stack asks it
      req.goals = space_goals(w.config, w.lot, "B05", planning::ParkingChoice::kReverseIn);
      const MarginPlanner::Outcome o = planner.plan(req);
      ASSERT_TRUE(o.result.solved()) << o.result.message << o.note;
      const std::string at = "from (" + std::to_string(req.start.x_m) + ", " + std::to_string(req.start.yaw_rad) + ")";
      EXPECT_DOUBLE_EQ(o.margin_m, w.config.safety.planning_margin_m) << at << o.note;
      EXPECT_LE(o.result.path.cusp_count(), 2u) << at;
      const Crossing c = w.crossings_of(o.result.path, {"B05"});
      EXPECT_EQ(c.centre_in_other_space, 0) << at << ": " << c.where;
      EXPECT_LE(c.deepest_m, w.lot.neighbour_mouth_m + 1e-6) << at << ": " << c.where;
      most = std::max<long long>(most, o.result.stats.expansions);
      longest = std::max(longest, o.result.path.length_m());
    }
  }
  std::printf("past the box from 25 poses: longest path %.1f m, most expansions %lld\n", longest, most);
}

}  // namespace autodrive::stack
