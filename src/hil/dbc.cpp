#include "autodrive/hil/dbc.hpp"

#include <cmath>
#include <regex>
#include <sstream>

#include "autodrive/core/error.hpp"

#include "util/files.hpp"
#include "util/numbers.hpp"

namespace autodrive::hil {

const DbcSignal& DbcMessage::signal(const std::string& n) const {
  for (const DbcSignal& s : signals) {
    if (s.name == n) return s;
  }
  throw Error("CAN message " + name, "no signal '" + n + "'");
}

namespace {
// The regular expressions admit the characters of a number, not its form
// ("-+0", 30 digits): the conversion checks.
double number(const std::string& s, const std::string& where, const char* field) {
  const auto d = util::to_double(s);
  if (!d || !std::isfinite(*d))
    throw Error(where, std::string("expected a finite number for ") + field + ", got '" + s + "'");
  return *d;
}
// Identifiers, lengths and bit positions: 0..2^20, so that sums of them cannot overflow.
int small_integer(const std::string& s, const std::string& where, const char* field) {
  const auto v = util::to_unsigned(s);
  if (!v || *v > (1ul << 20)) {
    throw Error(where, std::string("expected an integer 0..1048576 for ") + field + ", got '" + s + "'");
  }
  return static_cast<int>(*v);
}
}  // namespace

DbcDatabase DbcDatabase::parse(const std::string& text, const std::string& origin) {
  DbcDatabase db;
  static const std::regex bo(R"(^BO_\s+(\d+)\s+(\w+)\s*:\s*(\d+)\s+(\w+)\s*$)");
  static const std::regex sg(
      R"(^SG_\s+(\w+)\s*:\s*(\d+)\|(\d+)@([01])([+-])\s*\(([-+0-9.eE]+),([-+0-9.eE]+)\)\s*\[([-+0-9.eE]+)\|([-+0-9.eE]+)\]\s*\"([^\"]*)\".*$)");
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    std::string t = line.substr(first);
    while (!t.empty() && (t.back() == '\r' || t.back() == ' ')) t.pop_back();
    const std::string where = origin + ": line " + std::to_string(n);
    std::smatch m;
    if (t.rfind("BO_ ", 0) == 0) {
      if (!std::regex_match(t, m, bo)) throw Error(where, "malformed BO_ line: " + t);
      DbcMessage msg;
      const int id = small_integer(m[1], where, "the identifier");
      msg.name = m[2];
      msg.dlc = small_integer(m[3], where, "the DLC");
      msg.sender = m[4];
      if (id > 0x7FF) throw Error(where, "only 11-bit identifiers are supported, got " + std::string(m[1]));
      msg.id = static_cast<std::uint32_t>(id);
      if (msg.dlc < 1 || msg.dlc > 8) throw Error(where, "DLC must be 1..8, got " + std::string(m[3]));
      db.messages_.push_back(msg);
    } else if (t.rfind("SG_ ", 0) == 0) {
      if (db.messages_.empty()) throw Error(where, "SG_ before any BO_");
      if (!std::regex_match(t, m, sg)) throw Error(where, "malformed SG_ line: " + t);
      if (m[4] == "0") throw Error(where, "Motorola (big-endian) signals are not supported: " + std::string(m[1]));
      DbcSignal s;
      s.name = m[1];
      s.start_bit = small_integer(m[2], where, "the start bit");
      s.length = small_integer(m[3], where, "the length");
      s.is_signed = m[5] == "-";
      s.factor = number(m[6], where, "the factor");
      s.offset = number(m[7], where, "the offset");
      s.minimum = number(m[8], where, "the minimum");
      s.maximum = number(m[9], where, "the maximum");
      s.unit = m[10];
      DbcMessage& msg = db.messages_.back();
      if (s.length < 1 || s.length > 32 || s.start_bit + s.length > 8 * msg.dlc || s.factor == 0.0) {
        throw Error(where, "signal " + s.name + " does not fit message " + msg.name);
      }
      msg.signals.push_back(s);
    }
  }
  if (db.messages_.empty()) throw Error(origin, "no messages (BO_ lines)");
  return db;
}

DbcDatabase DbcDatabase::load(const std::string& path) {
  return parse(util::read_text_file(path, "CAN database"), path);
}

const DbcMessage& DbcDatabase::message(const std::string& name) const {
  for (const DbcMessage& m : messages_) {
    if (m.name == name) return m;
  }
  throw Error("CAN database", "no message '" + name + "'");
}

const DbcMessage* DbcDatabase::find(std::uint32_t id) const noexcept {
  for (const DbcMessage& m : messages_) {
    if (m.id == id) return &m;
  }
  return nullptr;
}

CanFrame DbcDatabase::encode(const std::string& name, const SignalValues& values) const {
  const DbcMessage& msg = message(name);
  CanFrame f;
  f.id = msg.id;
  f.dlc = static_cast<std::uint8_t>(msg.dlc);
  std::uint64_t bits = 0;
  for (const DbcSignal& s : msg.signals) {
    const auto it = values.find(s.name);
    const std::string where = name + "." + s.name;
    if (it == values.end()) throw Error(where, "missing value");
    const double v = it->second;
    if (!std::isfinite(v)) throw Error(where, "not finite");
    if (v < s.minimum - 1e-9 || v > s.maximum + 1e-9) {
      throw Error(where, "value " + std::to_string(v) + " outside [" + std::to_string(s.minimum) + ", " +
                             std::to_string(s.maximum) + "] " + s.unit);
    }
    const long long raw = std::llround((v - s.offset) / s.factor);
    const std::uint64_t mask = s.length == 64 ? ~0ull : ((1ull << s.length) - 1);
    bits |= (static_cast<std::uint64_t>(raw) & mask) << s.start_bit;
  }
  for (int i = 0; i < 8; ++i) f.data[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(bits >> (8 * i));
  return f;
}

SignalValues DbcDatabase::decode(const CanFrame& frame) const {
  const DbcMessage* msg = find(frame.id);
  if (msg == nullptr) throw Error("CAN frame 0x" + std::to_string(frame.id), "unknown identifier");
  if (frame.dlc < msg->dlc) {
    throw Error("CAN frame " + msg->name,
                "DLC " + std::to_string(frame.dlc) + ", expected " + std::to_string(msg->dlc));
  }
  std::uint64_t bits = 0;
  for (int i = 0; i < 8; ++i) bits |= static_cast<std::uint64_t>(frame.data[static_cast<std::size_t>(i)]) << (8 * i);
  SignalValues out;
  for (const DbcSignal& s : msg->signals) {
    const std::uint64_t mask = (1ull << s.length) - 1;
    std::uint64_t raw = (bits >> s.start_bit) & mask;
    long long value = static_cast<long long>(raw);
    if (s.is_signed && (raw >> (s.length - 1)) != 0) value -= static_cast<long long>(1ull << s.length);
    out[s.name] = static_cast<double>(value) * s.factor + s.offset;
  }
  return out;
}

std::uint8_t crc8_j1850(const std::uint8_t* data, std::size_t n) noexcept {
  std::uint8_t crc = 0xFF;
  for (std::size_t i = 0; i < n; ++i) {
    crc ^= data[i];
    for (int b = 0; b < 8; ++b)
      crc = (crc & 0x80) ? static_cast<std::uint8_t>((crc << 1) ^ 0x1D) : static_cast<std::uint8_t>(crc << 1);
  }
  return static_cast<std::uint8_t>(crc ^ 0xFF);
}

}  // namespace autodrive::hil
