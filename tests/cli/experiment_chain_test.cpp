// The experimental chain end to end: a rig experiment writes logs (CSV and LVM) and its truth,
// a fit reads them and writes fit.json, a model takes its parameters from the fit, and a
// composite compares model and experiment (claim 12).
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/io/atomic_file.hpp"
#include "core/io/lvm.hpp"
#include "pipeline/cli/runner.hpp"
#include "tests/testing/scratch_dir.hpp"

namespace magpend {
namespace {

namespace fs = std::filesystem;

nlohmann::json ReadJson(const fs::path& p) { return nlohmann::json::parse(ReadFile(p)); }

class Chain : public ::testing::Test {
 protected:
  RunOutcome Run(const std::string& text) {
    return RunExperiment(ParseSpec(text, (dir_ / "spec.yaml").string()), dir_);
  }
  test::ScratchDir scratch_{"chain"};
  const fs::path dir_ = scratch_.path();
};

TEST_F(Chain, RigFitModelAndComparison) {
  const RunOutcome rig = Run(R"(id: rig
model: 1
parameters: {preset: paper}
drive: {kind: sine, amplitude_1_a: 0.5, amplitude_2_a: 0.5, frequency_hz: 3}
analysis:
  kind: rig
  initial_states: [[0.57, 8.14], [0, 0.14]]
  duration_s: 8
  transient_s: 3
render: {enabled: false}
)");
  ASSERT_TRUE(rig.ok) << rig.message;
  const EncoderLog csv = ReadEncoderLog(dir_ / "rig/logs/run_0.csv");
  const EncoderLog lvm = ReadLvm(dir_ / "rig/logs/run_0.lvm", WrittenLvmChannels(4000));
  ASSERT_EQ(csv.counts.size(), 8001u);
  EXPECT_EQ(csv.counts, lvm.counts);
  EXPECT_EQ(csv.drive, "sine");
  const nlohmann::json truth = ReadJson(dir_ / "rig/logs/truth.json");
  ASSERT_EQ(truth["runs"].size(), 2u);
  EXPECT_EQ(rig.result["analysis"]["summary"]["responses"].size(), 2u);
  // The second initial state sits still near θ = 0 on the rig as in model 1 (claim-free check).
  EXPECT_EQ(rig.result["analysis"]["summary"]["responses"][1]["period_code"].get<int>(), 0);

  const RunOutcome fit = Run(R"(id: fit
model: 1
parameters: {preset: paper}
analysis:
  kind: fit
  logs: [{experiment: rig, runs: [0]}]
  free: [sigma]
render: {enabled: false}
)");
  ASSERT_TRUE(fit.ok) << fit.message;
  const nlohmann::json f = ReadJson(dir_ / "fit/fit.json");
  const double sigma = f["parameter_values"]["sigma_nm_per_a"].get<double>();
  const double true_sigma = truth["runs"][0]["model_equivalent"]["sigma"].get<double>();
  EXPECT_NEAR(sigma, true_sigma, 0.05 * true_sigma);
  EXPECT_TRUE(f["against_rig_truth"].contains("sigma"));

  const RunOutcome model = Run(R"(id: model
model: 1
parameters: {preset: paper, from_fit: fit, alpha_rad: 0.5235987755982988}
drive: {kind: sine, amplitude_1_a: 0.5, amplitude_2_a: 0.5, frequency_hz: 3}
analysis:
  kind: forced_response
  initial_states: [[0.57, 8.14], [0, 0.14]]
  transient_periods: 9
  sample_periods: 15
  lyapunov: false
  tolerance_rad: 0.03
  still_threshold_rad: 5e-3
render: {enabled: false}
)");
  ASSERT_TRUE(model.ok) << model.message;
  EXPECT_DOUBLE_EQ(model.result["parameters"]["sigma_nm_per_a"]["value"].get<double>(), sigma);
  EXPECT_EQ(model.result["parameter_sources"][0]["fit"], "fit");
  EXPECT_TRUE(model.result["stages"].empty());  // no σ stage: the fit gave σ

  const RunOutcome fig = Run(R"(id: fig
compose:
  panels: [model, rig]
  experiment_agreement: {experiment: rig, models: [model]}
render: {enabled: false}
)");
  ASSERT_TRUE(fig.ok) << fig.message;
  // Claim 12 is judged per model with the paper's parameters; this one's are fitted: no claim.
  EXPECT_TRUE(fig.result["claims"].empty());
  const auto& m = fig.result["agreement"]["models"][0];
  EXPECT_EQ(m["initial_states"], 2);
  EXPECT_EQ(m["parameters"], "fitted to the rig");
  EXPECT_LT(m["mean_portrait_distance_rad"].get<double>(), 0.5);
  EXPECT_TRUE(fs::exists(dir_ / "fig/data/agreement.csv"));
}

TEST_F(Chain, YourOwnLogsGetTheSameAnalysisAsTheRigs) {
  const RunOutcome rig = Run(R"(id: rig
model: 1
parameters: {preset: paper}
drive: {kind: sine, amplitude_1_a: 0.5, amplitude_2_a: 0.5, frequency_hz: 3}
analysis: {kind: rig, initial_states: [[0.57, 8.14], [0, 0.14]], duration_s: 8, transient_s: 3}
render: {enabled: false}
)");
  ASSERT_TRUE(rig.ok) << rig.message;
  // "Your" logs: the rig's, copied elsewhere, one as CSV and one as LVM.
  fs::create_directories(dir_ / "mine");
  fs::copy_file(dir_ / "rig/logs/run_0.csv", dir_ / "mine/a.csv");
  fs::copy_file(dir_ / "rig/logs/run_1.lvm", dir_ / "mine/b.lvm");
  const RunOutcome mine = RunExperiment(ParseSpec(R"(id: mine
model: 1
drive: {kind: sine, amplitude_1_a: 0.5, amplitude_2_a: 0.5, frequency_hz: 3}
analysis:
  kind: logs
  logs: [{file: mine/a.csv}, {file: mine/b.lvm, lvm: {angle: Encoder, current_1: I1, current_2: I2}}]
  transient_s: 3
render: {enabled: false}
)",
                                                  (dir_ / "mine.yaml").string()),
                                        dir_);
  ASSERT_TRUE(mine.ok) << mine.message;
  const auto& a = rig.result["analysis"]["summary"]["responses"];
  const auto& b = mine.result["analysis"]["summary"]["responses"];
  ASSERT_EQ(b.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(a[k]["period_code"], b[k]["period_code"]) << k;
    EXPECT_DOUBLE_EQ(a[k]["amplitude_rad"].get<double>(), b[k]["amplitude_rad"].get<double>());
  }
  // The initial state is read from the log's first samples.
  EXPECT_NEAR(b[0]["initial_state"][0].get<double>(), 0.57, 2e-3);
  // A fit to a file is the same as to the rig experiment's run.
  const RunOutcome fit = RunExperiment(ParseSpec(R"(id: fitmine
model: 1
parameters: {preset: paper}
analysis: {kind: fit, logs: [{file: mine/a.csv}], free: [sigma]}
render: {enabled: false}
)",
                                                 (dir_ / "fitmine.yaml").string()),
                                       dir_);
  ASSERT_TRUE(fit.ok) << fit.message;
  EXPECT_TRUE(ReadJson(dir_ / "fitmine/fit.json")["ok"].get<bool>());
}

TEST_F(Chain, AMissingFitStopsTheRunWithItsName) {
  const RunOutcome o = Run(R"(id: model
model: 2
parameters: {preset: paper, from_fit: nofit}
drive: {kind: constant, current_1_a: 1}
analysis: {kind: equilibria}
render: {enabled: false}
)");
  EXPECT_FALSE(o.ok);
  EXPECT_NE(o.message.find("fit 'nofit' has not run"), std::string::npos) << o.message;
}

}  // namespace
}  // namespace magpend
