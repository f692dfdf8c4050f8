// libFuzzer target: the TPCAP benchmark case parser (CSV).
#include "autodrive/map/tpcap.hpp"

#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  autodrive::fuzz::expect_value_or_error(
      [&] { (void)autodrive::map::parse_tpcap(autodrive::fuzz::text(data, size), "fuzz.csv"); });
  return 0;
}
