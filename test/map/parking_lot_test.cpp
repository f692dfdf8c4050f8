#include "autodrive/map/parking_lot.hpp"

#include <filesystem>
#include <fstream>
#include <set>

#include <gtest/gtest.h>

#include "autodrive/core/error.hpp"
#include "autodrive/map/map_io.hpp"

namespace autodrive::map {
namespace {
const std::string kLot = std::string(AUTODRIVE_SOURCE_DIR) + "/maps/parking_lot.lot.yaml";
}

TEST(ParkingLot, ShippedLotIsConsistentWithItsMap) {
  const ParkingLot lot = load_parking_lot(kLot);
  const OccupancyGrid grid = load_map(lot.map_file);
  EXPECT_NEAR(grid.width_m(), 65.0, 1e-9);
  EXPECT_NEAR(grid.height_m(), 45.0, 1e-9);
  EXPECT_DOUBLE_EQ(grid.resolution_m(), 0.5);
  std::size_t perpendicular = 0, parallel = 0, occupied = 0;
  std::set<std::string> ids;
  for (const ParkingSpace& s : lot.spaces) {
    EXPECT_TRUE(ids.insert(s.id).second) << s.id;
    (s.type == SpaceType::kPerpendicular ? perpendicular : parallel) += 1;
    for (const Point2& v : s.outline().vertices) EXPECT_TRUE(grid.contains(v)) << s.id;
    const CellIndex c = grid.cell_of({s.center.x_m, s.center.y_m});
    // A parked car fills its space's centre; a free space is free there.
    EXPECT_EQ(grid.is_obstacle(c.x, c.y), s.occupied) << s.id;
    if (s.occupied) ++occupied;
    if (s.type == SpaceType::kPerpendicular) {
      EXPECT_NEAR(s.length_m, 5.5, 1e-9);
      EXPECT_NEAR(s.width_m, 2.5, 1e-9);
    }
  }
  EXPECT_EQ(perpendicular, 68u);
  EXPECT_EQ(parallel, 7u);
  EXPECT_GT(occupied, 20u);
  EXPECT_FALSE(lot.space("B05").occupied);
  // The entrance is free and on the map.
  const CellIndex e = grid.cell_of(lot.entrance.position());
  EXPECT_FALSE(grid.is_obstacle(e.x, e.y));
}

TEST(ParkingLot, ForwardAndReverseGoalsCentreTheFootprint) {
  ParkingSpace s;
  s.center = {10.0, 20.0, kPi / 2};  // forward-in heading north
  const double d = 1.2;
  const Pose2 f = parking_goal(s, ParkingDirection::kForwardIn, d);
  EXPECT_NEAR(f.x_m, 10.0, 1e-12);
  EXPECT_NEAR(f.y_m, 18.8, 1e-12);  // rear axle nearer the aisle (south)
  EXPECT_NEAR(f.yaw_rad, kPi / 2, 1e-12);
  const Pose2 r = parking_goal(s, ParkingDirection::kReverseIn, d);
  EXPECT_NEAR(r.y_m, 21.2, 1e-12);  // rear axle deep in the space
  EXPECT_NEAR(angle_diff(r.yaw_rad, -kPi / 2), 0.0, 1e-12);
}

TEST(ParkingLot, UnknownSpaceAndBadFilesAreReported) {
  const ParkingLot lot = load_parking_lot(kLot);
  try {
    lot.space("Z99");
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "parking_lot: unknown parking space 'Z99'");
  }
  const auto d = std::filesystem::temp_directory_path() / "autodrive_lot_test";
  std::filesystem::create_directories(d);
  const std::string base =
      "name: t\nmap: m.yaml\nentrance: {x: 1, y: 2, yaw: 0}\nspaces:\n"
      "  - {id: S1, type: perpendicular, x: 1, y: 1, yaw: 0, length_m: 5.5, width_m: 2.5}\n";
  struct Case {
    std::string text;
    const char* expected;
  };
  const std::vector<Case> cases = {
      {base + "  - {id: S1, type: perpendicular, x: 1, y: 1, yaw: 0, length_m: 5.5, width_m: 2.5}\n",
       "spaces[1].id (line 6): duplicate space id 'S1'"},
      {base + "  - {id: S2, type: diagonal, x: 1, y: 1, yaw: 0, length_m: 5.5, width_m: 2.5}\n",
       "spaces[1].type (line 6): expected perpendicular or parallel, got 'diagonal'"},
      {base + "  - {id: S2, type: parallel, x: 1, y: 1, yaw: 0, length_m: -5.5, width_m: 2.5}\n",
       "spaces[1].length_m: expected a value > 0"},
      {base + "  - {id: S2, type: parallel, x: .nan, y: 1, yaw: 0, length_m: 5.5, width_m: 2.5}\n",
       "spaces[1].x (line 6): expected a finite number"},
      {base + "  - {id: S2, type: parallel, y: 1, yaw: 0, length_m: 5.5, width_m: 2.5}\n",
       "spaces[1].x: missing field"},
      {"name: t\nmap: m.yaml\nentrance: {x: 1, y: 2}\nspaces: []\n", "entrance.yaw: missing field"},
      {"name: t\nmap: m.yaml\nentrance: {x: 1, y: 2, yaw: 0}\nspaces: []\n",
       "spaces (line 4): expected a non-empty list"},
  };
  for (const Case& c : cases) {
    const std::string path = (d / "bad.lot.yaml").string();
    std::ofstream(path) << c.text;
    try {
      load_parking_lot(path);
      ADD_FAILURE() << "accepted: " << c.expected;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(c.expected), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("bad.lot.yaml"), std::string::npos) << e.what();
    }
  }
}

}  // namespace autodrive::map
