// End to end for sinusoidal drives: forced responses, bifurcation sweeps and harmonic balance run
// from specs into result.json, tables, claims and figures.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/io/atomic_file.hpp"
#include "core/io/csv.hpp"
#include "pipeline/cli/runner.hpp"
#include "tests/testing/scratch_dir.hpp"

namespace magpend {
namespace {

namespace fs = std::filesystem;

class Forced : public ::testing::Test {
 protected:
  RunOutcome Run(const std::string& yaml) { return RunExperiment(ParseSpec(yaml, "t.yaml"), dir_); }
  test::ScratchDir scratch_{"forced"};
  const fs::path dir_ = scratch_.path();
};

// A robustly period-1 point (out of phase, small current; stable across tolerance, transient and
// initial-state perturbations): its spectrum is dominated by f.
const char* kPeriodOne = R"(id: p1
model: 1
parameters: {alpha_rad: pi/10}
drive: {kind: sine, amplitude_1_a: 0.05, amplitude_2_a: 0.05, frequency_hz: 1, phase_rad: pi}
solver: {rtol: 1e-9, atol: 1e-11}
analysis:
  kind: forced_response
  initial_states: [[0.01, 0], [-0.01, 0]]
  transient_periods: 150
  sample_periods: 24
  samples_per_period: 64
  lyapunov_periods: 24
  claims: {spectral_peaks: [f]}
render: {figure: [phase_portrait, spectrum], formats: [png]}
)";

TEST_F(Forced, APeriodOneResponseHasItsClassSpectrumExponentAndOneAttractor) {
  const RunOutcome o = Run(kPeriodOne);
  ASSERT_TRUE(o.ok) << o.message;
  const auto& s = o.result["analysis"]["summary"];
  ASSERT_EQ(s["responses"].size(), 2u);
  for (const auto& r : s["responses"]) {
    EXPECT_EQ(r["period_code"], 1);
    EXPECT_LT(r["lyapunov_per_s"].get<double>(), -0.1);
    EXPECT_TRUE(r["lyapunov_agrees_with_period"].get<bool>());
    EXPECT_EQ(r["attractor"], "A");
  }
  EXPECT_EQ(s["distinct_attractors"], 1);
  ASSERT_EQ(o.result["claims"].size(), 1u);
  EXPECT_EQ(o.result["claims"][0]["claim"], 10);
  EXPECT_EQ(o.result["claims"][0]["verdict"], "holds");
  const Table strobe = ReadCsv(o.directory / "data" / "strobe.csv");
  EXPECT_EQ(strobe.rows.size(), 48u);  // 24 strobe points per initial state
  EXPECT_TRUE(fs::exists(o.directory / "p1.png"));
}

TEST_F(Forced, ABifurcationSweepWritesMaximaPerBranchAndItsClaim) {
  const RunOutcome o = Run(R"(id: bif
model: 2
parameters: {alpha_rad: pi/10}
drive: {kind: sine, amplitude_1_a: 0.05, amplitude_2_a: 0.05, frequency_hz: 1, phase_rad: pi}
solver: {rtol: 1e-8, atol: 1e-10}
analysis:
  kind: bifurcation
  parameter: frequency_hz
  from: 0.9
  to: 1.1
  count: 4
  initial_state: [0.01, 0]
  branches: [fixed, up]
  transient_periods: 100
  sample_periods: 12
  lyapunov_periods: 12
render: {figure: [maxima, lyapunov], formats: [png]}
)");
  ASSERT_TRUE(o.ok) << o.message;
  const Table points = ReadCsv(o.directory / "data" / "points.csv");
  EXPECT_EQ(points.rows.size(), 8u);  // 4 values × 2 branches
  for (const auto& row : points.rows) EXPECT_EQ(row[ColumnIndex(points, "period_code")], 1);
  ASSERT_EQ(o.result["claims"].size(), 1u);
  EXPECT_EQ(o.result["claims"][0]["claim"], 8);
  // One attractor here: fixed and continued branches agree, so multistability is not shown.
  EXPECT_EQ(o.result["claims"][0]["evidence"]["values_where_fixed_and_continued_differ"], 0);
  EXPECT_TRUE(fs::exists(o.directory / "bif.png"));
}

TEST_F(Forced, TheHarmonicBalanceSweepComparesThePaperPolynomialWithSimulation) {
  const RunOutcome o = Run(R"(id: hb
model: hb
parameters: {alpha_rad: pi/10}
drive: {kind: sine, amplitude_1_a: 1, amplitude_2_a: 1, frequency_hz: 1.8}
solver: {method: cvode-adams, rtol: 1e-8, atol: 1e-10}
analysis:
  kind: harmonic_balance
  from_a: 1.0
  to_a: 1.5
  count: 2
  simulate: ["1"]
  transient_periods: 60
  sample_response_periods: 8
  start_amplitudes: 8
  start_phases: 4
  claims: {agrees_above_a: 0.5}
render: {formats: [svg]}
)");
  ASSERT_TRUE(o.ok) << o.message;
  const Table bal = ReadCsv(o.directory / "data" / "balance.csv");
  int paper = 0;
  for (const auto& row : bal.rows) paper += row[1] == 1;
  EXPECT_EQ(paper, 2) << "Eq. (20) has one positive root at each of the two currents";
  ASSERT_EQ(o.result["claims"].size(), 1u);
  EXPECT_EQ(o.result["claims"][0]["claim"], 11);
  EXPECT_EQ(o.result["claims"][0]["evidence"]["points_above"], 2);
  EXPECT_TRUE(fs::exists(o.directory / "hb.svg"));
}

TEST_F(Forced, ForcedAnalysesRejectAConstantDriveAndHarmonicBalanceNeedsTheApproximateModel) {
  EXPECT_THROW(
      ParseSpec("id: x\nmodel: 1\ndrive: {kind: constant}\nanalysis: {kind: forced_response}\n",
                "x"),
      SpecError);
  EXPECT_THROW(ParseSpec("id: x\nmodel: 1\ndrive: {kind: sine, frequency_hz: 1}\nanalysis: {kind: "
                         "harmonic_balance}\n",
                         "x"),
               SpecError);
}

}  // namespace
}  // namespace magpend

