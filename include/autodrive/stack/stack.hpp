#pragma once
// The driving stack: what runs on the van's computer. From the sensors'
// measurements to a command, each control step: localisation, perception
// into the planner's map, the controller on the current reference, the
// supervisor over it all, and the plans the supervisor asks for. Hosts: the
// scenario runner (sim::run_scenario, with a simulated van) and the ROS
// nodes (ros/), which feed it the same measurements.

#include <atomic>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "autodrive/collision/collision_checker.hpp"
#include "autodrive/control/controller.hpp"
#include "autodrive/control/reference.hpp"
#include "autodrive/map/occupancy_grid.hpp"
#include "autodrive/stack/config.hpp"
#include "autodrive/stack/localizer.hpp"
#include "autodrive/stack/measurements.hpp"
#include "autodrive/stack/perception.hpp"
#include "autodrive/stack/planner.hpp"
#include "autodrive/stack/supervisor.hpp"

namespace autodrive::stack {

/// What the stack drives to: a parking space's goal poses (planned to, with
/// corrections until parked within the tolerance) or a route (followed to its end).
struct Task {
  std::vector<Pose2> goals;  ///< park at the nearest of these
  Path route;                ///< or, when not empty, follow this path
  std::string route_name;
  static Task park(std::vector<Pose2> goals) { return Task{std::move(goals), {}, {}}; }
  static Task follow(Path route, std::string name) { return Task{{}, std::move(route), std::move(name)}; }
  bool is_route() const noexcept { return !route.empty(); }
};

/// One plan the stack made (paths.csv, the host's path topic).
struct PlanReport {
  double t_s{0.0};
  PlanReason reason{PlanReason::kStart};
  bool solved{false};
  Path path;            ///< when solved
  double time_ms{0.0};  ///< the search and the speed caps (wall time)
};

struct StackOutput {
  Mode mode{Mode::kAuto};
  /// The command to the actuators; none in MANUAL (the driver drives).
  std::optional<Command> command;
  bool controlled{false};          ///< the controller ran this step
  control::ControlOutput control;  ///< its output, when it ran
  std::vector<PlanReport> plans;   ///< made this step
  std::vector<Event> events;       ///< this step's, oldest first
};

/// How the host runs the stack.
struct StackOptions {
  /// The planner searches on its own thread while the steps go on (a host
  /// on a real clock: the monitors keep watching, the van stands braked or
  /// drives on its old path, and a plan is taken at the first step after it
  /// is done). Off: each plan is made within the step that asks for it (the
  /// scenario runner, whose simulated clock waits; the run repeats exactly).
  bool plan_async{false};
  /// > 0: each plan is taken only at the first step this long after it was
  /// asked for, as from a search on its own thread that takes this long: the
  /// van stands braked or drives on its old path meanwhile. Without
  /// plan_async the plan is made within the step that asks for it (the
  /// scenario runner's way to show what a car computer's planning time does
  /// to a run, repeatably); with it, no plan is taken sooner. 0..60 s.
  double plan_latency_s{0.0};
  /// The lot of the map: its other spaces are keep-out for the planner
  /// (MarginPlanner; the lot's space_crossing). None: the grid is all it knows.
  std::optional<map::ParkingLot> lot;
};

class Stack {
 public:
  /// Starts at `start` (the estimate's initial pose) at t0_s, in MANUAL (a
  /// driver drives until Measurements::handover) or AUTO (the first plan is
  /// made now, or searched from now with plan_async; see take_events() and
  /// take_plans()). A parking task may have no goals yet (a host whose
  /// space is picked later: set_goals()); the van then stands braked.
  Stack(const StackConfig& config, const map::OccupancyGrid& static_map, Task task, const Pose2& start, Mode initial,
        double t0_s = 0.0, const StackOptions& options = {});
  ~Stack();
  Stack(const Stack&) = delete;
  Stack& operator=(const Stack&) = delete;

  /// One control step.
  StackOutput step(const Measurements& m);
  /// Park at these goal poses instead (another space picked; the first, when
  /// the stack was made with none): AUTO plans to them at once, MANUAL at the
  /// handover. False while a plan is being searched (try again) or on a route.
  bool set_goals(std::vector<Pose2> goals, double t_s);

  Mode mode() const noexcept { return supervisor_.mode(); }
  End end() const noexcept { return supervisor_.end(); }
  /// Still driving or able to (see Supervisor::active()).
  bool active() const noexcept { return supervisor_.active(); }
  const Supervisor& supervisor() const noexcept { return supervisor_; }
  const Pose2& estimate() const noexcept { return localizer_.pose(); }
  bool localized(double t_s) const noexcept { return localizer_.localized(t_s); }
  int gps_fixes_rejected() const noexcept { return gps_rejected_; }
  const control::ReferenceTrajectory& reference() const noexcept { return reference_; }
  control::Controller& controller() noexcept { return *controller_; }
  const map::OccupancyGrid& perceived() const noexcept { return perception_.perceived(); }
  /// What happened outside step() (at construction), oldest first.
  std::vector<Event> take_events();
  std::vector<PlanReport> take_plans();

 private:
  /// A search under way (async): what it was asked for, and its result to come.
  struct Search {
    PlanRequest request;
    double t_s{0.0}, speed_mps{0.0};
    std::future<MarginPlanner::Outcome> outcome;
    double take_at_s{0.0};  ///< not before (StackOptions::plan_latency_s)
  };

  void localize(const Measurements& m);
  void perceive(const Measurements& m);
  /// Plans (sync) or starts a search (async).
  void plan(const PlanRequest& request, double t_s, double speed_mps);
  /// A search's outcome: the event, the reference, the supervisor's verdict.
  void take(const PlanRequest& request, double t_s, double speed_mps, MarginPlanner::Outcome planned, double now_s);
  void drain_supervisor();

  StackConfig config_;
  StackOptions options_;
  Task task_;
  control::SpeedProfileConfig speed_;
  map::OccupancyGrid static_map_;
  Localizer localizer_;
  Perception perception_;
  std::optional<MarginPlanner> planner_;  ///< parking only
  /// The path ahead is checked with a thinner margin than it was planned
  /// with: a cell the perception adds beside the path does not stop the van
  /// unless it comes within blocked_margin_m of the body. The
  /// collision-imminent check uses the bare body: it is about contact, and
  /// paths may pass within the thin margin.
  std::optional<collision::FclCollisionChecker> blocked_checker_, body_checker_;
  std::unique_ptr<control::Controller> controller_;
  Supervisor supervisor_;
  control::ReferenceTrajectory reference_;
  collision::Footprint footprint_;

  double last_t_{0.0}, last_speed_mps_{0.0};
  bool stepped_{false};
  bool rejecting_{false}, was_localized_{true}, detected_reported_{false};
  int gps_rejected_{0}, plan_count_{0};
  control::ControlStatus last_status_{control::ControlStatus::kOk};
  std::vector<Event> events_;
  std::vector<PlanReport> plans_;
  // Async: the search in flight, the map changes it has not seen yet (the
  // planner follows them when it is done), and the flag that cancels it.
  std::optional<Search> search_;
  std::vector<map::CellIndex> unseen_changes_;
  std::atomic<bool> cancel_{false};
};

}  // namespace autodrive::stack
