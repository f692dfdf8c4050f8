#include "ompl_baseline.hpp"

#include <chrono>
#include <memory>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

namespace autodrive::apps {

namespace ob = ompl::base;
namespace og = ompl::geometric;

OmplRun run_rrtstar(const collision::CollisionChecker& checker, const map::BoundingBox& bounds, double turning_radius_m,
                    const Pose2& start, const Pose2& goal, double time_s, unsigned seed) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(seed);
  auto space = std::make_shared<ob::ReedsSheppStateSpace>(turning_radius_m);
  ob::RealVectorBounds b(2);
  b.setLow(0, bounds.min.x_m);
  b.setLow(1, bounds.min.y_m);
  b.setHigh(0, bounds.max.x_m);
  b.setHigh(1, bounds.max.y_m);
  space->setBounds(b);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([&checker](const ob::State* s) {
    const auto* se2 = s->as<ob::SE2StateSpace::StateType>();
    return !checker.in_collision({se2->getX(), se2->getY(), se2->getYaw()});
  });
  si->setStateValidityCheckingResolution(0.1 / space->getMaximumExtent());
  si->setup();

  ob::ScopedState<> s(space), g(space);
  s[0] = start.x_m;
  s[1] = start.y_m;
  s[2] = start.yaw_rad;
  g[0] = goal.x_m;
  g[1] = goal.y_m;
  g[2] = goal.yaw_rad;
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(s, g, 0.05);
  pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));

  OmplRun run;
  const auto t0 = std::chrono::steady_clock::now();
  pdef->setIntermediateSolutionCallback([&](const ob::Planner*, const std::vector<const ob::State*>&, const ob::Cost&) {
    if (run.first_solution_ms < 0.0) {
      run.first_solution_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    }
  });
  auto planner = std::make_shared<og::RRTstar>(si);
  planner->setProblemDefinition(pdef);
  planner->setup();
  const ob::PlannerStatus st = planner->ob::Planner::solve(time_s);
  run.solved = st == ob::PlannerStatus::EXACT_SOLUTION;
  if (run.solved) {
    run.length_m = pdef->getSolutionPath()->as<og::PathGeometric>()->length();
  }
  return run;
}

}  // namespace autodrive::apps
