#include "autodrive/control/config_io.hpp"

#include "autodrive/core/error.hpp"

#include "qp_solver.hpp"
#include "util/yaml_fields.hpp"

namespace autodrive::control {
namespace {
using util::FieldTable;
using util::ignore_field;
using util::nested;
using util::set_bool;
using util::set_int;
using util::set_number;

const std::vector<std::pair<std::string, QpBackend>> kBackends = {{"ipopt", QpBackend::kIpopt},
                                                                  {"qpoases", QpBackend::kQpoases}};
}  // namespace

std::optional<QpBackend> parse_qp_backend(const std::string& name, const std::string& where) {
  if (name.empty()) return std::nullopt;
  for (const auto& [n, b] : kBackends) {
    if (n != name) continue;
    detail::require_backend(b, where);
    return b;
  }
  throw Error(where, "expected ipopt or qpoases, got '" + name + "'");
}

MpcConfig load_mpc_config(const std::string& path) {
  const YAML::Node root = util::load_yaml_file(path, "MPC config");
  MpcConfig c;
  try {
    MpcWeights& w = c.weights;
    MpcScales& s = c.scales;
    MpcSolverOptions& o = c.solver;
    const FieldTable weights = {{"w_et", set_number(w.w_et)},         {"w_epsi", set_number(w.w_epsi)},
                                {"w_p", set_number(w.w_p)},           {"w_pdot", set_number(w.w_pdot)},
                                {"w_delta", set_number(w.w_delta)},   {"w_ddelta", set_number(w.w_ddelta)},
                                {"w_vdelta", set_number(w.w_vdelta)}, {"w_v", set_number(w.w_v)}};
    const FieldTable scales = {{"cross_track_m", set_number(s.cross_track_m)},
                               {"heading_rad", set_number(s.heading_rad)},
                               {"pedal_pct", set_number(s.pedal_pct)},
                               {"pedal_step_pct", set_number(s.pedal_step_pct)},
                               {"steering_rad", set_number(s.steering_rad)},
                               {"steering_step_rad", set_number(s.steering_step_rad)},
                               {"speed_steering_mps_rad", set_number(s.speed_steering_mps_rad)},
                               {"speed_mps", set_number(s.speed_mps)}};
    const FieldTable solver = {{"backend", util::set_choice(o.backend, kBackends)},
                               {"max_iterations", set_int(o.max_iterations)},
                               {"max_working_set_changes", set_int(o.max_working_set_changes)},
                               {"max_cpu_time_s", set_number(o.max_cpu_time_s)},
                               {"deadline_s", set_number(o.deadline_s)},
                               {"tolerance", set_number(o.tolerance)},
                               {"mu_strategy", util::set_choice(o.mu_strategy, {{"adaptive", MuStrategy::kAdaptive},
                                                                                {"monotone", MuStrategy::kMonotone}})},
                               {"mu_init", set_number(o.mu_init)},
                               {"warm_start", set_bool(o.warm_start)},
                               {"condensed", set_bool(o.condensed)},
                               {"max_consecutive_failures", set_int(o.max_consecutive_failures)},
                               {"stop_decel_mps2", set_number(o.stop_decel_mps2)},
                               {"mumps_mem_percent", set_int(o.mumps_mem_percent)},
                               {"mumps_pivot_order", set_int(o.mumps_pivot_order)},
                               {"print_level", set_int(o.print_level)},
                               {"mehrotra", set_bool(o.mehrotra)},
                               {"ipopt", [&o](const YAML::Node& n, const std::string& where) {
                                  if (!n.IsMap())
                                    throw Error(where + util::yaml_line(n), "expected a map of Ipopt options");
                                  for (const auto& kv : n) {
                                    const std::string name = kv.first.Scalar();
                                    o.ipopt[name] = util::as_string(kv.second, where + "." + name);
                                  }
                                }}};
    const FieldTable top = {
        {"name", ignore_field()},
        {"description", ignore_field()},
        {"weights", nested(weights)},
        {"scales", nested(scales)},
        {"solver", nested(solver)},
        {"model", util::set_choice(c.model, {{"kinematic", PredictionModel::kKinematic},
                                             {"dynamic", PredictionModel::kDynamic},
                                             {"auto", PredictionModel::kAuto}})},
        {"switch_speed_mps", set_number(c.switch_speed_mps)},
        {"tyres", util::set_choice(c.tyres, {{"linear", TyreModel::kLinear}, {"saturated", TyreModel::kSaturated}})},
        {"horizon", set_int(c.horizon)},
        {"dt_s", set_number(c.dt_s)},
        {"max_steering_rad", set_number(c.max_steering_rad)},
        {"max_steering_rate_radps", set_number(c.max_steering_rate_radps)},
        {"max_pedal_rate_pctps", set_number(c.max_pedal_rate_pctps)},
        {"lane_half_width_m", set_number(c.lane_half_width_m)},
        {"slack_weight", set_number(c.slack_weight)},
        {"slack_linear_weight", set_number(c.slack_linear_weight)}};
    util::apply_fields(root, "", top);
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
    const FieldTable top = {
        {"name", ignore_field()},
        {"description", ignore_field()},
        {"tuning", ignore_field()},
        {"lateral_law",
         util::set_choice(c.lateral_law, {{"pid", LateralLaw::kPid}, {"pure_pursuit", LateralLaw::kPurePursuit}})},
        {"lookahead_time_s", set_number(c.lookahead_time_s)},
        {"min_lookahead_m", set_number(c.min_lookahead_m)},
        {"lateral_kp", set_number(c.lateral_kp)},
        {"lateral_ki", set_number(c.lateral_ki)},
        {"lateral_kd", set_number(c.lateral_kd)},
        {"lateral_integral_limit_ms", set_number(c.lateral_integral_limit_ms)},
        {"min_schedule_speed_mps", set_number(c.min_schedule_speed_mps)},
        {"speed_kp", set_number(c.speed_kp)},
        {"speed_ki", set_number(c.speed_ki)},
        {"speed_integral_limit_pct", set_number(c.speed_integral_limit_pct)},
        {"max_steering_rad", set_number(c.max_steering_rad)},
        {"max_steering_rate_radps", set_number(c.max_steering_rate_radps)},
        {"max_pedal_rate_pctps", set_number(c.max_pedal_rate_pctps)},
        {"dt_s", set_number(c.dt_s)}};
    util::apply_fields(root, "", top);
    c.validate();
  } catch (const Error& e) {
    throw e.within(path);
  }
  return c;
}

}  // namespace autodrive::control
