#include "autodrive/map/keep_out.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "autodrive/core/error.hpp"

namespace autodrive::map {
namespace {

const std::string kLot = std::string(AUTODRIVE_SOURCE_DIR) + "/maps/parking_lot.lot.yaml";

double min_y(const std::vector<Point2>& v) {
  double y = v.front().y_m;
  for (const Point2& p : v) y = std::min(y, p.y_m);
  return y;
}
double max_y(const std::vector<Point2>& v) {
  double y = v.front().y_m;
  for (const Point2& p : v) y = std::max(y, p.y_m);
  return y;
}

std::string write_lot(const std::string& name, const std::string& extra_top, const std::string& extra_space) {
  const std::string path = testing::TempDir() + "/" + name + ".lot.yaml";
  std::ofstream f(path);
  f << "name: t\nmap: none.yaml\nentrance: {x: 0, y: 0, yaw: 0}\n"
    << extra_top << "spaces:\n  - {id: S1, type: perpendicular, x: 5, y: 5, yaw: 1.5707963, length_m: 5.5, width_m: 2.5"
    << extra_space << "}\n";
  return path;
}

}  // namespace

// Each row's mouth is the end on its aisle: A (south of aisle 1) and C (south
// of aisle 2) open north, B and D open south; the parallel bays of the north
// lane open on the lane, their south side.
TEST(KeepOut, EverySpaceOpensOnItsAisle) {
  const ParkingLot lot = load_parking_lot(kLot);
  EXPECT_DOUBLE_EQ(lot.neighbour_mouth_m, 1.0);
  const auto mouth_y = [&](const std::string& id) {
    const SpaceMouth m = space_mouth(lot, lot.space(id));
    EXPECT_NEAR(m.a.y_m, m.b.y_m, 1e-9) << id;
    return m.a.y_m;
  };
  EXPECT_NEAR(mouth_y("A05"), 6.0, 1e-6);  // aisle 1 spans y 6-13
  EXPECT_NEAR(mouth_y("B05"), 13.0, 1e-6);
  EXPECT_NEAR(mouth_y("C08"), 24.0, 1e-6);  // aisle 2 spans y 24-31
  EXPECT_NEAR(mouth_y("P4"), 42.0, 1e-6);   // the north lane's edge
  const SpaceMouth b = space_mouth(lot, lot.space("B05"));
  EXPECT_NEAR(b.inward.y_m, 1.0, 1e-9);
  EXPECT_DOUBLE_EQ(b.extent_m, 5.5);
  EXPECT_NEAR(depth_from_mouth(b, {25.25, 16.0}), 3.0, 1e-6);
  EXPECT_NEAR(depth_from_mouth(b, {25.25, 12.0}), -1.0, 1e-6);
  // The zone is the space beyond the mouth's strip.
  const std::vector<Point2> z = keep_out_zone(lot, lot.space("B05"), 1.0);
  ASSERT_EQ(z.size(), 4u);
  EXPECT_NEAR(min_y(z), 14.0, 1e-6);
  EXPECT_NEAR(max_y(z), 18.5, 1e-6);
  EXPECT_TRUE(keep_out_zone(lot, lot.space("B05"), 5.5).empty());
}

TEST(KeepOut, ZonesLeaveOutTheExemptAndPullThroughSpacesAndAllAllowed) {
  ParkingLot lot = load_parking_lot(kLot);
  lot.space_crossing = SpaceCrossing::kForbid;  // the shipped lot allows crossing
  const std::size_t all = keep_out_zones(lot, {}).size();
  EXPECT_EQ(all, lot.spaces.size());
  EXPECT_EQ(keep_out_zones(lot, {"B05", "A06"}).size(), all - 2);
  lot.spaces.front().pull_through = true;
  EXPECT_EQ(keep_out_zones(lot, {}).size(), all - 1);
  lot.space_crossing = SpaceCrossing::kAllow;
  EXPECT_TRUE(keep_out_zones(lot, {}).empty());
}

TEST(KeepOut, ConvexOverlapCountsAreaNotTouchAndDistanceIsZeroInside) {
  const Polygon a = Polygon::rectangle({0.0, 0.0, 0.0}, 2.0, 2.0);  // [-1, 1]^2
  EXPECT_TRUE(convex_overlap(a, Polygon::rectangle({1.5, 0.0, 0.0}, 2.0, 2.0)));
  EXPECT_FALSE(convex_overlap(a, Polygon::rectangle({2.0, 0.0, 0.0}, 2.0, 2.0)));  // edge on edge
  EXPECT_FALSE(convex_overlap(a, Polygon::rectangle({3.0, 0.0, 0.4}, 2.0, 2.0)));
  EXPECT_TRUE(convex_overlap(a, Polygon::rectangle({2.3, 0.0, M_PI / 4}, 2.0, 2.0)));  // a corner in
  EXPECT_DOUBLE_EQ(convex_distance(a.vertices, {0.5, 0.5}), 0.0);
  EXPECT_NEAR(convex_distance(a.vertices, {3.0, 0.0}), 2.0, 1e-12);
  EXPECT_NEAR(convex_distance(a.vertices, {4.0, 5.0}), std::hypot(3.0, 4.0), 1e-12);
  const ParkingLot lot = load_parking_lot(kLot);
  // A van across the back-to-back rows B and C at x = 25.25 overlaps B05 and C05.
  const std::vector<std::string> ids = spaces_overlapped(lot, Polygon::rectangle({25.25, 18.5, M_PI / 2}, 4.9, 1.8));
  EXPECT_EQ(ids, (std::vector<std::string>{"B05", "C05"}));
}

TEST(KeepOut, TheLotFilesRulesAreReadAndCheckedWithWhereAndWhat) {
  const ParkingLot lot = load_parking_lot(write_lot(
      "rules", "space_crossing: cost\nneighbour_mouth_m: 0.8\ncrossing_cost_per_m: 4\n", ", pull_through: true"));
  EXPECT_EQ(lot.space_crossing, SpaceCrossing::kCost);
  EXPECT_DOUBLE_EQ(lot.neighbour_mouth_m, 0.8);
  EXPECT_DOUBLE_EQ(lot.crossing_cost_per_m, 4.0);
  EXPECT_TRUE(lot.spaces.front().pull_through);
  EXPECT_EQ(load_parking_lot(write_lot("defaults", "", "")).space_crossing, SpaceCrossing::kForbid);
  auto error_of = [](const std::string& path) {
    try {
      load_parking_lot(path);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_of(write_lot("bad1", "space_crossing: sometimes\n", ""))
                .find("space_crossing (line 4): expected forbid, cost or allow, got 'sometimes'"),
            std::string::npos);
  EXPECT_NE(error_of(write_lot("bad2", "neighbour_mouth_m: -1\n", "")).find("neighbour_mouth_m"), std::string::npos);
  EXPECT_NE(error_of(write_lot("bad3", "", ", pull_through: maybe")).find("spaces[0].pull_through"), std::string::npos);
}

}  // namespace autodrive::map
