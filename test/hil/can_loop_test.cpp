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
    // The EPS measures the wheel somewhere other than the command and the
    // centre (still on its way), so that "held where it is" is told apart
    // from both "centred" and "the last command held".
    rig.steering_rad = 0.13;
    loop.set_link_fault(fault);
    for (int i = 0; i < 2; ++i) applied = loop.step(drive, rig, t += 0.1);
    EXPECT_EQ(loop.rig_timeouts(), 0);  // 0.2 s: within the watchdog's 0.25 s
    applied = loop.step(drive, rig, t += 0.1);
    EXPECT_EQ(loop.rig_timeouts(), 1);
    EXPECT_EQ(applied.pedal_pct, 0.0);
    EXPECT_EQ(applied.brake_pct, 50.0);
    EXPECT_EQ(applied.steering_rad, 0.13);  // the wheel held where it is
    if (fault.corrupt) {
      EXPECT_GT(loop.rejected_by_rig(), 0);
    }
    loop.set_link_fault({});
    for (int i = 0; i < 10; ++i) applied = loop.step(drive, rig, t += 0.1);
    EXPECT_NEAR(applied.pedal_pct, 20.0, 0.5) << "valid frames again end the watchdog's brake";
    EXPECT_EQ(loop.rig_timeouts(), 1);
  }
  EXPECT_THROW(CanLoop(DbcDatabase::load(kDbc), GateConfig{}, "", 0.0), Error);
  EXPECT_THROW(CanLoop(DbcDatabase::load(kDbc), GateConfig{}, "", 0.25, 0.0), Error);
}

// MANUAL with a driver at the rig: the van gets the hand wheel (over the
// steering ratio) and the pedals as the car computer reads them on the bus,
// whatever the controller asks; after the driver lets go the gate engages and
// the controller's command drives again. Without a driver, MANUAL holds the
// wheel where it is and applies no pedal, as before.
TEST(CanLoop, InManualTheDriversWheelAndPedalsDriveTheVanThroughTheBus) {
  CanLoop loop(DbcDatabase::load(kDbc), GateConfig{}, "", 0.25, 15.0);
  RigState rig;
  rig.driver_present = true;
  rig.driver_wheel_rad = 4.5;  // 0.3 rad at the road wheel
  rig.driver_accel_pct = 12.0;
  rig.driver_brake_pct = 0.0;
  const Command controller{-0.2, 40.0, 0.0, Gear::kDrive};
  Command applied;
  double t = 0.0;
  for (int i = 0; i < 3; ++i) applied = loop.step(controller, rig, t += 0.1);
  EXPECT_EQ(loop.gate().mode(), GateMode::kManual);
  EXPECT_NEAR(applied.steering_rad, 0.3, 1e-3);  // the wheel's 0.001 rad resolution, over 15
  EXPECT_NEAR(applied.pedal_pct, 12.0, 0.5);
  EXPECT_NEAR(applied.brake_pct, 0.0, 0.5);
  EXPECT_NEAR(loop.gate().driver_inputs().wheel_rad, 4.5, 1e-3);
  rig.driver_accel_pct = 0.0;
  rig.driver_brake_pct = 60.0;  // the driver stops at the entrance
  applied = loop.step(controller, rig, t += 0.1);
  EXPECT_NEAR(applied.brake_pct, 60.0, 0.5);
  EXPECT_FALSE(loop.engage(rig, t)) << "the gate must refuse while the driver brakes";
  rig = RigState{};  // lets go: hands and feet off
  rig.steering_rad = 0.3;
  ASSERT_TRUE(loop.engage(rig, t += 0.1)) << loop.gate().reason();
  for (int i = 0; i < 10; ++i) applied = loop.step(controller, rig, t += 0.1);
  EXPECT_NEAR(applied.steering_rad, -0.2, 0.01);
  EXPECT_NEAR(applied.pedal_pct, 40.0, 0.5);

  CanLoop nobody(DbcDatabase::load(kDbc), GateConfig{}, "", 0.25, 15.0);
  RigState empty;
  empty.steering_rad = 0.1;
  applied = nobody.step(controller, empty, 0.1);
  EXPECT_EQ(applied.steering_rad, 0.1);
  EXPECT_EQ(applied.pedal_pct, 0.0);
}

}  // namespace
}  // namespace autodrive::hil
