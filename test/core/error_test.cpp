#include "autodrive/core/error.hpp"

#include <gtest/gtest.h>

#include "autodrive/core/command.hpp"
#include "autodrive/core/validate.hpp"

namespace autodrive {

TEST(Error, MessageNamesWhereAndWhat) {
  const Error e("mass_kg", "expected a value > 0, got -1");
  EXPECT_STREQ(e.what(), "mass_kg: expected a value > 0, got -1");
  const Error f = e.within("config/evan.yaml");
  EXPECT_EQ(f.where(), "config/evan.yaml: mass_kg");
  EXPECT_STREQ(f.what(), "config/evan.yaml: mass_kg: expected a value > 0, got -1");
}

TEST(Error, RequireHelpersRejectNanInfinityAndRange) {
  EXPECT_THROW(require::finite(std::nan(""), "x"), Error);
  EXPECT_THROW(require::positive(0.0, "x"), Error);
  EXPECT_THROW(require::positive(HUGE_VAL, "x"), Error);
  EXPECT_THROW(require::in_range(1.5, 0.0, 1.0, "x"), Error);
  EXPECT_NO_THROW(require::in_range(1.0, 0.0, 1.0, "x"));
  EXPECT_NO_THROW(require::non_negative(0.0, "x"));
  try {
    require::in_range(std::nan(""), 0.0, 1.0, "tyres.friction_coefficient");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.where(), "tyres.friction_coefficient");
    EXPECT_NE(std::string(e.what()).find("finite"), std::string::npos);
  }
}

TEST(Command, SignedPedalMapsToAcceleratorOrBrake) {
  const Command a = Command::from_signed_pedal(0.1, 40.0, Gear::kDrive);
  EXPECT_EQ(a.pedal_pct, 40.0);
  EXPECT_EQ(a.brake_pct, 0.0);
  const Command b = Command::from_signed_pedal(0.1, -250.0, Gear::kReverse);
  EXPECT_EQ(b.pedal_pct, 0.0);
  EXPECT_EQ(b.brake_pct, 100.0);
  EXPECT_EQ(b.signed_pedal_pct(), -100.0);
  EXPECT_EQ(gear_sign(Gear::kReverse), -1);
  EXPECT_EQ(gear_sign(Gear::kNeutral), 0);
  EXPECT_STREQ(to_string(Gear::kDrive), "D");
}

}  // namespace autodrive
