#include "autodrive/hil/transport.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include <arpa/inet.h>
#include <fcntl.h>
#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include "autodrive/core/error.hpp"

#include "hex_payload.hpp"

namespace autodrive::hil {

// ---------------------------------------------------------------------------
// Loopback

class LoopbackEndpoint final : public CanTransport {
 public:
  explicit LoopbackEndpoint(std::shared_ptr<LoopbackBus> bus) : bus_(std::move(bus)) {
    std::lock_guard<std::mutex> l(bus_->mutex_);
    bus_->endpoints_.push_back(this);
  }
  ~LoopbackEndpoint() override {
    std::lock_guard<std::mutex> l(bus_->mutex_);
    auto& e = bus_->endpoints_;
    e.erase(std::remove(e.begin(), e.end(), this), e.end());
  }
  void send(const CanFrame& f) override {
    std::lock_guard<std::mutex> l(bus_->mutex_);
    for (LoopbackEndpoint* e : bus_->endpoints_) {
      if (e != this) e->queue_.push_back(f);
    }
  }
  bool receive(CanFrame& f, double timeout_s) override {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    for (;;) {
      {
        std::lock_guard<std::mutex> l(bus_->mutex_);
        if (!queue_.empty()) {
          f = queue_.front();
          queue_.pop_front();
          return true;
        }
      }
      if (std::chrono::steady_clock::now() >= until) return false;
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  }

 private:
  std::shared_ptr<LoopbackBus> bus_;
  std::deque<CanFrame> queue_;  // guarded by the bus's mutex
};

std::unique_ptr<CanTransport> LoopbackBus::endpoint() {
  return std::make_unique<LoopbackEndpoint>(shared_from_this());
}

namespace {

std::string errno_text() {
  return std::strerror(errno);
}

// Waits for fd to be readable; false on timeout.
bool wait_readable(int fd, double timeout_s) {
  pollfd p{fd, POLLIN, 0};
  const int ms = timeout_s <= 0.0 ? 0 : static_cast<int>(timeout_s * 1000.0 + 0.5);
  int r;
  do {
    r = ::poll(&p, 1, ms);
  } while (r < 0 && errno == EINTR);
  return r > 0;
}

void send_all(int fd, const std::string& s, const std::string& where) {
  std::size_t off = 0;
  while (off < s.size()) {
    const ssize_t n = ::send(fd, s.data() + off, s.size() - off, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw Error(where, "send failed: " + errno_text());
    off += static_cast<std::size_t>(n);
  }
}

}  // namespace

// ---------------------------------------------------------------------------
// SocketCAN

namespace {
class SocketCan final : public CanTransport {
 public:
  explicit SocketCan(const std::string& iface) : where_("SocketCAN " + iface) {
    fd_ = ::socket(PF_CAN, SOCK_RAW, CAN_RAW);
    if (fd_ < 0) {
      throw Error(where_,
                  "socket(PF_CAN) failed: " + errno_text() +
                      (errno == EAFNOSUPPORT ? " (this kernel has no AF_CAN; use socketcand / autodrive canhub)" : ""));
    }
    ifreq ifr{};
    std::strncpy(ifr.ifr_name, iface.c_str(), IFNAMSIZ - 1);
    if (::ioctl(fd_, SIOCGIFINDEX, &ifr) < 0) {
      const std::string e = errno_text();
      ::close(fd_);
      throw Error(where_, "no such interface: " + e);
    }
    sockaddr_can addr{};
    addr.can_family = AF_CAN;
    addr.can_ifindex = ifr.ifr_ifindex;
    if (::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) < 0) {
      const std::string e = errno_text();
      ::close(fd_);
      throw Error(where_, "bind failed: " + e);
    }
  }
  ~SocketCan() override { ::close(fd_); }
  void send(const CanFrame& f) override {
    can_frame cf{};
    cf.can_id = f.id;
    cf.can_dlc = f.dlc;
    std::memcpy(cf.data, f.data.data(), 8);
    if (::write(fd_, &cf, sizeof cf) != static_cast<ssize_t>(sizeof cf)) throw Error(where_, "write: " + errno_text());
  }
  bool receive(CanFrame& f, double timeout_s) override {
    if (!wait_readable(fd_, timeout_s)) return false;
    can_frame cf{};
    if (::read(fd_, &cf, sizeof cf) != static_cast<ssize_t>(sizeof cf)) throw Error(where_, "read: " + errno_text());
    f.id = cf.can_id & CAN_SFF_MASK;
    f.dlc = cf.can_dlc;
    std::memcpy(f.data.data(), cf.data, 8);
    return true;
  }

