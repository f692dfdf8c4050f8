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
  // Only the open may skip (no AF_CAN or no vcan0 on this machine); once both
  // ends are open, an Error from send or receive fails the test.
  std::unique_ptr<CanTransport> a, b;
  try {
    a = open_socketcan("vcan0");
    b = open_socketcan("vcan0");
  } catch (const Error& e) {
    GTEST_SKIP() << "no SocketCAN here (" << e.what()
                 << "); where vcan exists: sudo modprobe vcan && sudo ip link add dev vcan0 type vcan && "
                    "sudo ip link set up vcan0";
  }
  ASSERT_NO_THROW(a->send(frame(0x100, 1)));
  CanFrame got;
  bool received = false;
  ASSERT_NO_THROW(received = b->receive(got, 1.0));
  ASSERT_TRUE(received);
  EXPECT_EQ(got, frame(0x100, 1));
}

}  // namespace
}  // namespace autodrive::hil

// The socketcand client's input is bounded (SocketcandMessageBuffer). Kept
// apart from the tests above, with its own includes: the POSIX calls of a fake
// server.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

namespace autodrive::hil {
namespace {

// A server that sends `stream` to the first client (without reading it: the
// client's handshake goes through when `stream` starts with the replies).
class FakeSocketcand {
 public:
  explicit FakeSocketcand(std::string stream) {
    listen_fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t len = sizeof a;
    if (listen_fd_ < 0 || ::bind(listen_fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
        ::listen(listen_fd_, 1) != 0 || ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&a), &len) != 0) {
      return;
    }
    port_ = ntohs(a.sin_port);
    thread_ = std::thread([this, all = std::move(stream)] {
      const int fd = ::accept(listen_fd_, nullptr, nullptr);
      if (fd < 0) return;
      for (std::size_t off = 0; off < all.size();) {
        const ssize_t n = ::send(fd, all.data() + off, all.size() - off, MSG_NOSIGNAL);
        if (n <= 0) break;
        off += static_cast<std::size_t>(n);
      }
      char sink[256];
      while (::recv(fd, sink, sizeof sink, 0) > 0) {
      }  // until the client closes
      ::close(fd);
    });
  }
  ~FakeSocketcand() {
    ::shutdown(listen_fd_, SHUT_RDWR);  // ends an accept() that no client came to
    if (thread_.joinable()) thread_.join();
    ::close(listen_fd_);
  }
  int port() const { return port_; }

 private:
  int listen_fd_{-1};
  int port_{0};
  std::thread thread_;
};

TEST(SocketcandClient, UnmatchedOpenAndMegabytesOfJunkKeepMemoryBoundedAndTheNextFrameParses) {
  std::string junk;  // 4 MiB of every byte but '<' and '>'
  for (unsigned i = 0; junk.size() < (4u << 20); ++i) {
    const char c = static_cast<char>(i % 256);
    if (c != '<' && c != '>') junk += c;
  }
  const std::string frame_msg = "< frame 123 1700000000.000000 0102 >";
  constexpr std::size_t kMax = SocketcandMessageBuffer::kMaxMessage;

  // The buffer alone, fed in reads of 1 KiB as the client's.
  SocketcandMessageBuffer buffer;
  buffer.append("< frame 101 ", 12);
  std::string msg;
  std::size_t most = 0;
  for (std::size_t off = 0; off < junk.size(); off += 1024) {
    buffer.append(junk.data() + off, std::min<std::size_t>(1024, junk.size() - off));
    while (buffer.next(msg)) ADD_FAILURE() << "junk gave a message of " << msg.size() << " bytes";
    most = std::max(most, buffer.buffered());
  }
  EXPECT_LT(most, kMax);
  EXPECT_EQ(buffer.dropped(), 1u);
  buffer.append(frame_msg.data(), frame_msg.size());
  ASSERT_TRUE(buffer.next(msg));
  EXPECT_EQ(msg, frame_msg);
  EXPECT_EQ(buffer.buffered(), 0u);

  // The client: after the junk, an extended frame (not folded onto id 123) and
  // an error reply are skipped, and the frame is received.
  const std::string handshake = "< hi >< ok >< ok >";
  FakeSocketcand server(handshake + "< frame 101 " + junk + "< frame 00000123 1700000000.000000 11 >< error bad >" +
                        frame_msg);
  ASSERT_GT(server.port(), 0);
  auto client = open_socketcand("127.0.0.1", server.port(), "can0");
  CanFrame f;
  ASSERT_TRUE(client->receive(f, 10.0));
  EXPECT_EQ(f.id, 0x123u);
  EXPECT_EQ(f.dlc, 2);
  EXPECT_EQ(f.data[0], 1);
  EXPECT_EQ(f.data[1], 2);

  // In the handshake, an over-long message is a clear error.
  FakeSocketcand bad("< hi " + junk.substr(0, 65536));
  ASSERT_GT(bad.port(), 0);
  try {
    open_socketcand("127.0.0.1", bad.port(), "can0");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.where(), "socketcand 127.0.0.1:" + std::to_string(bad.port()));
    EXPECT_NE(e.problem().find("expected '< hi >', got a message over 256 bytes"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace autodrive::hil
