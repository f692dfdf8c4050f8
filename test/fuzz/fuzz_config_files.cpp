// libFuzzer target: the loaders that take a path (scenario, map YAML, parking
// lot, route, MPC and PID configs). The first byte picks the loader; the rest
// is the file.
#include "autodrive/control/config_io.hpp"
#include "autodrive/map/map_io.hpp"
#include "autodrive/map/parking_lot.hpp"
#include "autodrive/map/route.hpp"
#include "autodrive/sim/scenario.hpp"

#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::string path = autodrive::fuzz::write_temp("input.yaml", autodrive::fuzz::text(data + 1, size - 1));
  autodrive::fuzz::expect_value_or_error([&] {
    switch (data[0] % 6) {
      case 0:
        (void)autodrive::sim::load_scenario(path);
        break;
      case 1:
        (void)autodrive::map::load_map(path);
        break;
      case 2:
        (void)autodrive::map::load_parking_lot(path);
        break;
      case 3:
        (void)autodrive::map::load_route(path);
        break;
      case 4:
        (void)autodrive::control::load_mpc_config(path);
        break;
      default:
        (void)autodrive::control::load_pid_config(path);
        break;
    }
  });
  return 0;
}
