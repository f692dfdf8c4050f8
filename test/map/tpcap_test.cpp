#include "autodrive/map/tpcap.hpp"

#include <filesystem>

#include <gtest/gtest.h>

#include "autodrive/core/error.hpp"

namespace autodrive::map {
namespace {
std::vector<std::string> case_files() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(std::string(AUTODRIVE_SOURCE_DIR) + "/maps/tpcap")) {
    if (e.path().extension() == ".csv") out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string error_of(const std::string& text) {
  try {
    parse_tpcap(text, "CaseX.csv");
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}
}  // namespace

TEST(Tpcap, EveryShippedCaseLoadsIntoALocalFrame) {
  const auto files = case_files();
  ASSERT_EQ(files.size(), 15u);
  for (const std::string& f : files) {
    const TpcapCase c = load_tpcap(f);
    EXPECT_EQ(c.start.x_m, 0.0);
    EXPECT_EQ(c.start.y_m, 0.0);
    EXPECT_GE(c.start.yaw_rad, -kPi);
    EXPECT_LT(c.start.yaw_rad, kPi);
    EXPECT_FALSE(c.obstacles.empty()) << f;
    // Local coordinates stay near the origin even for the far-away cases.
    EXPECT_LT(std::hypot(c.goal.x_m, c.goal.y_m), 100.0) << f;
    for (const Polygon& p : c.obstacles) {
      for (const Point2& v : p.vertices) EXPECT_LT(std::hypot(v.x_m, v.y_m), 200.0) << f;
    }
  }
}

TEST(Tpcap, FarCasesKeepMillimetrePrecision) {
  const TpcapCase c = load_tpcap(std::string(AUTODRIVE_SOURCE_DIR) + "/maps/tpcap/Case14.csv");
  EXPECT_GT(std::abs(c.offset.x_m) + std::abs(c.offset.y_m), 1e9);
  const Point2 back = c.to_input(Point2{c.goal.x_m, c.goal.y_m});
  const TpcapCase again = load_tpcap(std::string(AUTODRIVE_SOURCE_DIR) + "/maps/tpcap/Case14.csv");
  EXPECT_EQ(back.x_m, again.to_input(Point2{again.goal.x_m, again.goal.y_m}).x_m);
  // Round trip input -> local -> input is exact to well below a millimetre.
  EXPECT_NEAR(back.x_m - c.offset.x_m, c.goal.x_m, 1e-6);
}

TEST(Tpcap, ParsesAHandWrittenCase) {
  const TpcapCase c = parse_tpcap("10,20,-6.0,15,22,0.5,1,3,10,30,12,30,11,32\n", "CaseX.csv");
  EXPECT_DOUBLE_EQ(c.offset.x_m, 10.0);
  EXPECT_NEAR(c.start.yaw_rad, -6.0 + kTwoPi, 1e-12);
  EXPECT_DOUBLE_EQ(c.goal.x_m, 5.0);
  ASSERT_EQ(c.obstacles.size(), 1u);
  EXPECT_DOUBLE_EQ(c.obstacles[0].vertices[2].y_m, 12.0);
}

TEST(Tpcap, BadCasesNameTheIndexAndTheProblem) {
  EXPECT_NE(error_of("1,2,3").find("CaseX.csv: truncated"), std::string::npos);
  EXPECT_NE(error_of("1,2,3,4,5,6,1,3,0,0,1,0").find("the counts imply 14 values, the file has 12"), std::string::npos);
  EXPECT_NE(error_of("1,2,3,4,5,6,1,3,0,0,1,0,0,1,7").find("the counts imply 14 values, the file has 15"),
            std::string::npos);
  EXPECT_NE(error_of("1,2,nan,4,5,6,0").find("CaseX.csv: value 3: expected a finite number, got 'nan'"),
            std::string::npos);
  EXPECT_NE(error_of("1,2,3,4,5,6,-1").find("CaseX.csv: value 7: expected a non-negative integer"), std::string::npos);
  EXPECT_NE(error_of("1,2,3,4,5,6,1,2,0,0,1,1").find("value 8: obstacle 1: expected an integer vertex count >= 3"),
            std::string::npos);
  EXPECT_NE(error_of("1,2,3,4,5,6,1,3,0,0,1,0,2,0").find("obstacle 1: polygon has zero area"), std::string::npos);
  EXPECT_NE(error_of("1,2,3,4,5,six,0").find("value 6: expected a finite number, got 'six'"), std::string::npos);
  EXPECT_THROW(load_tpcap("/nonexistent/Case0.csv"), Error);
}

}  // namespace autodrive::map
