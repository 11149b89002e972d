// Trajectory fits: the templated equation against Pendulum, recovery of known parameters from
// quantised, noisy logs of our own models (true values inside the 95 % intervals, profile and
// linearised), an encoder zero many revolutions away with rounded or floored counts, coil angles
// off their nominal, glitches, robustness to spikes, a model that does not explain the data,
// identifiability warnings and clear failures.
#include <cmath>
#include <memory>
#include <numbers>

#include <gtest/gtest.h>

#include "core/model/random.hpp"
#include "core/solve/integrator.hpp"
#include "fits/sigma_fit.hpp"
#include "fits/trajectory_fit.hpp"
#include "tests/testing/synthetic_log.hpp"

namespace magpend {
namespace {

PendulumParameters WithSigma(PendulumParameters p) {
  p.sigma_nm_per_a = FitSigmaToModel2(p, SigmaFitOptions{}).sigma_nm_per_a;
  return p;
}

// A log of `model` with parameters p: 1 kHz with 20 µs jitter, floor-quantised 4000-count
// encoder, currents logged with 2 mA noise.
EncoderLog MakeLog(ModelKind model, const PendulumParameters& p, std::shared_ptr<const Drive> drive,
                   std::array<double, 2> y0, double duration_s, std::uint64_t seed) {
  Pendulum pend(model, p, drive);
  SplitMix64 rng(seed);
  EncoderLog log;
  log.source = "synthetic.csv";
  log.drive = "none";
  if (const auto* sine = dynamic_cast<const SineDrive*>(drive.get())) {
    log.drive = "sine";
    log.drive_frequency_hz = sine->frequency_hz();
    log.drive_amplitude_1_a = sine->amplitude_1_a();
    log.drive_amplitude_2_a = sine->amplitude_2_a();
    log.drive_phase_rad = sine->phase_rad();
  }
  const int n = static_cast<int>(duration_s * 1000.0) + 1;
  TrajectoryRequest req;
  req.y0 = {y0[0], y0[1]};
  for (int k = 1; k < n; ++k) req.output_times.push_back(k * 1e-3 + 2e-5 * rng.Normal() * 0.3);
  req.t_end = req.output_times.back();
  IntegratorOptions o;
  o.rtol = 1e-11;
  o.atol = 1e-13;
  const TrajectoryResult tr = Integrate(pend, req, o);
  EXPECT_TRUE(tr.ok()) << tr.message;
  const double q = 2 * std::numbers::pi / 4000.0;
  auto push = [&](double t, double th) {
    const Currents c = drive->At(t);
    log.t_s.push_back(t);
    log.counts.push_back(std::floor(th / q));
    log.i1_a.push_back(c.i1_a + 2e-3 * rng.Normal());
    log.i2_a.push_back(c.i2_a + 2e-3 * rng.Normal());
  };
  push(0.0, y0[0]);
  for (std::size_t k = 0; k < tr.times.size(); ++k) push(tr.times[k], tr.states[k][0]);
  return log;
}

void ExpectWithin(const TrajectoryFitResult& r, const PendulumParameters& truth,
                  double alpha_1 = NAN, double alpha_2 = NAN) {
  for (const auto& p : r.parameters) {
    if (!p.free) continue;
    double v = FitParameterValue(truth, p.name);
    if (p.name == "alpha_1" && std::isfinite(alpha_1)) v = alpha_1;
    if (p.name == "alpha_2" && std::isfinite(alpha_2)) v = alpha_2;
    EXPECT_GE(v, p.ci95_lo) << p.name << " = " << p.value << " [" << p.ci95_lo << ", " << p.ci95_hi
                            << "] (" << p.interval << ")";
    EXPECT_LE(v, p.ci95_hi) << p.name << " = " << p.value << " [" << p.ci95_lo << ", " << p.ci95_hi
                            << "] (" << p.interval << ")";
    EXPECT_LT(0.5 * (p.ci95_hi - p.ci95_lo), 0.5 * std::abs(p.value)) << p.name << " too wide";
  }
}

TEST(FitModel, AccelerationEqualsPendulumRhs) {
  const PendulumParameters p = WithSigma(PaperParameters());
  for (ModelKind m : {ModelKind::kCharges, ModelKind::kFitted}) {
    SplitMix64 rng(5);
    for (int k = 0; k < 200; ++k) {
      const double th = -3 + 6 * rng.Uniform(), om = -12 + 24 * rng.Uniform();
      const Currents c{-2 + 4 * rng.Uniform(), -2 + 4 * rng.Uniform()};
      Pendulum pend(m, p, std::make_shared<ConstantDrive>(c));
      double y[2] = {th, om}, dy[2];
      pend.Rhs(0.0, y, dy);
      const double a = FitModelAcceleration(m, p, th, om, c.i1_a, c.i2_a);
      EXPECT_NEAR(a, dy[1], 1e-12 * (1 + std::abs(dy[1])));
    }
  }
}

TEST(TrajectoryFit, RecoversFrictionAndStiffnessFromFreeDecays) {
  PendulumParameters truth = PaperParameters();
  truth.beta_nm_s_per_rad *= 1.2;
  truth.c_nm_per_rad *= 0.9;
  truth.gamma_nm *= 1.05;
  truth.mc_nm *= 1.15;
  truth.ms_nm *= 1.15;
  auto none = std::make_shared<ConstantDrive>(Currents{});
  std::vector<EncoderLog> logs = {MakeLog(ModelKind::kFitted, truth, none, {1.0, 0.0}, 8.0, 1),
                                  MakeLog(ModelKind::kFitted, truth, none, {0.4, 0.0}, 8.0, 2)};
  TrajectoryFitOptions o;
  o.free = {"beta", "C", "gamma", "Mc", "Ms"};
  o.segment_s = 1.0;  // a decay is not chaotic: longer segments, fewer states, tighter estimates
  o.intervals = "linearised";
  const TrajectoryFitResult r = FitTrajectories(ModelKind::kFitted, PaperParameters(), logs, o);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_TRUE(r.converged);
  ExpectWithin(r, truth);
  // Residuals at the level of the quantisation noise.
  EXPECT_LT(r.residual_to_noise, 1.2);
  EXPECT_TRUE(r.explains_data);
  // Five parameters and each log's offset; a flooring encoder's offset is −q/2.
  EXPECT_EQ(r.correlation.rows(), 7);
  ASSERT_EQ(r.offsets.size(), 2u);
  for (const auto& o : r.offsets) {
    EXPECT_LE(o.offset.ci95_lo, -std::numbers::pi / 4000) << o.offset.value;
    EXPECT_GE(o.offset.ci95_hi, -std::numbers::pi / 4000) << o.offset.value;
  }
}

TEST(TrajectoryFit, RecoversModel2TorqueFromAnAcRun) {
  PendulumParameters truth = PaperParameters();
  truth.a_nm_rad_per_a *= 1.1;
  truth.b_rad2 *= 0.85;
  auto sine = std::make_shared<SineDrive>(0.5, 0.5, 3.0, 0.0);
  std::vector<EncoderLog> logs = {MakeLog(ModelKind::kFitted, truth, sine, {0.57, 8.14}, 8.0, 3)};
  TrajectoryFitOptions o;
  o.free = {"a", "b"};
  o.intervals = "linearised";
  const TrajectoryFitResult r = FitTrajectories(ModelKind::kFitted, PaperParameters(), logs, o);
  ASSERT_TRUE(r.ok) << r.message;
  ExpectWithin(r, truth);
}

TEST(TrajectoryFit, RecoversModel1StrengthAndEpsilonDespiteSpikes) {
  PendulumParameters truth = WithSigma(PaperParameters());
  const PendulumParameters start = truth;
  truth.sigma_nm_per_a *= 0.9;
  truth.epsilon_override = truth.Epsilon() * 1.3;
  auto sine = std::make_shared<SineDrive>(1.0, 1.0, 3.5, std::numbers::pi);
  EncoderLog log = MakeLog(ModelKind::kCharges, truth, sine, {0.57, 8.14}, 8.0, 4);
  // Spikes: 0.5 % of the samples off by 40 counts.
  SplitMix64 rng(9);
  for (std::size_t k = 0; k < log.counts.size(); ++k)
    if (rng.Uniform() < 0.005) log.counts[k] += 40;
  TrajectoryFitOptions o;
  o.free = {"sigma", "epsilon"};
  o.intervals = "linearised";
  const TrajectoryFitResult r = FitTrajectories(ModelKind::kCharges, start, {log}, o);
  ASSERT_TRUE(r.ok) << r.message;
  ExpectWithin(r, truth);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings[0].find("down-weighted"), std::string::npos) << r.warnings[0];
  // The spikes are outliers, not the model's mismatch: the residual within the Huber threshold is
  // at the noise.
  EXPECT_TRUE(r.explains_data) << r.residual_to_noise;
}

TEST(TrajectoryFit, RoundedCountsAndAZeroManyRevolutionsAwayWithProfileIntervals) {
  test::SyntheticRun run;
  run.model = ModelKind::kFitted;
  run.truth.beta_nm_s_per_rad *= 1.15;
  run.truth.c_nm_per_rad *= 0.92;
  run.truth.mc_nm *= 1.1;
  run.rounding = true;
  run.offset_rad = 25.3;  // four revolutions and 0.167 rad
  run.initial_state = {-0.9, 0.0};
  run.duration_s = 6.0;
  run.seed = 11;
  TrajectoryFitOptions o;
  o.free = {"beta", "C", "gamma", "Mc"};
  o.segment_s = 1.0;
  const TrajectoryFitResult r =
      FitTrajectories(ModelKind::kFitted, PaperParameters(), {test::MakeSyntheticLog(run)}, o);
  ASSERT_TRUE(r.ok) << r.message;
  ExpectWithin(r, run.truth);
  ASSERT_EQ(r.offsets.size(), 1u);
  const FittedParameter& off = r.offsets[0].offset;
  EXPECT_EQ(r.offsets[0].revolutions, 4);
  EXPECT_LE(off.ci95_lo, test::ExpectedOffset(run));
  EXPECT_GE(off.ci95_hi, test::ExpectedOffset(run));
  EXPECT_NEAR(off.value, 25.3 - 8 * std::numbers::pi, 1e-4);
  EXPECT_LT(r.residual_to_noise, 1.2);
  // Profile intervals bracket the estimate and, on this well-determined fit, agree with the
  // linearised ones to a few per cent of their width.
  for (const auto& p : r.parameters) {
    if (!p.free) continue;
    EXPECT_EQ(p.interval, "profile") << p.name;
    EXPECT_LT(p.ci95_lo, p.value);
    EXPECT_GT(p.ci95_hi, p.value);
    EXPECT_NEAR(p.ci95_hi - p.ci95_lo, p.linear_hi - p.linear_lo, 0.1 * (p.linear_hi - p.linear_lo))
        << p.name;
  }
  EXPECT_NE(r.interval_method.find("profile likelihood"), std::string::npos);
}

TEST(TrajectoryFit, CoilAnglesOffTheirNominalAreIdentifiedNotAbsorbed) {
  test::SyntheticRun run;
  run.model = ModelKind::kFitted;
  run.truth.a_nm_rad_per_a *= 1.05;
  run.alpha_1_rad = run.truth.alpha_rad + 0.012;
  run.alpha_2_rad = run.truth.alpha_rad - 0.009;
  run.sine = true;
  run.amplitude_1_a = run.amplitude_2_a = 0.5;
  run.frequency_hz = 3.0;
  run.initial_state = {0.3, 2.0};
  run.duration_s = 5.0;
  run.offset_rad = -3.0;
  run.seed = 12;
  const EncoderLog log = test::MakeSyntheticLog(run);
  TrajectoryFitOptions o;
  o.free = {"a", "b", "alpha_1", "alpha_2"};
  o.intervals = "linearised";
  TrajectoryFitResult r = FitTrajectories(ModelKind::kFitted, PaperParameters(), {log}, o);
  ASSERT_TRUE(r.ok) << r.message;
  ExpectWithin(r, run.truth, run.alpha_1_rad, run.alpha_2_rad);
  EXPECT_TRUE(r.explains_data) << r.residual_to_noise;
  // The models take the mean angle, and the fit says so.
  EXPECT_NEAR(r.fitted.alpha_rad, 0.5 * (run.alpha_1_rad + run.alpha_2_rad), 2e-4);
  // With the angles held at the nominal one, a and b absorb the mounting error, and the residual
  // says that the model does not explain the data.
  o.free = {"a", "b"};
  r = FitTrajectories(ModelKind::kFitted, PaperParameters(), {log}, o);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_GT(r.residual_to_noise, 1.2);
  EXPECT_FALSE(r.explains_data);
  bool said = false;
  for (const auto& w : r.warnings)
    said = said || w.find("does not explain the data to the noise level") != std::string::npos;
  EXPECT_TRUE(said);
  // "alpha" frees both angles as one: alpha_2 follows alpha_1.
  o.free = {"a", "b", "alpha"};
  r = FitTrajectories(ModelKind::kFitted, PaperParameters(), {log}, o);
  ASSERT_TRUE(r.ok) << r.message;
  const nlohmann::json j = r.ToJson();
  EXPECT_EQ(j["parameters"]["alpha_2"]["interval"], "tied to alpha_1");
  EXPECT_DOUBLE_EQ(j["parameters"]["alpha_2"]["value"].get<double>(),
                   j["parameters"]["alpha_1"]["value"].get<double>());
  EXPECT_DOUBLE_EQ(j["parameter_values"]["alpha_rad"].get<double>(),
                   j["parameters"]["alpha_1"]["value"].get<double>());
}

TEST(TrajectoryFit, GlitchesTheReaderExcludedCarryNoWeight) {
  test::SyntheticRun run;
  run.initial_state = {0.7, 0.0};
  run.duration_s = 4.0;
  run.seed = 13;
  EncoderLog log = test::MakeSyntheticLog(run);
  // Corrupt 20 samples as the reader would leave glitches: excluded (their counts are anything).
  for (std::size_t k = 500; k < 4000; k += 175) {
    log.counts[k] += 900;
    log.excluded.push_back(k);
  }
  TrajectoryFitOptions o;
  o.free = {"beta", "Mc"};
  o.segment_s = 1.0;
  o.intervals = "linearised";
  const TrajectoryFitResult r = FitTrajectories(ModelKind::kFitted, PaperParameters(), {log}, o);
  ASSERT_TRUE(r.ok) << r.message;
  ExpectWithin(r, run.truth);
  EXPECT_LT(r.residual_to_noise, 1.2);
  bool said = false;
  for (const auto& w : r.warnings) {
    EXPECT_EQ(w.find("down-weighted"), std::string::npos) << w;  // no outlier left
    said = said || w.find("20 sample(s) of the window excluded as glitches") != std::string::npos;
  }
  EXPECT_TRUE(said);
}

TEST(TrajectoryFit, InertiaWithEveryTorqueFreeIsNotIdentifiable) {
  auto none = std::make_shared<ConstantDrive>(Currents{});
  std::vector<EncoderLog> logs = {
      MakeLog(ModelKind::kFitted, PaperParameters(), none, {0.8, 0.0}, 6.0, 5)};
  TrajectoryFitOptions o;
  o.free = {"J", "beta", "C", "gamma", "Mc", "Ms"};
  const TrajectoryFitResult r = FitTrajectories(ModelKind::kFitted, PaperParameters(), logs, o);
  EXPECT_FALSE(r.identifiable);
  EXPECT_FALSE(r.warnings.empty());
  // Without a covariance the fit is not ok, and its message says why (not Ceres' "CONVERGENCE").
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("rank deficient"), std::string::npos) << r.message;
}

