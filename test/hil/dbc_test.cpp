#include "autodrive/hil/dbc.hpp"

#include <cstring>
#include <random>

#include <gtest/gtest.h>

#include "autodrive/core/error.hpp"
#include "autodrive/hil/protocol.hpp"

namespace autodrive::hil {
namespace {

const std::string kDbc = std::string(AUTODRIVE_SOURCE_DIR) + "/config/evan.dbc";

std::string error_of(const std::string& text) {
  try {
    DbcDatabase::parse(text, "t.dbc");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Dbc, ShippedDatabaseHasTheProtocol) {
  const DbcDatabase db = DbcDatabase::load(kDbc);
  EXPECT_EQ(db.messages().size(), 6u);
  const DbcMessage& eps = db.message("EPS_STATUS");
  EXPECT_EQ(eps.id, 0x101u);
  EXPECT_TRUE(eps.signal("DriverTorque").is_signed);
  EXPECT_DOUBLE_EQ(eps.signal("DriverTorque").factor, 0.01);
  EXPECT_EQ(eps.signal("Crc").start_bit, 56);
  EXPECT_NO_THROW(Protocol{db});
}

TEST(Dbc, EncodeDecodeRoundTripsWithinOneStep) {
  const DbcDatabase db = DbcDatabase::load(kDbc);
  std::mt19937 gen(3);
  for (const DbcMessage& m : db.messages()) {
    for (int k = 0; k < 200; ++k) {
      SignalValues v;
      for (const DbcSignal& s : m.signals) {
        std::uniform_real_distribution<double> d(s.minimum, s.maximum);
        v[s.name] = s.length == 1 || s.factor == 1.0 ? std::round(d(gen)) : d(gen);
      }
      const SignalValues back = db.decode(db.encode(m.name, v));
      for (const DbcSignal& s : m.signals)
        EXPECT_NEAR(back.at(s.name), v[s.name], 0.5 * s.factor) << m.name << "." << s.name;
    }
  }
  // Known bytes (checked against cantools by scripts/cantools_crosscheck.py too).
  const CanFrame f = db.encode("EPS_STATUS", {{"SteerAngle", -0.5},
                                              {"SteerRate", 1.25},
                                              {"DriverTorque", -2.5},
                                              {"Override", 1},
                                              {"Fault", 2},
                                              {"Counter", 7},
                                              {"Crc", 0}});
  const std::array<std::uint8_t, 8> expect = {0x0c, 0xfe, 0xe2, 0x04, 0x06, 0xff, 0x75, 0x00};
  EXPECT_EQ(f.data, expect);
}

TEST(Dbc, BadValuesAndFilesAreErrorsThatSayWhere) {
  const DbcDatabase db = DbcDatabase::load(kDbc);
  SignalValues v = {{"AccelCmd", 120.0}, {"BrakeCmd", 0.0}, {"Enable", 1}, {"Counter", 0}, {"Crc", 0}};
  try {
    db.encode("PEDAL_CMD", v);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("PEDAL_CMD.AccelCmd"), std::string::npos) << e.what();
  }
  v["AccelCmd"] = std::nan("");
  EXPECT_THROW(db.encode("PEDAL_CMD", v), Error);
  v.erase("AccelCmd");
  EXPECT_THROW(db.encode("PEDAL_CMD", v), Error);
  CanFrame unknown;
  unknown.id = 0x555;
  EXPECT_THROW(db.decode(unknown), Error);
  EXPECT_NE(error_of("BO_ 256 X: 8 A\n SG_ S : 0|8@0+ (1,0) [0|1] \"\" B\n").find("line 2: Motorola"),
            std::string::npos);
  EXPECT_NE(error_of("BO_ 256 X: 8 A\n SG_ S : 60|8@1+ (1,0) [0|1] \"\" B\n").find("does not fit"), std::string::npos);
  EXPECT_NE(error_of("BO_ 256 X 8 A\n").find("line 1: malformed BO_"), std::string::npos);
  EXPECT_NE(error_of("VERSION \"\"\n").find("no messages"), std::string::npos);
  // Found by fuzz_dbc: characters of a number that do not form one, and numbers too large.
  EXPECT_NE(error_of("BO_ 256 X: 8 A\n SG_ S : 0|8@1+ (1,0) [-+00|300] \"\" B\n")
                .find("line 2: expected a finite number for the minimum, got '-+00'"),
            std::string::npos);
  EXPECT_NE(error_of("BO_ 99999999999999999999999 X: 8 A\n").find("line 1: expected an integer 0..1048576"),
            std::string::npos);
  EXPECT_NE(
      error_of("BO_ 256 X: 8 A\n SG_ S : 0|2147483647@1+ (1,0) [0|1] \"\" B\n").find("line 2: expected an integer"),
      std::string::npos);
}

TEST(Crc8, J1850CheckValue) {
  const char* s = "123456789";
  EXPECT_EQ(crc8_j1850(reinterpret_cast<const std::uint8_t*>(s), std::strlen(s)), 0x4B);
}

TEST(Protocol, CountersAdvanceAndCorruptFramesAreCaught) {
  Protocol tx(DbcDatabase::load(kDbc)), rx(DbcDatabase::load(kDbc));
  for (int i = 0; i < 40; ++i) {
    const CanFrame f = tx.encode(EpsStatus{0.1, 0.0, 1.0, false, 0});
    ASSERT_EQ(rx.check(f), FrameCheck::kOk) << i;  // wraps 15 -> 0
    EXPECT_NEAR(rx.eps_status(f).driver_torque_nm, 1.0, 1e-9);
  }
  CanFrame f = tx.encode(EpsStatus{});
  f.data[0] ^= 0x01;  // one bit flipped on the wire
  EXPECT_EQ(rx.check(f), FrameCheck::kBadCrc);
  tx.encode(EpsStatus{});  // a frame lost
  f = tx.encode(EpsStatus{});
  EXPECT_EQ(rx.check(f), FrameCheck::kBadCounter);
  f.dlc = 4;
  EXPECT_EQ(rx.check(f), FrameCheck::kBadLength);
  f.id = 0x7FF;
  EXPECT_EQ(rx.check(f), FrameCheck::kUnknownId);
}

}  // namespace
}  // namespace autodrive::hil
