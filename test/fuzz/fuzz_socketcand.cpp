// libFuzzer target: what a socketcand peer sends. The input's first byte seeds
// the sizes of the chunks (1-1024 bytes, as recv() delivers them to the
// client) in which the rest, the byte stream, goes into a
// SocketcandMessageBuffer; every message it gives goes to the client's frame
// parser (parse_socketcand_frame) and, if it is a send command, to the hub's
// (parse_socketcand_send). Findings besides crashes, UB and non-Error
// exceptions (fuzz_common.hpp):
//  - the buffer holds more than kMaxMessage - 1 bytes once drained, or more
//    than that plus one chunk at any time;
//  - a message that is not '<', no '<' or '>', '>' within kMaxMessage bytes;
//  - other messages, or another count of dropped ones, than from the same
//    stream appended in one piece (the split must not matter);
//  - an accepted frame with an id over 7FF, a DLC over 8, data beyond the DLC,
//    or one that does not come back the same through socketcand_frame().
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "autodrive/hil/transport.hpp"

#include "fuzz_common.hpp"

namespace {

using autodrive::hil::CanFrame;
using autodrive::hil::SocketcandMessageBuffer;

void finding(const char* what, const std::string& msg) {
  std::fprintf(stderr, "finding: %s (message of %zu bytes: '%.300s')\n", what, msg.size(), msg.c_str());
  std::abort();
}

void check_message(const std::string& msg) {
  if (msg.size() < 2 || msg.size() > SocketcandMessageBuffer::kMaxMessage || msg.front() != '<' || msg.back() != '>' ||
      msg.find_first_of("<>", 1) != msg.size() - 1) {
    finding("the buffer gave a malformed message", msg);
  }
}

void check_frame(const std::string& msg) {
  CanFrame f;
  f.id = 0xFFFF;  // untouched unless accepted
  if (!autodrive::hil::parse_socketcand_frame(msg, f)) {
    if (f.id != 0xFFFF) finding("a rejected frame changed its output", msg);
    return;
  }
  if (f.id > 0x7FF || f.dlc > 8) finding("an accepted frame has an id over 7FF or a DLC over 8", msg);
  for (std::size_t i = f.dlc; i < 8; ++i) {
    if (f.data[i] != 0) finding("an accepted frame has data beyond its DLC", msg);
  }
  CanFrame back;
  if (!autodrive::hil::parse_socketcand_frame(autodrive::hil::socketcand_frame(f, 1.5), back) || !(back == f)) {
    finding("an accepted frame does not survive socketcand_frame()", msg);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  std::uint32_t rng = 0x9E3779B9u ^ data[0];
  const char* stream = reinterpret_cast<const char*>(data + 1);
  const std::size_t n = size - 1;

  SocketcandMessageBuffer chunked;
  std::vector<std::string> got;
  std::string msg;
  for (std::size_t off = 0; off < n;) {
    rng = rng * 1664525u + 1013904223u;
    // Mostly short reads, sometimes up to the client's 1024-byte buffer.
    const std::size_t want = (rng >> 16) % 8 == 0 ? 1 + (rng >> 8) % 1024 : 1 + (rng >> 8) % 64;
    const std::size_t chunk = std::min(want, n - off);
    chunked.append(stream + off, chunk);
    off += chunk;
    if (chunked.buffered() > SocketcandMessageBuffer::kMaxMessage - 1 + chunk) {
      finding("the buffer holds more than a partial message and one chunk", std::string(stream, off));
    }
    while (chunked.next(msg)) {
      check_message(msg);
      got.push_back(msg);
    }
    if (chunked.buffered() > SocketcandMessageBuffer::kMaxMessage - 1) {
      finding("the drained buffer holds more than one partial message", std::string(stream, off));
    }
  }

  SocketcandMessageBuffer whole;
  whole.append(stream, n);
  std::size_t k = 0;
  while (whole.next(msg)) {
    if (k >= got.size() || msg != got[k]) finding("the messages depend on how the stream is split", msg);
    ++k;
  }
  if (k != got.size() || whole.dropped() != chunked.dropped()) {
    finding("the messages depend on how the stream is split", std::string(stream, n));
  }

  for (const std::string& m : got) {
    check_frame(m);
    if (m.rfind("< send ", 0) == 0) {
      autodrive::fuzz::expect_value_or_error([&] { (void)autodrive::hil::parse_socketcand_send(m); });
    }
  }
  return 0;
}