TEST(TrajectoryFit, FailsClearly) {
  auto none = std::make_shared<ConstantDrive>(Currents{});
  std::vector<EncoderLog> logs = {
      MakeLog(ModelKind::kFitted, PaperParameters(), none, {0.3, 0.0}, 1.0, 6)};
  TrajectoryFitOptions o;
  o.free = {"bogus"};
  TrajectoryFitResult r = FitTrajectories(ModelKind::kFitted, PaperParameters(), logs, o);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("unknown parameter 'bogus'"), std::string::npos) << r.message;
  o.free = {"sigma"};
  r = FitTrajectories(ModelKind::kFitted, PaperParameters(), logs, o);
  EXPECT_NE(r.message.find("not part of model 2"), std::string::npos) << r.message;
  o.free = {"alpha", "alpha_1"};
  r = FitTrajectories(ModelKind::kFitted, PaperParameters(), logs, o);
  EXPECT_NE(r.message.find("either alpha"), std::string::npos) << r.message;
  o.free = {"beta"};
  o.intervals = "bootstrap";
  r = FitTrajectories(ModelKind::kFitted, PaperParameters(), logs, o);
  EXPECT_NE(r.message.find("intervals 'bootstrap' is not one of: profile, linearised"),
            std::string::npos)
      << r.message;
  o.intervals = "profile";
  o.free = {"beta"};
  o.from_s = 0.0;
  o.to_s = 0.01;
  r = FitTrajectories(ModelKind::kFitted, PaperParameters(), logs, o);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("samples in the fitted window"), std::string::npos) << r.message;
  // A corrupted log never reaches the fit: the reader names file and line.
  try {
    ParseEncoderLog(
        "# magpend-log: 1\n# encoder_counts_per_rev: 4000\n# sample_rate_hz: 1000\n# drive: none\n"
        "t_s,encoder_counts\n0.000,0\n0.001,x7\n",
        "bad.csv");
    ADD_FAILURE() << "no error";
  } catch (const LogError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:7:"), std::string::npos) << e.what();
  }
}

