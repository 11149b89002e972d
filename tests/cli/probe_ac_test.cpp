// `magpend probe` with an AC drive (--frequency): the JSON it prints, the classes of two points
// whose class is known (θ ≡ 0 in phase; a robust period 1 out of phase), and the exit codes.
// Tests that call Probe() directly shorten the transient and windows (see Short()); the class of
// both points is the same at the defaults (300 transient, 64 sampled, 128 Lyapunov periods).
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "pipeline/cli/probe.hpp"

namespace magpend {
namespace {

struct Output {
  int exit_code = -1;
  std::string stdout_text;
};

Output RunProbe(const std::string& args) {
  Output o;
  const std::string cmd =
      std::string(MAGPEND_BINARY).append(" probe ").append(args).append(" 2>/dev/null");
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (pipe == nullptr) return o;
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) o.stdout_text.append(buf, n);
  const int status = ::pclose(pipe);
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return o;
}

// α = π/10, Im1 = Im2 = amplitude, f = 1 Hz, IC (0.01, 0); 60 transient, 32 sampled and 32
// Lyapunov periods (the defaults are 300, 64 and 128).
ProbeRequest Short(double amplitude_a, double phase_rad) {
  ProbeRequest q;
  q.model = ModelKind::kCharges;
  q.alpha_rad = 0.3141592653589793;
  q.ac = AcDrive{.amplitude_1_a = amplitude_a,
                 .amplitude_2_a = amplitude_a,
                 .frequency_hz = 1.0,
                 .phase_rad = phase_rad,
                 .initial_state = {0.01, 0.0}};
  q.ac_settings.transient_periods = 60;
  q.ac_settings.sample_periods = 32;
  q.ac_settings.lyapunov_periods = 32;
  return q;
}

TEST(ProbeAc, TheJsonOfTheCommandLineExampleHasEveryRequiredKeyWithItsType) {
  const Output o = RunProbe(
      "--model 1 --alpha pi/10 --amplitude 1 --frequency 1.8 --phase 0 --ic 0.57,5.0 --json");
  ASSERT_EQ(o.exit_code, 0);
  const nlohmann::json j = nlohmann::json::parse(o.stdout_text);
  ASSERT_TRUE(j["period"].is_number_integer());
  const int period = j["period"];
  EXPECT_GE(period, 0);
  EXPECT_LE(period, 11);
  EXPECT_TRUE(j["period_name"].is_string());
  ASSERT_TRUE(j["strobe"].is_array());
  EXPECT_EQ(j["strobe"].size(), 64u);
  for (const auto& p : j["strobe"]) {
    ASSERT_TRUE(p.is_array() && p.size() == 2u);
    EXPECT_TRUE(p[0].is_number() && p[1].is_number());
  }
  EXPECT_TRUE(j["lyapunov_per_s"].is_number());
  EXPECT_TRUE(j["lyapunov_convergence_per_s"].is_number());
  ASSERT_TRUE(j["spectrum_peaks_hz"].is_array());
  ASSERT_TRUE(j["spectrum_peaks"].is_array());
  ASSERT_FALSE(j["spectrum_peaks"].empty());
  ASSERT_EQ(j["spectrum_peaks"].size(), j["spectrum_peaks_hz"].size());
  for (std::size_t k = 0; k < j["spectrum_peaks"].size(); ++k) {
    const auto& p = j["spectrum_peaks"][k];
    EXPECT_TRUE(p["frequency_hz"].is_number());
    EXPECT_TRUE(p["amplitude_rad"].is_number());
    EXPECT_TRUE(p["label"].is_string());
    EXPECT_EQ(p["frequency_hz"], j["spectrum_peaks_hz"][k]);
  }
  EXPECT_TRUE(j["amplitude_rad"].is_number());
  EXPECT_GT(j["amplitude_rad"].get<double>(), 0.1) << "IC (0.57, 5) swings";
  EXPECT_EQ(j["model"], "1");
  EXPECT_NEAR(j["alpha_rad"].get<double>(), 0.3141592653589793, 1e-15);
  EXPECT_EQ(j["drive"]["amplitudes_a"], nlohmann::json({1.0, 1.0}));
  EXPECT_EQ(j["drive"]["frequency_hz"], 1.8);
  EXPECT_EQ(j["drive"]["phase_rad"], 0.0);
  EXPECT_EQ(j["initial_state"], nlohmann::json({0.57, 5.0}));
  EXPECT_GT(j["sigma_nm_per_a"].get<double>(), 0);
  EXPECT_EQ(j["sigma_source"], "fit");
  const auto& s = j["settings"];
  EXPECT_EQ(s["transient_periods"], 300);
  EXPECT_EQ(s["sample_periods"], 64);
  EXPECT_EQ(s["samples_per_period"], 64);
  EXPECT_EQ(s["tolerance_rad"], 1e-3);
  EXPECT_EQ(s["lyapunov_periods"], 128);
  EXPECT_EQ(s["rtol"], 1e-8);
  EXPECT_EQ(s["method"], "arkode-erk");
  EXPECT_FALSE(j.contains("equilibria"));
}

TEST(ProbeAc, InPhaseSmallCurrentsFromNearRestGiveNoOscillation) {
  // In phase the coil torques cancel at θ = 0, so θ ≡ 0 is an exact solution; at 0.05 A it is
  // stable and the response from (0.01, 0) decays onto it.
  const nlohmann::json j = Probe(Short(0.05, 0.0));
  EXPECT_EQ(j["period"], 0);
  EXPECT_EQ(j["period_name"], "no oscillation");
  EXPECT_LT(j["amplitude_rad"].get<double>(), 1e-3);
  EXPECT_LT(j["lyapunov_per_s"].get<double>(), 0);
}

TEST(ProbeAc, OutOfPhaseSmallCurrentsGiveARobustPeriodOneDominatedByTheDrive) {
  const nlohmann::json j = Probe(Short(0.05, 3.141592653589793));
  EXPECT_EQ(j["period"], 1);
  EXPECT_EQ(j["period_name"], "period 1");
  const double lambda = j["lyapunov_per_s"];
  EXPECT_LT(lambda, 0);
  EXPECT_NEAR(lambda, -0.34, 0.05) << "a colleague measured -0.34 1/s";
  const auto& peaks = j["spectrum_peaks"];
  ASSERT_FALSE(peaks.empty());
  const auto largest =
      std::max_element(peaks.begin(), peaks.end(), [](const auto& a, const auto& b) {
        return a["amplitude_rad"].template get<double>() <
               b["amplitude_rad"].template get<double>();
      });
  EXPECT_EQ((*largest)["label"], "f");
  EXPECT_NEAR((*largest)["frequency_hz"].get<double>(), 1.0, 1e-6);
}

TEST(ProbeAc, OrbitFindsTheStablePeriodFourOrbitAtFivePointEightFiveHertz) {
  // Issue 18's point (1 A, 5.85 Hz, 0, π/10) from (0.37, 0): a period-4 orbit whose multipliers
  // are a complex pair of modulus ≈ 0.90 (2.6 % contraction per drive period).
  ProbeRequest q = Short(1.0, 0.0);
  q.ac->frequency_hz = 5.85;
  q.ac->initial_state = {0.37, 0.0};
  q.ac_settings.transient_periods = 300;
  q.ac_settings.orbit = true;
  const nlohmann::json j = Probe(q);
  const auto& o = j["orbit"];
  ASSERT_TRUE(o["found"].get<bool>()) << j.dump();
  EXPECT_EQ(o["period"], 4);
  EXPECT_TRUE(o["stable"].get<bool>());
  ASSERT_EQ(o["multipliers"].size(), 2u);
  const double mod =
      std::hypot(o["multipliers"][0][0].get<double>(), o["multipliers"][0][1].get<double>());
  EXPECT_NEAR(mod, 0.899, 0.01);
  EXPECT_NEAR(std::pow(mod, 0.25), 0.974, 0.003);
  EXPECT_LT(o["distance"].get<double>(), 0.01);
  EXPECT_EQ(RunProbe("--orbit").exit_code, 2) << "--orbit is an AC option";
}

TEST(ProbeAc, TheBinaryRejectsConstantCurrentsTogetherWithAFrequency) {
  EXPECT_EQ(RunProbe("--currents 1,1 --frequency 2").exit_code, 2);
  EXPECT_EQ(RunProbe("--currents 1,1 --frequency 2 --amplitude 1").exit_code, 2);
}

TEST(ProbeAc, TheBinaryRejectsBadAcOptionsWithExitTwo) {
  EXPECT_EQ(RunProbe("--amplitude 1").exit_code, 2) << "an AC option without --frequency";
  EXPECT_EQ(RunProbe("--frequency 2").exit_code, 2) << "no amplitude";
  EXPECT_EQ(RunProbe("--frequency 2 --amplitude 1 --amplitudes 1,1").exit_code, 2);
  EXPECT_EQ(RunProbe("--frequency 0 --amplitude 1").exit_code, 2);
  EXPECT_EQ(RunProbe("--frequency 2x --amplitude 1").exit_code, 2);
  EXPECT_EQ(RunProbe("--frequency 2 --amplitude 1 --ic 0.5").exit_code, 2);
  EXPECT_EQ(RunProbe("--frequency 2 --amplitude 1 --sample-periods 8").exit_code, 2);
  EXPECT_EQ(RunProbe("--frequency 2 --amplitude 1 --sample-periods 12.5").exit_code, 2);
  EXPECT_EQ(RunProbe("--frequency 2 --amplitude 1 --method euler").exit_code, 2);
}

TEST(ProbeAc, CurrentsAndStrengthsNoCoilHasAreRefusedBeforeIntegrating) {
  // 1e308 A, or a σ that drives the pendulum at 1e300 s⁻², once made the integrator fail on a
  // non-finite derivative (exit 1, the solver's message); they are refused first as bad input,
  // with the bound (the messages: tests/corpus, cli_probe_amplitude_huge and cli_probe_sigma_huge).
  EXPECT_EQ(RunProbe("--frequency 2 --amplitude 1e308 --sigma 1e10").exit_code, 2);
  EXPECT_EQ(RunProbe("--frequency 2 --amplitude 1 --sigma 1e300").exit_code, 2);
  EXPECT_EQ(RunProbe("--frequency 2 --amplitude 1 --sigma 1e-3").exit_code, 0);
}

TEST(ProbeAc, TheConstantCurrentProbeStillGivesItsOldKeys) {
  const Output o = RunProbe("--model 1 --alpha pi/6 --currents 1,1 --json");
  ASSERT_EQ(o.exit_code, 0);
  const nlohmann::json j = nlohmann::json::parse(o.stdout_text);
  for (const char* key : {"equilibria", "model", "alpha_rad", "currents_a", "sigma_nm_per_a",
                          "sigma_source", "stable_count"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_FALSE(j.contains("period"));
  ASSERT_EQ(j["equilibria"].size(), 5u);
  EXPECT_EQ(j["stable_count"], 3);
  for (const auto& e : j["equilibria"]) {
    for (const char* key : {"theta_rad", "stable", "type", "label", "eigenvalues"})
      EXPECT_TRUE(e.contains(key)) << key;
    ASSERT_EQ(e["eigenvalues"].size(), 2u);
    EXPECT_EQ(e["eigenvalues"][0].size(), 2u);
  }
  EXPECT_EQ(j["sigma_source"], "fit");
}

TEST(ProbeAc, TheTextSummaryNamesTheClassAndTheSpectrum) {
  const std::string text = FormatProbe(Probe(Short(0.05, 3.141592653589793)));
  EXPECT_NE(text.find("period 1"), std::string::npos) << text;
  EXPECT_NE(text.find("(f)"), std::string::npos) << text;
  EXPECT_NE(text.find("lyapunov"), std::string::npos) << text;
}

}  // namespace
}  // namespace magpend
