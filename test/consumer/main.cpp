// Links libautodrive from an installed package, loads the e-van, drives the
// plant for a second, plans a path on an empty map (the planner pulls in
// OMPL) and hosts the driving stack (config/stack.yaml beside the vehicle
// file) for a few steps. Exit code 0 when the numbers make sense.

#include <cmath>
#include <cstdio>
#include <filesystem>

#include <autodrive/core/types.hpp>
#include <autodrive/planning/hybrid_astar.hpp>
#include <autodrive/stack/config_io.hpp>
#include <autodrive/stack/stack.hpp>
#include <autodrive/vehicle/kinematic_bicycle.hpp>
#include <autodrive/vehicle/params.hpp>
#include <autodrive/vehicle/plant.hpp>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer evan.yaml\n");
    return 2;
  }
  try {
    const auto params = autodrive::vehicle::load_vehicle_params(argv[1]);
    autodrive::vehicle::VehiclePlant plant(params, autodrive::vehicle::BodyModel::kFourWheel, {});
    for (int i = 0; i < 500; ++i) plant.step(autodrive::Command{0.0, 50.0, 0.0, autodrive::Gear::kDrive}, 0.002);
    const double v = plant.snapshot().state.vx_mps;
    std::printf("consumer: mass %.0f kg, speed after 1 s at 50%% pedal %.2f m/s\n", params.inertia.mass_kg, v);
    autodrive::planning::PlannerConfig pc;
    pc.wheelbase_m = params.geometry.wheelbase_m;
    pc.max_steering_rad = params.steering.max_angle_rad;
    const autodrive::collision::Footprint fp{params.geometry.length_m, params.geometry.width_m,
                                             params.geometry.rear_overhang_m, 0.0};
    autodrive::planning::HybridAStar planner(pc, fp, autodrive::map::OccupancyGrid(60, 60, 0.5, {0.0, 0.0}));
    const auto r = planner.plan({5.0, 15.0, 0.0}, {20.0, 20.0, 1.5});
    std::printf("consumer: planned %s, %.2f m\n", autodrive::planning::to_string(r.status), r.path.length_m());
    // The stack: AUTO plans at once to the goal; a step drives it.
    namespace stack = autodrive::stack;
    const stack::StackConfig sc =
        stack::load_stack_config((std::filesystem::path(argv[1]).parent_path() / "stack.yaml").string());
    stack::Stack van(sc, autodrive::map::OccupancyGrid(60, 60, 0.5, {0.0, 0.0}), stack::Task::park({{20.0, 20.0, 1.5}}),
                     {5.0, 15.0, 0.0}, stack::Mode::kAuto);
    const bool planned = !van.take_plans().empty();
    stack::Measurements m;
    m.motion.pose = {5.0, 15.0, 0.0};
    m.gps = m.motion.pose;
    const stack::StackOutput out = van.step(m);
    std::printf("consumer: stack %s, planned %s, command %s\n", stack::to_string(out.mode), planned ? "yes" : "no",
                out.command && out.command->is_finite() ? "finite" : "missing");
    const bool stack_ok = planned && out.mode == stack::Mode::kAuto && out.controlled && out.command;
    return (v > 0.5 && v < 5.0 && r.solved() && stack_ok) ? 0 : 1;
  } catch (const autodrive::Error& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 1;
  }
}
