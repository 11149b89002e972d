// EnsembleBifurcation: bifurcation sweeps of the pendulum on the ensemble integrator (see
// bifurcation.hpp).
//
// Work items are (branch, value index). Each worker thread runs one RunSweptLanes whose source
// hands its lanes, in this order of priority: the next value of a continued chain owned by this
// worker when that chain has no value in flight (so a chain is always advancing, one value per
// round, from its previous final state), else the next value of the fixed branch from a queue that
// all workers share. A value's result depends only on its start state and the options, so the
// diagram does not depend on the thread count, the lane or the worker that computed it.
//
// In an MPI job (distributed.hpp) the fixed branch is cut into tiles of kFixedTileValues values
// that the ranks share, and the SUNDIALS check's rows are tiles too; the continued chains, one
// value after the other, then run on every rank (they cannot be split). A value's result is the
// same whichever process computed it, so the bytes are those of a single process.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <thread>

#include "core/analysis/bifurcation.hpp"
#include "core/ensemble/distributed.hpp"
#include "core/ensemble/kernel.hpp"
#include "core/ensemble/tangent.hpp"
#include "core/ensemble/tiles.hpp"

namespace magpend {

std::array<double, 3> PendulumSweep::At(double value) const {
  if (by_frequency) return {amplitude_1_a, amplitude_2_a, value};
  return {value, value, frequency_hz};
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Fixed-branch values per tile of an MPI job: enough to fill a few lanes, small enough that the
// low frequencies (the most steps) spread over the ranks.
constexpr std::size_t kFixedTileValues = 8;

struct Item {
  int branch = 0;  // index into the branch list
  std::size_t index = 0;
};

// One continued chain: its values in order and the state the next value starts from.
struct Chain {
  int branch = 0;
  std::vector<std::size_t> order;  // value indices in the order the chain visits them
  std::size_t next = 0;            // position in order of the next value to start
  bool in_flight = false;
  std::array<double, 2> state{};
};

struct Shared {
  Shared(const PendulumSweep& sweep_in, const BifurcationOptions& o_in,
         const std::vector<double>& values_in, int transient_in,
         std::vector<BifurcationBranch>* branches_in,
         std::vector<std::vector<std::array<double, 2>>>* starts_in)
      : sweep(sweep_in),
        o(o_in),
        values(values_in),
        transient(transient_in),
        branches(branches_in),
        starts(starts_in),
        lyapunov(o_in.lyapunov) {}
  const PendulumSweep& sweep;
  const BifurcationOptions& o;
  const std::vector<double>& values;
  int transient = 0;
  std::vector<BifurcationBranch>* branches;
  std::vector<std::vector<std::array<double, 2>>>* starts;  // start state of every point
  std::vector<std::size_t> fixed_order;                     // heavy (low frequency) values first
  int fixed_branch = -1;
  std::atomic<std::size_t> fixed_next{0};
  // Finished values waiting for their λ: workers whose lanes ran dry compute them while the
  // chains still run.
  std::mutex pending_mutex;
  std::vector<Item> pending;
  std::atomic<int> sweeping{0};  // workers still in RunSweptLanes
  bool lyapunov = false;
};

class SweepSource final : public SweptLaneSource {
 public:
  double rk4_steps = 0.0;  // RK4 steps taken (the adaptive kernels count their own)

  SweepSource(Shared* shared, std::vector<Chain*> chains)
      : s_(*shared), chains_(std::move(chains)) {
    history_ = static_cast<std::size_t>((s_.o.engine.exit_repeats + 1) * s_.o.engine.max_period);
  }

  bool Load(int lane, SweptLaneStart* start) override {
    if (lanes_.size() <= static_cast<std::size_t>(lane)) lanes_.resize(lane + 1);
    Lane& l = lanes_[lane];
    l.chain = nullptr;
    std::array<double, 2> y0 = s_.o.initial_state;
    bool found = false;
    for (Chain* c : chains_) {
      if (!c->in_flight && c->next < c->order.size()) {
        l.item = Item{c->branch, c->order[c->next++]};
        c->in_flight = true;
        l.chain = c;
        y0 = c->state;
        found = true;
        break;
      }
    }
    if (!found && s_.fixed_branch >= 0) {
      const std::size_t k = s_.fixed_next.fetch_add(1);
      if (k < s_.fixed_order.size()) {
        l.item = Item{s_.fixed_branch, s_.fixed_order[k]};
        found = true;
      }
    }
    if (!found) return false;
    const double value = s_.values[l.item.index];
    const auto [a1, a2, f] = s_.sweep.At(value);
    (*s_.starts)[l.item.branch][l.item.index] = y0;
    l.y0 = y0;
    l.frequency_hz = f;
    l.periods = 0;
    l.ring.assign(history_, Record{});
    l.current_maxima.clear();
    l.current_minima.clear();
    l.strobe.clear();
    l.maxima.clear();
    l.minima.clear();
    l.lo = std::numeric_limits<double>::infinity();
    l.hi = -l.lo;
    *start =
        SweptLaneStart{a1, a2, f, s_.sweep.phase_rad, StepsPerPeriod(f, s_.o.engine), y0[0], y0[1]};
    if (!std::isfinite(y0[0]) || !std::isfinite(y0[1])) {
      Finish(l, false, "the start state is not finite");
      return Load(lane, start);
    }
    return true;
  }

  void OnExtremum(int lane, double theta, bool maximum) override {
    Lane& l = lanes_[lane];
    (maximum ? l.current_maxima : l.current_minima).push_back(theta);
  }

  bool AfterPeriod(int lane, double th, double v, double lo, double hi) override {
    Lane& l = lanes_[lane];
    ++l.periods;
    if (s_.o.engine.method == StepMethod::kRk4)
      rk4_steps += StepsPerPeriod(l.frequency_hz, s_.o.engine);
    if (!std::isfinite(th) || !std::isfinite(v) || !(std::abs(th) < s_.o.engine.divergence_rad)) {
      Finish(l, false,
             "diverged (|theta| beyond " + std::to_string(s_.o.engine.divergence_rad) +
                 " rad or not finite)");
      return true;
    }
    Record& r = l.ring[Slot(l.periods)];
    r.theta = th;
    r.velocity = v;
    r.lo = lo;
    r.hi = hi;
    r.maxima.swap(l.current_maxima);
    r.minima.swap(l.current_minima);
    l.current_maxima.clear();
    l.current_minima.clear();
    if (l.periods > s_.transient) Absorb(l, r);
    if (l.periods == s_.transient + s_.o.strobe.sample_periods) {
      Finish(l, true, "");
      return true;
    }
    if (s_.o.engine.early_exit) {
      if (const int n = RepeatingPeriod(l); n > 0) {
        // The rest of the window is the cycle repeated.
        const int p = l.periods;
        for (int q = static_cast<int>(l.strobe.size()) + 1; q <= s_.o.strobe.sample_periods; ++q) {
          const int period = s_.transient + q;
          const int source = p - (((p - period) % n) + n) % n;
          Absorb(l, l.ring[Slot(source)]);
        }
        Finish(l, true, "");
        return true;
      }
    }
    return false;
  }

 private:
  struct Record {
    double theta = 0, velocity = 0, lo = 0, hi = 0;
    std::vector<double> maxima, minima;
  };
  struct Lane {
    Item item;
    Chain* chain = nullptr;
    std::array<double, 2> y0{};
    double frequency_hz = 1.0;
    int periods = 0;
    std::vector<Record> ring;
    std::vector<double> current_maxima, current_minima;
    std::vector<std::array<double, 2>> strobe;
    std::vector<double> maxima, minima;
    double lo = 0, hi = 0;
  };

  [[nodiscard]] std::size_t Slot(int period) const {
    return static_cast<std::size_t>(period) % history_;
  }

  // A window period: its strobe point, extrema and θ range.
  static void Absorb(Lane& l, const Record& r) {
    l.strobe.push_back({r.theta, r.velocity});
    l.maxima.insert(l.maxima.end(), r.maxima.begin(), r.maxima.end());
    l.minima.insert(l.minima.end(), r.minima.begin(), r.minima.end());
    l.lo = std::min(l.lo, r.lo);
    l.hi = std::max(l.hi, r.hi);
  }

  // As StrobeCells: the smallest n whose last exit_repeats cycles each repeat the one before.
  [[nodiscard]] int RepeatingPeriod(const Lane& l) const {
    const StrobeCellsOptions& e = s_.o.engine;
    for (int n = 1; n <= e.max_period; ++n) {
      const int span = e.exit_repeats * n;
      if (l.periods < span + n) break;
      bool repeats = true;
      for (int i = 0; i < span && repeats; ++i) {
        const Record& a = l.ring[Slot(l.periods - i)];
        const Record& b = l.ring[Slot(l.periods - i - n)];
        repeats = std::hypot(a.theta - b.theta, e.velocity_scale_s * (a.velocity - b.velocity)) <
                  e.exit_tolerance_rad;
      }
      if (repeats) return n;
    }
    return 0;
  }

  void Finish(Lane& l, bool ok, const std::string& message) {
    BifurcationPoint& p = (*s_.branches)[l.item.branch].points[l.item.index];
    p = BifurcationPoint{};
    p.value = s_.values[l.item.index];
    p.ok = ok;
    p.message = message;
    if (ok) {
      p.maxima_rad = l.maxima;
      if (!l.maxima.empty() && !l.minima.empty()) {
        p.amplitude_rad = 0.5 * (*std::max_element(l.maxima.begin(), l.maxima.end()) -
                                 *std::min_element(l.minima.begin(), l.minima.end()));
      } else {
        // As Stroboscope: over the strobe points when the window has no maximum or no minimum.
        double lo = l.strobe.front()[0], hi = lo;
        for (const auto& y : l.strobe) lo = std::min(lo, y[0]), hi = std::max(hi, y[0]);
        p.amplitude_rad = 0.5 * (hi - lo);
      }
      p.period_code = ClassifyStrobe(l.strobe, p.amplitude_rad, s_.o.strobe);
      p.final_state = l.strobe.back();
    } else {
      p.period_code = kPeriodFailed;
      p.final_state = l.y0;
    }
    if (l.chain != nullptr) {
      l.chain->state = NextChainStart(p.final_state, s_.o);
      l.chain->in_flight = false;
    }
    if (ok && s_.lyapunov) {
      const std::lock_guard lock(s_.pending_mutex);
      s_.pending.push_back(l.item);
    }
  }

  Shared& s_;
  std::vector<Chain*> chains_;
  std::size_t history_ = 1;
  std::vector<Lane> lanes_;
};

// Max over each set of the distance to the nearest element of the other set.
double SetDistance(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.empty() || b.empty()) return a.empty() && b.empty() ? 0.0 : kNaN;
  const auto one_way = [](const std::vector<double>& x, const std::vector<double>& y) {
    double worst = 0.0;
    for (double u : x) {
      double best = std::numeric_limits<double>::infinity();
      for (double w : y) best = std::min(best, std::abs(u - w));
      worst = std::max(worst, best);
    }
    return worst;
  };
  return std::max(one_way(a, b), one_way(b, a));
}

void PutString(const std::string& text, TileBuffer* out) {
  out->PutVector(std::vector<char>(text.begin(), text.end()));
}
std::string GetString(TileBuffer* in) {
  const std::vector<char> chars = in->GetVector<char>();
  return {chars.begin(), chars.end()};
}
void PutPoint(const BifurcationPoint& p, const std::array<double, 2>& start, TileBuffer* out) {
  out->Put(p.value);
  out->Put(p.ok);
  PutString(p.message, out);
  out->Put(p.period_code);
  out->PutVector(p.maxima_rad);
  out->Put(p.amplitude_rad);
  out->Put(p.lyapunov_per_s);
  out->Put(p.final_state);
  out->Put(start);
}
void GetPoint(TileBuffer* in, BifurcationPoint* p, std::array<double, 2>* start) {
  p->value = in->Get<double>();
  p->ok = in->Get<bool>();
  p->message = GetString(in);
  p->period_code = in->Get<int>();
  p->maxima_rad = in->GetVector<double>();
  p->amplitude_rad = in->Get<double>();
  p->lyapunov_per_s = in->Get<double>();
  p->final_state = in->Get<std::array<double, 2>>();
  *start = in->Get<std::array<double, 2>>();
}

}  // namespace