TEST(TrajectoryFit, JsonRoundTripsIntoParameters) {
  auto none = std::make_shared<ConstantDrive>(Currents{});
  PendulumParameters truth = PaperParameters();
  truth.beta_nm_s_per_rad *= 1.3;
  std::vector<EncoderLog> logs = {MakeLog(ModelKind::kFitted, truth, none, {0.7, 0.0}, 4.0, 7)};
  TrajectoryFitOptions o;
  o.free = {"beta"};
  o.intervals = "linearised";
  const TrajectoryFitResult r = FitTrajectories(ModelKind::kFitted, PaperParameters(), logs, o);
  ASSERT_TRUE(r.ok) << r.message;
  const nlohmann::json j = r.ToJson();
  EXPECT_TRUE(j["converged"].get<bool>());
  EXPECT_EQ(j["parameters"]["beta"]["ci95"].size(), 2u);
  EXPECT_EQ(j["parameters"]["beta"]["ci95_linearised"].size(), 2u);
  EXPECT_EQ(j["offsets"].size(), 1u);
  EXPECT_TRUE(j["offsets"][0]["free"].get<bool>());
  EXPECT_TRUE(j.contains("residual_to_noise"));
  const PendulumParameters back = ParametersFromFitJson(j, PaperParameters());
  EXPECT_DOUBLE_EQ(back.beta_nm_s_per_rad, r.fitted.beta_nm_s_per_rad);
  EXPECT_THROW(ParametersFromFitJson(nlohmann::json::object(), PaperParameters()),
               std::runtime_error);
}

}  // namespace
}  // namespace magpend
