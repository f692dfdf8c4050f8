#include "autodrive/hil/can_loop.hpp"

#include <gtest/gtest.h>

#include "autodrive/core/error.hpp"
#include "autodrive/hil/dbc.hpp"

namespace autodrive::hil {
namespace {

const std::string kDbc = std::string(AUTODRIVE_SOURCE_DIR) + "/config/evan.dbc";

// Faults on the link to the rig: lost, corrupt or late command frames trip the
// rig's watchdog, which brakes and holds the wheel instead of holding the last
// command; valid frames in time end it.
TEST(CanLoop, LostCorruptOrLateCommandsTripTheRigsWatchdog) {
  for (const LinkFault fault :
       {LinkFault{true, false, 0.0}, LinkFault{false, true, 0.0}, LinkFault{false, false, 0.5}}) {
    GateConfig gc;
    gc.command_timeout_s = 0.15;
    CanLoop loop(DbcDatabase::load(kDbc), gc, "", 0.25);
    RigState rig;
    ASSERT_TRUE(loop.engage(rig, 0.0));
    const Command drive{0.2, 20.0, 0.0, Gear::kDrive};
    double t = 0.0;
    Command applied;
    for (int i = 0; i < 5; ++i) applied = loop.step(drive, rig, t += 0.1);
    EXPECT_NEAR(applied.steering_rad, 0.2, 0.01);
    EXPECT_NEAR(applied.pedal_pct, 20.0, 0.5);
    loop.set_link_fault(fault);
    for (int i = 0; i < 2; ++i) applied = loop.step(drive, rig, t += 0.1);
    EXPECT_EQ(loop.rig_timeouts(), 0);  // 0.2 s: within the watchdog's 0.25 s
    applied = loop.step(drive, rig, t += 0.1);
    EXPECT_EQ(loop.rig_timeouts(), 1);
    EXPECT_EQ(applied.pedal_pct, 0.0);
    EXPECT_EQ(applied.brake_pct, 50.0);
    EXPECT_EQ(applied.steering_rad, rig.steering_rad);  // the wheel held where it is
    if (fault.corrupt) {
      EXPECT_GT(loop.rejected_by_rig(), 0);
    }
    loop.set_link_fault({});
    for (int i = 0; i < 10; ++i) applied = loop.step(drive, rig, t += 0.1);
    EXPECT_NEAR(applied.pedal_pct, 20.0, 0.5) << "valid frames again end the watchdog's brake";
    EXPECT_EQ(loop.rig_timeouts(), 1);
  }
  EXPECT_THROW(CanLoop(DbcDatabase::load(kDbc), GateConfig{}, "", 0.0), Error);
}

}  // namespace
}  // namespace autodrive::hil
