// Specs: strict reading with file:line:col diagnostics, every shipped spec is valid, and the
// experimental side (rig, fit, from_fit, experiment agreement, ordering by dependencies).
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "pipeline/spec/spec.hpp"

namespace magpend {
namespace {

const char* kValid = R"(id: tiny
title: A tiny spec
model: 1
parameters:
  preset: paper
  alpha_rad: pi/10
  sigma_nm_per_a: 2e-3
drive:
  kind: constant
  current_1_a: -1
  current_2_a: 0.5
analysis:
  kind: equilibrium_sweep
  from_a: -1
  to_a: 1
  count: 11
)";

std::vector<Diagnostic> Diagnose(const std::string& text) {
  try {
    ParseSpec(text, "t.yaml");
  } catch (const SpecError& e) {
    return e.diagnostics();
  }
  return {};
}

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(Spec, AValidSpecIsReadWithExpressions) {
  const ExperimentSpec s = ParseSpec(kValid, "t.yaml");
  EXPECT_EQ(s.id, "tiny");
  EXPECT_EQ(s.model, ModelKind::kCharges);
  EXPECT_DOUBLE_EQ(s.parameters.alpha_rad, 3.141592653589793 / 10);
  EXPECT_DOUBLE_EQ(s.parameters.sigma_nm_per_a, 2e-3);
  EXPECT_FALSE(s.sigma_from_fit);
  EXPECT_DOUBLE_EQ(s.drive.constant.i1_a, -1);
  const auto& a = std::get<EquilibriumSweepAnalysis>(s.analysis);
  EXPECT_EQ(a.count, 11);
  EXPECT_EQ(s.tables, (std::vector<std::string>{"equilibria", "approximate_roots"}));
}

TEST(Spec, AMisspeltKeyStopsWithLineColumnAndASuggestion) {
  const auto d = Diagnose(Replace(kValid, "  alpha_rad: pi/10", "  alpah_rad: pi/10"));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].line, 6);
  EXPECT_EQ(d[0].column, 3);
  EXPECT_EQ(d[0].key_path, "parameters.alpah_rad");
  EXPECT_NE(d[0].message.find("did you mean 'alpha_rad'"), std::string::npos) << d[0].message;
  EXPECT_EQ(d[0].ToString().rfind("t.yaml:6:3: parameters.alpah_rad: unknown key", 0), 0u)
      << d[0].ToString();
}

TEST(Spec, AWrongTypeIsReported) {
  const auto d = Diagnose(Replace(kValid, "count: 11", "count: eleven"));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].key_path, "analysis.count");
  EXPECT_NE(d[0].message.find("expected a number"), std::string::npos);
  EXPECT_EQ(d[0].line, 16);
}

TEST(Spec, AnOutOfRangeValueNamesTheViolatedBound) {
  const auto d = Diagnose(Replace(kValid, "alpha_rad: pi/10", "alpha_rad: 2"));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NE(d[0].message.find("2 violates 0 <= alpha_rad <= 1.5708"), std::string::npos)
      << d[0].message;
}

TEST(Spec, AllProblemsOfAFileAreReportedTogether) {
  std::string text = Replace(kValid, "model: 1", "model: 3");
  text = Replace(text, "kind: constant", "kind: konstant");
  text = Replace(text, "count: 11", "count: 1");
  const auto d = Diagnose(text);
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d[0].key_path, "model");
  EXPECT_EQ(d[1].key_path, "drive.kind");
  EXPECT_NE(d[1].message.find("did you mean 'constant'"), std::string::npos);
  EXPECT_EQ(d[2].key_path, "analysis.count");
}

TEST(Spec, ADuplicatedKeyIsAnError) {
  const auto d =
      Diagnose(Replace(kValid, "  current_2_a: 0.5", "  current_2_a: 0.5\n  current_2_a: 0.7"));
  ASSERT_FALSE(d.empty());
  EXPECT_NE(d[0].message.find("duplicate key"), std::string::npos);
}

TEST(Spec, MissingRequiredSectionsAreNamed) {
  const auto d = Diagnose("id: x\nmodel: 2\n");
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].key_path, "drive");
  EXPECT_EQ(d[1].key_path, "analysis");
}

TEST(Spec, AnUnknownTableSuggestsTheClosestOne) {
  const auto d = Diagnose(std::string(kValid) + "outputs:\n  tables: [equilibira]\n");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NE(d[0].message.find("did you mean 'equilibria'"), std::string::npos) << d[0].message;
}

TEST(Spec, AYamlSyntaxErrorHasItsLine) {
  const auto d = Diagnose("id: x\nmodel: [1\n");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_GT(d[0].line, 0);
  EXPECT_NE(d[0].message.find("YAML syntax error"), std::string::npos);
}

TEST(Spec, EquilibriumAnalysesNeedAConstantDrive) {
  const auto d = Diagnose(Replace(kValid, "  kind: constant\n  current_1_a: -1\n  current_2_a: 0.5",
                                  "  kind: sine\n  amplitude_1_a: 1\n  frequency_hz: 1.8"));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NE(d[0].message.find("constant drive"), std::string::npos);
}

