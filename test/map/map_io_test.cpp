#include "autodrive/map/map_io.hpp"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "autodrive/core/error.hpp"

namespace autodrive::map {
namespace fs = std::filesystem;

namespace {
fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("autodrive_map_io_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

std::string error_of(const std::string& yaml_path) {
  try {
    load_map(yaml_path);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

const char* kMeta = "resolution: 0.5\norigin: [-3.0, 2.5, 0.0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\nnegate: 0\n";
}  // namespace

TEST(MapIo, PixelValuesFollowMapServerRules) {
  // 0 = black = occupied, 254 = free, 205 = unknown (map_saver's values);
  // image row 0 is the top of the map.
  const unsigned char px[] = {0, 254, 205, 128, 100, 10};
  MapMetadata m;
  m.image = "x";
  m.resolution_m = 1.0;
  const OccupancyGrid g = grid_from_pixels(px, nullptr, 3, 2, m);
  EXPECT_EQ(g.at(0, 1), OccupancyGrid::kOccupied);
  EXPECT_EQ(g.at(1, 1), OccupancyGrid::kFree);
  EXPECT_EQ(g.at(2, 1), OccupancyGrid::kUnknown);
  EXPECT_EQ(g.at(0, 0), OccupancyGrid::kUnknown);   // p = 0.498
  EXPECT_EQ(g.at(1, 0), OccupancyGrid::kUnknown);   // p = 0.608
  EXPECT_EQ(g.at(2, 0), OccupancyGrid::kOccupied);  // p = 0.96
  m.negate = true;
  const OccupancyGrid n = grid_from_pixels(px, nullptr, 3, 2, m);
  EXPECT_EQ(n.at(0, 1), OccupancyGrid::kFree);
  EXPECT_EQ(n.at(1, 1), OccupancyGrid::kOccupied);
  m.negate = false;
  m.mode = MapMode::kScale;
  const OccupancyGrid s = grid_from_pixels(px, nullptr, 3, 2, m);
  EXPECT_GT(s.at(0, 0), 0);
  EXPECT_LT(s.at(0, 0), 100);
  const unsigned char alpha[] = {255, 0, 255, 255, 255, 255};
  EXPECT_EQ(grid_from_pixels(px, alpha, 3, 2, m).at(1, 1), OccupancyGrid::kUnknown);
}

TEST(MapIo, SaveAndLoadRoundTripPgmAndPng) {
  const fs::path d = scratch("roundtrip");
  OccupancyGrid g(7, 5, 0.25, {-1.0, 3.0});
  g.set(0, 0, OccupancyGrid::kOccupied);
  g.set(6, 4, OccupancyGrid::kUnknown);
  g.set(3, 2, OccupancyGrid::kOccupied);
  for (const std::string image : {"", "grid.png"}) {
    const std::string yaml = (d / ("grid" + std::to_string(image.size()) + ".yaml")).string();
    save_map(g, yaml, image);
    const OccupancyGrid r = load_map(yaml);
    EXPECT_EQ(r.width(), 7);
    EXPECT_EQ(r.height(), 5);
    EXPECT_DOUBLE_EQ(r.resolution_m(), 0.25);
    EXPECT_DOUBLE_EQ(r.origin().x_m, -1.0);
    EXPECT_DOUBLE_EQ(r.origin().y_m, 3.0);
    EXPECT_EQ(r.data(), g.data()) << image;
  }
}

TEST(MapIo, WorldToCellConvention) {
  const OccupancyGrid g(10, 4, 0.5, {-1.0, 2.0});
  const CellIndex c = g.cell_of({-0.75, 3.9});
  EXPECT_EQ(c.x, 0);
  EXPECT_EQ(c.y, 3);
  EXPECT_DOUBLE_EQ(g.cell_center(0, 3).x_m, -0.75);
  EXPECT_DOUBLE_EQ(g.cell_center(0, 3).y_m, 3.75);
  EXPECT_TRUE(g.is_obstacle(-1, 0));  // outside is an obstacle
  EXPECT_FALSE(g.contains({4.0, 2.0}));
}

struct BadMap {
  const char* name;
  std::string yaml;
  const char* expected;
};

TEST(MapIo, BadFilesAreRejectedWithFileAndField) {
  const fs::path d = scratch("bad");
  write(d / "ok.pgm", std::string("P5\n2 2\n255\n") + std::string("\xfe\xfe\x00\xfe", 4));
  write(d / "garbage.pgm", "this is not an image");
  // A header number past INT_MAX (stb 2.27 overflows an int on it).
  write(d / "wide.pgm", "P5\n99999999999 2\n255\n\xfe\xfe");
  write(d / "nodim.pgm", "P5\n# comment\nx 2\n255\n");
  const std::string ok = std::string("image: ok.pgm\n") + kMeta;
  auto with = [&](const std::string& from, const std::string& to) {
    std::string s = ok;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  const std::vector<BadMap> cases = {
      {"negative resolution", with("resolution: 0.5", "resolution: -0.5"),
       "bad.yaml: resolution: expected a resolution > 0"},
      {"zero resolution", with("resolution: 0.5", "resolution: 0"), "bad.yaml: resolution: expected a resolution > 0"},
      {"nan resolution", with("resolution: 0.5", "resolution: .nan"),
       "bad.yaml: resolution (line 2): expected a finite number"},
      {"wrong type", with("resolution: 0.5", "resolution: fine"),
       "bad.yaml: resolution (line 2): expected a number, got 'fine'"},
      {"missing field", with("free_thresh: 0.196\n", ""), "bad.yaml: free_thresh: missing field"},
      {"origin shape", with("[-3.0, 2.5, 0.0]", "[1, 2]"), "bad.yaml: origin (line 3): expected [x, y, yaw]"},
      {"rotated", with("[-3.0, 2.5, 0.0]", "[1, 2, 0.5]"), "bad.yaml: origin: a rotated map"},
      {"thresholds", with("occupied_thresh: 0.65", "occupied_thresh: 0.1"),
       "bad.yaml: free_thresh: expected free_thresh < occupied_thresh"},
      {"threshold range", with("occupied_thresh: 0.65", "occupied_thresh: 1.5"),
       "bad.yaml: occupied_thresh: expected a value in [0, 1]"},
      {"negate type", with("negate: 0", "negate: maybe"), "bad.yaml: negate (line 6): expected true/false"},
      {"mode", ok + "mode: fancy\n", "bad.yaml: mode (line 7): expected trinary, scale or raw, got 'fancy'"},
      {"missing image", with("ok.pgm", "nope.pgm"), "bad.yaml: image: image file '"},
      {"undecodable image", with("ok.pgm", "garbage.pgm"), "garbage.pgm: image does not decode"},
      {"huge PNM width", with("ok.pgm", "wide.pgm"),
       "wide.pgm: PNM header: the width is not a decimal number below 1000000000 (9999999999...)"},
      {"PNM height missing", with("ok.pgm", "nodim.pgm"),
       "nodim.pgm: PNM header: the width is not a decimal number below 1000000000 (none)"},
      {"syntax", with("negate: 0", "negate: [0"), "bad.yaml: line "},
      {"not a map", "- 1\n- 2\n", "bad.yaml: expected a YAML map"},
  };
  for (const BadMap& c : cases) {
    write(d / "bad.yaml", c.yaml);
    const std::string msg = error_of((d / "bad.yaml").string());
    EXPECT_NE(msg.find(c.expected), std::string::npos) << c.name << ": " << msg;
  }
  EXPECT_NE(error_of((d / "absent.yaml").string()).find("absent.yaml: cannot open map file"), std::string::npos);
  write(d / "good.yaml", ok);
  EXPECT_EQ(load_map((d / "good.yaml").string()).count(OccupancyGrid::kOccupied), 1u);
}

TEST(MapIo, GridRejectsImpossibleSizes) {
  EXPECT_THROW(OccupancyGrid(0, 5, 0.5, {}), Error);
  EXPECT_THROW(OccupancyGrid(5, 5, -0.5, {}), Error);
  EXPECT_THROW(OccupancyGrid(100000, 100000, 0.5, {}), Error);  // 1e10 cells
}

}  // namespace autodrive::map
