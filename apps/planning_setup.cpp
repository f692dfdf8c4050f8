#include "planning_setup.hpp"

#include "autodrive/map/map_io.hpp"
#include "autodrive/planning/config_io.hpp"
#include "autodrive/vehicle/params.hpp"

namespace autodrive::apps {

PlanningWorld lot_world(const std::string& lot_file, const std::string& vehicle_file, const std::string& config_file) {
  PlanningWorld w;
  w.lot = map::load_parking_lot(lot_file);
  w.name = w.lot.name;
  w.grid = map::load_map(w.lot.map_file);
  const vehicle::VehicleParams p = vehicle::load_vehicle_params(vehicle_file);
  w.footprint = collision::Footprint::from_dimensions(p.geometry.wheelbase_m, p.geometry.front_overhang_m(),
                                                      p.geometry.rear_overhang_m, p.geometry.width_m);
  w.config = config_file.empty() ? planning::PlannerConfig{} : planning::load_planner_config(config_file);
  w.config.wheelbase_m = p.geometry.wheelbase_m;
  w.config.max_steering_rad = p.steering.max_angle_rad;
  return w;
}

planning::PlannerConfig tpcap_defaults() {
  planning::PlannerConfig c;
  c.xy_resolution_m = 0.25;
  return c;
}

PlanningWorld tpcap_world(const std::string& case_file, double steering_limit_rad, const std::string& config_file,
                          map::TpcapCase& tc) {
  PlanningWorld w;
  tc = map::load_tpcap(case_file);
  w.name = tc.name;
  w.polygons = tc.obstacles;
  w.offset = tc.offset;
  using V = map::TpcapVehicle;
  w.footprint =
      collision::Footprint::from_dimensions(V::kWheelbaseM, V::kFrontOverhangM, V::kRearOverhangM, V::kWidthM);
  w.config = config_file.empty() ? tpcap_defaults() : planning::load_planner_config(config_file);
  w.config.wheelbase_m = V::kWheelbaseM;
  w.config.max_steering_rad = steering_limit_rad;
  return w;
}

}  // namespace autodrive::apps
