// The ensemble integrator against its baselines, measured in one run (issue: sweeps at speed).
//
//  1. Right-hand sides per second per core: the scalar std:: build, the same RK4 on Eigen arrays
//     (the alternative to a SIMD library), then every SIMD target the CPU supports (forced one at
//     a time), on the same 64 trajectories; ratios against scalar.
//  2. One small grid (8 × 8 cells of Fig 6a's settings, 300 + 64 periods, early exit off so every
//     method does the same work) through: per-trajectory CVODE (Adams, rtol 1e-8), ARKODE ERK on
//     one batched vector per frequency row, the ensemble kernel, and SciPy's solve_ivp (DOP853,
//     rtol 1e-8; a subset of cells, extrapolated, because it takes ~10 s a cell); ratios against
//     the ensemble.
//  3. The full-size sweeps of the report: a 200 × 200 period map (Fig 6a) and 1000 × 1000 basins
//     (the worst case of Fig 5 for each model: 5a for model 1, 5b for model 2), on all cores, in
//     cells per second, each on fixed-step RK4 and on the adaptive engine (dopri5 at its default
//     tolerances) with its SUNDIALS sample check; ratios against RK4. With --basin-reference the
//     basins also at dopri5's rtol 1e-10, and how many labels of either method differ from those.
//  4. A bifurcation diagram of Fig 8a's settings (1000 values, 0.2–7 Hz, fixed + up + down
//     branches, 200 + 32 periods, λ over 32 periods at every value) on the ensemble engine with
//     fixed-step RK4 and with adaptive Dormand–Prince 5(4), and through SUNDIALS (arkode-erk,
//     rtol 1e-8: the previous engine), all cores, in the same run; ratios to SUNDIALS and to RK4,
//     steps taken, and each ensemble run's own SUNDIALS sample check (rtol 1e-10).
//
// Options: --quick skips parts 3 and 4; --no-scipy skips SciPy; --bifurcation runs part 4 only;
// --maps runs part 3's period maps only, --basins its basins only; --count N sets part 4's values
// (default 1000); --map-size N part 3's N × N period map (default 200), --basin-size N its basins
// (default 1000); --no-sundials skips part 4's SUNDIALS sweep; --tolerance X sets dopri5's rtol
// and atol. The load average
// is printed before and after: on a shared machine the ratios, measured in one run, are what
// carries over, not the seconds.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "core/analysis/basins.hpp"
#include "core/analysis/bifurcation.hpp"
#include "core/analysis/period_map.hpp"
#include "core/analysis/strobe.hpp"
#include "core/ensemble/kernel.hpp"
#include "core/ensemble/strobe_cells.hpp"
#include "core/ensemble/tiles.hpp"
#include "core/solve/integrator.hpp"
#include "fits/sigma_fit.hpp"

using namespace magpend;

namespace {

constexpr double kPi = std::numbers::pi;

double Seconds(const std::function<void()>& f) {
  const auto a = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
}

// θ'' of N pendulums of one frequency row in one state vector, for ARKODE on a batched vector.
struct BatchedRow final : OdeSystem {
  std::vector<std::unique_ptr<Pendulum>> cells;
  [[nodiscard]] std::size_t Dimension() const override { return 2 * cells.size(); }
  void Rhs(double t, const double* y, double* dydt) const override {
    for (std::size_t i = 0; i < cells.size(); ++i) cells[i]->Rhs(t, y + 2 * i, dydt + 2 * i);
  }
};

std::string RunCommand(const std::string& cmd, const std::string& input) {
  const std::string in_file = "/tmp/magpend_bench_scipy_in.json";
  std::FILE* f = std::fopen(in_file.c_str(), "w");
  if (f == nullptr) return "";
  std::fputs(input.c_str(), f);
  std::fclose(f);
  std::FILE* p = popen((cmd + " < " + in_file).c_str(), "r");
  if (p == nullptr) return "";
  std::string out;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p) != nullptr) out += buf;
  pclose(p);
  return out;
}

