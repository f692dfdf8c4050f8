#include "autodrive/stack/supervisor.hpp"

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "autodrive/core/error.hpp"
#include "autodrive/map/occupancy_grid.hpp"
#include "autodrive/planning/reeds_shepp.hpp"
#include "autodrive/stack/planner.hpp"

namespace autodrive::stack {
namespace {

using control::ControlStatus;

// One control step as the supervisor sees it: the van on a straight lane (the
// path runs along y = 10 from x = 2 to x = 30), its measurements and the
// controller's output.
struct Step {
  double x{10.0}, y{10.0}, yaw{0.0};
  double v{1.0};         ///< measured speed
  double steering{0.0};  ///< measured road-wheel angle
  double command{0.0};   ///< the controller's steering command
  ControlStatus status{ControlStatus::kOk};
  double cross_track{0.0};
  double remaining{25.0};  ///< in the path's segment
  bool localized{true};
  bool with_path{true};  ///< false: the supervisor is given no path (only its own-arc check watches)
};

// A 40 x 20 m lot, the van's default geometry (its body reaches 3.52 m ahead
// of the rear axle, 0.92 m to each side), the stack's default rules.
struct Lane {
  map::OccupancyGrid grid{80, 40, 0.5, {0.0, 0.0}};
  StackConfig config;
  Path path;
  std::optional<collision::FclCollisionChecker> body, blocked;
  std::optional<Supervisor> sup;
  double t{0.0};
  std::vector<Event> events;