 private:
  std::string where_;
  int fd_{-1};
};
}  // namespace

std::unique_ptr<CanTransport> open_socketcan(const std::string& iface) {
  return std::make_unique<SocketCan>(iface);
}

// ---------------------------------------------------------------------------
// socketcand protocol

CanFrame parse_socketcand_send(const std::string& msg) {
  std::istringstream in(msg);
  std::string lt, cmd, id, len, gt;
  in >> lt >> cmd >> id >> len;
  if (lt != "<" || cmd != "send") throw Error("socketcand", "not a send command: '" + msg + "'");
  CanFrame f;
  try {
    f.id = static_cast<std::uint32_t>(std::stoul(id, nullptr, 16));
    const unsigned long n = std::stoul(len, nullptr, 16);
    if (n > 8) throw Error("socketcand", "DLC " + len + " > 8");
    f.dlc = static_cast<std::uint8_t>(n);
    for (unsigned long i = 0; i < n; ++i) {
      std::string b;
      in >> b;
      f.data[i] = static_cast<std::uint8_t>(std::stoul(b, nullptr, 16));
    }
  } catch (const Error&) {
    throw;
  } catch (const std::exception&) {
    throw Error("socketcand", "malformed send: '" + msg + "'");
  }
  in >> gt;
  if (gt != ">") throw Error("socketcand", "malformed send (no closing >): '" + msg + "'");
  return f;
}

std::string socketcand_frame(const CanFrame& f, double t_s) {
  char head[64];
  std::snprintf(head, sizeof head, "< frame %03X %.6f ", static_cast<unsigned>(f.id), t_s);
  std::string s = head;
  detail::append_hex_payload(s, f);
  return s + " >";
}

void SocketcandMessageBuffer::append(const char* bytes, std::size_t n) {
  data_.erase(0, pos_);
  pos_ = 0;
  data_.append(bytes, n);
}

bool SocketcandMessageBuffer::next(std::string& msg) {
  for (;;) {
    const std::size_t open = data_.find('<', pos_);
    if (open == std::string::npos) {  // nothing but bytes outside a message
      data_.clear();
      pos_ = 0;
      return false;
    }
    const std::size_t end = data_.find_first_of("<>", open + 1);
    if (end == std::string::npos) {
      // A partial message, kept while its '>' can still come within the limit.
      if (data_.size() - open >= kMaxMessage) {
        ++dropped_;
        data_.clear();
      } else {
        data_.erase(0, open);
      }
      pos_ = 0;
      return false;
    }
    if (data_[end] == '<' || end - open + 1 > kMaxMessage) {
      ++dropped_;
      pos_ = data_[end] == '<' ? end : end + 1;
      continue;
    }
    msg.assign(data_, open, end - open + 1);
    pos_ = end + 1;
    return true;
  }
}

namespace {
bool is_hex(const std::string& s) {
  return !s.empty() &&
         std::all_of(s.begin(), s.end(), [](char c) { return std::isxdigit(static_cast<unsigned char>(c)); });
}
bool is_digits(const std::string& s) {
  return !s.empty() &&
         std::all_of(s.begin(), s.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
}
}  // namespace

bool parse_socketcand_frame(const std::string& msg, CanFrame& f) {
  std::istringstream in(msg);
  std::string lt, cmd, id, t, hex, gt, rest;
  in >> lt >> cmd >> id >> t >> hex;
  if (hex == ">") {
    hex.clear();  // no data bytes
    gt = ">";
  } else {
    in >> gt;
  }
  if (in >> rest) return false;  // trailing words
  if (lt != "<" || cmd != "frame" || gt != ">") return false;
  if (id.size() > 3 || !is_hex(id)) return false;
  const std::size_t dot = t.find('.');
  if (!is_digits(t.substr(0, dot)) || (dot != std::string::npos && !is_digits(t.substr(dot + 1)))) return false;
  CanFrame out;
  if (!detail::parse_hex_payload(hex, out)) return false;
  out.id = static_cast<std::uint32_t>(std::stoul(id, nullptr, 16));
  if (out.id > 0x7FF) return false;
  f = out;
  return true;
}

namespace {

double now_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

class SocketcandClient final : public CanTransport {
 public:
  SocketcandClient(const std::string& host, int port, const std::string& bus, double timeout_s)
      : where_("socketcand " + host + ":" + std::to_string(port)) {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    if (fd_ < 0) throw Error(where_, "socket: " + errno_text());
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    if (::inet_pton(AF_INET, host.c_str(), &a.sin_addr) != 1) {
      ::close(fd_);
      throw Error(where_, "not an IPv4 address");
    }
    if (::connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) < 0) {
      const std::string e = errno_text();
      ::close(fd_);
      throw Error(where_, "connect: " + e);
    }
    const int one = 1;
    ::setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    try {
      expect("< hi >", timeout_s);
      send_all(fd_, "< open " + bus + " >", where_);
      expect("< ok >", timeout_s);
      send_all(fd_, "< rawmode >", where_);
      expect("< ok >", timeout_s);
    } catch (const Error&) {
      ::close(fd_);  // no destructor for a half-built client
      throw;
    }
  }
  ~SocketcandClient() override { ::close(fd_); }

