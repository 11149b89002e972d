// Trajectory fits: the templated equation against Pendulum, recovery of known parameters from
// quantised, noisy logs of our own models (true values inside the 95 % intervals), robustness to
// spikes, identifiability warnings and clear failures.
#include <cmath>
#include <memory>
#include <numbers>

#include <gtest/gtest.h>

#include "core/model/random.hpp"
#include "core/solve/integrator.hpp"
#include "fits/sigma_fit.hpp"
#include "fits/trajectory_fit.hpp"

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

void ExpectWithin(const TrajectoryFitResult& r, const PendulumParameters& truth) {
  for (const auto& p : r.parameters) {
    if (!p.free) continue;
    const double v = FitParameterValue(truth, p.name);
    EXPECT_GE(v, p.ci95_lo) << p.name << " = " << p.value << " ± " << 1.96 * p.std_error;
    EXPECT_LE(v, p.ci95_hi) << p.name << " = " << p.value << " ± " << 1.96 * p.std_error;
    EXPECT_LT(1.96 * p.std_error, 0.5 * std::abs(p.value)) << p.name << " interval too wide";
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
  std::vector<EncoderLog> logs = {MakeLog(ModelKind::kFitted, truth, none, {1.0, 0.0}, 12.0, 1),
                                  MakeLog(ModelKind::kFitted, truth, none, {0.4, 0.0}, 12.0, 2)};
  TrajectoryFitOptions o;
  o.free = {"beta", "C", "gamma", "Mc", "Ms"};
  o.segment_s = 1.0;  // a decay is not chaotic: longer segments, fewer states, tighter estimates
  const TrajectoryFitResult r = FitTrajectories(ModelKind::kFitted, PaperParameters(), logs, o);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_TRUE(r.converged);
  ExpectWithin(r, truth);
  // Residuals at the level of the quantisation noise.
  EXPECT_LT(r.rms_residual_rad, 2 * r.noise_rad);
  EXPECT_EQ(r.correlation.rows(), 5);
}

TEST(TrajectoryFit, RecoversModel2TorqueFromAnAcRun) {
  PendulumParameters truth = PaperParameters();
  truth.a_nm_rad_per_a *= 1.1;
  truth.b_rad2 *= 0.85;
  auto sine = std::make_shared<SineDrive>(0.5, 0.5, 3.0, 0.0);
  std::vector<EncoderLog> logs = {MakeLog(ModelKind::kFitted, truth, sine, {0.57, 8.14}, 8.0, 3)};
  TrajectoryFitOptions o;
  o.free = {"a", "b"};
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
  const TrajectoryFitResult r = FitTrajectories(ModelKind::kCharges, start, {log}, o);
  ASSERT_TRUE(r.ok) << r.message;
  ExpectWithin(r, truth);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings[0].find("down-weighted"), std::string::npos) << r.warnings[0];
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
  const TrajectoryFitResult r = FitTrajectories(ModelKind::kFitted, PaperParameters(), logs, o);
  ASSERT_TRUE(r.ok) << r.message;
  const nlohmann::json j = r.ToJson();
  EXPECT_TRUE(j["converged"].get<bool>());
  EXPECT_EQ(j["parameters"]["beta"]["ci95"].size(), 2u);
  const PendulumParameters back = ParametersFromFitJson(j, PaperParameters());
  EXPECT_DOUBLE_EQ(back.beta_nm_s_per_rad, r.fitted.beta_nm_s_per_rad);
  EXPECT_THROW(ParametersFromFitJson(nlohmann::json::object(), PaperParameters()),
               std::runtime_error);
}

}  // namespace
}  // namespace magpend