  Lane() {
    std::vector<Pose2> poses;
    for (int i = 0; i <= 280; ++i) poses.push_back({2.0 + 0.1 * i, 10.0, 0.0});
    path = Path::from_poses(poses, std::vector<Direction>(poses.size(), Direction::kForward));
  }
  void occupy(double x0, double y0, double x1, double y1) {
    for (double x = x0; x < x1; x += 0.5) {
      for (double y = y0; y < y1; y += 0.5) {
        grid.set(static_cast<int>(x / 0.5), static_cast<int>(y / 0.5), map::OccupancyGrid::kOccupied);
      }
    }
  }
  // Starts in AUTO with a plan made with `margin_m` (the planning margin by default).
  void start(double margin_m = -1.0, bool route = false) {
    collision::Footprint f = van_footprint(config.vehicle);
    body.emplace(f, grid, std::vector<map::Polygon>{});
    f.margin_m = config.safety.blocked_margin_m;
    blocked.emplace(f, grid, std::vector<map::Polygon>{});
    sup.emplace(config, route ? nullptr : &*body, route ? nullptr : &*blocked);
    sup->set_goals({path.back().pose}, route);
    const auto first = sup->start(Mode::kAuto, 0.0);
    EXPECT_TRUE(first && first->reason == PlanReason::kStart);
    sup->on_plan(*first, true, margin_m < 0.0 ? config.safety.planning_margin_m : margin_m, 0.0);
    take();
  }
  SupervisorOutput step(const Step& s) {
    t += 0.1;
    control::ControlOutput out;
    out.command = Command{s.command, 10.0, 0.0, Gear::kDrive};
    out.status = s.status;
    out.tracking.index = static_cast<std::size_t>(std::clamp((s.x - 2.0) / 0.1, 0.0, 280.0));
    out.tracking.s_m = path[out.tracking.index].s_m;
    out.tracking.cross_track_m = s.cross_track;
    out.tracking.remaining_in_segment_m = s.remaining;
    SupervisorInput in;
    in.t_s = t;
    in.pose = {s.x, s.y, s.yaw};
    in.speed_mps = s.v;
    in.steering_rad = s.steering;
    in.localized = s.localized;
    in.last_fix_s = s.localized ? t : 0.0;
    in.control = sup->may_drive(s.localized) ? &out : nullptr;
    in.path = s.with_path ? &path : nullptr;
    const SupervisorOutput o = sup->step(in);
    take();
    return o;
  }
  void take() {
    for (Event& e : sup->take_events()) events.push_back(std::move(e));
  }
  int count(const std::string& type) const {
    return static_cast<int>(
        std::count_if(events.begin(), events.end(), [&](const Event& e) { return e.type == type; }));
  }
  std::string last(const std::string& type) const {
    for (auto it = events.rbegin(); it != events.rend(); ++it) {
      if (it->type == type) return it->detail;
    }
    return "(none)";
  }
};

// The brake of an emergency stop at the default 4 m/s^2 with 8 m/s^2 brakes.
constexpr double kStopBrakePct = 50.0;

TEST(Supervisor, DrivesUntouchedWhileEveryMonitorIsQuiet) {
  Lane lane;
  lane.start();
  for (int i = 0; i < 50; ++i) {
    const SupervisorOutput o = lane.step({10.0 + 0.1 * i});
    EXPECT_EQ(o.mode, Mode::kAuto);
    EXPECT_FALSE(o.command);
    EXPECT_FALSE(o.plan);
  }
  EXPECT_EQ(lane.sup->emergency_stops(), 0);
  EXPECT_EQ(lane.sup->replans(), 0);
}

// Localisation lost: a stop that waits for the localiser, however long the van stands.
TEST(Supervisor, LosingLocalisationStopsTheVanAndItResumesOnlyWhenLocalisedAgain) {
  Lane lane;
  lane.start();
  Step s;
  s.localized = false;
  SupervisorOutput o = lane.step(s);
  EXPECT_EQ(o.mode, Mode::kEmergencyStop);
  ASSERT_TRUE(o.command);
  EXPECT_DOUBLE_EQ(o.command->brake_pct, kStopBrakePct);
  EXPECT_DOUBLE_EQ(o.command->pedal_pct, 0.0);
  EXPECT_NE(lane.last("emergency_stop").find("localization lost"), std::string::npos);
  s.v = 0.0;
  for (int i = 0; i < 30; ++i) EXPECT_FALSE(lane.step(s).plan) << "resumed while not localised";
  s.localized = true;
  o = lane.step(s);
  ASSERT_TRUE(o.plan);
  EXPECT_EQ(o.plan->reason, PlanReason::kResume);
  lane.sup->on_plan(*o.plan, true, 0.3, lane.t);
  EXPECT_EQ(lane.sup->mode(), Mode::kAuto);
  EXPECT_EQ(lane.sup->emergency_stops(), 1);
}

// The van's own arc (measured speed and steering, whatever the command) meets
// an obstacle within what it covers before it can stand (one control period,
// then its stopping distance) plus a margin up to the segment's end: a
// full-brake stop. The path itself passes clear of it.
TEST(Supervisor, ACollisionOnTheVansOwnArcBrakesWithEverything) {
  const double steering = 0.6;
  const double kappa = std::tan(steering) / 2.472;
  struct Case {
    double steering, v, remaining, obstacle_at_m;  ///< the obstacle ahead of the bumper where the van is this far along
    bool stops;
  };
  // At 3 m/s: 0.3 m to the next check + 1.125 m stopping distance; + 0.5 m margin.
  for (const Case c : {Case{steering, 3.0, 25.0, 1.8, true},     // the EPS turns left while commanded straight
                       Case{0.0, 3.0, 25.0, 1.8, false},         // straight on: clear
                       Case{steering, 3.0, 1.0, 1.8, false},     // the segment ends first: the van stops there anyway
                       Case{steering, 3.0, 0.05, 1.2, true},     // too fast to stop at the segment's end
                       Case{steering, 0.5, 0.0, 0.3, false},     // at 0.5 m/s it covers 0.08 m
                       Case{steering, 0.5, 0.0, 0.06, true}}) {  // past the end of its segment
    const Pose2 ahead = planning::drive_arc({10.0, 10.0, 0.0}, kappa, c.obstacle_at_m);
    // The body reaches 3.52 m ahead of the rear axle: a post (one 5 cm cell) just beyond that.
    const Point2 post{ahead.x_m + 3.53 * std::cos(ahead.yaw_rad), ahead.y_m + 3.53 * std::sin(ahead.yaw_rad)};
    Lane lane;
    lane.grid = map::OccupancyGrid(800, 400, 0.05, {0.0, 0.0});
    lane.grid.set(static_cast<int>(post.x_m / 0.05), static_cast<int>(post.y_m / 0.05), map::OccupancyGrid::kOccupied);
    lane.start();
    Step s;
    s.v = c.v;
    s.steering = c.steering;
    s.command = 0.0;
    s.remaining = c.remaining;
    s.with_path = false;  // the straight path would pass the post too close: its own check would stop the van
    const SupervisorOutput o = lane.step(s);
    EXPECT_EQ(o.mode == Mode::kEmergencyStop, c.stops) << c.steering << " " << c.v << " " << c.remaining << " "
                                                       << c.obstacle_at_m << ": " << lane.last("emergency_stop");
    if (!c.stops) continue;
    EXPECT_NE(lane.last("emergency_stop").find("collision imminent"), std::string::npos);
    ASSERT_TRUE(o.command);
    EXPECT_DOUBLE_EQ(o.command->brake_pct, 100.0);
    EXPECT_DOUBLE_EQ(o.command->steering_rad, steering);  // holds the wheel where it is
  }
}

TEST(Supervisor, ACrossTrackErrorBeyondTheLimitStops) {
  for (const double cross : {1.4, -1.6, 1.6}) {
    Lane lane;
    lane.start();
    Step s;
    s.cross_track = cross;
    const SupervisorOutput o = lane.step(s);
    EXPECT_EQ(o.mode == Mode::kEmergencyStop, std::abs(cross) > 1.5) << cross;
  }
}

// Commanded 0.3 rad, measured 0: after steering_fault_time_s (0.5 s) on the move, a stop; never while standing.
TEST(Supervisor, ASteeringActuatorThatDoesNotFollowStopsTheVanAfterTheFaultTime) {
  Lane lane;
  lane.start();
  Step s;
  s.command = 0.3;
  s.v = 0.0;
  for (int i = 0; i < 20; ++i) EXPECT_EQ(lane.step(s).mode, Mode::kAuto) << "stopped while standing";
  s.v = 1.0;
  s.status = ControlStatus::kOk;
  int steps = 0;
  while (lane.step(s).mode == Mode::kAuto && steps < 20) ++steps;
  EXPECT_EQ(steps, 5);  // 0.5 s at 10 Hz after the first deviating step
  EXPECT_NE(lane.last("emergency_stop").find("steering actuator"), std::string::npos);
}

// A controller that asks only a step beyond the measured angle (the MPC asks
// one step of the steering rate): a stuck actuator stays within the deviation
// limit, and is caught by not following. An actuator that follows, one asked
// less than steering_follow_rad (a dead band) and one asked back and forth
// are not stopped.
TEST(Supervisor, ASteeringActuatorThatStaysWithinTheLimitButDoesNotFollowIsStopped) {
  struct Case {
    const char* what;
    double ask_rad;      ///< the command beyond the measured angle at each step
    double follows_rad;  ///< how far the measured angle moves towards it per step
    bool alternate;      ///< the ask changes sign every step
    bool stops;
  };
  for (const Case c : {Case{"stuck", 0.06, 0.0, false, true}, Case{"stuck, turning right", -0.06, 0.0, false, true},
                       Case{"creeping", 0.06, 0.002, false, true}, Case{"following", 0.06, 0.05, false, false},
                       Case{"slow but following", 0.06, 0.004, false, false},
                       Case{"dead band", 0.02, 0.0, false, false}, Case{"back and forth", 0.06, 0.0, true, false}}) {
    Lane lane;
    lane.start();
    Step s;
    double measured = 0.1;
    int steps = 0;
    for (; steps < 30; ++steps) {
      const double sign = c.alternate && steps % 2 == 1 ? -1.0 : 1.0;
      s.steering = measured;
      s.command = measured + sign * c.ask_rad;
      if (lane.step(s).mode != Mode::kAuto) break;
      measured += (c.ask_rad > 0.0 ? 1.0 : -1.0) * c.follows_rad;
    }
    EXPECT_EQ(steps < 30, c.stops) << c.what;
    if (!c.stops) continue;
    EXPECT_EQ(steps, 5) << c.what;  // 0.5 s after the first step that asked
    EXPECT_NE(lane.last("emergency_stop").find("not following"), std::string::npos) << c.what;
  }
}

// The path blocked by what the sensors saw: within the stopping distance
// (plus stop_margin_m) a stop, beyond it a re-plan on the move; with no path
// around, a stop too.
TEST(Supervisor, APathBlockedAheadIsAStopWithinTheStoppingDistanceElseAReplanOnTheMove) {
  struct Case {
    double x;      ///< rear axle
    double box_x;  ///< the box's face; the body grown by 0.1 m touches it 3.62 m before
    bool stop, replan;
  };
  for (const Case c : {Case{15.0, 20.0, true, false}, Case{10.0, 20.0, false, true},
                       Case{4.0, 25.0, false, false}}) {  // 17.4 m ahead: beyond the lookahead (15 m)
    Lane lane;
    lane.occupy(c.box_x, 9.5, c.box_x + 1.0, 10.5);
    lane.start();
    Step s;
    s.x = c.x;
    s.v = 2.0;  // stops in 0.5 m + 1.5 m
    const SupervisorOutput o = lane.step(s);
    EXPECT_EQ(o.mode == Mode::kEmergencyStop, c.stop) << c.x;
    EXPECT_EQ(o.plan.has_value(), c.replan) << c.x;
    if (c.stop) {
      EXPECT_NE(lane.last("emergency_stop").find("path blocked"), std::string::npos);
    }
    if (!c.replan) continue;
    EXPECT_EQ(o.plan->reason, PlanReason::kBlocked);
    EXPECT_EQ(lane.sup->replans(), 1);
    lane.sup->on_plan(*o.plan, false, 0.0, lane.t);  // no way around
    lane.take();
    EXPECT_EQ(lane.sup->mode(), Mode::kEmergencyStop);
    EXPECT_EQ(lane.last("emergency_stop"), "no path around the blocked path");
    EXPECT_EQ(lane.sup->emergency_stops(), 1);
  }
}

// A plan searched beside the steps (stack::StackOptions::plan_async): no
// other is asked for until it comes, the watch goes on, and a stop in the
// meantime makes it stale.
TEST(Supervisor, WhileAPlanIsComingTheWatchGoesOnAndAStopMakesThePlanStale) {
  Lane lane;
  lane.occupy(20.0, 9.5, 21.0, 10.5);
  lane.start();
  Step s;
  s.v = 2.0;
  const SupervisorOutput asked = lane.step(s);
  ASSERT_TRUE(asked.plan);
  EXPECT_TRUE(lane.sup->planning());
  s.x = 11.0;
  EXPECT_FALSE(lane.step(s).plan);  // still blocked far ahead: the plan is coming
  s.x = 15.0;
  EXPECT_EQ(lane.step(s).mode, Mode::kEmergencyStop);  // now within the stopping distance
  EXPECT_FALSE(lane.sup->on_plan(*asked.plan, true, 0.3, lane.t));
  EXPECT_FALSE(lane.sup->planning());
  EXPECT_EQ(lane.sup->mode(), Mode::kEmergencyStop);
  EXPECT_EQ(lane.sup->replans(), 1);
  // The same plan in time is taken.
  Lane fresh;
  fresh.occupy(20.0, 9.5, 21.0, 10.5);
  fresh.start();
  const SupervisorOutput o = fresh.step(Step{10.0, 10.0, 0.0, 2.0});
  ASSERT_TRUE(o.plan);
  EXPECT_TRUE(fresh.sup->on_plan(*o.plan, true, 0.3, fresh.t));
  EXPECT_EQ(fresh.sup->mode(), Mode::kAuto);
}

// A bare-body way out (margin 0) is followed for escape_out_m, then the rest
// is planned with the margins once the van is clear of the thin margin.
TEST(Supervisor, AWayOutIsReplacedByAPlanWithTheMarginsOnceTheVanIsClear) {
  Lane lane;
  lane.start(/*margin_m=*/0.0);
  Step s;
  s.x = 2.5;  // 0.5 m along
  EXPECT_FALSE(lane.step(s).plan);
  s.x = 3.1;
  SupervisorOutput o = lane.step(s);
  ASSERT_TRUE(o.plan);
  EXPECT_EQ(o.plan->reason, PlanReason::kEscaped);
  EXPECT_EQ(lane.count("escaped"), 1);
  lane.sup->on_plan(*o.plan, false, 0.0, lane.t);
  lane.take();
  EXPECT_EQ(lane.sup->mode(), Mode::kEmergencyStop);
  EXPECT_EQ(lane.last("emergency_stop"), "no path with the margins from where the way out led");
  // With the margins: no more escapes.
  Lane planned;
  planned.start();
  EXPECT_FALSE(planned.step(s).plan);
}

// Standing without arriving for stall_time_s: a correction, at most max_corrections times.
TEST(Supervisor, StandingStillWithoutArrivingIsCorrectedAtMostThreeTimes) {
  Lane lane;
  lane.start();
  Step s;
  s.v = 0.0;
  int corrections = 0;
  for (int i = 0; i < 200; ++i) {
    const SupervisorOutput o = lane.step(s);
    if (!o.plan) continue;
    EXPECT_EQ(o.plan->reason, PlanReason::kStalled);
    ++corrections;
    lane.sup->on_plan(*o.plan, true, 0.3, lane.t);
  }
  EXPECT_EQ(corrections, 3);
  EXPECT_EQ(lane.count("stalled"), 3);
  EXPECT_EQ(lane.sup->replans(), 3);
  EXPECT_EQ(lane.sup->mode(), Mode::kAuto);
  // The first after 3 s: steps 1..30 stand, the 31st is 3 s after the first.
  Lane timed;
  timed.start();
  int steps = 0;
  while (!timed.step(s).plan && steps < 100) ++steps;
  EXPECT_EQ(steps, 30);
  // A route is never corrected.
  Lane route;
  route.start(-1.0, /*route=*/true);
  for (int i = 0; i < 100; ++i) EXPECT_FALSE(route.step(s).plan);
}

// At the path's end: PARKED within the tolerance, standing; else a correction
// with the straight final approach, until none is left.
TEST(Supervisor, AtThePathsEndTheVanIsParkedWithinTheToleranceElseCorrected) {
  const Pose2 goal = Lane().path.back().pose;
  struct Case {
    double dx, dyaw, v;
    Mode mode;
    End end;
    bool correction;
  };
  for (const Case c :
       {Case{0.10, 0.02, 0.0, Mode::kParked, End::kParked, false},
        Case{0.10, 0.02, 0.2, Mode::kAuto, End::kNone, false},  // still rolling: neither
        Case{0.30, 0.0, 0.0, Mode::kAuto, End::kNone, true}, Case{0.0, 0.1, 0.0, Mode::kAuto, End::kNone, true}}) {
    Lane lane;
    lane.start();
    Step s;
    s.x = goal.x_m - c.dx;
    s.yaw = c.dyaw;
    s.v = c.v;
    s.status = ControlStatus::kFinished;
    s.remaining = 0.0;
    const SupervisorOutput o = lane.step(s);
    EXPECT_EQ(o.mode, c.mode) << c.dx << " " << c.dyaw << " " << c.v;
    EXPECT_EQ(lane.sup->end(), c.end);
    EXPECT_EQ(o.plan.has_value(), c.correction);
    if (c.correction) {
      EXPECT_EQ(o.plan->reason, PlanReason::kOffTarget);
      EXPECT_DOUBLE_EQ(o.plan->final_straight_m, 3.0);
    }
  }
  // Three corrections, then the run ends off target.
  Lane lane;
  lane.start();
  Step off;
  off.x = goal.x_m - 0.5;
  off.v = 0.0;
  off.status = ControlStatus::kFinished;
  off.remaining = 0.0;
  for (int i = 0; i < 3; ++i) {
    const SupervisorOutput o = lane.step(off);
    ASSERT_TRUE(o.plan) << i;
    lane.sup->on_plan(*o.plan, true, 0.3, lane.t);
  }
  EXPECT_FALSE(lane.step(off).plan);
  EXPECT_EQ(lane.sup->end(), End::kFinishedOffTarget);
  EXPECT_FALSE(lane.sup->active());
}

TEST(Supervisor, ARoutesEndFinishesTheRun) {
  Lane lane;
  lane.start(-1.0, /*route=*/true);
  Step s;
  s.x = 30.0;  // anywhere: a route ends where its reference does
  s.status = ControlStatus::kFinished;
  lane.step(s);
  EXPECT_EQ(lane.sup->end(), End::kFinished);
  EXPECT_EQ(lane.count("finished"), 1);
}

// Several monitors fire in one step: one transition, the first by priority
// (tracking error before a blocked path), one emergency stop, no plan.
TEST(Supervisor, OneTransitionPerStepWhenSeveralMonitorsFire) {
  Lane lane;
  lane.occupy(20.0, 9.5, 21.0, 10.5);
  lane.start();
  Step s;
  s.x = 15.0;  // blocked within the stopping distance
  s.v = 2.0;
  s.cross_track = 2.0;  // and off the path
  s.command = 0.5;      // and the steering deviates (not yet for long)
  const SupervisorOutput o = lane.step(s);
  EXPECT_EQ(o.mode, Mode::kEmergencyStop);
  EXPECT_FALSE(o.plan);
  EXPECT_EQ(lane.sup->emergency_stops(), 1);
  EXPECT_EQ(lane.count("emergency_stop"), 1);
  EXPECT_NE(lane.last("emergency_stop").find("tracking error"), std::string::npos);
  // Stopped, the van stands for resume_delay_s before it re-plans; a
  // re-plan that finds nothing is retried after retry_s, not every step.
  s = Step{};
  s.x = 15.0;
  s.v = 0.0;
  std::vector<double> asked;
  for (int i = 0; i < 40; ++i) {
    const SupervisorOutput r = lane.step(s);
    if (!r.plan) continue;
    EXPECT_EQ(r.plan->reason, PlanReason::kResume);
    asked.push_back(lane.t);
    lane.sup->on_plan(*r.plan, false, 0.0, lane.t);
  }
  ASSERT_GE(asked.size(), 3u);
  // Standing from the first step after the stop (t = 0.2 s): resume_delay_s
  // later, within a step (the times are sums of 0.1 s).
  EXPECT_GE(asked[0], 0.7 - 1e-9);
  EXPECT_LE(asked[0], 0.8 + 1e-9);
  EXPECT_NEAR(asked[1] - asked[0], 1.0, 1e-9);
  EXPECT_NEAR(asked[2] - asked[1], 1.0, 1e-9);
  EXPECT_EQ(lane.sup->mode(), Mode::kEmergencyStop);
}

// A re-plan that found a way only through other parking spaces
// (MarginPlanner::kBlockedBySpaces) is tried again after blocked_wait_s: the
// van waits for the aisle to clear instead of asking every second.
// The van at 2 m/s 5 m before a box on its path: stopped; the step of it standing.
Step stopped_before_a_box(Lane& lane) {
  lane.occupy(20.0, 9.5, 21.0, 10.5);
  lane.start();
  Step s;
  s.x = 15.0;
  s.v = 2.0;
  EXPECT_EQ(lane.step(s).mode, Mode::kEmergencyStop);
  s.v = 0.0;
  return s;
}

TEST(Supervisor, AWayOnlyThroughOtherSpacesIsWaitedOutForBlockedWaitS) {
  Lane lane;
  const Step s = stopped_before_a_box(lane);
  std::vector<double> asked;
  for (int i = 0; i < 160; ++i) {
    const SupervisorOutput r = lane.step(s);
    if (!r.plan) continue;
    asked.push_back(lane.t);
    lane.sup->on_plan(*r.plan, false, 0.0, lane.t, /*blocked_by_spaces=*/true);
  }
  ASSERT_GE(asked.size(), 3u);
  const double wait = StackConfig{}.supervisor.blocked_wait_s;
  for (std::size_t i = 1; i < 3; ++i) {  // at the first step (0.1 s) after the wait
    EXPECT_GE(asked[i] - asked[i - 1], wait - 1e-9);
    EXPECT_LE(asked[i] - asked[i - 1], wait + 0.1 + 1e-9);
  }
  EXPECT_EQ(lane.sup->mode(), Mode::kEmergencyStop);
}

// Blocked so for blocked_give_up_s, the van gives up on its target: it stands
// braked, asks for no plan and the run ends "blocked", telling the operator;
// another space picked then is planned for at once. A way found in between
// starts the count again.
TEST(Supervisor, BlockedForBlockedGiveUpSTheVanStandsUntilTheOperatorPicksAnotherSpace) {
  for (const bool found_between : {false, true}) {
    SCOPED_TRACE(found_between ? "a way found in between" : "blocked throughout");
    Lane lane;
    Step s = stopped_before_a_box(lane);
    const SupervisorConfig rules = StackConfig{}.supervisor;
    double first = -1.0, blocked_from = -1.0, ended = -1.0;
    int asked_after_end = 0;
    for (int i = 0; i < 600; ++i) {
      const SupervisorOutput r = lane.step(s);
      ASSERT_TRUE(r.command) << "at " << lane.t << " s: the van stands braked";
      EXPECT_GT(r.command->brake_pct, 0.0);
      if (ended >= 0.0) {
        asked_after_end += r.plan.has_value();
        continue;
      }
      if (!r.plan) continue;
      if (first < 0.0) first = lane.t;
      // One way found (then blocked again at once, as the box is still there).
      const bool solved = found_between && lane.t - first > 10.0 && lane.t - first < 16.0;
      lane.sup->on_plan(*r.plan, solved, 0.3, lane.t, !solved);
      if (!solved && blocked_from < 0.0) blocked_from = lane.t;
      if (solved) {
        blocked_from = -1.0;
        lane.step(s);  // AUTO again; the path watch stops it at once
        s.v = 2.0;
        ASSERT_EQ(lane.step(s).mode, Mode::kEmergencyStop);
        s.v = 0.0;
      }
      if (lane.sup->end() == End::kBlocked) ended = lane.t;
    }
    ASSERT_GE(ended, 0.0) << "never gave up";
    EXPECT_GE(ended - blocked_from, rules.blocked_give_up_s - 1e-9);
    EXPECT_LE(ended - blocked_from, rules.blocked_give_up_s + rules.blocked_wait_s + 0.2);
    if (found_between) {
      EXPECT_GT(ended - first, rules.blocked_give_up_s + 10.0);
    }
    EXPECT_EQ(asked_after_end, 0);
    EXPECT_FALSE(lane.sup->active());
    bool told = false;
    for (const Event& e : lane.events)
      told |= e.type == "blocked" && e.detail.find("pick another space") != std::string::npos;
    EXPECT_TRUE(told);
    // The operator picks another space: planned for once the stop allows.
    ASSERT_FALSE(lane.sup->retarget({{12.0, 9.5, 0.0}}, lane.t));
    EXPECT_TRUE(lane.sup->active());
    std::optional<PlanRequest> next;
    for (int i = 0; i < 20 && !next; ++i) next = lane.step(s).plan;
    ASSERT_TRUE(next) << "no plan for the new target";
    lane.sup->on_plan(*next, true, 0.3, lane.t);
    EXPECT_EQ(lane.sup->mode(), Mode::kAuto);
    EXPECT_EQ(lane.sup->end(), End::kNone);
  }
}

// After a full-brake stop the next ordinary stop brakes as configured again.
TEST(Supervisor, TheFullBrakeOfAnImminentCollisionIsForgottenOnResuming) {
  Lane lane;
  lane.occupy(14.0, 9.5, 14.5, 10.5);  // 0.48 m ahead of the bumper
  lane.start();
  Step s;
  s.v = 2.0;
  ASSERT_DOUBLE_EQ(lane.step(s).command->brake_pct, 100.0);
  s.v = 0.0;
  SupervisorOutput o;
  for (int i = 0; i < 10 && !o.plan; ++i) o = lane.step(s);
  ASSERT_TRUE(o.plan);
  lane.sup->on_plan(*o.plan, true, 0.3, lane.t);
  s.v = 0.5;
  s.localized = false;
  EXPECT_DOUBLE_EQ(lane.step(s).command->brake_pct, kStopBrakePct);
}

TEST(Supervisor, ManualUntilEngagedThenAutoWithAPlan) {
  Lane lane;
  collision::Footprint f = van_footprint(lane.config.vehicle);
  collision::FclCollisionChecker body(f, lane.grid, {});
  Supervisor sup(lane.config, &body, &body);
  sup.set_goals({lane.path.back().pose}, false);
  EXPECT_FALSE(sup.start(Mode::kManual, 0.0));
  EXPECT_FALSE(sup.may_drive(true));
  EXPECT_TRUE(sup.active());
  const auto r = sup.engage(5.0);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->reason, PlanReason::kStart);
  sup.on_plan(*r, false, 0.0, 5.0);
  EXPECT_EQ(sup.end(), End::kNoPath);
  EXPECT_FALSE(sup.active());
  EXPECT_EQ(sup.replans(), 0);  // the first plan of AUTO is not a re-plan
}

// Another space picked: parked or driving, AUTO plans to it at once; stopped,
// the stop's re-plan (standing, localised) goes to it; in MANUAL it waits.
TEST(Supervisor, NewGoalsArePlannedToAtOnceExceptWhileStoppedOrManual) {
  const std::vector<Pose2> other{{20.0, 14.0, 0.0}};
  Lane parked;
  parked.start();
  Step end;
  end.x = parked.path.back().pose.x_m;
  end.v = 0.0;
  end.status = ControlStatus::kFinished;
  parked.step(end);
  ASSERT_EQ(parked.sup->end(), End::kParked);
  const auto r = parked.sup->retarget(other, parked.t);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->reason, PlanReason::kStart);
  EXPECT_EQ(parked.sup->mode(), Mode::kAuto);
  EXPECT_EQ(parked.sup->end(), End::kNone);
  EXPECT_FALSE(parked.sup->retarget(other, parked.t)) << "a second plan while one is coming";

