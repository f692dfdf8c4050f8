#include "autodrive/hil/transport.hpp"

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "autodrive/core/error.hpp"
#include "autodrive/hil/protocol.hpp"

namespace autodrive::hil {
namespace {

CanFrame frame(std::uint32_t id, std::uint8_t b0) {
  CanFrame f;
  f.id = id;
  f.data = {b0, 1, 2, 3, 4, 5, 6, 7};
  return f;
}

TEST(Loopback, EveryOtherEndpointGetsTheFrame) {
  auto bus = std::make_shared<LoopbackBus>();
  auto a = bus->endpoint(), b = bus->endpoint(), c = bus->endpoint();
  a->send(frame(0x101, 9));
  CanFrame got;
  ASSERT_TRUE(b->receive(got, 0.1));
  EXPECT_EQ(got, frame(0x101, 9));
  ASSERT_TRUE(c->receive(got, 0.1));
  EXPECT_FALSE(a->receive(got, 0.01));  // not echoed to the sender
}

TEST(CanHub, SocketcandClientsShareOneBusOverTcp) {
  CanHub hub("127.0.0.1", 0);
  ASSERT_GT(hub.port(), 0);
  auto rig = open_socketcand("127.0.0.1", hub.port(), "can0");
  auto computer = open_socketcand("127.0.0.1", hub.port(), "can0");
  Protocol tx(DbcDatabase::load(std::string(AUTODRIVE_SOURCE_DIR) + "/config/evan.dbc"));
  Protocol rx(tx.database());
  for (int i = 0; i < 50; ++i) {
    computer->send(tx.encode(SteerCommand{0.001 * i, 0.6, true}));
    CanFrame f;
    ASSERT_TRUE(rig->receive(f, 2.0)) << i;
    ASSERT_EQ(rx.check(f), FrameCheck::kOk) << i;  // CRC and counter survive the trip
    EXPECT_NEAR(rx.steer_command(f).angle_rad, 0.001 * i, 1e-9);
  }
  CanFrame short_frame;
  short_frame.id = 0x7;
  short_frame.dlc = 0;
  rig->send(short_frame);
  CanFrame got;
  ASSERT_TRUE(computer->receive(got, 2.0));
  EXPECT_EQ(got.id, 0x7u);
  EXPECT_EQ(got.dlc, 0);
  EXPECT_GE(hub.frames_relayed(), 51u);
}

// A node that polls the bus (receive with a zero timeout, as the ROS bridge
// and the sim's rig do every tick) gets what has arrived, and the address
// form of open_bus reaches the same hub.
TEST(CanHub, PollingWithAZeroTimeoutReadsWhatHasArrived) {
  CanHub hub("127.0.0.1", 0);
  auto sender = open_bus("socketcand://127.0.0.1:" + std::to_string(hub.port()) + "/can0");
  auto poller = open_socketcand("127.0.0.1", hub.port(), "can0");
  for (int i = 0; i < 3; ++i) sender->send(frame(0x100 + i, static_cast<std::uint8_t>(i)));
  std::vector<CanFrame> got;
  for (int tries = 0; tries < 2000 && got.size() < 3; ++tries) {
    CanFrame f;
    if (poller->receive(f, 0.0)) {
      got.push_back(f);
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }
  ASSERT_EQ(got.size(), 3u);
  for (int i = 0; i < 3; ++i)
    EXPECT_EQ(got[static_cast<std::size_t>(i)], frame(0x100 + i, static_cast<std::uint8_t>(i)));
  CanFrame none;
  EXPECT_FALSE(poller->receive(none, 0.0));
  EXPECT_EQ(parse_bus_address("socketcan://can1").name, "can1");
}

TEST(CanHub, WrongBusAndDeadServerAreErrors) {
  CanHub hub("127.0.0.1", 0, "can0");
  EXPECT_THROW(open_socketcand("127.0.0.1", hub.port(), "can7", 1.0), Error);
  const int port = hub.port();
  EXPECT_THROW(open_socketcand("127.0.0.1", port + 1 == 65536 ? 1 : port + 1, "can0", 0.5), Error);
  EXPECT_THROW(parse_socketcand_send("< send 101 9 0 0 0 0 0 0 0 0 0 >"), Error);
  EXPECT_THROW(parse_socketcand_send("< send xyz 1 0 >"), Error);
  EXPECT_EQ(parse_socketcand_send("< send 101 2 a ff >").data[1], 0xFF);
}

TEST(SocketCan, RunsWhereTheKernelHasVcan) {
  try {
    auto a = open_socketcan("vcan0");
    auto b = open_socketcan("vcan0");
    a->send(frame(0x100, 1));
    CanFrame got;
    ASSERT_TRUE(b->receive(got, 1.0));
    EXPECT_EQ(got, frame(0x100, 1));
  } catch (const Error& e) {
    GTEST_SKIP() << "no SocketCAN here (" << e.what()
                 << "); where vcan exists: sudo modprobe vcan && sudo ip link add dev vcan0 type vcan && "
                    "sudo ip link set up vcan0";
  }
}

}  // namespace
}  // namespace autodrive::hil