// The same RK4 on Eigen arrays of 16 lanes (Eigen's own vector math: the alternative to a SIMD
// library): seconds for `steps` steps of 64 trajectories of model 1.
double EigenArraysSeconds(const KernelCoefficients& k, const ChunkPlan& plan, int periods) {
  using A = Eigen::Array<double, 16, 1>;
  const auto accel = [&k](const A& th, const A& v, const A& i1, const A& i2) -> A {
    const A x1 = th - k.alpha, x2 = th + k.alpha;
    const A q1 = k.one_plus_eps - x1.cos(), q2 = k.one_plus_eps - x2.cos();
    const A g1 = x1.sin() / (q1 * q1.sqrt()), g2 = x2.sin() / (q2 * q2.sqrt());
    const A fr = k.beta * v + (k.mc + k.dm * (-k.inv_vs2 * v * v).exp()) * (k.chi * v).tanh();
    return k.inv_j * (k.sigma * (i1 * g1 + i2 * g2) - k.c * th - k.gamma * th.sin() - fr);
  };
  const double h = plan.step_s;
  A sink = A::Zero();
  const double s = Seconds([&] {
    for (int batch = 0; batch < 4; ++batch) {
      A th = A::Constant(0.57), v = A::Constant(5.0), amp;
      for (int i = 0; i < 16; ++i) amp[i] = 0.05 * (16 * batch + i);
      for (int per = 0; per < periods; ++per) {
        for (int j = 0; j < plan.steps; ++j) {
          const double* d1 = plan.drive_1.data() + 3 * j;
          const double* d2 = plan.drive_2.data() + 3 * j;
          const A k1 = accel(th, v, amp * d1[0], amp * d2[0]);
          const A th2 = th + 0.5 * h * v, v2 = v + 0.5 * h * k1;
          const A k2 = accel(th2, v2, amp * d1[1], amp * d2[1]);
          const A th3 = th + 0.5 * h * v2, v3 = v + 0.5 * h * k2;
          const A k3 = accel(th3, v3, amp * d1[1], amp * d2[1]);
          const A th4 = th + h * v3, v4 = v + h * k3;
          const A k4 = accel(th4, v4, amp * d1[2], amp * d2[2]);
          th += h / 6.0 * (v + 2.0 * (v2 + v3) + v4);
          v += h / 6.0 * (k1 + 2.0 * (k2 + k3) + k4);
        }
      }
      sink += th;
    }
  });
  if (!std::isfinite(sink.sum())) std::printf("   (Eigen run diverged)\n");
  return s;
}