  void send(const CanFrame& f) override {
    char buf[64];
    std::string s;
    std::snprintf(buf, sizeof buf, "< send %03X %X", static_cast<unsigned>(f.id), f.dlc);
    s = buf;
    for (int i = 0; i < f.dlc; ++i) {
      std::snprintf(buf, sizeof buf, " %X", f.data[static_cast<std::size_t>(i)]);
      s += buf;
    }
    send_all(fd_, s + " >", where_);
  }

  bool receive(CanFrame& f, double timeout_s) override {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    for (;;) {
      std::string msg;
      // Other messages (socketcand's "< error ... >", frames not of this bus) are skipped.
      while (buffer_.next(msg)) {
        if (parse_socketcand_frame(msg, f)) return true;
      }
      // A zero timeout still polls the socket once: what has arrived is read.
      const double left = std::chrono::duration<double>(until - std::chrono::steady_clock::now()).count();
      if (!wait_readable(fd_, std::max(left, 0.0))) return false;
      read_some();
    }
  }

 private:
  void read_some() {
    char buf[1024];
    const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
    if (n <= 0) throw Error(where_, "connection closed");
    buffer_.append(buf, static_cast<std::size_t>(n));
  }
  // The handshake: the next message must be `want`, within timeout_s in all.
  void expect(const std::string& want, double timeout_s) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    const std::uint64_t dropped = buffer_.dropped();
    const auto not_socketcand = [&] {
      return Error(where_, "expected '" + want + "', got a message over " +
                               std::to_string(SocketcandMessageBuffer::kMaxMessage) +
                               " bytes or with a '<' inside (not a socketcand server?)");
    };
    std::string msg;
    while (!buffer_.next(msg)) {
      if (buffer_.dropped() != dropped) throw not_socketcand();
      const double left = std::chrono::duration<double>(until - std::chrono::steady_clock::now()).count();
      if (left <= 0.0 || !wait_readable(fd_, left)) throw Error(where_, "no '" + want + "' from the server");
      read_some();
    }
    if (buffer_.dropped() != dropped) throw not_socketcand();
    if (msg != want) throw Error(where_, "expected '" + want + "', got '" + msg + "'");
  }
  std::string where_;
  int fd_{-1};
  SocketcandMessageBuffer buffer_;
};

}  // namespace

std::unique_ptr<CanTransport> open_socketcand(const std::string& host, int port, const std::string& bus,
                                              double timeout_s) {
  return std::make_unique<SocketcandClient>(host, port, bus, timeout_s);
}

BusAddress parse_bus_address(const std::string& url) {
  const auto bad = [&url](const std::string& why) {
    return Error(url, why + " (expected socketcan://IFACE or socketcand://HOST:PORT/BUS)");
  };
  BusAddress a;
  a.url = url;
  if (url.rfind("socketcan://", 0) == 0) {
    a.kind = BusAddress::kSocketCan;
    a.name = url.substr(12);
    if (a.name.empty()) throw bad("no interface");
    return a;
  }
  if (url.rfind("socketcand://", 0) != 0) throw bad("unknown scheme");
  a.kind = BusAddress::kSocketcand;
  const std::string rest = url.substr(13);
  const std::size_t colon = rest.find(':'), slash = rest.find('/');
  if (colon == std::string::npos || slash == std::string::npos || slash < colon) throw bad("no port or bus");
  a.name = rest.substr(0, colon);
  a.bus = rest.substr(slash + 1);
  const std::string port_text = rest.substr(colon + 1, slash - colon - 1);
  if (a.name.empty() || a.bus.empty()) throw bad("empty host or bus");
  char* end = nullptr;
  const long port = std::strtol(port_text.c_str(), &end, 10);
  if (port_text.empty() || *end != '\0' || port < 1 || port > 65535)
    throw bad("port '" + port_text + "' is not 1-65535");
  a.port = static_cast<int>(port);
  return a;
}

std::unique_ptr<CanTransport> open_bus(const BusAddress& a, double timeout_s) {
  return a.kind == BusAddress::kSocketCan ? open_socketcan(a.name) : open_socketcand(a.name, a.port, a.bus, timeout_s);
}

std::unique_ptr<CanTransport> open_bus(const std::string& url, double timeout_s) {
  return open_bus(parse_bus_address(url), timeout_s);
}

// ---------------------------------------------------------------------------
// Hub

CanHub::CanHub(const std::string& host, int port, const std::string& bus) : bus_(bus) {
  const std::string where = "canhub " + host + ":" + std::to_string(port);
  listen_fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
  if (listen_fd_ < 0) throw Error(where, "socket: " + errno_text());
  const int one = 1;
  ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  if (::inet_pton(AF_INET, host.c_str(), &a.sin_addr) != 1) {
    ::close(listen_fd_);
    throw Error(where, "not an IPv4 address");
  }
  if (::bind(listen_fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) < 0 || ::listen(listen_fd_, 16) < 0) {
    const std::string e = errno_text();
    ::close(listen_fd_);
    throw Error(where, "cannot listen: " + e);
  }
  socklen_t len = sizeof a;
  ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&a), &len);
  port_ = ntohs(a.sin_port);
  thread_ = std::thread([this] { loop(); });
}

