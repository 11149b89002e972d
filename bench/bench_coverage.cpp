// The coverage of the fits' 95 % intervals: synthetic logs with known truth (several parameter
// sets; free decays and AC runs of models 1 and 2; quantised, flooring or rounding encoders with
// their zero at a random offset many revolutions away; jittered sample times; noisy currents),
// each fitted from Table 1's values, and per parameter the fraction of intervals that contain the
// truth, profile likelihood and linearised, with the median width of each.
//
//   bench_coverage [--logs N] [--seed S] [--threads T] [--case K] [--verbose] [--quick]
//                  [--min-coverage F] [--substeps N]
//
// --logs N: N logs (default 60, in equal parts decays, model 2 AC runs and model 1 AC runs);
// --case K: only case K (with --verbose its fit table); --quick: shorter logs (decays 4 s, AC
// runs 2.5 s); --min-coverage F: exit 3 when the profile intervals of all parameters together
// contain the truth less often than F (the ctest test's check); --substeps N: the fits' RK4 steps
// per sample interval (default 4). Prints one line per fit and the
// table; exit 1 when a fit failed.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "fits/sigma_fit.hpp"
#include "fits/trajectory_fit.hpp"
#include "tests/testing/synthetic_log.hpp"

using namespace magpend;

namespace {

struct Case {
  std::string kind;  // decay, ac2, ac1
  test::SyntheticRun run;
  std::vector<std::string> free;
  PendulumParameters start;
  double segment_s = 0.25;
};

// Case k of the study: kind k % 3, its parameters, drive, encoder and offset drawn from seed + k.
Case MakeCase(int k, std::uint64_t seed, double sigma, bool quick) {
  SplitMix64 rng(seed + 7919 * static_cast<std::uint64_t>(k));
  const auto u = [&](double lo, double hi) { return lo + (hi - lo) * rng.Uniform(); };
  Case c;
  c.start = PaperParameters();
  c.start.sigma_nm_per_a = sigma;
  test::SyntheticRun& r = c.run;
  r.seed = seed * 1000 + static_cast<std::uint64_t>(k);
  r.truth = PaperParameters();
  r.truth.sigma_nm_per_a = sigma;
  r.rounding = rng.Uniform() < 0.5;
  r.offset_rad = u(-40.0, 40.0);  // up to six revolutions either way
  r.jitter_s = 2e-5;
  const int kind = k % 3;
  if (kind == 0) {
    c.kind = "decay";
    r.model = ModelKind::kFitted;
    r.truth.beta_nm_s_per_rad *= u(0.8, 1.25);
    r.truth.c_nm_per_rad *= u(0.85, 1.15);
    r.truth.gamma_nm *= u(0.9, 1.1);
    r.truth.mc_nm *= u(0.85, 1.25);
    r.truth.ms_nm *= u(0.85, 1.25);
    r.initial_state = {u(0.5, 1.2) * (rng.Uniform() < 0.5 ? -1 : 1), 0.0};
    r.duration_s = quick ? 4.0 : 8.0;
    c.free = {"beta", "C", "gamma", "Mc", "Ms"};
    c.segment_s = 1.0;
  } else {
    c.kind = kind == 1 ? "ac2" : "ac1";
    r.model = kind == 1 ? ModelKind::kFitted : ModelKind::kCharges;
    r.sine = true;
    r.amplitude_1_a = r.amplitude_2_a = u(0.3, 0.8);
    r.frequency_hz = u(1.2, 3.5);
    r.phase_rad = rng.Uniform() < 0.5 ? 0.0 : std::numbers::pi;
    r.alpha_1_rad = r.truth.alpha_rad + u(-0.01, 0.01);
    r.alpha_2_rad = r.truth.alpha_rad + u(-0.01, 0.01);
    r.initial_state = {u(-0.6, 0.6), u(-4.0, 4.0)};
    r.duration_s = quick ? 2.5 : 5.0;
    if (kind == 1) {
      r.truth.a_nm_rad_per_a *= u(0.9, 1.1);
      r.truth.b_rad2 *= u(0.85, 1.15);
      c.free = {"a", "b", "alpha_1", "alpha_2"};
    } else {
      r.truth.sigma_nm_per_a *= u(0.9, 1.1);
      r.truth.epsilon_override = r.truth.Epsilon() * u(0.85, 1.2);
      c.free = {"sigma", "epsilon", "alpha_1", "alpha_2"};
    }
  }
  return c;
}

double Truth(const Case& c, const std::string& name) {
  if (name == "alpha_1")
    return std::isfinite(c.run.alpha_1_rad) ? c.run.alpha_1_rad : c.run.truth.alpha_rad;
  if (name == "alpha_2")
    return std::isfinite(c.run.alpha_2_rad) ? c.run.alpha_2_rad : c.run.truth.alpha_rad;
  if (name == "offset") return test::ExpectedOffset(c.run);
  return FitParameterValue(c.run.truth, name);
}

struct Tally {
  int n = 0, profile_in = 0, linear_in = 0, open = 0;
  std::vector<double> profile_width, linear_width;  // relative to |truth| (offsets: rad)
};

double Median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  int logs = 60, only = -1, threads = 0;
  std::uint64_t seed = 2024;
  bool verbose = false, quick = false;
  double min_coverage = 0.0;
  int substeps = TrajectoryFitOptions{}.substeps;
  double current_noise = -1.0;
  for (int i = 1; i < argc; ++i) {
    const auto next = [&] { return i + 1 < argc ? argv[++i] : "0"; };
    if (!std::strcmp(argv[i], "--logs"))
      logs = std::atoi(next());
    else if (!std::strcmp(argv[i], "--seed"))
      seed = std::strtoull(next(), nullptr, 10);
    else if (!std::strcmp(argv[i], "--case"))
      only = std::atoi(next());
    else if (!std::strcmp(argv[i], "--threads"))
      threads = std::atoi(next());
    else if (!std::strcmp(argv[i], "--verbose"))
      verbose = true;
    else if (!std::strcmp(argv[i], "--current-noise"))
      current_noise = std::atof(next());
    else if (!std::strcmp(argv[i], "--substeps"))
      substeps = std::atoi(next());
    else if (!std::strcmp(argv[i], "--quick"))
      quick = true;
    else if (!std::strcmp(argv[i], "--min-coverage"))
      min_coverage = std::atof(next());
    else {
      std::fprintf(stderr,
                   "usage: bench_coverage [--logs N] [--seed S] [--threads T] [--case K] "
                   "[--verbose] [--quick] [--min-coverage F] [--substeps N]\n");
      return 2;
    }
  }
  const double sigma = FitSigmaToModel2(PaperParameters(), {}).sigma_nm_per_a;
  std::map<std::string, Tally> tally;
  std::vector<std::string> order;
  int failed = 0, explained = 0, fits = 0;
  std::vector<double> ratios;
  const auto t_start = std::chrono::steady_clock::now();
  for (int k = 0; k < logs; ++k) {
    if (only >= 0 && k != only) continue;
    Case c = MakeCase(k, seed, sigma, quick);
    if (current_noise >= 0) c.run.current_noise_a = current_noise;
    EncoderLog log;
    try {
      log = test::MakeSyntheticLog(c.run);
    } catch (const std::exception& e) {
      std::printf("case %d (%s): no log: %s\n", k, c.kind.c_str(), e.what());
      ++failed;
      continue;
    }
    TrajectoryFitOptions o;
    o.free = c.free;
    o.segment_s = c.segment_s;
    o.threads = threads;
    o.substeps = substeps;
    const TrajectoryFitResult r = FitTrajectories(c.run.model, c.start, {log}, o);
    ++fits;
    if (!r.ok) {
      std::printf("case %d (%s): FAILED: %s\n", k, c.kind.c_str(), r.message.c_str());
      ++failed;
      continue;
    }
    ratios.push_back(r.residual_to_noise);
    if (r.explains_data) ++explained;
    std::string line;
    std::vector<const FittedParameter*> ps;
    for (const auto& p : r.parameters)
      if (p.free) ps.push_back(&p);
    ps.push_back(&r.offsets[0].offset);
    for (const FittedParameter* p : ps) {
      const std::string key = c.kind + " " + p->name;
      if (!tally.count(key)) order.push_back(key);
      Tally& t = tally[key];
      const double truth = Truth(c, p->name);
      const bool in_p = truth >= p->ci95_lo && truth <= p->ci95_hi;
      const bool in_l = truth >= p->linear_lo && truth <= p->linear_hi;
      const double scale = p->name == "offset" ? 1.0 : std::abs(truth);
      ++t.n;
      t.profile_in += in_p;
      t.linear_in += in_l;
      t.open += p->open_lo || p->open_hi;
      t.profile_width.push_back((p->ci95_hi - p->ci95_lo) / scale);
      t.linear_width.push_back((p->linear_hi - p->linear_lo) / scale);
      char buf[96];
      std::snprintf(buf, sizeof buf, " %s%s%s", p->name.c_str(), in_p ? "" : "!", in_l ? "" : "~");
      line += buf;
    }
    std::printf("case %2d %-5s %s offset %7.2f: residual %.2f x noise, %4d re-solves, %5.1f s:%s\n",
                k, c.kind.c_str(), c.run.rounding ? "round" : "floor", c.run.offset_rad,
                r.residual_to_noise, r.profile_solves, r.seconds, line.c_str());
    if (verbose) {
      for (const FittedParameter* p : ps)
        std::printf(
            "    %-8s truth %.6g  value %.6g  profile [%.6g, %.6g]%s  linearised [%.6g, "
            "%.6g]  (%d solves)\n",
            p->name.c_str(), Truth(c, p->name), p->value, p->ci95_lo, p->ci95_hi,
            p->open_lo || p->open_hi ? " open" : "", p->linear_lo, p->linear_hi, p->profile_solves);
      for (const auto& w : r.warnings) std::printf("    warning: %s\n", w.c_str());
    }
    std::fflush(stdout);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  std::printf(
      "\n%d fits (%d failed) in %.0f s; residual / noise median %.3f, max %.3f; %d of %d "
      "explain the data to the noise level (ratio <= 1.2)\n",
      fits, failed, seconds, Median(ratios),
      ratios.empty() ? NAN : *std::max_element(ratios.begin(), ratios.end()), explained,
      static_cast<int>(ratios.size()));
  std::printf(
      "\n| logs | parameter | fits | profile coverage | linearised coverage | profile width "
      "| linearised width | open profiles |\n|---|---|---|---|---|---|---|---|\n");
  for (const auto& key : order) {
    const Tally& t = tally[key];
    const auto space = key.find(' ');
    std::printf("| %s | %s | %d | %.2f | %.2f | %.3g | %.3g | %d |\n", key.substr(0, space).c_str(),
                key.substr(space + 1).c_str(), t.n, static_cast<double>(t.profile_in) / t.n,
                static_cast<double>(t.linear_in) / t.n, Median(t.profile_width),
                Median(t.linear_width), t.open);
  }
  std::printf("\n(widths: median of the interval's width over |truth|; for offsets in rad)\n");
  int intervals = 0, inside = 0;
  for (const auto& [key, t] : tally) intervals += t.n, inside += t.profile_in;
  const double pooled = intervals > 0 ? static_cast<double>(inside) / intervals : 0.0;
  std::printf("all parameters together: %d of %d profile intervals contain the truth (%.3f)\n",
              inside, intervals, pooled);
  if (failed > 0) return 1;
  if (pooled < min_coverage) {
    std::printf("FAIL: coverage %.3f below %.3f\n", pooled, min_coverage);
    return 3;
  }
  return 0;
}
