// libFuzzer target: the DBC parser, and decoding a frame (the input's last 8
// bytes) with every message of whatever database parsed.
#include <algorithm>

#include "autodrive/hil/dbc.hpp"

#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  autodrive::fuzz::expect_value_or_error([&] {
    const auto db = autodrive::hil::DbcDatabase::parse(autodrive::fuzz::text(data, size), "fuzz.dbc");
    autodrive::hil::CanFrame f;
    std::copy_n(data + (size > 8 ? size - 8 : 0), std::min<std::size_t>(size, 8), f.data.begin());
    for (const auto& m : db.messages()) {
      f.id = m.id;
      f.dlc = static_cast<std::uint8_t>(size % 9);
      autodrive::fuzz::expect_value_or_error([&] { (void)db.decode(f); });
    }
  });
  return 0;
}
