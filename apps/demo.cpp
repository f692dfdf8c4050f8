#include "demo.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "autodrive/core/angles.hpp"
#include "autodrive/core/error.hpp"
#include "autodrive/vehicle/params.hpp"
#include "autodrive/vehicle/plant.hpp"

namespace autodrive::apps {

namespace {
vehicle::BodyModel parse_model(const std::string& m) {
  if (m == "four_wheel") return vehicle::BodyModel::kFourWheel;
  if (m == "dynamic_bicycle") return vehicle::BodyModel::kDynamicBicycle;
  if (m == "kinematic") return vehicle::BodyModel::kKinematic;
  throw Error("--model", "expected four_wheel, dynamic_bicycle or kinematic, got '" + m + "'");
}
}  // namespace

int run_demo(const DemoOptions& opt) {
  const vehicle::VehicleParams p = vehicle::load_vehicle_params(opt.vehicle_file);
  std::filesystem::create_directories(opt.out_dir);
  const std::string csv_path = (std::filesystem::path(opt.out_dir) / "trace.csv").string();
  std::ofstream csv(csv_path);
  if (!csv) throw Error(csv_path, "cannot write");
  csv << "t,x,y,yaw,vx,vy,yaw_rate,steering_rad,pedal_pct,brake_pct,ax_mps2,ay_mps2,motor_power_w,"
         "battery_power_w,energy_wh,soc\n";

  vehicle::VehiclePlant plant(p, parse_model(opt.model), VehicleState{});
  // Script: full accelerator for 8 s; hold 20 km/h on a 0.15 rad steady
  // circle until 30 s; straighten and brake at 30 % to a stop by 45 s.
  constexpr double kAccelEnd = 8.0, kCircleEnd = 30.0, kEnd = 45.0;
  constexpr double kCircleSpeed = kph_to_mps(20.0), kCircleSteer = 0.15;
  double t_to_50 = -1.0, speed_at_accel_end = 0.0, energy_before_brake = 0.0, max_speed = 0.0;
  double radius_sum = 0.0, ay_sum = 0.0;
  int radius_n = 0;
  const auto wall0 = std::chrono::steady_clock::now();
  const int steps = static_cast<int>(std::lround(kEnd / opt.dt_s));
  const int log_every = std::max(1, static_cast<int>(std::lround(0.1 / opt.dt_s)));
  vehicle::PlantSnapshot s = plant.snapshot();  // one snapshot per step, reused as the next step's start
  for (int k = 0; k < steps; ++k) {
    const double t = plant.time_s();
    Command cmd;
    if (t < kAccelEnd) {
      cmd.pedal_pct = 100.0;
    } else if (t < kCircleEnd) {
      cmd.steering_rad = kCircleSteer;
      const double u = 40.0 * (kCircleSpeed - s.state.vx_mps) + 8.0;  // P control plus a feed-forward for drag
      cmd = Command::from_signed_pedal(kCircleSteer, u, Gear::kDrive);
    } else {
      cmd.brake_pct = 30.0;
    }
    if (k % log_every == 0) {
      csv << t << ',' << s.state.pose.x_m << ',' << s.state.pose.y_m << ',' << s.state.pose.yaw_rad << ','
          << s.state.vx_mps << ',' << s.state.vy_mps << ',' << s.state.yaw_rate_radps << ',' << s.state.steering_rad
          << ',' << s.pedal_pct << ',' << s.brake_pct << ',' << s.state.ax_mps2 << ',' << s.lat_accel_mps2 << ','
          << s.powertrain.motor_power_w << ',' << s.powertrain.battery_power_w << ',' << s.energy_used_wh << ','
          << s.soc << '\n';
    }
    plant.step(cmd, opt.dt_s);
    s = plant.snapshot();
    const vehicle::PlantSnapshot& after = s;
    max_speed = std::max(max_speed, after.state.vx_mps);
    if (t_to_50 < 0.0 && after.state.vx_mps >= kph_to_mps(50.0)) t_to_50 = plant.time_s();
    if (std::abs(plant.time_s() - kAccelEnd) < 0.5 * opt.dt_s) speed_at_accel_end = after.state.vx_mps;
    if (std::abs(plant.time_s() - kCircleEnd) < 0.5 * opt.dt_s) energy_before_brake = after.energy_used_wh;
    if (plant.time_s() > kCircleEnd - 5.0 && plant.time_s() < kCircleEnd && after.state.yaw_rate_radps > 1e-6) {
      radius_sum += after.state.vx_mps / after.state.yaw_rate_radps;
      ay_sum += after.lat_accel_mps2;
      ++radius_n;
    }
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const vehicle::PlantSnapshot end = plant.snapshot();
  const double radius = radius_n ? radius_sum / radius_n : 0.0;

  nlohmann::json j;
  j["vehicle_file"] = opt.vehicle_file;
  j["model"] = opt.model;
  j["dt_s"] = opt.dt_s;
  j["time_0_to_50kph_s"] = t_to_50 > 0.0 ? nlohmann::json(t_to_50) : nlohmann::json(nullptr);
  j["speed_after_8s_full_pedal_kph"] = mps_to_kph(speed_at_accel_end);
  j["max_speed_kph"] = mps_to_kph(max_speed);
  j["circle_steering_rad"] = kCircleSteer;
  j["circle_radius_m"] = radius;
  j["kinematic_radius_m"] = p.geometry.wheelbase_m / std::tan(kCircleSteer);
  j["circle_lat_accel_mps2"] = radius_n ? ay_sum / radius_n : 0.0;
  j["energy_used_wh"] = end.energy_used_wh;
  j["energy_recovered_braking_wh"] = energy_before_brake - end.energy_used_wh;
  j["final_speed_mps"] = end.state.vx_mps;
  j["final_soc"] = end.soc;
  j["sim_time_s"] = plant.time_s();
  j["wall_time_s"] = wall_s;
  j["real_time_factor"] = wall_s > 0.0 ? plant.time_s() / wall_s : 0.0;
  const std::string summary_path = (std::filesystem::path(opt.out_dir) / "summary.json").string();
  std::ofstream(summary_path) << j.dump(2) << '\n';
  std::printf("%s\n", j.dump(2).c_str());
  std::printf("wrote %s and %s\n", csv_path.c_str(), summary_path.c_str());
  return 0;
}

}  // namespace autodrive::apps
