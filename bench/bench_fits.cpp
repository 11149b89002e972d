// The trajectory fits' Jacobian: the segments' forward sensitivities with the analytic partials
// of θ̈ (the default) against Ceres' autodiff over every block (the reference it replaced),
// timed in the same run on synthetic logs with known truth: a free decay (model 2's friction,
// stiffness and gravity), a model-2 AC run (a, b and the coil angles) and a model-1 AC run
// (σ, ε and the coil angles), each with profile-likelihood intervals and the drive currents'
// uncertainty, as the report's fits run. Per case: the seconds of each (and of its profile
// re-solves), the ratio, and how far the two results differ, in units of each value's standard
// error (values and interval bounds).
//
//   bench_fits [--seconds S] [--threads T]
//
// --seconds S: the AC runs' length (default 12 s; the decay 8 s); --threads T: Ceres threads
// (default 1, as each run under `make -j2 report` on 2 cores).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

#include "fits/sigma_fit.hpp"
#include "fits/trajectory_fit.hpp"
#include "tests/testing/synthetic_log.hpp"

using namespace magpend;

namespace {

struct Case {
  std::string name;
  test::SyntheticRun run;
  std::vector<std::string> free;
  PendulumParameters start;
  double segment_s = 0.25;
};

std::vector<Case> Cases(double ac_seconds) {
  const double sigma = FitSigmaToModel2(PaperParameters(), {}).sigma_nm_per_a;
  std::vector<Case> cases;
  {
    Case c{"free decay, model 2: beta C gamma Mc Ms",
           {},
           {"beta", "C", "gamma", "Mc", "Ms"},
           PaperParameters(),
           1.0};
    c.run.model = ModelKind::kFitted;
    c.run.truth.beta_nm_s_per_rad *= 1.1;
    c.run.truth.mc_nm *= 0.9;
    c.run.initial_state = {0.9, 0.0};
    c.run.duration_s = 8.0;
    c.run.seed = 11;
    cases.push_back(c);
  }
  for (const bool charges : {false, true}) {
    Case c;
    c.name = charges ? "AC run, model 1: sigma epsilon alpha_1 alpha_2"
                     : "AC run, model 2: a b alpha_1 alpha_2";
    c.start = PaperParameters();
    c.start.sigma_nm_per_a = sigma;
    c.run.truth = c.start;
    c.run.model = charges ? ModelKind::kCharges : ModelKind::kFitted;
    c.run.sine = true;
    c.run.amplitude_1_a = c.run.amplitude_2_a = 0.6;
    c.run.frequency_hz = 2.2;
    c.run.alpha_1_rad = c.start.alpha_rad + 0.004;
    c.run.alpha_2_rad = c.start.alpha_rad - 0.003;
    c.run.initial_state = {0.3, 1.0};
    c.run.duration_s = ac_seconds;
    c.run.seed = charges ? 13 : 12;
    if (charges) {
      c.run.truth.sigma_nm_per_a *= 1.05;
      c.free = {"sigma", "epsilon", "alpha_1", "alpha_2"};
    } else {
      c.run.truth.a_nm_rad_per_a *= 0.95;
      c.free = {"a", "b", "alpha_1", "alpha_2"};
    }
    cases.push_back(c);
  }
  return cases;
}

// The free values of a result with their offsets.
std::vector<const FittedParameter*> Free(const TrajectoryFitResult& r) {
  std::vector<const FittedParameter*> v;
  for (const auto& p : r.parameters)
    if (p.free) v.push_back(&p);
  for (const auto& o : r.offsets) v.push_back(&o.offset);
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  double ac_seconds = 12.0;
  int threads = 1;
  for (int i = 1; i < argc; ++i) {
    const auto next = [&] { return i + 1 < argc ? argv[++i] : "0"; };
    if (!std::strcmp(argv[i], "--seconds")) {
      ac_seconds = std::atof(next());
    } else if (!std::strcmp(argv[i], "--threads")) {
      threads = std::atoi(next());
    } else {
      std::fprintf(stderr, "usage: bench_fits [--seconds S] [--threads T]\n");
      return 2;
    }
  }
  std::printf(
      "bench_fits: trajectory fits with profile intervals, %d thread(s); autodiff (the "
      "reference, 1.00) against forward sensitivities\n\n",
      threads);
  std::printf(
      "| case | autodiff s (profile s) | sensitivities s (profile s) | ratio | largest "
      "difference / std error |\n|---|---|---|---|---|\n");
  int failed = 0;
  double total_ad = 0.0, total_sens = 0.0;
  for (const Case& c : Cases(ac_seconds)) {
    const EncoderLog log = test::MakeSyntheticLog(c.run);
    TrajectoryFitResult r[2];
    for (int k = 0; k < 2; ++k) {
      TrajectoryFitOptions o;
      o.free = c.free;
      o.segment_s = c.segment_s;
      o.threads = threads;
      o.jacobian = k == 0 ? "autodiff" : "sensitivities";
      r[k] = FitTrajectories(c.run.model, c.start, {log}, o);
    }
    if (!r[0].ok || !r[1].ok) {
      std::printf("| %s | failed: %s / %s | | | |\n", c.name.c_str(), r[0].message.c_str(),
                  r[1].message.c_str());
      ++failed;
      continue;
    }
    const auto a = Free(r[0]), b = Free(r[1]);
    double worst = 0.0;
    for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
      const double se = a[i]->std_error;
      for (const auto m :
           {&FittedParameter::value, &FittedParameter::ci95_lo, &FittedParameter::ci95_hi})
        worst = std::max(worst, std::abs(a[i]->*m - b[i]->*m) / se);
    }
    total_ad += r[0].seconds;
    total_sens += r[1].seconds;
    std::printf("| %s | %.2f (%.2f) | %.2f (%.2f) | %.3f | %.1e |\n", c.name.c_str(), r[0].seconds,
                r[0].seconds_profile, r[1].seconds, r[1].seconds_profile,
                r[1].seconds / r[0].seconds, worst);
    std::fflush(stdout);
  }
  if (total_ad > 0)
    std::printf("\nall cases: autodiff %.1f s, sensitivities %.1f s (ratio %.3f)\n", total_ad,
                total_sens, total_sens / total_ad);
  return failed == 0 ? 0 : 1;
}