namespace magpend {
namespace {

TEST_F(Forced, TheRigViewWritesItsGeometryTorquesAndPicture) {
  const RunOutcome o = Run(R"(id: rv
model: 1
parameters: {alpha_rad: pi/6}
drive: {kind: constant, current_1_a: 1.5, current_2_a: -0.8}
analysis: {kind: rig_view, theta_rad: 0.35}
render: {figure: [rig_view, signal_flow], formats: [png], width_mm: 120, height_mm: 50, dpi: 100}
)");
  ASSERT_TRUE(o.ok) << o.message;
  const auto& s = o.result["analysis"]["summary"];
  const double ell = 1.2, r = 0.1, a = std::numbers::pi / 6, th = 0.35;
  ASSERT_EQ(s["coils"].size(), 2u);
  const double d1 =
      std::sqrt(ell * ell + (ell + r) * (ell + r) - 2 * ell * (ell + r) * std::cos(th - a));
  EXPECT_NEAR(s["coils"][0]["magnet_distance_m"].get<double>(), d1, 1e-12);
  // Positive current repels: coil 1 at +α pushes the magnet (θ < α) to smaller θ; coil 2 at −α
  // with a negative current attracts it, also to smaller θ.
  EXPECT_LT(s["coils"][0]["torque_nm"].get<double>(), 0.0);
  EXPECT_LT(s["coils"][1]["torque_nm"].get<double>(), 0.0);
  EXPECT_NEAR(s["magnetic_torque_nm"].get<double>(),
              s["coils"][0]["torque_nm"].get<double>() + s["coils"][1]["torque_nm"].get<double>(),
              1e-15);
  const Table g = ReadCsv(o.directory / "data" / "geometry.csv");
  ASSERT_EQ(g.rows.size(), 4u);
  EXPECT_NEAR(g.rows[1][1], ell * std::sin(th), 1e-12);
  EXPECT_NEAR(g.rows[1][3], -ell * std::cos(th), 1e-12);
  EXPECT_TRUE(fs::exists(o.directory / "rv.png"));
}

TEST_F(Forced, TheMotionIsDrawnIn3DAsSnapshotsGhostsTheTorusAndAnAnimation) {
  const RunOutcome o = Run(R"(id: m
model: 1
parameters: {alpha_rad: pi/10}
drive: {kind: sine, amplitude_1_a: 0.05, amplitude_2_a: 0.05, frequency_hz: 1, phase_rad: pi}
solver: {rtol: 1e-8, atol: 1e-10}
analysis:
  kind: forced_response
  initial_states: [[0.01, 0], [-0.01, 0]]
  transient_periods: 20
  sample_periods: 12
  samples_per_period: 32
  lyapunov: false
render:
  figure: [snapshot, filmstrip, multi_exposure, attractor_3d]
  formats: [png]
  width_mm: 160
  height_mm: 40
  dpi: 100
  scene: {focus: coils, frames: 3, exposures: 4, periods: 2, animation: true, animation_frames: 6}
)");
  ASSERT_TRUE(o.ok) << o.message;
  EXPECT_TRUE(fs::exists(o.directory / "m.png"));
  ASSERT_TRUE(fs::exists(o.directory / "m.webp"));
  const std::string webp = ReadFile(o.directory / "m.webp");
  EXPECT_EQ(webp.substr(0, 4), "RIFF");
  const auto files = o.result["figures"];
  EXPECT_NE(std::find(files.begin(), files.end(), "m.webp"), files.end()) << files.dump();
  // A snapshot time outside the run is refused when the spec is read, naming the key and the
  // drawn run, not drawn as a blank picture.
  try {
    ParseSpec(R"(id: m2
model: 1
parameters: {alpha_rad: pi/10}
drive: {kind: sine, amplitude_1_a: 0.05, amplitude_2_a: 0.05, frequency_hz: 1, phase_rad: pi}
analysis:
  kind: forced_response
  initial_states: [[0.01, 0]]
  transient_periods: 20
  sample_periods: 12
  samples_per_period: 32
  lyapunov: false
render: {figure: snapshot, formats: [png], scene: {times_s: [1]}}
)",
              "t.yaml");
    ADD_FAILURE() << "a snapshot time outside the run was accepted";
  } catch (const SpecError& e) {
    EXPECT_NE(std::string(e.what()).find("render.scene.times_s"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("outside the drawn run"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace magpend
