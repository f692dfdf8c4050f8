#include "autodrive/control/config_io.hpp"

#include <functional>
#include <map>

#include "autodrive/core/error.hpp"

#include "util/yaml_fields.hpp"

namespace autodrive::control {
namespace {

using Setter = std::function<void(const YAML::Node&, const std::string&)>;

// Applies the fields of a YAML map through a table of setters; anything not
// in the table is an error.
void apply(const YAML::Node& node, const std::string& prefix, const std::map<std::string, Setter>& table) {
  if (!node.IsMap()) throw Error(prefix + util::yaml_line(node), "expected a map");
  for (const auto& kv : node) {
    const std::string key = kv.first.Scalar();
    const std::string where = prefix.empty() ? key : prefix + "." + key;
    const auto it = table.find(key);
    if (it == table.end()) throw Error(where + util::yaml_line(kv.first), "unknown field");
    it->second(kv.second, where);
  }
}

Setter number(double& target) {
  return [&target](const YAML::Node& n, const std::string& w) { target = util::as_finite(n, w); };
}
Setter integer(int& target) {
  return [&target](const YAML::Node& n, const std::string& w) { target = util::as_int(n, w); };
}
Setter boolean(bool& target) {
  return [&target](const YAML::Node& n, const std::string& w) { target = util::as_bool(n, w); };
}

}  // namespace

MpcConfig load_mpc_config(const std::string& path) {
  const YAML::Node root = util::load_yaml_file(path, "MPC config");
  MpcConfig c;
  try {
    MpcWeights& w = c.weights;
    MpcScales& s = c.scales;
    MpcSolverOptions& o = c.solver;
    const std::map<std::string, Setter> weights = {{"w_et", number(w.w_et)},         {"w_epsi", number(w.w_epsi)},
                                                   {"w_p", number(w.w_p)},           {"w_pdot", number(w.w_pdot)},
                                                   {"w_delta", number(w.w_delta)},   {"w_ddelta", number(w.w_ddelta)},
                                                   {"w_vdelta", number(w.w_vdelta)}, {"w_v", number(w.w_v)}};
    const std::map<std::string, Setter> scales = {{"cross_track_m", number(s.cross_track_m)},
                                                  {"heading_rad", number(s.heading_rad)},
                                                  {"pedal_pct", number(s.pedal_pct)},
                                                  {"pedal_step_pct", number(s.pedal_step_pct)},
                                                  {"steering_rad", number(s.steering_rad)},
                                                  {"steering_step_rad", number(s.steering_step_rad)},
                                                  {"speed_steering_mps_rad", number(s.speed_steering_mps_rad)},
                                                  {"speed_mps", number(s.speed_mps)}};
    const std::map<std::string, Setter> solver = {{"max_iterations", integer(o.max_iterations)},
                                                  {"max_cpu_time_s", number(o.max_cpu_time_s)},
                                                  {"tolerance", number(o.tolerance)},
                                                  {"mu_init", number(o.mu_init)},
                                                  {"warm_start", boolean(o.warm_start)},
                                                  {"max_consecutive_failures", integer(o.max_consecutive_failures)},
                                                  {"stop_decel_mps2", number(o.stop_decel_mps2)},
                                                  {"mumps_mem_percent", integer(o.mumps_mem_percent)},
                                                  {"print_level", integer(o.print_level)},
                                                  {"mehrotra", boolean(o.mehrotra)}};
    const std::map<std::string, Setter> top = {
        {"name", [](const YAML::Node&, const std::string&) {}},
        {"description", [](const YAML::Node&, const std::string&) {}},
        {"weights", [&](const YAML::Node& n, const std::string& wh) { apply(n, wh, weights); }},
        {"scales", [&](const YAML::Node& n, const std::string& wh) { apply(n, wh, scales); }},
        {"solver", [&](const YAML::Node& n, const std::string& wh) { apply(n, wh, solver); }},
        {"model",
         [&](const YAML::Node& n, const std::string& wh) {
           const std::string m = util::as_string(n, wh);
           if (m == "kinematic") {
             c.model = PredictionModel::kKinematic;
           } else if (m == "dynamic") {
             c.model = PredictionModel::kDynamic;
           } else if (m == "auto") {
             c.model = PredictionModel::kAuto;
           } else {
             throw Error(wh + util::yaml_line(n), "expected kinematic, dynamic or auto, got '" + m + "'");
           }
         }},
        {"switch_speed_mps", number(c.switch_speed_mps)},
        {"horizon", integer(c.horizon)},
        {"dt_s", number(c.dt_s)},
        {"max_steering_rad", number(c.max_steering_rad)},
        {"max_steering_rate_radps", number(c.max_steering_rate_radps)},
        {"max_pedal_rate_pctps", number(c.max_pedal_rate_pctps)},
        {"lane_half_width_m", number(c.lane_half_width_m)},
        {"slack_weight", number(c.slack_weight)},
        {"slack_linear_weight", number(c.slack_linear_weight)}};
    apply(root, "", top);
    c.validate();
  } catch (const Error& e) {
    throw e.within(path);
  }
  return c;
}

PidConfig load_pid_config(const std::string& path) {
  const YAML::Node root = util::load_yaml_file(path, "PID config");
  PidConfig c;
  try {
    const std::map<std::string, Setter> top = {{"name", [](const YAML::Node&, const std::string&) {}},
                                               {"description", [](const YAML::Node&, const std::string&) {}},
                                               {"tuning", [](const YAML::Node&, const std::string&) {}},
                                               {"lateral_kp", number(c.lateral_kp)},
                                               {"lateral_ki", number(c.lateral_ki)},
                                               {"lateral_kd", number(c.lateral_kd)},
                                               {"lateral_integral_limit_ms", number(c.lateral_integral_limit_ms)},
                                               {"min_schedule_speed_mps", number(c.min_schedule_speed_mps)},
                                               {"speed_kp", number(c.speed_kp)},
                                               {"speed_ki", number(c.speed_ki)},
                                               {"speed_integral_limit_pct", number(c.speed_integral_limit_pct)},
                                               {"max_steering_rad", number(c.max_steering_rad)},
                                               {"max_steering_rate_radps", number(c.max_steering_rate_radps)},
                                               {"max_pedal_rate_pctps", number(c.max_pedal_rate_pctps)},
                                               {"dt_s", number(c.dt_s)}};
    apply(root, "", top);
    c.validate();
  } catch (const Error& e) {
    throw e.within(path);
  }
  return c;
}

}  // namespace autodrive::control
