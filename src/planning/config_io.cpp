#include "autodrive/planning/config_io.hpp"

#include "autodrive/core/error.hpp"

#include "util/yaml_fields.hpp"

namespace autodrive::planning {
namespace {

PlannerConfig from_yaml(const YAML::Node& root, const std::string& origin) {
  using util::set_bool;
  using util::set_int;
  using util::set_number;
  PlannerConfig c;
  try {
    PlannerCosts& k = c.costs;
    const util::FieldTable costs = {
        {"reverse_factor", set_number(k.reverse_factor)},     {"gear_switch_m", set_number(k.gear_switch_m)},
        {"steering_factor", set_number(k.steering_factor)},   {"steering_change_m", set_number(k.steering_change_m)},
        {"clearance_factor", set_number(k.clearance_factor)}, {"clearance_ref_m", set_number(k.clearance_ref_m)}};
    const util::FieldTable top = {{"name", util::ignore_field()},
                                  {"description", util::ignore_field()},
                                  {"wheelbase_m", set_number(c.wheelbase_m)},
                                  {"max_steering_rad", set_number(c.max_steering_rad)},
                                  {"steering_reserve", set_number(c.steering_reserve)},
                                  {"xy_resolution_m", set_number(c.xy_resolution_m)},
                                  {"heading_bins", set_int(c.heading_bins)},
                                  {"steering_samples", set_int(c.steering_samples)},
                                  {"start_steering_samples", set_int(c.start_steering_samples)},
                                  {"start_fine_radius_m", set_number(c.start_fine_radius_m)},
                                  {"step_length_m", set_number(c.step_length_m)},
                                  {"path_spacing_m", set_number(c.path_spacing_m)},
                                  {"allow_reverse", set_bool(c.allow_reverse)},
                                  {"costs", util::nested(costs)},
                                  {"heuristic_weight", set_number(c.heuristic_weight)},
                                  {"shot_distance_m", set_number(c.shot_distance_m)},
                                  {"rs_table_radius_m", set_number(c.rs_table_radius_m)},
                                  {"free_space_margin_m", set_number(c.free_space_margin_m)},
                                  {"max_time_ms", set_number(c.max_time_ms)},
                                  {"max_expansions", set_int(c.max_expansions)},
                                  {"record_tree", set_bool(c.record_tree)},
                                  {"smooth", set_bool(c.smooth)},
                                  {"smooth_waypoint_spacing_m", set_number(c.smooth_waypoint_spacing_m)},
                                  {"escape_trigger_m", set_number(c.escape_trigger_m)}};
    util::apply_fields(root, "", top);
    c.validate();
  } catch (const Error& e) {
    throw e.within(origin);
  }
  return c;
}

}  // namespace

PlannerConfig load_planner_config(const std::string& path) {
  return from_yaml(util::load_yaml_file(path, "planner config"), path);
}

PlannerConfig parse_planner_config(const std::string& yaml_text, const std::string& origin) {
  return from_yaml(util::parse_yaml(yaml_text, origin), origin);
}

}  // namespace autodrive::planning
