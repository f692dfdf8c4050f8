// libFuzzer target: the YAML parsers that take text (vehicle parameters,
// planner config). The first byte picks the parser.
#include "autodrive/planning/config_io.hpp"
#include "autodrive/vehicle/params.hpp"

#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::string t = autodrive::fuzz::text(data + 1, size - 1);
  autodrive::fuzz::expect_value_or_error([&] {
    if (data[0] % 2 == 0) {
      (void)autodrive::vehicle::parse_vehicle_params(t, "fuzz.yaml");
    } else {
      (void)autodrive::planning::parse_planner_config(t, "fuzz.yaml");
    }
  });
  return 0;
}
