#pragma once
// CAN frames and a DBC database: the e-van's protocol lives in one file
// (config/evan.dbc), which this codec reads at run time, so the file is the
// single source of truth for IDs, bit positions, scales and ranges.

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace autodrive::hil {

struct CanFrame {
  std::uint32_t id{0};  ///< 11-bit standard identifier
  std::uint8_t dlc{8};
  std::array<std::uint8_t, 8> data{};
  bool operator==(const CanFrame& o) const noexcept { return id == o.id && dlc == o.dlc && data == o.data; }
};

struct DbcSignal {
  std::string name;
  int start_bit{0};  ///< Intel (little-endian) bit numbering
  int length{1};
  bool is_signed{false};
  double factor{1.0};
  double offset{0.0};
  double minimum{0.0};
  double maximum{0.0};
  std::string unit;
};

struct DbcMessage {
  std::uint32_t id{0};
  std::string name;
  int dlc{8};
  std::string sender;
  std::vector<DbcSignal> signals;
  const DbcSignal& signal(const std::string& name) const;  ///< throws autodrive::Error
};

using SignalValues = std::map<std::string, double>;

class DbcDatabase {
 public:
  /// Parses BO_ / SG_ lines (Intel byte order only; Motorola signals are an
  /// error naming the line). Throws autodrive::Error with file and line.
  static DbcDatabase parse(const std::string& text, const std::string& origin);
  static DbcDatabase load(const std::string& path);

  const DbcMessage& message(const std::string& name) const;  ///< throws autodrive::Error
  const DbcMessage* find(std::uint32_t id) const noexcept;
  const std::vector<DbcMessage>& messages() const noexcept { return messages_; }

  /// Physical values -> frame: every signal of the message must be given, finite
  /// and within [min, max]; raw values are rounded. Throws autodrive::Error.
  CanFrame encode(const std::string& message, const SignalValues& values) const;
  /// Frame -> physical values. Throws autodrive::Error for an unknown id or a short frame.
  SignalValues decode(const CanFrame& frame) const;

 private:
  std::vector<DbcMessage> messages_;
};

/// CRC-8 SAE J1850 (polynomial 0x1D, init 0xFF, final xor 0xFF) of the first n bytes.
std::uint8_t crc8_j1850(const std::uint8_t* data, std::size_t n) noexcept;

}  // namespace autodrive::hil
