#include "autodrive/vehicle/params.hpp"

#include <fstream>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>

#include "autodrive/core/error.hpp"

#include "test_support.hpp"

namespace autodrive::vehicle {
namespace {

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The shipped file with one regex substitution applied.
std::string evan_with(const std::string& pattern, const std::string& replacement) {
  const std::string text = read(testing::evan_yaml());
  const std::string out =
      std::regex_replace(text, std::regex(pattern), replacement, std::regex_constants::format_first_only);
  EXPECT_NE(out, text) << "pattern did not match: " << pattern;
  return out;
}

}  // namespace

TEST(VehicleParams, ShippedFileLoadsAndMatchesTheDefaults) {
  const VehicleParams p = load_vehicle_params(testing::evan_yaml());
  const VehicleParams d;
  EXPECT_DOUBLE_EQ(p.inertia.mass_kg, 1460.0);
  EXPECT_DOUBLE_EQ(p.powertrain.rated_power_w, 45000.0);
  EXPECT_DOUBLE_EQ(p.battery.capacity_wh, 32000.0);
  // Defaults and file are the same e-van.
  EXPECT_DOUBLE_EQ(p.geometry.wheelbase_m, d.geometry.wheelbase_m);
  EXPECT_DOUBLE_EQ(p.geometry.rear_overhang_m, d.geometry.rear_overhang_m);
  EXPECT_DOUBLE_EQ(p.geometry.aero_height_m, d.geometry.aero_height_m);
  EXPECT_DOUBLE_EQ(p.inertia.yaw_inertia_kgm2, d.inertia.yaw_inertia_kgm2);
  EXPECT_DOUBLE_EQ(p.tyres.cornering_stiffness_front_npr, d.tyres.cornering_stiffness_front_npr);
  EXPECT_DOUBLE_EQ(p.tyres.cornering_stiffness_rear_npr, d.tyres.cornering_stiffness_rear_npr);
  EXPECT_DOUBLE_EQ(p.resistance.air_density_kgpm3, d.resistance.air_density_kgpm3);
  EXPECT_DOUBLE_EQ(p.resistance.drag_coefficient, d.resistance.drag_coefficient);
  EXPECT_DOUBLE_EQ(p.steering.max_angle_rad, d.steering.max_angle_rad);
  EXPECT_DOUBLE_EQ(p.powertrain.max_torque_nm, d.powertrain.max_torque_nm);
  EXPECT_DOUBLE_EQ(p.brakes.front_bias, d.brakes.front_bias);
  EXPECT_EQ(p.powertrain.drive_axle, DriveAxle::kRear);
  EXPECT_NEAR(p.min_turning_radius_m(), 2.472 / std::tan(0.60), 1e-12);
  EXPECT_NO_THROW(d.validate());
}

struct BadCase {
  const char* name;
  const char* pattern;
  const char* replacement;
  const char* expected;  // regex the message must match
};

class VehicleParamsBadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(VehicleParamsBadInput, IsRejectedWithFileFieldAndReason) {
  const BadCase& c = GetParam();
  const std::string text = evan_with(c.pattern, c.replacement);
  try {
    parse_vehicle_params(text, "evan_bad.yaml");
    FAIL() << "accepted: " << c.name;
  } catch (const Error& e) {
    EXPECT_TRUE(std::regex_search(e.what(), std::regex(c.expected))) << "message: " << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("evan_bad.yaml: ", 0), 0u) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Table, VehicleParamsBadInput,
    ::testing::Values(BadCase{"nan", R"(mass_kg:( +)\{value: 1460.0)", "mass_kg:$1{value: .nan",
                              R"(inertia.mass_kg: expected a finite number, got nan)"},
                      BadCase{"infinity", R"(wheel_radius_m:( +)\{value: 0.344)", "wheel_radius_m:$1{value: .inf",
                              R"(geometry.wheel_radius_m: expected a finite number)"},
                      BadCase{"negative", R"(mass_kg:( +)\{value: 1460.0)", "mass_kg:$1{value: -5",
                              R"(inertia.mass_kg: expected a value > 0, got -5)"},
                      BadCase{"not a number", R"(capacity_wh:( +)\{value: 32000.0)", "capacity_wh:$1{value: lots",
                              R"(battery.capacity_wh \(line \d+\): expected a number, got 'lots')"},
                      BadCase{"wrong unit", R"(max_angle_rad:( +)\{value: 0.60, unit: rad)",
                              "max_angle_rad:$1{value: 34, unit: deg",
                              R"(steering.max_angle_rad \(line \d+\): expected unit 'rad', got 'deg')"},
                      BadCase{"missing unit", R"(gear_ratio:( +)\{value: 7.0,( +)unit: "1",)",
                              "gear_ratio:$1{value: 7.0,", R"(powertrain.gear_ratio \(line \d+\): missing 'unit')"},
                      BadCase{"missing source", R"(, source: "CommonRoad vehicle 3: T_f = 5.165 ft")", "",
                              R"(geometry.track_front_m \(line \d+\): missing 'source')"},
                      BadCase{"missing field", R"(  lr_m: .*\n)", "", R"(geometry.lr_m: missing field)"},
                      BadCase{"missing group", R"(battery:\n)", "batteries:\n", R"(battery: missing group)"},
                      BadCase{"unknown field", R"(  lf_m:)", "  mass_kg: {value: 1, unit: kg, source: x}\n  lf_m:",
                              R"(geometry.mass_kg \(line \d+\): unknown field)"},
                      BadCase{"inconsistent wheelbase", R"(lf_m:( +)\{value: 1.151)", "lf_m:$1{value: 1.251",
                              R"(geometry.wheelbase_m: expected lf_m \+ lr_m = wheelbase_m within 1 mm)"},
                      BadCase{"out of range", R"(initial_soc:( +)\{value: 0.9)", "initial_soc:$1{value: 1.5",
                              R"(battery.initial_soc: expected a value in \[0, 1\], got 1.5)"},
                      BadCase{"bad enum", R"(drive_axle:( +)\{value: rear)", "drive_axle:$1{value: middle",
                              R"(powertrain.drive_axle \(line \d+\): expected 'front' or 'rear', got 'middle')"},
                      BadCase{"scalar group", R"(tyres:\n(.*\n)*?  friction_coefficient:.*\n)", "tyres: 3\n",
                              R"(tyres \(line \d+\): expected a map of fields)"},
                      BadCase{"yaml syntax", R"(mass_kg:( +)\{value: 1460.0,)", "mass_kg:$1{value: [1460.0,",
                              R"(line \d+: YAML syntax error)"}),
    [](const ::testing::TestParamInfo<BadCase>& i) {
      std::string n = i.param.name;
      for (char& ch : n) {
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      }
      return n;
    });

TEST(VehicleParams, MissingFileNamesThePath) {
  try {
    load_vehicle_params("/nonexistent/evan.yaml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/evan.yaml: cannot open vehicle file");
  }
}

TEST(VehicleParams, TruncatedFileIsRejected) {
  const std::string text = read(testing::evan_yaml());
  EXPECT_THROW(parse_vehicle_params(text.substr(0, text.size() / 2), "half.yaml"), Error);
  EXPECT_THROW(parse_vehicle_params("", "empty.yaml"), Error);
}

}  // namespace autodrive::vehicle
