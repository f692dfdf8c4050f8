#include "autodrive/map/tpcap.hpp"

#include <cctype>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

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
  // Case 14 lies 4.5e9 m and 5.5e9 m from the origin, where a double's step
  // is 1e-6 m (2^-20 m between 2^32 and 2^33 m): the loader's local frame
  // must still give every coordinate to a millimetre. The reference: the
  // file's own decimal digits, subtracted exactly (integer and fractional
  // digits apart), never going through a double at 4.5e9 m.
  const std::string path = std::string(AUTODRIVE_SOURCE_DIR) + "/maps/tpcap/Case14.csv";
  const TpcapCase c = load_tpcap(path);
  std::ifstream in(path);
  std::vector<std::string> raw;
  for (std::string token; std::getline(in, token, ',');) raw.push_back(token);
  ASSERT_GT(raw.size(), 7u);
  // A decimal token as (sign, integer digits, fraction in [0, 1)), exact.
  struct Decimal {
    int sign;
    long long whole;
    double fraction;
  };
  auto decimal = [](std::string t) {
    while (!t.empty() && std::isspace(static_cast<unsigned char>(t.back()))) t.pop_back();
    Decimal d{1, 0, 0.0};
    if (!t.empty() && t[0] == '-') {
      d.sign = -1;
      t.erase(0, 1);
    }
    const std::size_t dot = t.find('.');
    d.whole = std::stoll(t.substr(0, dot));
    if (dot != std::string::npos) d.fraction = std::stod("0" + t.substr(dot));
    return d;
  };
  // raw[i] - raw[j], exact to the fraction's 1e-16.
  auto minus = [&](std::size_t i, std::size_t j) {
    const Decimal a = decimal(raw[i]), b = decimal(raw[j]);
    return static_cast<double>(a.sign * a.whole - b.sign * b.whole) + (a.sign * a.fraction - b.sign * b.fraction);
  };
  EXPECT_GT(std::abs(decimal(raw[0]).whole), 4000000000LL);
  EXPECT_EQ(c.offset.x_m, std::stod(raw[0]));
  EXPECT_EQ(c.offset.y_m, std::stod(raw[1]));
  EXPECT_NEAR(c.goal.x_m, minus(3, 0), 1e-3);
  EXPECT_NEAR(c.goal.y_m, minus(4, 1), 1e-3);
  // And every obstacle vertex (after the counts: x, y pairs in order).
  std::size_t k = 7 + c.obstacles.size();
  for (const Polygon& p : c.obstacles) {
    for (const Point2& v : p.vertices) {
      EXPECT_NEAR(v.x_m, minus(k, 0), 1e-3) << "value " << k + 1;
      EXPECT_NEAR(v.y_m, minus(k + 1, 1), 1e-3) << "value " << k + 2;
      k += 2;
    }
  }
  EXPECT_EQ(k, raw.size());
  // Back to the input frame: the goal as the file gives it, to a double's step.
  EXPECT_EQ(c.to_input(Point2{c.goal.x_m, c.goal.y_m}).x_m, std::stod(raw[3]));
  EXPECT_EQ(c.to_input(Point2{c.goal.x_m, c.goal.y_m}).y_m, std::stod(raw[4]));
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
