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
  // Table 1 as the paper's sec. 5.1 states it (the table itself did not
  // survive extraction): Setting 1 puts 27.5 % each on w_et and w_epsi, 20 %
  // on w_v, 85 % on the states (so w_vdelta = 10), 10 % on w_p + w_pdot and
  // 15 % on w_delta + w_ddelta + w_vdelta (so 5 on the steering pair);
  // Setting 2: 17.5 % each, w_v 12.5 %, 62.5 % on the states (w_vdelta = 15),
  // 20 % on the pedal pair and 32.5 % on the comfort terms (17.5 on the
  // steering pair). The text gives the pairs only as sums; both files and
  // paper_setting_1/2() split them evenly.
  struct Row {
    const char* name;
    double MpcWeights::*w;
    double setting1, setting2;
  };
  const Row table1[] = {
      {"w_et", &MpcWeights::w_et, 27.5, 17.5},
      {"w_epsi", &MpcWeights::w_epsi, 27.5, 17.5},
      {"w_p", &MpcWeights::w_p, 5.0, 10.0},
      {"w_pdot", &MpcWeights::w_pdot, 5.0, 10.0},
      {"w_delta", &MpcWeights::w_delta, 2.5, 8.75},
      {"w_ddelta", &MpcWeights::w_ddelta, 2.5, 8.75},
      {"w_vdelta", &MpcWeights::w_vdelta, 10.0, 15.0},
      {"w_v", &MpcWeights::w_v, 20.0, 12.5},
  };
  const MpcWeights p1 = paper_setting_1(), p2 = paper_setting_2();
  for (const Row& r : table1) {
    EXPECT_EQ(s1.weights.*r.w, r.setting1) << "mpc_setting1.yaml " << r.name;
    EXPECT_EQ(s2.weights.*r.w, r.setting2) << "mpc_setting2.yaml " << r.name;
    EXPECT_EQ(p1.*r.w, r.setting1) << "paper_setting_1() " << r.name;
    EXPECT_EQ(p2.*r.w, r.setting2) << "paper_setting_2() " << r.name;
  }
  EXPECT_NEAR(s1.weights.sum(), 100.0, 1e-12);
  EXPECT_NEAR(s2.weights.sum(), 100.0, 1e-12);
  // The text's category sums: the states 85 % and 62.5 %.
  EXPECT_EQ(s1.weights.w_et + s1.weights.w_epsi + s1.weights.w_v + s1.weights.w_vdelta, 85.0);
  EXPECT_EQ(s2.weights.w_et + s2.weights.w_epsi + s2.weights.w_v + s2.weights.w_vdelta, 62.5);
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
