# The e-van of the seed paper (Chung & Yang, Electronics 2021, 10, 2447, sec. 2):
# a Chung-Hua Motor commercial van, 1.46 t gross, 2 seats, 45 kW (rated) IPM
# motor, 32 kWh lithium battery. The paper gives no geometry or tyre data; those
# come from a public vehicle of similar size and mass, CommonRoad's vehicle 3
# (VW Vanagon; Althoff et al., "CommonRoad: Vehicle Models", parameters_vehicle3,
# BSD-3-Clause), or are stated assumptions.
#
# Every leaf: {value, unit, source}. The loader checks the unit against the one
# it expects (e.g. 'm', 'kg', 'N/rad') and rejects NaN, infinity, out-of-range
# and unknown fields with the file, field and line in the message.
name: evan
description: Chung-Hua e-van of the seed paper, geometry after CommonRoad vehicle 3

geometry:
  wheelbase_m:     {value: 2.472, unit: m, source: "CommonRoad vehicle 3: a + b = 3.775563 ft + 4.334437 ft"}
  lf_m:            {value: 1.151, unit: m, source: "CommonRoad vehicle 3: a = 3.775563 ft"}
  lr_m:            {value: 1.321, unit: m, source: "CommonRoad vehicle 3: b = 4.334437 ft"}
  track_front_m:   {value: 1.574, unit: m, source: "CommonRoad vehicle 3: T_f = 5.165 ft"}
  track_rear_m:    {value: 1.544, unit: m, source: "CommonRoad vehicle 3: T_r = 5.065 ft"}
  length_m:        {value: 4.569, unit: m, source: "CommonRoad vehicle 3: l"}
  width_m:         {value: 1.844, unit: m, source: "CommonRoad vehicle 3: w"}
  rear_overhang_m: {value: 1.048, unit: m, source: "assumption: the 2.097 m of overhang split evenly front/rear"}
  cg_height_m:     {value: 0.748, unit: m, source: "CommonRoad vehicle 3: h_cg = 2.453467 ft"}
  aero_height_m:   {value: 0.95,  unit: m, source: "assumption: half of a 1.9 m van height"}
  wheel_radius_m:  {value: 0.344, unit: m, source: "CommonRoad vehicle 3: R_w"}

inertia:
  mass_kg:          {value: 3219.0, unit: lb, source: "paper sec. 2: gross weight 1.46 t"}
  yaw_inertia_kgm2: {value: 2442.0, unit: "kg*m^2", source: "CommonRoad vehicle 3: I_z = 1824.078 slug ft^2 = 2473 kg m^2, scaled by 1460 / 1478.9 kg"}

tyres:
  # Axle values (both tyres). The paper's eq. (17)-(19) use 2 C_alpha per tyre.
  # CommonRoad's C_S (per unit load) times mu times the static axle load; the
  # result is nearly neutral steer (understeer gradient about -1e-5 rad/(m/s^2)).
  cornering_stiffness_front_npr: {value: 168000.0, unit: N/rad, source: "CommonRoad vehicle 3: C_Sf 20.89/rad * mu 1.0489 * 7654 N static front axle load"}
  cornering_stiffness_rear_npr:  {value: 146000.0, unit: N/rad, source: "CommonRoad vehicle 3: C_Sr 20.89/rad * mu 1.0489 * 6669 N static rear axle load"}
  friction_coefficient:          {value: 1.0, unit: "1", source: "assumption: dry asphalt (CommonRoad p_dy1 = 1.0489)"}

resistance:
  drag_coefficient:     {value: 0.40,  unit: "1", source: "assumption: boxy light commercial van, typical 0.35-0.45"}
  frontal_area_m2:      {value: 3.2,   unit: m^2, source: "assumption: 0.9 * width 1.844 m * height 1.9 m"}
  air_density_kgpm3:    {value: 1.204, unit: kg/m^3, source: "dry air at 20 degC, 101.325 kPa"}
  rolling_coefficient:  {value: 0.012, unit: "1", source: "assumption: car tyres on asphalt, typical 0.010-0.015 (C_t of eq. 8)"}
  gravity_mps2:         {value: 9.81,  unit: m/s^2, source: "standard gravity"}
  grade_rad:            {value: 0.0,   unit: rad, source: "flat test field (paper sec. 5)"}
  standstill_speed_mps: {value: 0.1,   unit: m/s, source: "numerical: regularisation of sign(v) for rolling and brake forces"}

low_speed:
  low_speed_mps:  {value: 1.0,  unit: m/s, source: "numerical: below this the dynamic models follow the kinematic one"}
  high_speed_mps: {value: 2.5,  unit: m/s, source: "numerical: above this the dynamic models are purely dynamic"}
  relax_time_s:   {value: 0.05, unit: s,   source: "numerical: relaxation of lateral states to the no-slip values at low speed"}

steering:
  max_angle_rad:   {value: 0.60, unit: rad,   source: "assumption: 34 deg road-wheel lock, rear-axle turning radius 3.6 m"}
  max_rate_radps:  {value: 0.60, unit: rad/s, source: "assumption: EPS at about 520 deg/s hand-wheel with a 15:1 ratio (CommonRoad vehicle 3 has 0.4)"}
  time_constant_s: {value: 0.10, unit: s,     source: "assumption: first-order lag of the EPS position loop"}
  ratio:           {value: 15.0, unit: "1",   source: "assumption: hand wheel to road wheel, as the EPS rate above"}

powertrain:
  rated_power_w:         {value: 45000.0, unit: W,     source: "paper sec. 2: 45 kW rated IPM motor"}
  max_torque_nm:         {value: 210.0,   unit: "N*m", source: "assumption: base speed about 2050 rpm at 45 kW"}
  max_motor_speed_radps: {value: 942.0,   unit: rad/s, source: "assumption: 9000 rpm"}
  gear_ratio:            {value: 7.0,     unit: "1",   source: "assumption: gives 46 m/s at 9000 rpm with R_w = 0.344 m"}
  drivetrain_efficiency: {value: 0.95,    unit: "1",   source: "assumption: single-stage reduction"}
  motor_efficiency:      {value: 0.90,    unit: "1",   source: "assumption: IPM motor and inverter, average"}
  max_regen_power_w:     {value: 30000.0, unit: W,     source: "assumption: about 1C charge of the 32 kWh pack"}
  pedal_lag_s:           {value: 0.10,    unit: s,     source: "assumption: pedal-to-torque and brake pressure build-up"}
  drive_axle:            {value: rear,                 source: "assumption: rear-wheel drive, common for light commercial EVs"}

brakes:
  max_decel_mps2:             {value: 8.0,  unit: m/s^2, source: "assumption: full braking on dry asphalt with mu 1.0"}
  front_bias:                 {value: 0.64, unit: "1",   source: "CommonRoad vehicle 3: T_sb = 0.64"}
  regen_blend_max_decel_mps2: {value: 2.0,  unit: m/s^2, source: "assumption: brake blending serves up to 0.2 g by regeneration"}

battery:
  capacity_wh:       {value: 32000.0, unit: Wh, source: "paper sec. 2: 32 kWh lithium battery"}
  initial_soc:       {value: 0.9,     unit: "1", source: "assumption"}
  auxiliary_power_w: {value: 300.0,   unit: W,  source: "assumption: car computer, sensors, HMI"}
