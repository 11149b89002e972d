// End to end: specs run into output folders, result.json checked by value; probe; index; exit
// codes.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/io/atomic_file.hpp"
#include "pipeline/cli/probe.hpp"
#include "pipeline/cli/runner.hpp"
#include "reports/index.hpp"
#include "tests/testing/scratch_dir.hpp"

namespace magpend {
namespace {

namespace fs = std::filesystem;

class Cli : public ::testing::Test {
 protected:
  test::ScratchDir scratch_{"cli"};
  const fs::path dir_ = scratch_.path();
};

nlohmann::json ReadJson(const fs::path& p) { return nlohmann::json::parse(ReadFile(p)); }

TEST_F(Cli, APotentialSpecWritesItsResultTablesAndAComputedClaim) {
  const ExperimentSpec s = ParseSpec(R"(id: pot
model: 1
drive: {kind: constant, current_1_a: 1, current_2_a: 1}
analysis: {kind: potential, points: 101}
)",
                                     "pot.yaml");
  const RunOutcome o = RunExperiment(s, dir_);
  ASSERT_TRUE(o.ok) << o.message;
  const nlohmann::json r = ReadJson(dir_ / "pot" / "result.json");
  EXPECT_EQ(r["status"], "ok");
  EXPECT_EQ(r["analysis"]["summary"]["wells"], 3);
  EXPECT_EQ(r["analysis"]["summary"]["shape"], "tristable");
  ASSERT_EQ(r["stages"].size(), 1u);
  EXPECT_EQ(r["stages"][0]["stage"], "sigma_fit");
  EXPECT_GT(r["parameters"]["sigma_nm_per_a"]["value"].get<double>(), 0);
  ASSERT_EQ(r["claims"].size(), 1u);
  EXPECT_EQ(r["claims"][0]["claim"], 3);
  EXPECT_EQ(r["claims"][0]["verdict"], "holds");
  const std::string csv = ReadFile(dir_ / "pot" / "data" / "potential.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "theta_rad,potential_j");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 102);
  EXPECT_TRUE(fs::exists(dir_ / "pot" / "data" / "extrema.csv"));
  EXPECT_FALSE(r["provenance"]["sundials_version"].get<std::string>().empty());
}

TEST_F(Cli, ATrajectoryWithoutFrictionConservesEnergyThroughTheWholePipeline) {
  const ExperimentSpec s = ParseSpec(R"(id: conservative
model: 1
parameters: {beta_nm_s_per_rad: 0, mc_nm: 0, ms_nm: 0, sigma_nm_per_a: 1.5e-3}
drive: {kind: constant, current_1_a: -1, current_2_a: -1}
solver: {method: cvode-adams, rtol: 1e-11, atol: 1e-13}
analysis: {kind: trajectory, initial_state: [0.3, 2.0], duration_s: 5, sample_rate_hz: 100}
)",
                                     "c.yaml");
  const RunOutcome o = RunExperiment(s, dir_);
  ASSERT_TRUE(o.ok) << o.message;
  const auto& sum = o.result["analysis"]["summary"];
  const double e0 = sum["energy_initial_j"], e1 = sum["energy_final_j"];
  EXPECT_NEAR(e1, e0, 1e-8 * std::abs(e0));
  EXPECT_EQ(sum["samples"], 501);
  EXPECT_GT(sum["maxima"].get<int>(), 2);
}

TEST_F(Cli, AFailedComputationIsAResultWithTheSolverFlagNotACrash) {
  const ExperimentSpec s = ParseSpec(R"(id: starved
model: 2
drive: {kind: sine, amplitude_1_a: 1, amplitude_2_a: 1, frequency_hz: 2}
solver: {max_steps: 5}
analysis: {kind: trajectory, initial_state: [0.57, 5.0], duration_s: 50}
)",
                                     "s.yaml");
  const RunOutcome o = RunExperiment(s, dir_);
  EXPECT_FALSE(o.ok);
  const nlohmann::json r = ReadJson(dir_ / "starved" / "result.json");
  EXPECT_EQ(r["status"], "failed");
  EXPECT_NE(r["message"].get<std::string>().find("TOO_MUCH_WORK"), std::string::npos)
      << r["message"];
}

