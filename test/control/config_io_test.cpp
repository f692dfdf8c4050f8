#include "autodrive/control/config_io.hpp"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "autodrive/core/error.hpp"

namespace autodrive::control {
namespace {
const std::string kConfig = std::string(AUTODRIVE_SOURCE_DIR) + "/config/";

std::string error_of(const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / "autodrive_bad_mpc.yaml";
  std::ofstream(path) << text;
  try {
    load_mpc_config(path.string());
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}
}  // namespace

TEST(ControlConfig, ShippedSettingsAreThePapersTable1) {
  const MpcConfig s1 = load_mpc_config(kConfig + "mpc_setting1.yaml");
  const MpcConfig s2 = load_mpc_config(kConfig + "mpc_setting2.yaml");
  const MpcWeights p1 = paper_setting_1(), p2 = paper_setting_2();
  EXPECT_EQ(s1.weights.w_et, p1.w_et);
  EXPECT_EQ(s1.weights.w_pdot, p1.w_pdot);
  EXPECT_EQ(s1.weights.w_ddelta, p1.w_ddelta);
  EXPECT_EQ(s2.weights.w_vdelta, p2.w_vdelta);
  EXPECT_EQ(s2.weights.w_delta, p2.w_delta);
  EXPECT_EQ(s2.weights.w_v, p2.w_v);
  EXPECT_NEAR(s1.weights.sum(), 100.0, 1e-12);
  EXPECT_NEAR(s2.weights.sum(), 100.0, 1e-12);
  EXPECT_EQ(s1.horizon, 30);
  EXPECT_EQ(s1.solver.mu_strategy, MuStrategy::kAdaptive);
  EXPECT_EQ(s1.scales.cross_track_m, MpcScales{}.cross_track_m);
  const PidConfig pid = load_pid_config(kConfig + "pid.yaml");
  EXPECT_EQ(pid.lateral_kp, PidConfig{}.lateral_kp);
  EXPECT_EQ(pid.lateral_kd, PidConfig{}.lateral_kd);
}

TEST(ControlConfig, BadFilesNameTheField) {
  EXPECT_NE(error_of("weights: {w_et: -1}\n").find("mpc.weights.w_et: expected a value >= 0"), std::string::npos);
  EXPECT_NE(error_of("weights: {w_tracking: 1}\n").find("weights.w_tracking (line 1): unknown field"),
            std::string::npos);
  EXPECT_NE(error_of("horizon: 12.5\n").find("horizon (line 1): expected an integer"), std::string::npos);
  EXPECT_NE(error_of("horizon: 1\n").find("mpc.horizon: expected 2..200"), std::string::npos);
  EXPECT_NE(error_of("model: neural\n").find("model (line 1): expected kinematic, dynamic or auto"), std::string::npos);
  EXPECT_NE(error_of("dt_s: .nan\n").find("dt_s (line 1): expected a finite number"), std::string::npos);
  EXPECT_NE(error_of("solver: {warm_start: perhaps}\n").find("solver.warm_start (line 1): expected true/false"),
            std::string::npos);
  EXPECT_NE(
      error_of("solver: {mu_strategy: fast}\n").find("solver.mu_strategy (line 1): expected adaptive or monotone"),
      std::string::npos);
  EXPECT_NE(error_of("solver: {ipopt: [mu_oracle]}\n").find("solver.ipopt (line 1): expected a map of Ipopt options"),
            std::string::npos);
  EXPECT_NE(
      error_of("solver: {ipopt: {mu_oracle: [loqo]}}\n").find("solver.ipopt.mu_oracle (line 1): expected a string"),
      std::string::npos);
  EXPECT_EQ(error_of("solver: {ipopt: {mu_oracle: loqo, max_iter: 7}}\n"), "(no error)");
  EXPECT_THROW(load_pid_config("/nonexistent/pid.yaml"), Error);
}

}  // namespace autodrive::control
