#include "autodrive/hil/gate.hpp"

#include <gtest/gtest.h>

namespace autodrive::hil {
namespace {

const std::string kDbc = std::string(AUTODRIVE_SOURCE_DIR) + "/config/evan.dbc";

// The rig's side of the bus: encodes what the EPS and the pedal box send.
struct Rig {
  Protocol p{DbcDatabase::load(kDbc)};
  CanFrame eps(double torque = 0.0, int fault = 0, bool override_flag = false) {
    return p.encode(EpsStatus{0.0, 0.0, torque, override_flag, fault});
  }
  CanFrame pedals(double accel = 0.0, double brake = 0.0, double accel2 = -1.0) {
    return p.encode(PedalStatus{accel, accel2 < 0.0 ? accel : accel2, brake, 0});
  }
};

struct Engaged {
  DriveByWireGate gate{DbcDatabase::load(kDbc)};
  Rig rig;
  double t{0.0};
  Engaged() {
    gate.on_frame(rig.eps(), t);
    gate.on_frame(rig.pedals(), t);
    gate.on_heartbeat(t);
    EXPECT_TRUE(gate.request_auto(t)) << gate.reason();
  }
  // One 10 ms bus cycle with a fresh command and heartbeat.
  ActuatorRequest cycle(const Command& c, double torque = 0.0, double brake = 0.0) {
    t += 0.01;
    gate.on_command(c, t);
    gate.on_heartbeat(t);
    gate.on_frame(rig.eps(torque), t);
    gate.on_frame(rig.pedals(0.0, brake), t);
    return gate.update(t);
  }
};

TEST(Gate, FollowsFreshCommandsWithinRateLimits) {
  Engaged e;
  ActuatorRequest r = e.cycle(Command{0.5, 50.0, 0.0, Gear::kDrive});
  EXPECT_EQ(e.gate.mode(), GateMode::kAuto);
  EXPECT_TRUE(r.steer.enable);
  EXPECT_NEAR(r.steer.angle_rad, 0.006, 1e-9);  // 0.6 rad/s x 10 ms
  EXPECT_NEAR(r.pedals.accel_pct, 2.0, 1e-9);   // 200 %/s x 10 ms
  for (int i = 0; i < 100; ++i) r = e.cycle(Command{0.5, 50.0, 0.0, Gear::kDrive});
  EXPECT_NEAR(r.steer.angle_rad, 0.5, 1e-9);
  EXPECT_NEAR(r.pedals.accel_pct, 50.0, 1e-9);
  r = e.cycle(Command{2.0, 0.0, 0.0, Gear::kDrive});  // beyond the lock
  for (int i = 0; i < 100; ++i) r = e.cycle(Command{2.0, 0.0, 0.0, Gear::kDrive});
  EXPECT_NEAR(r.steer.angle_rad, 0.6, 1e-9);
}

TEST(Gate, StaleCommandsDisengageToManualWithZeroRequests) {
  Engaged e;
  e.cycle(Command{0.1, 30.0, 0.0, Gear::kDrive});
  for (int i = 0; i < 15; ++i) {  // 150 ms of heartbeat but no command
    e.t += 0.01;
    e.gate.on_heartbeat(e.t);
    const ActuatorRequest r = e.gate.update(e.t);
    if (e.gate.mode() == GateMode::kManual) {
      EXPECT_FALSE(r.steer.enable);
      EXPECT_FALSE(r.pedals.enable);
      EXPECT_EQ(r.pedals.accel_pct, 0.0);  // the driver's own pedal (none)
      EXPECT_GE(e.t, 0.01 + 0.1 - 1e-9);
      break;
    }
  }
  EXPECT_EQ(e.gate.mode(), GateMode::kManual);
  EXPECT_NE(e.gate.reason().find("older"), std::string::npos);
}

TEST(Gate, CorruptFramesAreCountedAndFiveInARowLatchAFault) {
  Engaged e;
  for (int i = 0; i < 4; ++i) {
    CanFrame f = e.rig.eps();
    f.data[2] ^= 0x10;
    e.gate.on_frame(f, e.t);
  }
  EXPECT_EQ(e.gate.rejected_frames(), 4);
  EXPECT_EQ(e.gate.faults(), 0u);  // a good frame resets the run
  e.cycle(Command{});
  for (int i = 0; i < 5; ++i) {
    CanFrame f = e.rig.pedals();
    f.data[7] ^= 0xFF;
    e.gate.on_frame(f, e.t);
  }
  EXPECT_NE(e.gate.faults() & kFaultBus, 0u);
  EXPECT_EQ(e.gate.mode(), GateMode::kManual);
  EXPECT_FALSE(e.gate.request_auto(e.t));  // refused while latched ...
  e.cycle(Command{});                      // ... even after good frames again
  EXPECT_FALSE(e.gate.request_auto(e.t));
  e.gate.clear_faults();
  EXPECT_TRUE(e.gate.request_auto(e.t)) << e.gate.reason();
}

TEST(Gate, DriverTorqueOverridesAndEnableNeedsAReleaseFirst) {
  Engaged e;
  e.cycle(Command{}, 5.0);  // 5 N m: not yet 100 ms
  EXPECT_EQ(e.gate.mode(), GateMode::kAuto);
  for (int i = 0; i < 11; ++i) e.cycle(Command{}, 5.0);
  EXPECT_EQ(e.gate.mode(), GateMode::kManual);
  EXPECT_TRUE(e.gate.override_latched());
  EXPECT_FALSE(e.gate.request_auto(e.t));  // still holding the wheel
  e.cycle(Command{}, 0.5);                 // released
  EXPECT_TRUE(e.gate.request_auto(e.t)) << e.gate.reason();
  EXPECT_FALSE(e.gate.override_latched());
}

TEST(Gate, DriverBrakeOverridesAndTheDriversPedalIsNeverReduced) {
  Engaged e;
  e.cycle(Command{0.0, 20.0, 0.0, Gear::kDrive});
  e.cycle(Command{0.0, 20.0, 0.0, Gear::kDrive}, 0.0, 40.0);
  EXPECT_EQ(e.gate.mode(), GateMode::kManual);
  EXPECT_NE(e.gate.reason().find("brake"), std::string::npos);
  const ActuatorRequest r = e.cycle(Command{0.0, 20.0, 0.0, Gear::kDrive}, 0.0, 40.0);
  EXPECT_GE(r.pedals.brake_pct, 40.0);  // MANUAL: at least the driver's own brake
  EXPECT_EQ(r.pedals.accel_pct, 0.0);
}

TEST(Gate, FaultsFromTheRigDisengageAndRefuseEnable) {
  Engaged e;
  e.gate.on_frame(e.rig.eps(0.0, 1), e.t);  // EPS motor fault
  EXPECT_NE(e.gate.faults() & kFaultEps, 0u);
  EXPECT_EQ(e.gate.mode(), GateMode::kManual);
  EXPECT_FALSE(e.gate.request_auto(e.t));
  Engaged p;
  p.gate.on_frame(p.rig.pedals(30.0, 0.0, 10.0), p.t);  // the two channels disagree
  EXPECT_NE(p.gate.faults() & kFaultPedals, 0u);
}

TEST(Gate, LostHeartbeatMeansAControlledStop) {
  Engaged e;
  for (int i = 0; i < 50; ++i) e.cycle(Command{0.2, 30.0, 0.0, Gear::kDrive});
  ActuatorRequest r;
  for (int i = 0; i < 100; ++i) {  // commands still come, the heartbeat does not (1 s)
    e.t += 0.01;
    e.gate.on_command(Command{0.2, 30.0, 0.0, Gear::kDrive}, e.t);
    r = e.gate.update(e.t);
  }
  EXPECT_EQ(e.gate.mode(), GateMode::kStopping);
  EXPECT_TRUE(r.pedals.enable);
  EXPECT_EQ(r.pedals.accel_pct, 0.0);
  EXPECT_NEAR(r.pedals.brake_pct, 31.25, 1e-9);
  EXPECT_NEAR(r.steer.angle_rad, 0.2, 1e-9);  // the wheel held
}

}  // namespace
}  // namespace autodrive::hil
