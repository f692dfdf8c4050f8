// Pull-out manoeuvres from hemmed-in goals (src/planning/escape.hpp), checked
// with the exact polygon test of map/ (independent of FCL).
#include "planning/escape.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "autodrive/collision/footprint.hpp"
#include "autodrive/core/angles.hpp"
#include "autodrive/map/polygon.hpp"

namespace autodrive::planning::detail {
namespace {

const collision::Footprint kVan{4.569, 1.844, 1.048, 0.0};
constexpr double kKappaMax = 0.2766;  // tan(0.6) / 2.472

// A kerb-side slot `slack_m` longer than the van between two parked vans,
// the kerb 0.15 m beside it; the goal is the slot's centre, heading +x.
struct Slot {
  std::vector<map::Polygon> obstacles;
  Pose2 goal;
  explicit Slot(double slack_m) {
    const double len = kVan.length_m + slack_m;
    const double side = 0.5 * kVan.width_m + 0.15;
    obstacles.push_back(map::Polygon::rectangle({-0.5 * len - 2.5, 0.0, 0.0}, 5.0, 1.9));  // parked van behind
    obstacles.push_back(map::Polygon::rectangle({0.5 * len + 2.5, 0.0, 0.0}, 5.0, 1.9));   // parked van ahead
    obstacles.push_back(map::Polygon::rectangle({0.0, -side - 0.1, 0.0}, 40.0, 0.2));      // kerb
    goal = {-kVan.rear_axle_to_center_m(), 0.0, 0.0};
  }
  bool in_collision(const Pose2& p) const {
    const map::Polygon body = kVan.polygon(p);
    for (const auto& o : obstacles) {
      if (map::polygons_intersect(body, o)) return true;
    }
    return false;
  }
  EscapeLimits limits() const {
    EscapeLimits l;
    l.max_curvature_1pm = kKappaMax;
    l.in_collision = [this](const Pose2& p) { return in_collision(p); };
    l.clearance_m = [this](const Pose2& p) {
      double c = 1e9;
      const map::Polygon body = kVan.polygon(p);
      for (const auto& o : obstacles) {
        for (const Point2& v : body.vertices) c = std::min(c, o.signed_distance(v));
      }
      return c;
    };
    return l;
  }
};

TEST(Escape, ATightSlotHemsTheVanInAndAnOpenOneDoesNot) {
  const Slot tight(0.5), roomy(3.0);
  ASSERT_FALSE(tight.in_collision(tight.goal));
  EXPECT_TRUE(hemmed_in(tight.goal, tight.limits()));
  EXPECT_FALSE(hemmed_in(roomy.goal, roomy.limits()));
  EXPECT_TRUE(goal_escapes(roomy.goal, roomy.limits()).empty());
}

TEST(Escape, FreeLengthStopsBeforeTheObstacle) {
  const Slot tight(0.5);
  const EscapeLimits lim = tight.limits();
  const double ahead = free_length(tight.goal, 0.0, 1, 2.0, lim);
  // 0.25 m free ahead of the van's nose (half the slack), to the centimetre below.
  EXPECT_NEAR(ahead, 0.25, 0.011);
  EXPECT_FALSE(tight.in_collision(drive_arc(tight.goal, 0.0, ahead)));
  EXPECT_TRUE(tight.in_collision(drive_arc(tight.goal, 0.0, ahead + 0.02)));
}

TEST(Escape, StagingsLeadBackIntoTheSlotThroughFreePoses) {
  const Slot tight(0.5);
  const EscapeLimits lim = tight.limits();
  const std::vector<Staging> st = goal_escapes(tight.goal, lim);
  ASSERT_FALSE(st.empty());
  for (const Staging& s : st) {
    EXPECT_FALSE(hemmed_in(s.pose, lim));
    EXPECT_GE(s.moves, 3);  // a single move does not get out of a 0.5 m slack
    EXPECT_EQ(static_cast<int>(s.to_goal.size()), s.moves);
    // On the way out: moved towards the road (+y) and turned towards it.
    EXPECT_GT(s.pose.y_m, 0.1);
    EXPECT_GT(std::abs(s.pose.yaw_rad), 0.1);
    Pose2 p = s.pose;
    double length = 0.0;
    for (const ArcSegment& a : s.to_goal) {
      for (double d = 0.01; d < std::abs(a.length_m); d += 0.01) {
        ASSERT_FALSE(tight.in_collision(drive_arc(p, a.steering_curvature_1pm, std::copysign(d, a.length_m))));
      }
      p = drive_arc(p, a.steering_curvature_1pm, a.length_m);
      length += std::abs(a.length_m);
    }
    EXPECT_LT(distance(p, tight.goal), 1e-9);
    EXPECT_LT(std::abs(angle_diff(p.yaw_rad, tight.goal.yaw_rad)), 1e-9);
    EXPECT_NEAR(length, s.length_m, 1e-9);
  }
}

TEST(Escape, AnEnclosedGoalHasNoEscape) {
  Slot boxed(0.1);
  // Close the road side too: the van can only shuffle in place.
  boxed.obstacles.push_back(map::Polygon::rectangle({0.0, 0.5 * kVan.width_m + 0.25, 0.0}, 40.0, 0.2));
  EXPECT_TRUE(goal_escapes(boxed.goal, boxed.limits()).empty());
}

}  // namespace
}  // namespace autodrive::planning::detail