CanHub::~CanHub() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  ::close(listen_fd_);
}

void CanHub::loop() {
  struct Client {
    int fd;
    SocketcandMessageBuffer in;
    bool open{false};
    bool raw{false};
  };
  std::vector<Client> clients;
  while (!stop_) {
    std::vector<pollfd> fds{{listen_fd_, POLLIN, 0}};
    for (const Client& c : clients) fds.push_back({c.fd, POLLIN, 0});
    if (::poll(fds.data(), fds.size(), 50) <= 0) continue;
    if (fds[0].revents & POLLIN) {
      const int fd = ::accept(listen_fd_, nullptr, nullptr);
      if (fd >= 0) {
        const int one = 1;
        ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
        try {
          send_all(fd, "< hi >", "canhub");
          clients.push_back({fd, {}, false, false});
        } catch (const Error&) {
          ::close(fd);
        }
      }
    }
    std::vector<int> dead;
    for (std::size_t i = 1; i < fds.size(); ++i) {
      if ((fds[i].revents & (POLLIN | POLLHUP | POLLERR)) == 0) continue;
      Client& c = clients[i - 1];
      char buf[2048];
      const ssize_t n = ::recv(c.fd, buf, sizeof buf, 0);
      if (n <= 0) {
        dead.push_back(c.fd);
        continue;
      }
      c.in.append(buf, static_cast<std::size_t>(n));
      std::string msg;
      try {
        while (c.in.next(msg)) {
          if (msg == "< open " + bus_ + " >") {
            c.open = true;
            send_all(c.fd, "< ok >", "canhub");
          } else if (msg.rfind("< open ", 0) == 0) {
            send_all(c.fd, "< error unknown bus >", "canhub");
          } else if (msg == "< rawmode >" && c.open) {
            c.raw = true;
            send_all(c.fd, "< ok >", "canhub");
          } else if (msg.rfind("< send ", 0) == 0 && c.raw) {
            const CanFrame f = parse_socketcand_send(msg);
            const std::string out = socketcand_frame(f, now_s());
            // Counted before it is forwarded: a receiver that then asks the
            // hub sees its frame counted (the test checks exactly that).
            ++relayed_;
            for (Client& o : clients) {
              if (o.fd != c.fd && o.raw) {
                try {
                  send_all(o.fd, out, "canhub");
                } catch (const Error&) {
                  dead.push_back(o.fd);
                }
              }
            }
          }
        }
      } catch (const Error&) {
        // A malformed command from one client drops that message, not the hub.
      }
    }
    for (int fd : dead) {
      for (std::size_t i = 0; i < clients.size(); ++i) {
        if (clients[i].fd == fd) {
          ::close(fd);
          clients.erase(clients.begin() + static_cast<std::ptrdiff_t>(i));
          break;
        }
      }
    }
  }
  for (const Client& c : clients) ::close(c.fd);
}

}  // namespace autodrive::hil