  Lane stopped;
  stopped.start();
  Step lost;
  lost.localized = false;
  stopped.step(lost);
  ASSERT_EQ(stopped.sup->mode(), Mode::kEmergencyStop);
  EXPECT_FALSE(stopped.sup->retarget(other, stopped.t));
  EXPECT_EQ(stopped.sup->mode(), Mode::kEmergencyStop);

  Lane manual;
  collision::FclCollisionChecker body(van_footprint(manual.config.vehicle), manual.grid, {});
  Supervisor sup(manual.config, &body, &body);
  EXPECT_FALSE(sup.start(Mode::kAuto, 0.0)) << "no goals yet: nothing to plan";
  EXPECT_TRUE(sup.retarget(other, 1.0));
  Supervisor m(manual.config, &body, &body);
  m.start(Mode::kManual, 0.0);
  EXPECT_FALSE(m.retarget(other, 1.0));
  EXPECT_TRUE(m.engage(2.0));
}

TEST(Supervisor, ItsConfigurationIsValidated) {
  StackConfig c;
  c.supervisor.stall_time_s = 0.0;
  EXPECT_THROW(c.supervisor.validate(), Error);
  c.supervisor = SupervisorConfig{};
  c.supervisor.max_corrections = -1;
  EXPECT_THROW(c.supervisor.validate(), Error);
  c.supervisor = SupervisorConfig{};
  c.supervisor.retry_s = std::nan("");
  EXPECT_THROW(c.validate(), Error);
  try {
    c.validate();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("supervisor.retry_s"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace autodrive::stack