TEST(Spec, PeriodMapsAreReadAndTheirAxesChecked) {
  const std::string sine =
      Replace(kValid, "  kind: constant\n  current_1_a: -1\n  current_2_a: 0.5",
              "  kind: sine\n  amplitude_1_a: 1\n  frequency_hz: 1.8\n"
              "  phase_rad: pi");
  const std::string analysis =
      "analysis:\n  kind: period_map\n"
      "  frequency_hz: {from: 0.5, to: 8, count: 30}\n"
      "  amplitude_a: {from: 0, to: 2, count: 20}\n"
      "  transient_periods: 100\n  sample_periods: 32\n";
  const std::string text = Replace(sine, sine.substr(sine.find("analysis:")), analysis);
  const ExperimentSpec s = ParseSpec(text, "t.yaml");
  const auto& a = std::get<PeriodMapAnalysis>(s.analysis);
  EXPECT_EQ(a.options.frequency_count, 30);
  EXPECT_EQ(a.options.engine.transient_periods, 100);
  EXPECT_EQ(a.options.classify.sample_periods, 32);
  const auto d = Diagnose(Replace(text, "{from: 0, to: 2, count: 20}", "{from: 2, to: 1}"));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].key_path, "analysis.amplitude_a.to");
  EXPECT_GT(d[0].line, 0);
  // A period map needs a sinusoidal drive, basins a constant one.
  EXPECT_FALSE(Diagnose(Replace(text, "kind: sine", "kind: constant")).empty());
}

TEST(Spec, SigmaDefaultsToTheFitAndModelTwoNeedsNone) {
  const ExperimentSpec s = ParseSpec(Replace(kValid, "  sigma_nm_per_a: 2e-3\n", ""), "t.yaml");
  EXPECT_TRUE(s.sigma_from_fit);
  const ExperimentSpec m2 = ParseSpec(
      Replace(Replace(kValid, "  sigma_nm_per_a: 2e-3\n", ""), "model: 1", "model: 2"), "t.yaml");
  EXPECT_FALSE(m2.sigma_from_fit);
}

TEST(Spec, RenderDefaultsToTheAnalysisFigureAndRejectsAnUnknownKind) {
  const ExperimentSpec s = ParseSpec(kValid, "t.yaml");
  EXPECT_TRUE(s.render.enabled);
  EXPECT_EQ(s.render.figures, std::vector<std::string>{"equilibria"});
  EXPECT_EQ(s.render.formats, (std::vector<std::string>{"png", "svg", "pdf"}));
  const auto d =
      Diagnose(std::string(kValid) + "render:\n  figure: eigenvalue\n  formats: [png, gif]\n");
  ASSERT_EQ(d.size(), 2u);
  EXPECT_NE(d[0].message.find("did you mean 'eigenvalues'"), std::string::npos) << d[0].message;
  EXPECT_EQ(d[1].key_path, "render.formats");
  const auto c = Diagnose(std::string(kValid) + "render:\n  colors: ['#00ff00', red]\n");
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NE(c[0].message.find("'red' is not a colour of the form #rrggbb"), std::string::npos);
}

TEST(Spec, ACompositeNamesItsPanelsAndHasNothingToCompute) {
  const ExperimentSpec s =
      ParseSpec("id: fig9\ncompose: {panels: [a, b, c], columns: 2}\n", "c.yaml");
  ASSERT_TRUE(s.composite.has_value());
  EXPECT_EQ(s.composite->panels, (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(s.render.width_mm, 160);
  EXPECT_EQ(s.render.height_mm, 115);  // two rows of 55 mm + 5 mm
  const auto d = Diagnose("id: fig9\nmodel: 1\ncompose: {panels: [A]}\n");
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].key_path, "compose.panels");
  EXPECT_EQ(d[1].key_path, "model");
}

TEST(Spec, DidYouMeanOnlySuggestsCloseWords) {
  EXPECT_EQ(DidYouMean("alpha", {"alpha_rad", "r_m"}), "alpha_rad");
  EXPECT_EQ(DidYouMean("gama_nm", {"gamma_nm", "mc_nm"}), "gamma_nm");
  EXPECT_EQ(DidYouMean("zzzzzz", {"gamma_nm", "mc_nm"}), "");
}

TEST(Spec, EveryShippedExperimentIsValid) {
  int n = 0;
  for (const auto& e :
       std::filesystem::directory_iterator(std::string(MAGPEND_SOURCE_DIR) + "/experiments")) {
    if (e.path().extension() != ".yaml") continue;
    ++n;
    EXPECT_NO_THROW({
      try {
        const ExperimentSpec s = LoadSpec(e.path());
        EXPECT_EQ(s.id, e.path().stem().string()) << "the file name is the id";
      } catch (const SpecError& err) {
        ADD_FAILURE() << err.what();
      }
    }) << e.path();
  }
  EXPECT_GE(n, 8);
}