BifurcationResult EnsembleBifurcation(const PendulumSweep& sweep, const BifurcationOptions& o) {
  BifurcationResult r;
  r.engine = "ensemble";
  std::string why;
  if (!o.IsValid(&why)) {
    r.ok = false;
    r.message = "invalid bifurcation options: " + why;
    return r;
  }
  const std::vector<double> values = SweepValues(o);
  const std::size_t n = values.size();
  std::vector<BifurcationBranch> branches;
  if (o.fixed) branches.push_back({"fixed", std::vector<BifurcationPoint>(n)});
  if (o.continued_up) branches.push_back({"up", std::vector<BifurcationPoint>(n)});
  if (o.continued_down) branches.push_back({"down", std::vector<BifurcationPoint>(n)});
  std::vector<std::vector<std::array<double, 2>>> starts(branches.size(),
                                                         std::vector<std::array<double, 2>>(n));
  const Pendulum model(sweep.kind, sweep.parameters,
                       std::make_shared<SineDrive>(sweep.amplitude_1_a, sweep.amplitude_2_a,
                                                   sweep.frequency_hz, sweep.phase_rad));
  const KernelCoefficients k = KernelCoefficientsFor(model);

  Shared shared(sweep, o, values, static_cast<int>(std::ceil(o.strobe.transient_periods - 1e-9)),
                &branches, &starts);
  std::vector<Chain> chains;
  for (std::size_t b = 0; b < branches.size(); ++b) {
    if (branches[b].mode == "fixed") {
      shared.fixed_branch = static_cast<int>(b);
      continue;
    }
    Chain c;
    c.branch = static_cast<int>(b);
    c.state = o.initial_state;
    for (std::size_t i = 0; i < n; ++i) c.order.push_back(branches[b].mode == "up" ? i : n - 1 - i);
    chains.push_back(std::move(c));
  }
  if (shared.fixed_branch >= 0) {
    // In increasing order: along a frequency sweep the most steps first (low f), so the longest
    // values do not finish last.
    for (std::size_t i = 0; i < n; ++i) shared.fixed_order.push_back(i);
  }
  const bool adaptive = o.engine.method == StepMethod::kDopri5;
  r.method = StepMethodName(o.engine.method);
  r.threads = o.threads > 0 ? o.threads : DefaultThreads();
  r.target = o.engine.scalar ? "scalar (std::)" : EnsembleTarget();
  r.lanes = o.engine.scalar ? 1 : EnsembleLanes();
  // Workers: one per thread, the chains dealt out among them.
  const int workers = std::max(1, r.threads);
  std::vector<std::vector<Chain*>> owned(static_cast<std::size_t>(workers));
  for (std::size_t c = 0; c < chains.size(); ++c)
    owned[c % static_cast<std::size_t>(workers)].push_back(&chains[c]);

  const auto system_at = [&](double value) {
    const auto [a1, a2, f] = sweep.At(value);
    return Pendulum(sweep.kind, sweep.parameters,
                    std::make_shared<SineDrive>(a1, a2, f, sweep.phase_rad));
  };
  const double window = shared.transient + o.strobe.sample_periods;
  // λ of one finished value from its final state, as LyapunovAfterStrobe does after a
  // Stroboscope run (on the kernel's steps by default).
  std::atomic<long long> lyapunov_ns{0};
  const auto lyapunov_of = [&](const Item& item) {
    BifurcationPoint& p = branches[static_cast<std::size_t>(item.branch)].points[item.index];
    if (!p.ok) return;
    const auto [a1, a2, f] = sweep.At(p.value);
    const double period = 1.0 / f;
    if (o.lyapunov_on_kernel) {
      TangentOptions to;
      to.periods = o.lyapunov_periods;
      to.tolerance_per_s = o.lyapunov_tolerance_per_s;
      to.max_periods = o.lyapunov_max_periods;
      to.adaptive = adaptive;
      to.control = o.engine.control;
      const TangentResult ly =
          LaneLyapunov(k,
                       SweptLaneStart{a1, a2, f, sweep.phase_rad, StepsPerPeriod(f, o.engine),
                                      p.final_state[0], p.final_state[1]},
                       to);
      if (ly.ok) {
        p.lyapunov_per_s = ly.exponent_per_s;
      } else {
        p.ok = false;
        p.message = "Lyapunov: the tangent or the state became non-finite";
      }
      return;
    }
    const Pendulum system = system_at(p.value);
    StrobeResult st;
    st.ok = true;
    st.final_state = p.final_state;
    st.t_final_s = window * period;
    const LyapunovResult ly =
        LyapunovAfterStrobe(system, st, period, o.lyapunov_periods, o.strobe.solver);
    if (ly.ok) {
      p.lyapunov_per_s = ly.exponent_per_s;
    } else {
      p.ok = false;
      p.message = "Lyapunov: " + ly.message;
    }
  };
  const auto take_pending = [&](Item* item) {
    const std::lock_guard lock(shared.pending_mutex);
    if (shared.pending.empty()) return false;
    *item = shared.pending.back();
    shared.pending.pop_back();
    return true;
  };

  // Runs one source's lanes; returns the sweep's (accepted, rejected) steps.
  const auto run_sweep = [&](SweepSource* source) {
    StepCounts counts;
    if (adaptive && o.engine.scalar)
      RunSweptLanesAdaptiveScalar(k, o.engine.control, source, &counts);
    else if (adaptive)
      RunSweptLanesAdaptive(k, o.engine.control, source, &counts);
    else if (o.engine.scalar)
      RunSweptLanesScalar(k, source);
    else
      RunSweptLanes(k, source);
    return std::array<double, 2>{static_cast<double>(counts.accepted) + source->rk4_steps,
                                 static_cast<double>(counts.rejected)};
  };
  std::mutex counts_mutex;
  const auto add_counts = [&](const std::array<double, 2>& c) {
    const std::lock_guard lock(counts_mutex);
    r.accepted_steps += c[0];
    r.rejected_steps += c[1];
  };
  const auto timed_lyapunov = [&](const Item& item) {
    const auto t0 = std::chrono::steady_clock::now();
    lyapunov_of(item);
    lyapunov_ns +=
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0)
            .count();
  };

  const auto start = std::chrono::steady_clock::now();
  if (shared.fixed_branch >= 0 && cluster::Distributing() && cluster::Size() > 1) {
    // The fixed branch as tiles over the ranks, each tile's values in the lanes of one thread,
    // their λ after them; then the chains below without it.
    const int fixed = shared.fixed_branch;
    const std::size_t tiles = (n + kFixedTileValues - 1) / kFixedTileValues;
    RunDistributedTiles(
        tiles, o.threads,
        [&](std::size_t t, TileBuffer* out) {
          Shared tile(sweep, o, values, shared.transient, &branches, &starts);
          tile.fixed_branch = fixed;
          for (std::size_t i = t * kFixedTileValues; i < std::min(n, (t + 1) * kFixedTileValues);
               ++i)
            tile.fixed_order.push_back(i);
          {
            SweepSource source(&tile, {});
            out->Put(run_sweep(&source));  // the tile's step counts, for every rank's total
          }
          for (const Item& item : tile.pending) timed_lyapunov(item);
          for (std::size_t i : tile.fixed_order)
            PutPoint(branches[static_cast<std::size_t>(fixed)].points[i],
                     starts[static_cast<std::size_t>(fixed)][i], out);
        },
        [&](std::size_t t, TileBuffer* in) {
          add_counts(in->Get<std::array<double, 2>>());
          for (std::size_t i = t * kFixedTileValues; i < std::min(n, (t + 1) * kFixedTileValues);
               ++i)
            GetPoint(in, &branches[static_cast<std::size_t>(fixed)].points[i],
                     &starts[static_cast<std::size_t>(fixed)][i]);
        });
    shared.fixed_branch = -1;
  }
  shared.sweeping = workers;
  RunParallel(static_cast<std::size_t>(workers), workers, [&](std::size_t w) {
    {
      SweepSource source(&shared, owned[w]);
      add_counts(run_sweep(&source));
    }
    --shared.sweeping;
    // Then the λ of finished values, while other workers' chains still run.
    for (Item item;;) {
      // Read before taking: when no worker sweeps any more, an empty queue stays empty.
      const bool last = shared.sweeping.load() == 0;
      if (take_pending(&item)) {
        timed_lyapunov(item);
      } else if (last) {
        break;
      } else {
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      }
    }
  });
  const auto swept = std::chrono::steady_clock::now();
  r.sweep_seconds = std::chrono::duration<double>(swept - start).count();
  r.lyapunov_seconds = 1e-9 * static_cast<double>(lyapunov_ns.load());
  const auto lyapunov_done = swept;

  // Reference: a seeded sample of values of every branch through SUNDIALS from the same start.
  if (o.reference_sample > 0) {
    std::uint64_t rng = o.seed;
    const std::vector<std::size_t> chosen =
        ChooseIndices(n, static_cast<std::size_t>(o.reference_sample), &rng);
    std::vector<SweepReferenceRow> rows(branches.size() * chosen.size());
    StrobeOptions so = o.strobe;
    so.transient_periods = shared.transient;
    so.samples_per_period = 0;
    so.solver = o.reference_solver;
    // One row per tile (over the ranks of an MPI job, else on threads).
    const auto compute_row = [&](std::size_t t, TileBuffer* out) {
      const std::size_t b = t / chosen.size(), i = chosen[t % chosen.size()];
      const BifurcationPoint& p = branches[b].points[i];
      SweepReferenceRow row;
      const Pendulum system = system_at(p.value);
      const double period = 1.0 / sweep.At(p.value)[2];
      const StrobeResult st = Stroboscope(system, period, 0.0, starts[b][i], so);
      row.reference_code = st.ok ? st.period_code : kPeriodFailed;
      const bool periodic = p.ok && p.period_code >= 1 && p.period_code <= o.strobe.max_period;
      if (periodic && row.reference_code == p.period_code)
        row.maxima_difference_rad = SetDistance(p.maxima_rad, st.maxima_rad);
      if (periodic) {
        TrajectoryRequest req;
        req.y0 = {p.final_state[0], p.final_state[1]};
        req.t_end = p.period_code * period;
        const TrajectoryResult tr = Integrate(system, req, o.reference_solver);
        row.closure_rad =
            tr.ok() && tr.y_final.size() == 2
                ? std::hypot(tr.y_final[0] - p.final_state[0],
                             o.strobe.velocity_scale_s * (tr.y_final[1] - p.final_state[1]))
                : std::numeric_limits<double>::infinity();
      }
      out->Put(row.reference_code);
      out->Put(row.maxima_difference_rad);
      out->Put(row.closure_rad);
    };
    RunDistributedTiles(rows.size(), o.threads, compute_row, [&](std::size_t t, TileBuffer* in) {
      const std::size_t b = t / chosen.size(), i = chosen[t % chosen.size()];
      SweepReferenceRow& row = rows[t];
      row.mode = branches[b].mode;
      row.value = branches[b].points[i].value;
      row.code = branches[b].points[i].period_code;
      row.reference_code = in->Get<int>();
      row.maxima_difference_rad = in->Get<double>();
      row.closure_rad = in->Get<double>();
    });
    SweepReference& ref = r.reference;
    for (const SweepReferenceRow& row : rows) {
      ++ref.compared;
      ref.same_class += row.code == row.reference_code;
      if (row.maxima_difference_rad >= 0 || std::isnan(row.maxima_difference_rad)) {
        ++ref.periodic_compared;
        const bool agree = row.maxima_difference_rad <= o.maxima_tolerance_rad;
        ref.maxima_agree += agree;
        ref.max_maxima_difference_rad =
            std::isnan(row.maxima_difference_rad)
                ? std::numeric_limits<double>::infinity()
                : std::max(ref.max_maxima_difference_rad, row.maxima_difference_rad);
      }
      if (row.closure_rad >= 0) {
        ++ref.cycles_checked;
        ref.cycles_closed += row.closure_rad < o.strobe.tolerance_rad;
        ref.max_closure_rad = std::max(ref.max_closure_rad, row.closure_rad);
      }
    }
    ref.rows = std::move(rows);
    ref.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - lyapunov_done).count();
  }

  for (BifurcationBranch& b : branches) {
    for (const auto& p : b.points) r.failed_points += !p.ok;
    r.branches.push_back(std::move(b));
  }
  return r;
}

}  // namespace magpend
