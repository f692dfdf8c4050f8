#include "autodrive/stack/stack.hpp"

#include <chrono>
#include <cmath>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "autodrive/core/error.hpp"
#include "autodrive/map/map_io.hpp"
#include "autodrive/map/parking_lot.hpp"
#include "autodrive/sim/scenario.hpp"
#include "autodrive/vehicle/plant.hpp"

namespace autodrive::stack {
namespace {

const std::string kSource = AUTODRIVE_SOURCE_DIR;

// The stack on the van of reverse_parking (entrance -> B05, reverse-in), fed
// perfect measurements: the true speed and yaw rate, a GPS fix every step, no
// range sensors. What the host does, in a dozen lines.
struct Drive {
  sim::Scenario sc = sim::load_scenario(kSource + "/config/scenarios/reverse_parking.yaml");
  StackConfig config = sim::stack_config(sc, ControllerOverrides{2.0, std::nullopt, std::nullopt});
  map::ParkingLot lot = map::load_parking_lot(sc.lot_file);
  map::OccupancyGrid grid = map::load_map(lot.map_file);

  struct Result {
    End end{End::kNone};
    int steps{0};
    int steps_before_plan{0};      ///< steps until the first plan was taken
    bool braked_until_plan{true};  ///< each of those held the brake, with no controller
    double plan_taken_s{-1.0};
    int plans{0};
  };

  Result run(const StackOptions& options) {
    const std::vector<Pose2> goals = space_goals(config, lot, "B05", planning::ParkingChoice::kReverseIn);
    VehicleState init;
    init.pose = lot.entrance;
    vehicle::VehiclePlant plant(config.vehicle, vehicle::BodyModel::kKinematic, init);
    Stack stack(config, grid, Task::park(goals), lot.entrance, Mode::kAuto, 0.0, options);
    Result r;
    r.plans = static_cast<int>(stack.take_plans().size());
    if (r.plans > 0) r.plan_taken_s = 0.0;
    for (double t = 0.0; stack.active() && t < 90.0; t += config.control_dt_s, ++r.steps) {
      const VehicleState s = plant.snapshot().state;
      Measurements m;
      m.t_s = t;
      m.speed_mps = s.vx_mps;
      m.yaw_rate_radps = s.yaw_rate_radps;
      m.motion = s;
      m.gps = s.pose;
      const StackOutput out = stack.step(m);
      if (r.plan_taken_s < 0.0) {
        if (out.plans.empty()) {
          ++r.steps_before_plan;
          r.braked_until_plan = r.braked_until_plan && !out.controlled && out.command && out.command->brake_pct > 0.0 &&
                                out.command->pedal_pct == 0.0;
        } else {
          r.plan_taken_s = out.plans.front().t_s;
        }
      }
      r.plans += static_cast<int>(out.plans.size());
      // On a real clock while the search runs (the simulated van would
      // otherwise stand its 90 s in a few milliseconds).
      if (stack.supervisor().planning()) std::this_thread::sleep_for(std::chrono::milliseconds(100));
      for (int i = 0; i < 50; ++i) plant.step(*out.command, 0.002);
    }
    r.end = stack.end();
    return r;
  }
};

TEST(Stack, ParksTheVanWithEveryPlanMadeWithinItsStep) {
  Drive d;
  const Drive::Result r = d.run({});
  EXPECT_EQ(r.end, End::kParked);
  EXPECT_DOUBLE_EQ(r.plan_taken_s, 0.0);  // made at construction
  EXPECT_EQ(r.plans, 1);
}

// The search on its own thread: the steps go on meanwhile, braked, and the
// plan is taken at the first step after it is done; the van parks the same.
TEST(Stack, ParksTheVanWithTheSearchBesideTheSteps) {
  Drive d;
  StackOptions o;
  o.plan_async = true;
  const Drive::Result r = d.run(o);
  EXPECT_EQ(r.end, End::kParked);
  EXPECT_EQ(r.plans, 1);
  EXPECT_TRUE(r.braked_until_plan);
  EXPECT_NEAR(r.plan_taken_s, r.steps_before_plan * d.config.control_dt_s, 1e-9);
}

// A planning latency: the plan made at construction is taken 0.5 s later
// (the van braked meanwhile, the controller idle), and the van parks.
TEST(Stack, WithAPlanningLatencyThePlanIsTakenThatLongAfterAndTheVanParks) {
  Drive d;
  StackOptions o;
  o.plan_latency_s = 0.5;
  const Drive::Result r = d.run(o);
  EXPECT_EQ(r.end, End::kParked);
  EXPECT_EQ(r.plans, 1);
  EXPECT_TRUE(r.braked_until_plan);
  EXPECT_NEAR(r.plan_taken_s, 0.5, 1e-9);
  for (const double bad : {-0.1, std::nan(""), 61.0}) {
    o.plan_latency_s = bad;
    try {
      Stack(d.config, d.grid, Task::park({d.lot.entrance}), d.lot.entrance, Mode::kManual, 0.0, o);
      ADD_FAILURE() << "plan_latency_s " << bad << " accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("plan_latency_s"), std::string::npos) << e.what();
    }
  }
}

TEST(Stack, ABadConfigurationIsRefusedWithTheField) {
  Drive d;
  StackConfig bad = d.config;
  bad.safety.blocked_margin_m = 0.5;  // above the planning margin
  try {
    Stack(bad, d.grid, Task::park({d.lot.entrance}), d.lot.entrance, Mode::kManual);
    ADD_FAILURE() << "a bad configuration accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("safety.blocked_margin_m"), std::string::npos) << e.what();
  }
}

// A host whose space is picked later (the ROS stack node): AUTO without
// goals stands braked and plans nothing; the goals come, it plans at once.
TEST(Stack, WithoutGoalsTheVanStandsUntilASpaceIsPicked) {
  Drive d;
  Stack stack(d.config, d.grid, Task::park({}), d.lot.entrance, Mode::kAuto);
  EXPECT_TRUE(stack.take_plans().empty());
  Measurements m;
  m.motion.pose = d.lot.entrance;
  m.gps = d.lot.entrance;
  for (int i = 0; i < 5; ++i) {
    m.t_s = 0.1 * i;
    const StackOutput out = stack.step(m);
    EXPECT_FALSE(out.controlled);
    ASSERT_TRUE(out.command);
    EXPECT_GT(out.command->brake_pct, 0.0);
  }
  ASSERT_TRUE(stack.set_goals(space_goals(d.config, d.lot, "B05", planning::ParkingChoice::kReverseIn), 0.5));
  const std::vector<PlanReport> plans = stack.take_plans();
  ASSERT_EQ(plans.size(), 1u);
  EXPECT_TRUE(plans.front().solved);
  m.t_s = 0.6;
  EXPECT_TRUE(stack.step(m).controlled);
  EXPECT_EQ(stack.mode(), Mode::kAuto);
}

}  // namespace
}  // namespace autodrive::stack
