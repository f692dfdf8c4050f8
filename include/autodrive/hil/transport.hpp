#pragma once
// Ways to put CAN frames on a bus, behind one interface: SocketCAN (raw
// AF_CAN socket), socketcand (CAN over TCP, ASCII protocol) with a small hub
// server that relays among its clients, and an in-process loopback.

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "autodrive/hil/dbc.hpp"

namespace autodrive::hil {

class CanTransport {
 public:
  virtual ~CanTransport() = default;
  /// Throws autodrive::Error when the bus is gone.
  virtual void send(const CanFrame& f) = 0;
  /// Waits up to timeout_s for a frame; false on timeout. Throws when the bus is gone.
  virtual bool receive(CanFrame& f, double timeout_s) = 0;
};

/// In-process bus: every frame one endpoint sends reaches all the others.
class LoopbackBus : public std::enable_shared_from_this<LoopbackBus> {
 public:
  std::unique_ptr<CanTransport> endpoint();

 private:
  friend class LoopbackEndpoint;
  std::mutex mutex_;
  std::vector<class LoopbackEndpoint*> endpoints_;
};

/// A raw SocketCAN socket bound to `iface` (e.g. "can0", "vcan0"). Throws
/// autodrive::Error saying why when the kernel has no AF_CAN or no such interface.
std::unique_ptr<CanTransport> open_socketcan(const std::string& iface);

/// A socketcand client: connects, opens `bus`, switches to raw mode.
std::unique_ptr<CanTransport> open_socketcand(const std::string& host, int port, const std::string& bus,
                                              double timeout_s = 2.0);

/// A bus by its address: "socketcan://can0" or "socketcand://127.0.0.1:29536/can0".
struct BusAddress {
  enum Kind { kSocketCan, kSocketcand } kind{kSocketcand};
  std::string name;  ///< the interface (SocketCAN) or the host (socketcand)
  int port{0};
  std::string bus;
  std::string url;
};
/// Throws autodrive::Error naming the address and what is wrong with it.
BusAddress parse_bus_address(const std::string& url);
/// Throws autodrive::Error when the bus cannot be opened (a malformed address: see parse_bus_address).
std::unique_ptr<CanTransport> open_bus(const BusAddress& address, double timeout_s = 2.0);
std::unique_ptr<CanTransport> open_bus(const std::string& url, double timeout_s = 2.0);

/// A socketcand-protocol hub: accepts clients on host:port, answers
/// `< open bus >` and `< rawmode >`, and relays every `< send ... >` to all
/// other clients as `< frame ... >`. Runs in its own thread until destroyed.
class CanHub {
 public:
  /// port 0 picks a free port (see port()). Throws autodrive::Error if it cannot listen.
  CanHub(const std::string& host, int port, const std::string& bus = "can0");
  ~CanHub();
  CanHub(const CanHub&) = delete;
  CanHub& operator=(const CanHub&) = delete;
  int port() const noexcept { return port_; }
  std::uint64_t frames_relayed() const noexcept { return relayed_; }

 private:
  void loop();
  int listen_fd_{-1};
  int port_{0};
  std::string bus_;
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> relayed_{0};
  std::thread thread_;
};

/// "< send 101 8 c fe e2 4 6 ff 75 0 >" -> frame; throws autodrive::Error.
CanFrame parse_socketcand_send(const std::string& msg);
std::string socketcand_frame(const CanFrame& f, double t_s);

/// "< frame 101 1700000000.123456 0CFEE20406FF7500 >" -> f: what the socketcand
/// client takes from its server in raw mode. An id of 1-3 hex digits up to 7FF,
/// a timestamp "seconds[.fraction]", 0-8 data bytes as one even run of hex
/// digits (none at all for a frame without data), then ">" and nothing else.
/// Anything else is not a frame of this bus: false, f untouched (socketcand's
/// 8-digit ids are extended frames, which CanFrame does not carry; they are not
/// folded onto an 11-bit id).
bool parse_socketcand_frame(const std::string& msg, CanFrame& f);

/// Splits a socketcand byte stream (the client's from its server, the hub's
/// from each client) into "< ... >" messages in bounded memory, whatever the
/// peer sends. A message is '<', bytes other than '<' and '>', then '>', at most
/// kMaxMessage bytes in all. Everything else is skipped: bytes outside a
/// message; and, counted in dropped(), a message cut short by a new '<' and a
/// message longer than kMaxMessage (once a pending one reaches kMaxMessage
/// bytes without its '>', it is discarded up to the next '<'). So the messages
/// do not depend on how the stream is split into reads, and after next() has
/// returned false at most kMaxMessage - 1 bytes (one partial message) are kept.
class SocketcandMessageBuffer {
 public:
  /// socketcand's longest message is a frame: "< frame 1FFFFFFF
  /// 1700000000.123456 0011223344556677 >" is 53 bytes, a CAN FD one with 64
  /// data bytes 165, error replies ("< error ... >") are shorter. 256 bytes
  /// hold all of them with margin.
  static constexpr std::size_t kMaxMessage = 256;

  void append(const char* bytes, std::size_t n);
  /// The next complete message, '<' to '>'; false when there is none yet.
  bool next(std::string& msg);
  /// Bytes held that next() has not consumed.
  std::size_t buffered() const noexcept { return data_.size() - pos_; }
  /// Messages skipped for length or for a '<' inside them, since construction.
  std::uint64_t dropped() const noexcept { return dropped_; }

 private:
  std::string data_;
  std::size_t pos_{0};  ///< data_ before pos_ is consumed
  std::uint64_t dropped_{0};
};

}  // namespace autodrive::hil
