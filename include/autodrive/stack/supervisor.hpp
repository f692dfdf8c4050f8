#pragma once
// The stack's supervisor: the mode of the van (MANUAL, AUTO, EMERGENCY_STOP,
// PARKED) and the monitors that change it. Shaped like hil::DriveByWireGate:
// a configuration, injected time, the inputs a van has (its estimate and
// localisation, measured speed and steering, the controller's output, the
// perceived map through two collision checkers, the path), and per step at
// most one transition with its reason. It commands nothing itself: it
// overrides the controller's command with a stop and asks its host
// (stack::Stack) for plans.

#include <optional>
#include <string>
#include <vector>

#include "autodrive/collision/collision_checker.hpp"
#include "autodrive/control/controller.hpp"
#include "autodrive/core/command.hpp"
#include "autodrive/core/path.hpp"
#include "autodrive/core/pose.hpp"
#include "autodrive/stack/config.hpp"

namespace autodrive::stack {

enum class Mode { kManual, kAuto, kEmergencyStop, kParked };
const char* to_string(Mode m) noexcept;

/// A line of the run's story (summary.json's events, the ROS node's log).
struct Event {
  double t_s{0.0};
  std::string type;  ///< mode, emergency_stop, plan, replan, stalled, off_target, escaped, parked, ...
  std::string detail;
};

/// Why the supervisor asks for a plan from where the van is.
enum class PlanReason {
  kStart,      ///< AUTO begins (at the start, or at the handover from MANUAL)
  kResume,     ///< standing after an emergency stop
  kBlocked,    ///< the path ahead is blocked beyond the stopping distance: around it, on the move
  kEscaped,    ///< the bare-body way out is a metre out: the rest with the margins
  kStalled,    ///< standing without arriving (a correction)
  kOffTarget,  ///< stopped at the path's end outside the tolerance (a correction)
};
const char* to_string(PlanReason r) noexcept;

struct PlanRequest {
  PlanReason reason{PlanReason::kStart};
  double final_straight_m{0.0};  ///< planning::PlanRequest::final_straight_m
  int epoch{0};                  ///< the supervisor's count of emergency stops when it asked
};

/// How a run of the stack ends (none while it drives).
/// kBlocked: the only way to the target crossed other spaces for
/// supervisor.blocked_give_up_s; the van stands braked until retarget().
enum class End { kNone, kParked, kFinished, kFinishedOffTarget, kNoPath, kBlocked };
const char* to_string(End e) noexcept;  ///< parked, finished, finished_off_target, no_path, blocked

/// Position [m] and heading error [rad] of `pose` to the nearest of `goals`
/// (the parking tolerance's measure; infinity without goals).
std::pair<double, double> goal_error(const std::vector<Pose2>& goals, const Pose2& pose);

struct SupervisorInput {
  double t_s{0.0};
  Pose2 pose;                ///< the estimate (rear axle)
  double speed_mps{0.0};     ///< measured (odometry), signed
  double steering_rad{0.0};  ///< measured road-wheel angle (the EPS's sensor)
  bool localized{true};      ///< the localiser's verdict
  double last_fix_s{0.0};    ///< of its last accepted GPS fix
  /// This step's controller output when it ran (may_drive() was true), else null.
  const control::ControlOutput* control{nullptr};
  /// The path being followed (the reference's), when there is one.
  const Path* path{nullptr};
};

struct SupervisorOutput {
  Mode mode{Mode::kAuto};
  std::optional<Command> command;   ///< replaces the controller's: a stop
  std::optional<PlanRequest> plan;  ///< the host plans, then calls on_plan()
};

class Supervisor {
 public:
  /// `body` (the bare body) and `blocked` (the body grown by
  /// safety.blocked_margin_m) check against the perceived map, which their
  /// owner keeps current; both null on a route (nothing to re-plan around:
  /// no path watch, no collision-imminent check).
  Supervisor(const StackConfig& config, const collision::FclCollisionChecker* body,
             const collision::FclCollisionChecker* blocked);