// /proc/loadavg's first three fields ("" where unavailable).
std::string LoadAverage() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c;
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false, scipy = true, only_bifurcation = false, only_maps = false, sundials = true;
  bool only_basins = false, basin_reference = false;
  int count = 1000, map_size = 200, basin_size = 1000;
  double tolerance = 0;  // > 0: dopri5's rtol and atol instead of the defaults
  for (int i = 1; i < argc; ++i) {
    only_bifurcation = only_bifurcation || std::strcmp(argv[i], "--bifurcation") == 0;
    only_maps = only_maps || std::strcmp(argv[i], "--maps") == 0;
    only_basins = only_basins || std::strcmp(argv[i], "--basins") == 0;
    basin_reference = basin_reference || std::strcmp(argv[i], "--basin-reference") == 0;
    if (std::strcmp(argv[i], "--basin-size") == 0 && i + 1 < argc)
      basin_size = std::atoi(argv[++i]);
    quick = quick || std::strcmp(argv[i], "--quick") == 0;
    scipy = scipy && std::strcmp(argv[i], "--no-scipy") != 0;
    sundials = sundials && std::strcmp(argv[i], "--no-sundials") != 0;
    if (std::strcmp(argv[i], "--count") == 0 && i + 1 < argc) count = std::atoi(argv[++i]);
    if (std::strcmp(argv[i], "--map-size") == 0 && i + 1 < argc) map_size = std::atoi(argv[++i]);
    if (std::strcmp(argv[i], "--tolerance") == 0 && i + 1 < argc) tolerance = std::atof(argv[++i]);
  }
  count = std::max(count, 2);
  map_size = std::max(map_size, 2);
  basin_size = std::max(basin_size, 2);
  std::printf("load average at start: %s\n", LoadAverage().c_str());
  PendulumParameters p = PaperParameters();
  p.alpha_rad = kPi / 10;
  p.sigma_nm_per_a = FitSigmaToModel2(p, {}).sigma_nm_per_a;
  std::printf("ensemble kernel: dispatched target %s, %d lanes; compiled and supported:",
              EnsembleTarget().c_str(), EnsembleLanes());
  const std::vector<std::string> targets = EnsembleTargets();
  for (const auto& t : targets) std::printf(" %s", t.c_str());
  std::printf("; %d hardware threads, %d used\n\n", HardwareThreads(), DefaultThreads());

  // 1. Right-hand sides per second per core.
  if (!only_bifurcation && !only_maps && !only_basins) {
    const Pendulum pend(ModelKind::kCharges, p, std::make_shared<SineDrive>(1.0, 1.0, 1.8, 0.0));
    const KernelCoefficients k = KernelCoefficientsFor(pend);
    std::vector<StrobeCell> cells;
    for (int i = 0; i < 64; ++i) cells.push_back({0.05 * i, 0.05 * i, {0.57, 5.0}});
    StrobeCellsOptions o;
    o.transient_periods = 40;
    o.sample_periods = 11;
    o.early_exit = false;
    const double rhs = 64.0 * 51 * StepsPerPeriod(1.8, o) * 4;
    o.scalar = true;
    const double scalar = Seconds([&] { (void)RunStrobeCells(k, 1.8, 0.0, cells, o); });
    o.scalar = false;
    std::printf("1. right-hand sides per second per core (model 1, 64 trajectories, 1 thread)\n");
    std::printf("   %-16s %12s %10s %8s\n", "build", "rhs/s", "ns/rhs", "ratio");
    std::printf("   %-16s %12.3g %10.2f %8.2f\n", "scalar (std::)", rhs / scalar,
                scalar / rhs * 1e9, 1.0);
    const double eigen =
        EigenArraysSeconds(k, ChunkPlan::Periodic(1.8, 0.0, StepsPerPeriod(1.8, o)), 51);
    std::printf("   %-16s %12.3g %10.2f %8.2f\n", "Eigen arrays x16", rhs / eigen,
                eigen / rhs * 1e9, scalar / eigen);
    for (const auto& t : targets) {
      ForceEnsembleTarget(t);
      const double s = Seconds([&] { (void)RunStrobeCells(k, 1.8, 0.0, cells, o); });
      std::printf("   %-16s %12.3g %10.2f %8.2f\n", ("Highway " + t).c_str(), rhs / s,
                  s / rhs * 1e9, scalar / s);
    }
    ForceEnsembleTarget("");
  }

  // 2. One 8 × 8 grid through every method.
  if (!only_bifurcation && !only_maps && !only_basins) {
    std::printf("\n2. an 8 x 8 grid of Fig 6a (f 0.5..8 Hz, Im 0.25..3 A, 300 + 64 periods)\n");
    std::vector<double> fs, ims;
    for (int i = 0; i < 8; ++i)
      fs.push_back(0.5 + 7.5 * i / 7.0), ims.push_back(0.25 + 2.75 * i / 7.0);
    const Pendulum proto(ModelKind::kCharges, p, std::make_shared<ConstantDrive>(Currents{}));
    PeriodMapOptions mo;
    mo.frequency_from_hz = fs.front();
    mo.frequency_to_hz = fs.back();
    mo.amplitude_from_a = ims.front();
    mo.amplitude_to_a = ims.back();
    mo.frequency_count = mo.amplitude_count = 8;
    mo.sensitivity_sample = mo.reference_sample = 0;
    mo.engine.early_exit = false;
    mo.threads = 1;
    PeriodMapResult ens;
    const double t_ens = Seconds([&] { ens = ComputePeriodMap(proto, 0.0, mo); });
    mo.engine.early_exit = true;
    const double t_exit = Seconds([&] { (void)ComputePeriodMap(proto, 0.0, mo); });

    IntegratorOptions cv;
    cv.method = Method::kCvodeAdams;
    cv.rtol = 1e-8;
    cv.atol = 1e-10;
    StrobeOptions so;
    so.solver = cv;
    int same = 0;
    const double t_cvode = Seconds([&] {
      for (std::size_t fi = 0; fi < 8; ++fi) {
        for (std::size_t ai = 0; ai < 8; ++ai) {
          const Pendulum pend(ModelKind::kCharges, p,
                              std::make_shared<SineDrive>(ims[ai], ims[ai], fs[fi], 0.0));
          const StrobeResult r = Stroboscope(pend, 1.0 / fs[fi], 0.0, {0.57, 5.0}, so);
          same += r.ok && r.period_code == ens.codes[ens.Index(fi, ai)];
        }
      }
    });
    IntegratorOptions erk;
    erk.rtol = 1e-8;
    erk.atol = 1e-10;
    erk.max_steps = 100000000;
    const double t_batched = Seconds([&] {
      for (std::size_t fi = 0; fi < 8; ++fi) {
        BatchedRow row;
        TrajectoryRequest req;
        for (std::size_t ai = 0; ai < 8; ++ai) {
          row.cells.push_back(std::make_unique<Pendulum>(
              ModelKind::kCharges, p, std::make_shared<SineDrive>(ims[ai], ims[ai], fs[fi], 0.0)));
          req.y0.insert(req.y0.end(), {0.57, 5.0});
        }
        req.t_end = 364 / fs[fi];
        for (int k = 301; k <= 364; ++k) req.output_times.push_back(k / fs[fi]);
        req.output_times.back() = req.t_end;
        (void)Integrate(row, req, erk);
      }
    });
    std::printf("   %-46s %10s %10s %10s\n", "method", "s", "ms/cell", "ratio");
    const auto row = [&](const char* name, double s, double cells) {
      std::printf("   %-46s %10.2f %10.2f %10.1f\n", name, s, 1e3 * s / cells,
                  (s / cells) / (t_ens / 64));
    };
    row("ensemble kernel (RK4, 1 thread, exit off)", t_ens, 64);
    row("ensemble kernel (RK4, 1 thread, early exit)", t_exit, 64);
    row("ARKODE ERK6 on one vector per row, rtol 1e-8", t_batched, 64);
    row("CVODE Adams per trajectory, rtol 1e-8", t_cvode, 64);
    if (scipy) {
      // Every 8th cell (8 of 64): SciPy takes seconds per cell.
      nlohmann::json job = {{"phase_rad", 0.0},
                            {"initial_state", {0.57, 5.0}},
                            {"transient_periods", 300},
                            {"sample_periods", 64},
                            {"rtol", 1e-8},
                            {"atol", 1e-10},
                            {"params",
                             {{"j", p.j_kg_m2},
                              {"c", p.c_nm_per_rad},
                              {"gamma", p.gamma_nm},
                              {"beta", p.beta_nm_s_per_rad},
                              {"mc", p.mc_nm},
                              {"ms", p.ms_nm},
                              {"vs", p.vs_rad_per_s},
                              {"chi", p.chi_s_per_rad},
                              {"sigma", p.sigma_nm_per_a},
                              {"eps", p.Epsilon()},
                              {"alpha", p.alpha_rad}}}};
      job["cells"] = nlohmann::json::array();
      for (std::size_t i = 0; i < 8; ++i) job["cells"].push_back({fs[i], ims[(3 * i) % 8]});
      // Debian's interpreter, where python3-scipy installs (a python3 earlier on PATH may lack it).
      const char* python =
          std::ifstream("/usr/bin/python3").good() ? "/usr/bin/python3" : "python3";
      const std::string out = RunCommand(
          std::string(python) + " " MAGPEND_SOURCE_DIR "/bench/scipy_baseline.py", job.dump());
      try {
        const auto r = nlohmann::json::parse(out);
        row("SciPy solve_ivp DOP853, rtol 1e-8 (8 cells)", r["seconds"].get<double>() * 8, 64);
      } catch (const std::exception&) {
        std::printf("   SciPy baseline did not run (python3-scipy missing?)\n");
      }
    }
    std::printf(
        "   classes: CVODE and the ensemble agree at %d of 64 cells (chaotic transients "
        "from (0.57, 5) may settle differently)\n",
        same);
  }
  if (quick) return 0;

  // 3. The report's full-size sweeps on every core.
  if (!only_bifurcation) {
    std::printf("\n3. full-size sweeps, %d threads\n", DefaultThreads());
    if (!only_basins) {
      const Pendulum proto(ModelKind::kCharges, p, std::make_shared<ConstantDrive>(Currents{}));
      PeriodMapOptions mo;  // Fig 6a: 200 x 200, 300 + 64 periods, early exit on
      mo.frequency_count = mo.amplitude_count = map_size;
      mo.sensitivity_sample = 0;
      mo.reference_sample = 24;
      mo.engine.max_step_s = 1e-3;
      const auto map_row = [&](const char* name, const PeriodMapResult& m, double rk4_seconds) {
        int exits = 0;
        for (int e : m.exit_period) exits += e > 0;
        std::printf(
            "   period map %d x %d (Fig 6a), %-7s %7.1f s  %9.0f cells/s  ratio to RK4 %5.2f  "
            "(%.0f%% "
            "exited early; SUNDIALS sample: %d of %d same class, %d of %d cycles closed, worst "
            "%.2g rad)\n",
            map_size, map_size, name, m.seconds, m.codes.size() / m.seconds,
            m.seconds / rk4_seconds, 100.0 * exits / m.codes.size(), m.reference_same_class,
            m.reference_compared, m.reference_closed, m.reference_closures,
            m.reference_max_closure_rad);
      };
      const PeriodMapResult m = ComputePeriodMap(proto, 0.0, mo);
      map_row("rk4", m, m.seconds);
      mo.engine.method = StepMethod::kDopri5;
      if (tolerance > 0) mo.engine.control.rtol = mo.engine.control.atol = tolerance;
      const PeriodMapResult ma = ComputePeriodMap(proto, 0.0, mo);
      map_row("dopri5", ma, m.seconds);
      int same = 0;
      for (std::size_t c = 0; c < m.codes.size(); ++c) same += m.codes[c] == ma.codes[c];
      std::printf("   dopri5 and rk4 maps: %d of %zu cells the same class\n", same, m.codes.size());
    }
    PendulumParameters p6 = p;
    p6.alpha_rad = kPi / 6;
    p6.sigma_nm_per_a = FitSigmaToModel2(p6, {}).sigma_nm_per_a;
    struct BasinCase {
      ModelKind model;
      Currents currents;
      const char* figure;
    };
    // The worst of Fig 5's four cases for each model (the longest mean capture times).
    for (const BasinCase& bc : {BasinCase{ModelKind::kCharges, {-1, -1}, "5a, model 1"},
                                BasinCase{ModelKind::kFitted, {-1, 1}, "5b, model 2"}}) {
      if (only_maps) break;
      const Pendulum pend(bc.model, p6, std::make_shared<ConstantDrive>(bc.currents));
      BasinOptions bo;  // Fig 5's settings, basin_size x basin_size
      bo.theta_count = bo.velocity_count = basin_size;
      bo.exit_check_sample = 0;
      bo.reference_sample = 64;
      const auto basin_row = [&](const char* name, const BasinResult& b, double rk4_seconds) {
        std::printf(
            "   basins %d x %d (Fig %s), %-7s %7.1f s  %9.0f cells/s  ratio to RK4 %5.2f  "
            "(SUNDIALS sample: %d of %d labels the same; %.0f%% labelled at once, mean %.2f s "
            "simulated per cell",
            basin_size, basin_size, bc.figure, name, b.seconds, b.labels.size() / b.seconds,
            b.seconds / rk4_seconds, b.reference_agree, b.reference_compared,
            100 * b.instant_fraction, b.mean_capture_time_s);
        if (b.accepted_steps > 0)
          std::printf("; %.3g steps, %.0f%% rejected", b.accepted_steps + b.rejected_steps,
                      100 * b.rejected_steps / (b.accepted_steps + b.rejected_steps));
        std::printf(")\n");
      };
      bo.method = StepMethod::kRk4;
      const BasinResult rk4 = ComputeBasins(pend, bo);
      basin_row("rk4", rk4, rk4.seconds);
      bo.method = StepMethod::kDopri5;
      if (tolerance > 0) bo.control.rtol = bo.control.atol = tolerance;
      const BasinResult ad = ComputeBasins(pend, bo);
      basin_row("dopri5", ad, rk4.seconds);
      const auto differ = [](const BasinResult& a, const BasinResult& b) {
        int n = 0;
        for (std::size_t c = 0; c < a.labels.size(); ++c) n += a.labels[c] != b.labels[c];
        return n;
      };
      std::printf("   dopri5 and rk4 basins: %d of %zu cells labelled differently\n",
                  differ(ad, rk4), rk4.labels.size());
      if (basin_reference) {
        // The same pair at rtol 1e-10 as the reference map (its SUNDIALS sample is printed).
        bo.control.rtol = bo.control.atol = 1e-10;
        const BasinResult ref = ComputeBasins(pend, bo);
        std::printf(
            "   reference: dopri5 at rtol 1e-10 %.1f s (SUNDIALS sample %d of %d): rk4 differs "
            "at %d cells, dopri5 at %d\n",
            ref.seconds, ref.reference_agree, ref.reference_compared, differ(rk4, ref),
            differ(ad, ref));
      }
    }
  }
  // 4. A bifurcation diagram of Fig 8a's settings: the ensemble on RK4 and on dopri5, and
  // SUNDIALS.
  if (!only_maps && !only_basins) {
    std::printf(
        "\n4. bifurcation diagram, %d values 0.2..7 Hz, fixed + up + down, 200 + 32 "
        "periods, lambda over 32 periods, %d threads\n",
        count, DefaultThreads());
    PendulumSweep sweep;
    sweep.parameters = p;
    BifurcationOptions o;
    o.count = count;
    o.strobe.transient_periods = 200;
    o.strobe.sample_periods = 32;
    o.lyapunov_periods = 32;
    o.strobe.solver.rtol = 1e-8;
    o.strobe.solver.atol = 1e-10;
    o.engine.method = StepMethod::kRk4;
    const BifurcationResult e = EnsembleBifurcation(sweep, o);
    o.engine.method = StepMethod::kDopri5;
    if (tolerance > 0) o.engine.control.rtol = o.engine.control.atol = tolerance;
    const BifurcationResult a = EnsembleBifurcation(sweep, o);
    const SystemAt at = [&](double f) {
      return SweptSystem{std::make_shared<Pendulum>(ModelKind::kCharges, p,
                                                    std::make_shared<SineDrive>(1, 1, f, 0.0)),
                         1.0 / f};
    };
    BifurcationResult s;
    if (sundials) s = Bifurcation(at, o);
    std::printf("   %-62s %8s %10s %10s %10s %10s\n", "engine", "s", "/SUNDIALS", "/RK4", "steps",
                "lambda s");
    const auto row = [&](const std::string& name, const BifurcationResult& r) {
      std::printf("   %-62s %8.1f %10.3f %10.3f %10.3g %10.1f\n", name.c_str(), r.sweep_seconds,
                  sundials ? r.sweep_seconds / s.sweep_seconds : std::nan(""),
                  r.sweep_seconds / e.sweep_seconds, r.accepted_steps, r.lyapunov_seconds);
    };
    std::printf("   (lambda s: thread seconds spent on lambda, inside the wall time s)\n");
    if (sundials) row("SUNDIALS arkode-erk rtol 1e-8, lambda by SUNDIALS", s);
    row("ensemble, fixed-step RK4 (1 ms), lambda on the kernel", e);
    char name[128];
    std::snprintf(name, sizeof name, "ensemble, dopri5 rtol %g atol %g, lambda on the kernel",
                  o.engine.control.rtol, o.engine.control.atol);
    row(name, a);
    std::printf("   dopri5: %.3g rejected steps (%.1f%% of tries)\n", a.rejected_steps,
                100.0 * a.rejected_steps / (a.accepted_steps + a.rejected_steps));
    const auto check = [&](const char* what, const BifurcationResult& r) {
      const SweepReference& ref = r.reference;
      std::printf(
          "   %-7s check (%d values, SUNDIALS rtol 1e-10, same start): %d same class; %d of %d "
          "periodic with maxima within %.0e rad (worst %.2g rad); %d of %d cycles closed (worst "
          "%.2g rad)\n",
          what, ref.compared, ref.same_class, ref.maxima_agree, ref.periodic_compared,
          o.maxima_tolerance_rad, ref.max_maxima_difference_rad, ref.cycles_closed,
          ref.cycles_checked, ref.max_closure_rad);
    };
    check("rk4", e);
    check("dopri5", a);
    int same = 0, compared = 0;
    for (std::size_t b = 0; b < e.branches.size(); ++b)
      for (std::size_t i = 0; i < e.branches[b].points.size(); ++i, ++compared)
        same += e.branches[b].points[i].period_code == a.branches[b].points[i].period_code;
    std::printf("   dopri5 and rk4: %d of %d values the same class\n", same, compared);
  }
  std::printf("load average at end: %s\n", LoadAverage().c_str());
  return 0;
}
