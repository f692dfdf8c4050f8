// Loader of vehicle files (config/evan.yaml). yaml-cpp stays private to this
// file.

#include <fstream>
#include <functional>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "autodrive/core/error.hpp"
#include "autodrive/vehicle/params.hpp"

#include "util/files.hpp"
#include "util/yaml_fields.hpp"

namespace autodrive::vehicle {
namespace {

struct NumberField {
  const char* group;
  const char* key;
  const char* unit;
  std::function<double&(VehicleParams&)> ref;
};

#define AD_FIELD(group, member, unit)                                                  \
  NumberField {                                                                        \
#group, #member, unit, [](VehicleParams & p) -> double& { return p.group.member; } \
  }

std::vector<NumberField> number_fields() {
  return {
      AD_FIELD(geometry, wheelbase_m, "m"),
      AD_FIELD(geometry, lf_m, "m"),
      AD_FIELD(geometry, lr_m, "m"),
      AD_FIELD(geometry, track_front_m, "m"),
      AD_FIELD(geometry, track_rear_m, "m"),
      AD_FIELD(geometry, length_m, "m"),
      AD_FIELD(geometry, width_m, "m"),
      AD_FIELD(geometry, rear_overhang_m, "m"),
      AD_FIELD(geometry, cg_height_m, "m"),
      AD_FIELD(geometry, aero_height_m, "m"),
      AD_FIELD(geometry, wheel_radius_m, "m"),
      AD_FIELD(inertia, mass_kg, "kg"),
      AD_FIELD(inertia, yaw_inertia_kgm2, "kg*m^2"),
      AD_FIELD(tyres, cornering_stiffness_front_npr, "N/rad"),
      AD_FIELD(tyres, cornering_stiffness_rear_npr, "N/rad"),
      AD_FIELD(tyres, friction_coefficient, "1"),
      AD_FIELD(resistance, drag_coefficient, "1"),
      AD_FIELD(resistance, frontal_area_m2, "m^2"),
      AD_FIELD(resistance, air_density_kgpm3, "kg/m^3"),
      AD_FIELD(resistance, rolling_coefficient, "1"),
      AD_FIELD(resistance, gravity_mps2, "m/s^2"),
      AD_FIELD(resistance, grade_rad, "rad"),
      AD_FIELD(resistance, standstill_speed_mps, "m/s"),
      AD_FIELD(low_speed, low_speed_mps, "m/s"),
      AD_FIELD(low_speed, high_speed_mps, "m/s"),
      AD_FIELD(low_speed, relax_time_s, "s"),
      AD_FIELD(steering, max_angle_rad, "rad"),
      AD_FIELD(steering, max_rate_radps, "rad/s"),
      AD_FIELD(steering, time_constant_s, "s"),
      AD_FIELD(steering, ratio, "1"),
      AD_FIELD(powertrain, rated_power_w, "W"),
      AD_FIELD(powertrain, max_torque_nm, "N*m"),
      AD_FIELD(powertrain, max_motor_speed_radps, "rad/s"),
      AD_FIELD(powertrain, gear_ratio, "1"),
      AD_FIELD(powertrain, drivetrain_efficiency, "1"),
      AD_FIELD(powertrain, motor_efficiency, "1"),
      AD_FIELD(powertrain, max_regen_power_w, "W"),
      AD_FIELD(powertrain, pedal_lag_s, "s"),
      AD_FIELD(brakes, max_decel_mps2, "m/s^2"),
      AD_FIELD(brakes, front_bias, "1"),
      AD_FIELD(brakes, regen_blend_max_decel_mps2, "m/s^2"),
      AD_FIELD(battery, capacity_wh, "Wh"),
      AD_FIELD(battery, initial_soc, "1"),
      AD_FIELD(battery, auxiliary_power_w, "W"),
  };
}
#undef AD_FIELD

using util::yaml_line;

// A leaf is {value: <number>, unit: <text>, source: <text>}.
const YAML::Node leaf(const YAML::Node& root, const std::string& group, const std::string& key) {
  const std::string where = group + "." + key;
  const YAML::Node g = root[group];
  if (!g) throw Error(group, "missing group");
  if (!g.IsMap()) throw Error(group + yaml_line(g), "expected a map of fields");
  const YAML::Node n = g[key];
  if (!n) throw Error(where, "missing field");
  if (!n.IsMap() || !n["value"]) {
    throw Error(where + yaml_line(n), "expected {value: ..., unit: ..., source: ...}");
  }
  if (!n["source"] || !n["source"].IsScalar() || n["source"].as<std::string>().empty()) {
    throw Error(where + yaml_line(n), "missing 'source' (every value needs a source or a stated assumption)");
  }
  return n;
}

double number(const YAML::Node& n, const std::string& where) {
  // NaN and infinity parse; validate() rejects them with a clear message.
  return util::as_number(n["value"], where);
}

}  // namespace

VehicleParams parse_vehicle_params(const std::string& yaml_text, const std::string& origin) {
  const YAML::Node root = util::parse_yaml(yaml_text, origin);
  if (!root.IsMap()) throw Error(origin, "expected a YAML map with groups geometry, inertia, ...");

  VehicleParams p;
  std::set<std::string> known_groups;
  std::set<std::string> known_keys;
  try {
    for (const NumberField& f : number_fields()) {
      known_groups.insert(f.group);
      known_keys.insert(std::string(f.group) + "." + f.key);
      const std::string where = std::string(f.group) + "." + f.key;
      const YAML::Node n = leaf(root, f.group, f.key);
      if (!n["unit"] || !n["unit"].IsScalar()) {
        throw Error(where + yaml_line(n), std::string("missing 'unit' (expected '") + f.unit + "')");
      }
      const std::string unit = n["unit"].as<std::string>();
      if (unit != f.unit) {
        throw Error(where + yaml_line(n), "expected unit '" + std::string(f.unit) + "', got '" + unit + "'");
      }
      f.ref(p) = number(n, where);
    }
    // The one non-numeric field.
    known_keys.insert("powertrain.drive_axle");
    const YAML::Node axle = leaf(root, "powertrain", "drive_axle");
    const std::string a = axle["value"].as<std::string>();
    if (a == "rear") {
      p.powertrain.drive_axle = DriveAxle::kRear;
    } else if (a == "front") {
      p.powertrain.drive_axle = DriveAxle::kFront;
    } else {
      throw Error("powertrain.drive_axle" + yaml_line(axle), "expected 'front' or 'rear', got '" + a + "'");
    }
    // Unknown fields are mistakes (a typo would otherwise silently keep a default).
    for (const auto& g : root) {
      const std::string group = g.first.as<std::string>();
      if (group == "name" || group == "description") continue;
      if (!known_groups.count(group)) throw Error(group + yaml_line(g.first), "unknown group");
      for (const auto& k : g.second) {
        const std::string key = group + "." + k.first.as<std::string>();
        if (!known_keys.count(key)) throw Error(key + yaml_line(k.first), "unknown field");
      }
    }
    p.validate();
  } catch (const Error& e) {
    throw e.within(origin);
  } catch (const YAML::Exception& e) {
    throw Error(origin + ": line " + std::to_string(e.mark.line + 1), e.msg);
  }
  return p;
}

VehicleParams load_vehicle_params(const std::string& path) {
  return parse_vehicle_params(util::read_text_file(path, "vehicle file"), path);
}

}  // namespace autodrive::vehicle
