#pragma once
// The stack file (format: config/stack.yaml): the driving stack's
// configuration as the van's computer loads it, without a scenario.

#include <optional>
#include <string>

#include "autodrive/stack/config.hpp"

namespace autodrive::stack {

/// A stack file as written: the files it names (resolved beside it) and its sections.
struct StackFile {
  std::string file;
  std::string vehicle_file;
  std::string planner_file;  ///< may be empty: the planner's defaults
  ControllerType controller{ControllerType::kMpc};
  std::string controller_file;
  std::string can_dbc;  ///< may be empty: evan.dbc beside the vehicle file
  control::SpeedProfileConfig speed;
  SafetyConfig safety;
  ParkedTolerance parked;
  SupervisorConfig supervisor;
  LocalizerConfig localizer;
  double range_noise_m{0.05};
  Pose2 lidar_mount{1.2, 0.0, 0.0};
  std::optional<Pose2> radar_mount;  ///< default: the front bumper
  double control_dt_s{0.1};
};

/// Throws autodrive::Error naming the file, the field and the line.
StackFile parse_stack_file(const std::string& path);

/// The sections with the files they name loaded (defaults: the radar at the
/// van's front bumper, evan.dbc beside the vehicle file), `overrides`
/// applied; validated. Throws autodrive::Error naming the file and the field.
StackConfig resolve_stack_file(const StackFile& file, const ControllerOverrides& overrides = {});

/// resolve_stack_file(parse_stack_file(path)), errors naming `path`.
StackConfig load_stack_config(const std::string& path, const ControllerOverrides& overrides = {});

}  // namespace autodrive::stack