  /// What to park at (the nearest of these counts) or, with `route`, that the
  /// path is a route: followed to its end, never corrected.
  void set_goals(std::vector<Pose2> goals, bool route);
  /// MANUAL or AUTO at t_s (an event); AUTO with goals asks for the first
  /// plan (without: it waits, braked, for retarget()).
  std::optional<PlanRequest> start(Mode mode, double t_s);
  /// New goals (another space picked, or the first): in MANUAL they wait for
  /// engage(), in EMERGENCY_STOP for the stop's re-plan; else the run starts
  /// again towards them (AUTO, corrections and the end forgotten) and asks
  /// for a plan. Ignored while a plan is coming (ask again when planning()
  /// is false).
  std::optional<PlanRequest> retarget(std::vector<Pose2> goals, double t_s);
  /// MANUAL -> AUTO (the driver handed over): asks for a plan.
  std::optional<PlanRequest> engage(double t_s);

  /// Whether the controller may drive this step (AUTO with a plan, localised).
  bool may_drive(bool localized) const noexcept { return mode_ == Mode::kAuto && planned_ && localized; }
  /// One control step: at most one transition.
  SupervisorOutput step(const SupervisorInput& in);
  /// The outcome of a plan asked for by start(), engage() or step(); until
  /// it comes, no other plan is asked for (the search may run beside the
  /// steps: the monitors go on, and may stop the van meanwhile). False: the
  /// plan is stale, to be dropped (asked for in AUTO, and the van has
  /// stopped since; the stop re-plans from where it stands).
  /// `margin_m`: the margin the planner kept (below safety.blocked_margin_m: a way out).
  /// `blocked_by_spaces`: not solved because the only way crosses other
  /// parking spaces: the next try waits supervisor.blocked_wait_s, and after
  /// supervisor.blocked_give_up_s of such answers the run ends kBlocked.
  bool on_plan(const PlanRequest& request, bool solved, double margin_m, double t_s, bool blocked_by_spaces = false);
  /// A plan asked for has not come yet.
  bool planning() const noexcept { return pending_; }

  Mode mode() const noexcept { return mode_; }
  End end() const noexcept { return end_; }
  /// A plan is being followed (or held while stopped).
  bool planned() const noexcept { return planned_; }
  /// Driving or able to drive on (not ended; AUTO with a plan or one coming, or stopped, or MANUAL).
  bool active() const noexcept { return end_ == End::kNone && (planned_ || pending_ || mode_ != Mode::kAuto); }
  int emergency_stops() const noexcept { return emergency_stops_; }
  int replans() const noexcept { return replans_; }  ///< plans asked for after the first of AUTO
  /// Events since the last call, oldest first.
  std::vector<Event> take_events();

 private:
  void emergency_stop(double t, const std::string& why, bool full_brake = false);
  void set_mode(Mode m, double t);
  void event(double t, std::string type, std::string detail = {});
  std::optional<PlanRequest> ask(PlanReason reason, double t, double final_straight_m = 0.0);
  /// The AUTO monitors, in order of priority; the first that fires is the step's transition.
  std::optional<PlanRequest> watch(const SupervisorInput& in, const control::ControlOutput& out);

  SafetyConfig safety_;
  ParkedTolerance parked_;
  SupervisorConfig rules_;
  double wheelbase_m_, control_dt_s_, full_brake_decel_mps2_;
  const collision::FclCollisionChecker* body_;
  const collision::FclCollisionChecker* blocked_;
  std::vector<Pose2> goals_;
  bool route_{false};

  Mode mode_{Mode::kManual};
  End end_{End::kNone};
  bool planned_{false};        ///< a plan is being followed (or held while stopped)
  double plan_margin_m_{0.0};  ///< the margin it was made with
  bool pending_{false};        ///< a plan was asked for and has not come
  bool full_brake_{false};     ///< this stop brakes with all the brakes have (a collision was imminent)
  Gear gear_{Gear::kDrive};    ///< of the last command (a stop holds it)
  double stalled_since_{-1.0}, stopped_since_{-1.0}, deviating_since_{-1.0}, next_retry_{0.0};
  double blocked_since_{-1.0};  ///< the first answer "only through other spaces" of this target (-1: none)
  /// The actuator's following: since when the command asks one way (sign)
  /// beyond steering_follow_rad, and the measured angle then.
  double asking_since_{-1.0}, asked_sign_{0.0}, asked_from_rad_{0.0};
  int corrections_{0}, emergency_stops_{0}, replans_{0};
  double transition_t_{-1.0};  ///< when the last transition happened (one per step)
  std::vector<Event> events_;
};

}  // namespace autodrive::stack