// The experimental side: rig and fit analyses, parameters from fits, experiment agreement, and
// the order in which specs that read each other's outputs run.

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
  logs:
    - {experiment: rig, runs: [1], angle_offset_rad: 0.25}
    - {file: logs/run.lvm, lvm: {angle: Theta, angle_unit: deg, encoding: windows-1250}}
    - {file: logs/b.lvm, lvm: {angle: 2, current_1: "3", segment: 2}}
    - file: logs/capture.txt
      table: {time: ms, time_unit: ms, angle: 2, angle_unit: deg, current_1: "Coil 1",
              delimiter: semicolon, decimal: comma, skip_lines: 3, skip_non_data: true,
              sample_rate_hz: 50, angle_resolution: 0.1}
  free: [a, b, alpha_1, alpha_2]
  segment_s: 0.5
  intervals: linearised
)",
                                       "dir/fit.yaml");
  const auto& f = std::get<FitAnalysis>(fit.analysis);
  ASSERT_EQ(f.logs.size(), 4u);
  EXPECT_EQ(f.logs[0].experiment, "rig");
  EXPECT_EQ(f.logs[0].runs, std::vector<int>{1});
  EXPECT_EQ(f.logs[0].angle_offset_rad, 0.25);
  EXPECT_EQ(f.logs[1].file, std::filesystem::path("dir/logs/run.lvm"));  // beside the spec
  EXPECT_EQ(f.logs[1].lvm.angle_unit, "deg");
  EXPECT_EQ(f.logs[1].lvm.encoding, "windows-1250");
  EXPECT_FALSE(f.logs[1].angle_offset_rad.has_value());
  // A plain integer is a channel's index, a quoted one its name.
  EXPECT_EQ(f.logs[2].lvm.angle, "#2");
  EXPECT_EQ(f.logs[2].lvm.current_1, "3");
  EXPECT_EQ(f.logs[2].lvm.segment, 2);
  // A foreign table's format.
  const TableLogFormat& t = f.logs[3].table;
  EXPECT_EQ(t.time, "ms");
  EXPECT_EQ(t.time_unit, "ms");
  EXPECT_EQ(t.angle, "#2");
  EXPECT_EQ(t.angle_unit, "deg");
  EXPECT_EQ(t.current_1, "Coil 1");
  EXPECT_EQ(t.delimiter, "semicolon");
  EXPECT_EQ(t.decimal, "comma");
  EXPECT_EQ(t.skip_lines, 3);
  EXPECT_TRUE(t.skip_non_data);
  EXPECT_EQ(t.sample_rate_hz, 50);
  EXPECT_EQ(t.angle_resolution, 0.1);
  EXPECT_FALSE(f.logs[1].table.Given());
  EXPECT_EQ(f.options.intervals, "linearised");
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
  // LVM options: an encoding that is not one of the three, and the time channel (LVM files say
  // where time is) is no option.
  EXPECT_TRUE(Mentions(Diagnose(R"(id: f
model: 2
analysis: {kind: fit, logs: [{file: x.lvm, lvm: {angle: 2, encoding: latin-2}}], free: [a]}
)"),
                       "encoding"));
  EXPECT_TRUE(Mentions(Diagnose(R"(id: f
model: 2
analysis: {kind: fit, logs: [{file: x.lvm, lvm: {angle: Theta, time: X_Value}}], free: [a]}
)"),
                       "unknown key 'time'"));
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

namespace magpend {
namespace {

const char* kRigView = R"(id: rv
model: 2
drive: {kind: constant, current_1_a: 1, current_2_a: 0}
analysis: {kind: rig_view, theta_rad: 0.3}
render:
  figure: [rig_view, signal_flow]
  scene: {focus: coil_1, azimuth_deg: -40, frames: 4}
)";

TEST(Spec, SceneSettingsAreReadAndCheckedLikeEveryOtherKey) {
  const ExperimentSpec s = ParseSpec(kRigView, "t.yaml");
  EXPECT_EQ(s.render.figures, (std::vector<std::string>{"rig_view", "signal_flow"}));
  EXPECT_EQ(s.render.scene.focus, "coil_1");
  EXPECT_DOUBLE_EQ(s.render.scene.azimuth_deg, -40.0);
  EXPECT_TRUE(std::isnan(s.render.scene.elevation_deg));  // the figure kind's default
  EXPECT_EQ(s.render.scene.frames, 4);
  auto d = Diagnose(Replace(kRigView, "focus: coil_1", "focus: coil_3"));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].key_path, "render.scene.focus");
  d = Diagnose(Replace(kRigView, "frames: 4", "frames: 40"));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].key_path, "render.scene.frames");
  d = Diagnose(Replace(kRigView, "frames: 4", "animation: true"));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NE(d[0].message.find("snapshots (trajectory, forced_response)"), std::string::npos);
  d = Diagnose(Replace(kRigView, "kind: constant, current_1_a: 1, current_2_a: 0",
                       "kind: sine, amplitude_1_a: 1, amplitude_2_a: 1, frequency_hz: 1"));
  ASSERT_FALSE(d.empty());
  EXPECT_NE(d[0].message.find("constant drive"), std::string::npos);
  d = Diagnose(Replace(kRigView, "[rig_view, signal_flow]", "[rig_veiw]"));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NE(d[0].message.find("did you mean 'rig_view'"), std::string::npos);
}

}  // namespace
}  // namespace magpend
