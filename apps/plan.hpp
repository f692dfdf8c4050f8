#pragma once
// `autodrive plan`: one planning query on a lot or a TPCAP case.

#include <string>
#include <vector>

namespace autodrive::apps {

struct PlanOptions {
  std::string lot_file;
  std::string tpcap_file;
  std::string vehicle_file{"config/evan.yaml"};
  std::string config_file;
  std::vector<double> start;  ///< x, y, yaw; default: the lot's entrance
  std::vector<double> goal;   ///< x, y, yaw
  std::string space;          ///< parking space id
  std::string direction{"auto"};
  double steering_limit_rad{0.7};
  double time_limit_ms{-1.0};
  double final_straight_m{0.0};  ///< PlanRequest::final_straight_m
  bool json{false};
  std::string png_file;
  std::string space_crossing;  ///< forbid, cost or allow instead of the lot's (empty: the lot's)
};

int run_plan(const PlanOptions& opt);

}  // namespace autodrive::apps