TEST_F(Cli, TheSweepRecordsClaimVerdictsComputedPointByPoint) {
  const ExperimentSpec s = ParseSpec(R"(id: sweep
model: 1
drive: {kind: constant, current_1_a: 1}
analysis: {kind: equilibrium_sweep, from_a: 0.5, to_a: 1.5, count: 5}
)",
                                     "w.yaml");
  const RunOutcome o = RunExperiment(s, dir_);
  ASSERT_TRUE(o.ok) << o.message;
  bool saw3 = false, saw4 = false;
  for (const auto& c : o.result["claims"]) {
    if (c["claim"] == 3) {
      saw3 = true;
      EXPECT_EQ(c["verdict"], "holds");
    }
    if (c["claim"] == 4) {
      saw4 = true;
      EXPECT_GT(c["evidence"]["compared_roots"].get<int>(), 0);
    }
  }
  EXPECT_TRUE(saw3 && saw4);
  const std::string csv = ReadFile(dir_ / "sweep" / "data" / "approximate_roots.csv");
  EXPECT_EQ(csv.rfind("i2_a,theta_a_rad,theta_b_rad,theta_o_rad,theta_c_rad,theta_d_rad", 0), 0u);
}

TEST_F(Cli, ProbeListsEquilibriaOrderedByThetaWithTheStableKeys) {
  ProbeRequest q;
  q.currents = {1, 1};
  q.alpha_rad = 0.5235987755982988;
  const nlohmann::json j = Probe(q);
  ASSERT_EQ(j["equilibria"].size(), 5u);
  double prev = -10;
  for (const auto& e : j["equilibria"]) {
    EXPECT_GT(e["theta_rad"].get<double>(), prev);
    prev = e["theta_rad"];
    EXPECT_TRUE(e["stable"].is_boolean());
    ASSERT_EQ(e["eigenvalues"].size(), 2u);
    EXPECT_EQ(e["eigenvalues"][0].size(), 2u);
  }
  EXPECT_EQ(j["sigma_source"], "fit");
  q.overrides["alpah_rad"] = 1;
  EXPECT_THROW(Probe(q), std::invalid_argument);
}

TEST_F(Cli, TheIndexListsCompleteFailedAndIncompleteFolders) {
  RunExperiment(ParseSpec("id: a\nmodel: 2\ndrive: {kind: constant}\nanalysis: {kind: potential, "
                          "points: 51}\nrender: {formats: [png]}\n",
                          "a"),
                dir_);
  fs::create_directories(dir_ / "b");  // no result.json: an interrupted run
  const IndexSummary s = WriteIndex(dir_);
  EXPECT_EQ(s.experiments, 1);
  EXPECT_EQ(s.incomplete, 1);
  const nlohmann::json j = ReadJson(dir_ / "index.json");
  EXPECT_EQ(j["experiments"][0]["id"], "a");
  EXPECT_EQ(j["experiments"][1]["status"], "incomplete");
  EXPECT_EQ(j["experiments"][0]["files"].back(), "a/a.png") << "figures are listed with the data";
  EXPECT_TRUE(fs::exists(dir_ / "index.html"));
}

int RunBinary(const std::string& args) {
  const std::string cmd = std::string(MAGPEND_BINARY) + " " + args + " >/dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST_F(Cli, TheBinaryUsesTheDocumentedExitCodes) {
  WriteFileAtomically(dir_ / "bad.yaml", "id: bad\nmodel: 1\nmodle: 2\n");
  WriteFileAtomically(
      dir_ / "good.yaml",
      "id: good\nmodel: 2\ndrive: {kind: constant}\nanalysis: {kind: equilibria}\n");
  EXPECT_EQ(RunBinary("--version"), 0);
  EXPECT_EQ(RunBinary("--help"), 0);
  EXPECT_EQ(RunBinary("validate " + (dir_ / "good.yaml").string()), 0);
  EXPECT_EQ(RunBinary("validate " + (dir_ / "bad.yaml").string()), 2);
  EXPECT_EQ(RunBinary("run --out " + dir_.string() + " " + (dir_ / "good.yaml").string() + " " +
                      (dir_ / "bad.yaml").string()),
            2);
  EXPECT_FALSE(fs::exists(dir_ / "good")) << "nothing runs until every spec is valid";
  EXPECT_EQ(RunBinary("run --out " + dir_.string() + " " + (dir_ / "good.yaml").string()), 0);
  EXPECT_TRUE(fs::exists(dir_ / "good" / "result.json"));
  EXPECT_EQ(RunBinary("probe --currents 1,x"), 2);
  EXPECT_EQ(RunBinary("nonsense"), 2);
}

}  // namespace
}  // namespace magpend
