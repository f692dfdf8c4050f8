#pragma once
// Parameters of the e-van. Values and their sources live in config/evan.yaml;
// the defaults below are the same numbers so a default-constructed
// VehicleParams is the e-van.

#include <string>

namespace autodrive::vehicle {

enum class DriveAxle { kFront, kRear };

struct GeometryParams {
  double wheelbase_m{2.472};    ///< L = lf + lr
  double lf_m{1.151};           ///< centre of mass to front axle
  double lr_m{1.321};           ///< centre of mass to rear axle
  double track_front_m{1.574};  ///< Lw of eq. (11)-(12), front axle
  double track_rear_m{1.544};
  double length_m{4.569};
  double width_m{1.844};
  double rear_overhang_m{1.048};  ///< rear bumper to rear axle
  double cg_height_m{0.748};      ///< h_m of eq. (6)-(7)
  double aero_height_m{0.95};     ///< h_a of eq. (6)-(7)
  double wheel_radius_m{0.344};

  double front_overhang_m() const noexcept { return length_m - wheelbase_m - rear_overhang_m; }
};

struct InertiaParams {
  double mass_kg{1460.0};
  double yaw_inertia_kgm2{2442.0};  ///< I_z
};

struct TyreParams {
  double cornering_stiffness_front_npr{168000.0};  ///< axle (both tyres), N/rad
  double cornering_stiffness_rear_npr{146000.0};   ///< axle (both tyres), N/rad
  double friction_coefficient{1.0};                ///< mu for the force saturation
};

struct ResistanceParams {
  double drag_coefficient{0.40};      ///< C_d
  double frontal_area_m2{3.2};        ///< A_f
  double air_density_kgpm3{1.204};    ///< rho
  double rolling_coefficient{0.012};  ///< C_t of eq. (8)
  double gravity_mps2{9.81};
  double grade_rad{0.0};             ///< theta of eq. (6)-(8), + uphill
  double standstill_speed_mps{0.1};  ///< sign(v) of rolling and brake forces is regularised as clamp(v / this, -1, 1)
};

/// Below low_speed_mps the dynamic and four-wheel models follow the kinematic
/// model (their lateral states relax to the no-slip values); above
/// high_speed_mps they are purely dynamic; in between they blend smoothly
/// (cf. Kabzan et al., "AMZ Driverless", J. Field Robotics 2019). This keeps
/// them well defined at v = 0, where slip angles are undefined.
struct LowSpeedBlendParams {
  double low_speed_mps{1.0};
  double high_speed_mps{2.5};
  double relax_time_s{0.05};
};

struct SteeringParams {
  double max_angle_rad{0.60};    ///< road-wheel lock
  double max_rate_radps{0.60};   ///< EPS rate limit at the road wheel
  double time_constant_s{0.10};  ///< first-order lag of the EPS
  double ratio{15.0};            ///< hand-wheel angle per road-wheel angle (manual driving on the rig)
};

struct PowertrainParams {
  double rated_power_w{45000.0};        ///< motor power limit (motoring and regen)
  double max_torque_nm{210.0};          ///< motor torque limit below base speed
  double max_motor_speed_radps{942.0};  ///< 9000 rpm; no torque above
  double gear_ratio{7.0};               ///< motor revolutions per wheel revolution
  double drivetrain_efficiency{0.95};   ///< gearbox, wheel side
  double motor_efficiency{0.90};        ///< motor + inverter, constant
  double max_regen_power_w{30000.0};    ///< electrical power the battery accepts
  double pedal_lag_s{0.10};             ///< accelerator / brake actuator lag
  DriveAxle drive_axle{DriveAxle::kRear};
};

struct BrakeParams {
  double max_decel_mps2{8.0};              ///< at 100 % brake on dry road
  double front_bias{0.64};                 ///< share of friction brake force on the front axle
  double regen_blend_max_decel_mps2{2.0};  ///< braking served by the motor first, up to this
};

struct BatteryParams {
  double capacity_wh{32000.0};
  double initial_soc{0.9};          ///< 0..1
  double auxiliary_power_w{300.0};  ///< electronics, HMI, car computer
};

struct VehicleParams {
  GeometryParams geometry;
  InertiaParams inertia;
  TyreParams tyres;
  ResistanceParams resistance;
  LowSpeedBlendParams low_speed;
  SteeringParams steering;
  PowertrainParams powertrain;
  BrakeParams brakes;
  BatteryParams battery;

  /// Throws autodrive::Error naming the field (e.g. "geometry.lf_m") if a value
  /// is not finite, out of its physical range, or inconsistent with others
  /// (lf + lr must equal the wheelbase within 1 mm).
  void validate() const;

  /// Minimum turning radius of the rear-axle centre, r = L / tan(delta_max).
  double min_turning_radius_m() const noexcept;
};

/// Loads and validates a vehicle file (format: config/evan.yaml). Every leaf is
/// `{value: <number>, unit: <unit>, source: <text>}`; the unit must be the one
/// this loader expects. Throws autodrive::Error naming the file and the field.
VehicleParams load_vehicle_params(const std::string& path);

/// Same, from YAML text; `origin` names the text in error messages.
VehicleParams parse_vehicle_params(const std::string& yaml_text, const std::string& origin);

}  // namespace autodrive::vehicle
