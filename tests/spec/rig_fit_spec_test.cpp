// Specs of the experimental side: rig and fit analyses, parameters from fits, experiment
// agreement, and the order in which specs that read each other's outputs run.
#include <gtest/gtest.h>

#include "spec/spec.hpp"

namespace magpend {
namespace {

std::vector<Diagnostic> Diagnose(const std::string& text) {
  try {
    ParseSpec(text, "t.yaml");
  } catch (const SpecError& e) {
    return e.diagnostics();
  }
  return {};
}

bool Mentions(const std::vector<Diagnostic>& d, const std::string& what) {
  for (const auto& x : d)
    if (x.ToString().find(what) != std::string::npos) return true;
  return false;
}

TEST(RigFitSpec, ARigAndAFitAreReadWithTheirOptions) {
  const ExperimentSpec rig = ParseSpec(R"(id: rig
model: 1
parameters: {preset: paper}
drive: {kind: sine, amplitude_1_a: 0.5, amplitude_2_a: 0.5, frequency_hz: 3}
analysis:
  kind: rig
  initial_states: [[0.57, 8.14], [0, 0.14]]
  duration_s: 12
  transient_s: 4
  seed: 7
)",
                                       "rig.yaml");
  const auto& r = std::get<RigAnalysis>(rig.analysis);
  EXPECT_EQ(r.initial_states.size(), 2u);
  EXPECT_DOUBLE_EQ(r.response.transient_s, 4);
  EXPECT_EQ(r.seed, 7u);
  const ExperimentSpec fit = ParseSpec(R"(id: fit
model: 2
parameters: {preset: paper, from_fit: [decay], alpha_rad: pi/6}
analysis:
  kind: fit
  logs: [{experiment: rig, runs: [1]}, {file: logs/run.lvm, lvm: {angle: Theta, angle_unit: deg}}]
  free: [a, b]
  segment_s: 0.5
)",
                                       "dir/fit.yaml");
  const auto& f = std::get<FitAnalysis>(fit.analysis);
  ASSERT_EQ(f.logs.size(), 2u);
  EXPECT_EQ(f.logs[0].experiment, "rig");
  EXPECT_EQ(f.logs[0].runs, std::vector<int>{1});
  EXPECT_EQ(f.logs[1].file, std::filesystem::path("dir/logs/run.lvm"));  // beside the spec
  EXPECT_EQ(f.logs[1].lvm.angle_unit, "deg");
  EXPECT_EQ(fit.parameters_from_fit, std::vector<std::string>{"decay"});
  EXPECT_EQ(fit.parameter_keys_set, std::vector<std::string>{"alpha_rad"});
  EXPECT_EQ(SpecDependencies(fit), (std::vector<std::string>{"decay", "rig"}));
}

TEST(RigFitSpec, MistakesAreDiagnosedByKey) {
  EXPECT_TRUE(Mentions(Diagnose(R"(id: r
model: 2
drive: {kind: constant}
analysis: {kind: rig}
)"),
                       "model 1's charge law"));
  EXPECT_TRUE(Mentions(Diagnose(R"(id: r
model: 1
drive: {kind: constant, current_1_a: 1}
analysis: {kind: rig}
)"),
                       "zero constant drive"));
  EXPECT_TRUE(Mentions(Diagnose(R"(id: f
model: 2
analysis: {kind: fit, logs: [{experiment: r}], free: [sigma]}
)"),
                       "not a parameter of model 2"));
  EXPECT_TRUE(Mentions(Diagnose(R"(id: f
model: 2
analysis: {kind: fit, logs: [{experiment: r, file: x.csv}], free: [a]}
)"),
                       "exactly one of experiment"));
  EXPECT_TRUE(Mentions(Diagnose(R"(id: f
model: 2
analysis: {kind: fit, logs: [{file: x.lvm}], free: [a]}
)"),
                       "lvm.angle"));
  const auto d = Diagnose(R"(id: f
model: 2
parameters: {from_fit: Bad_Id}
analysis: {kind: fit, logs: [{experiment: r}], free: [bogus]}
)");
  EXPECT_TRUE(Mentions(d, "t.yaml:3:"));
  EXPECT_TRUE(Mentions(d, "'Bad_Id' is not an experiment id"));
  EXPECT_TRUE(Mentions(d, "unknown parameter 'bogus'"));
}

ExperimentSpec Named(const std::string& id, const std::string& body) {
  return ParseSpec("id: " + id + "\n" + body, id + ".yaml");
}

TEST(RigFitSpec, SpecsRunAfterWhatTheyRead) {
  std::vector<ExperimentSpec> specs = {
      Named("fig", "compose: {panels: [m, r], experiment_agreement: {experiment: r, models: [m]}}"),
      Named("m",
            "model: 2\nparameters: {from_fit: f}\ndrive: {kind: sine, frequency_hz: 3}\n"
            "analysis: {kind: forced_response}\n"),
      Named("f", "model: 2\nanalysis: {kind: fit, logs: [{experiment: r}], free: [a]}\n"),
      Named("r", "model: 1\ndrive: {kind: constant}\nanalysis: {kind: rig}\n"),
  };
  std::string cycle;
  const auto ordered = OrderByDependencies(specs, &cycle);
  ASSERT_TRUE(cycle.empty());
  std::vector<std::string> ids;
  for (const auto& s : ordered) ids.push_back(s.id);
  EXPECT_EQ(ids, (std::vector<std::string>{"r", "f", "m", "fig"}));
  // A fit that reads a spec whose parameters come from that fit: a cycle.
  specs = {Named("f", "model: 2\nanalysis: {kind: fit, logs: [{experiment: r}], free: [a]}\n"),
           Named("r",
                 "model: 1\nparameters: {from_fit: f}\ndrive: {kind: constant}\n"
                 "analysis: {kind: rig}\n")};
  OrderByDependencies(specs, &cycle);
  EXPECT_EQ(cycle, "f, r");
}

}  // namespace
}  // namespace magpend
