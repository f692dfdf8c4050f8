#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "autodrive/map/generators.hpp"
#include "autodrive/map/map_io.hpp"
#include "autodrive/map/route.hpp"
#include "autodrive/vehicle/params.hpp"

namespace autodrive::map {
namespace fs = std::filesystem;

namespace {
std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
const fs::path kMaps = fs::path(AUTODRIVE_SOURCE_DIR) / "maps";
}  // namespace

TEST(ShippedMaps, MatchTheGenerator) {
  const fs::path out = fs::temp_directory_path() / "autodrive_regenerated_maps";
  fs::remove_all(out);
  const auto van = vehicle::load_vehicle_params(std::string(AUTODRIVE_SOURCE_DIR) + "/config/evan.yaml");
  write_shipped_maps(out.string(), van.geometry.width_m);
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(out)) {
    EXPECT_EQ(slurp(e.path()), slurp(kMaps / e.path().filename()))
        << e.path().filename() << " differs: run `autodrive make-maps --out maps`";
    ++n;
  }
  EXPECT_EQ(n, 9u);
}

TEST(ShippedMaps, RouteLoopIsAboutThePapersLength) {
  const Route r = load_route((kMaps / "route_loop.route.yaml").string());
  const Path p = r.to_path();
  // 1200 samples at 10 Hz and 10 km/h (paper sec. 5.3): about 333 m.
  EXPECT_NEAR(p.length_m(), 330.0, 10.0);
  EXPECT_NEAR(r.reference_speed_mps, 10.0 / 3.6, 1e-6);
  const OccupancyGrid g = load_map(r.map_file);
  for (const Point2& q : r.points) {
    const CellIndex c = g.cell_of(q);
    ASSERT_FALSE(g.is_obstacle(c.x, c.y)) << q.x_m << ", " << q.y_m;
  }
}

TEST(ShippedMaps, DoubleLaneChangeFollowsIso3888Part2) {
  const Route r = load_route((kMaps / "dlc.route.yaml").string());
  const double w = 1.844;
  ASSERT_EQ(r.cones.size(), 30u);
  // Lane widths between the cones' inner faces, sections 1, 3 and 5.
  auto width_at = [&](std::size_t first_cone) {
    const Cone& right = r.cones[first_cone];
    const Cone& left = r.cones[first_cone + 5];
    return (left.position.y_m - left.radius_m) - (right.position.y_m + right.radius_m);
  };
  EXPECT_NEAR(width_at(0), 1.1 * w + 0.25, 1e-9);
  EXPECT_NEAR(width_at(10), w + 1.0, 1e-9);
  EXPECT_NEAR(width_at(20), 3.0, 1e-9);  // 1.3 w + 0.25 = 2.65 < 3
  // Section lengths 12 / 13.5 / 11 / 12.5 / 12 m.
  EXPECT_NEAR(r.cones[4].position.x_m - r.cones[0].position.x_m, 12.0, 1e-9);
  EXPECT_NEAR(r.cones[10].position.x_m - r.cones[4].position.x_m, 13.5, 1e-9);
  EXPECT_NEAR(r.cones[14].position.x_m - r.cones[10].position.x_m, 11.0, 1e-9);
  EXPECT_NEAR(r.cones[20].position.x_m - r.cones[14].position.x_m, 12.5, 1e-9);
  EXPECT_NEAR(r.cones[24].position.x_m - r.cones[20].position.x_m, 12.0, 1e-9);
  // Lane 3's right edge is 1 m left of lane 1's left edge.
  const double lane1_left = r.cones[5].position.y_m - r.cones[5].radius_m;
  const double lane3_right = r.cones[10].position.y_m + r.cones[10].radius_m;
  EXPECT_NEAR(lane3_right - lane1_left, 1.0, 1e-9);
  // The cones are obstacles in the grid.
  const OccupancyGrid g = load_map(r.map_file);
  for (const Cone& c : r.cones) {
    const CellIndex i = g.cell_of(c.position);
    EXPECT_TRUE(g.is_obstacle(i.x, i.y));
  }
}

}  // namespace autodrive::map
