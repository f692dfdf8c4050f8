// libFuzzer target: received CAN traffic. The input is a stream of frames
// (2 bytes id, 1 byte length, 8 data bytes) checked and decoded by the rig's
// protocol (config/evan.dbc: CRC, counters), then the same bytes as the text of
// a candump line and a socketcand message. Each input gets a fresh Protocol
// (its receive counters), so that an input's outcome does not depend on the
// inputs before it: the frames go through two fresh Protocols, and different
// verdicts are a finding.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "autodrive/hil/candump.hpp"
#include "autodrive/hil/protocol.hpp"
#include "autodrive/hil/transport.hpp"

#include "fuzz_common.hpp"

namespace {

using autodrive::hil::FrameCheck;
using autodrive::hil::Protocol;

const autodrive::hil::DbcDatabase& database() {
  static const autodrive::hil::DbcDatabase db =
      autodrive::hil::DbcDatabase::load(AUTODRIVE_SOURCE_DIR "/config/evan.dbc");
  return db;
}

// check() of every frame of the input, and the typed decoding of those it accepts.
std::vector<FrameCheck> receive(Protocol& p, const std::uint8_t* data, std::size_t size) {
  std::vector<FrameCheck> verdicts;
  for (std::size_t i = 0; i + 11 <= size; i += 11) {
    autodrive::hil::CanFrame f;
    f.id = static_cast<std::uint32_t>(data[i] | (data[i + 1] << 8)) & 0x7FF;
    f.dlc = data[i + 2];
    std::copy_n(data + i + 3, 8, f.data.begin());
    verdicts.push_back(p.check(f));
    if (verdicts.back() != FrameCheck::kOk) continue;
    autodrive::fuzz::expect_value_or_error([&] {
      switch (f.id) {
        case Protocol::kSteerCmd:
          (void)p.steer_command(f);
          break;
        case Protocol::kEpsStatus:
          (void)p.eps_status(f);
          break;
        case Protocol::kPedalCmd:
          (void)p.pedal_command(f);
          break;
        case Protocol::kPedalStatus:
          (void)p.pedal_status(f);
          break;
        case Protocol::kModeHeartbeat:
          (void)p.mode_heartbeat(f);
          break;
        default:
          (void)p.database().decode(f);
      }
    });
  }
  return verdicts;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Protocol first(database());
  const std::vector<FrameCheck> verdicts = receive(first, data, size);
  Protocol second(database());
  if (receive(second, data, size) != verdicts) {
    std::fprintf(stderr, "finding: the same frames got other verdicts from a second fresh Protocol\n");
    std::abort();
  }
  const std::string t = autodrive::fuzz::text(data, size);
  autodrive::fuzz::expect_value_or_error([&] { (void)autodrive::hil::parse_candump_line(t, "fuzz.log:1"); });
  autodrive::fuzz::expect_value_or_error([&] { (void)autodrive::hil::parse_socketcand_send(t); });
  return 0;
}
