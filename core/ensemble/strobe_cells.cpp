#include "core/ensemble/strobe_cells.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace magpend {

// The step method's name and the adaptive control's check live here, not in kernel.cpp (compiled
// once per SIMD target), so that what reads and checks options links without the kernel.
const char* StepMethodName(StepMethod method) {
  return method == StepMethod::kDopri5 ? "dopri5" : "rk4";
}

namespace {

struct PeriodRecord {
  double theta, velocity, lo, hi;
};

class StrobeSource final : public LaneSource {
 public:
  StrobeSource(const std::vector<StrobeCell>& cells, const StrobeCellsOptions& o,
               std::vector<StrobeCellResult>* results)
      : cells_(cells), o_(o), results_(results) {
    history_ = static_cast<std::size_t>((o.exit_repeats + 1) * o.max_period);
  }

  bool Load(int lane, LaneStart* start) override {
    if (next_ >= cells_.size()) return false;
    if (lanes_.size() <= static_cast<std::size_t>(lane)) lanes_.resize(lane + 1);
    Lane& l = lanes_[lane];
    l.cell = next_++;
    l.periods = 0;
    l.ring.assign(history_, PeriodRecord{0, 0, 0, 0});
    l.lo = std::numeric_limits<double>::infinity();
    l.hi = -l.lo;
    StrobeCellResult& r = (*results_)[l.cell];
    r = StrobeCellResult{};
    r.strobe.reserve(static_cast<std::size_t>(o_.sample_periods));
    const StrobeCell& c = cells_[l.cell];
    *start = LaneStart{c.amplitude_1_a, c.amplitude_2_a, c.initial_state[0], c.initial_state[1]};
    if (!std::isfinite(c.initial_state[0]) || !std::isfinite(c.initial_state[1])) {
      // Not integrated: reported as diverged, and the lane takes the next cell.
      r.ok = false;
      return Load(lane, start);
    }
    return true;
  }

  bool AfterChunk(int lane, double th, double v, double lo, double hi) override {
    Lane& l = lanes_[lane];
    StrobeCellResult& r = (*results_)[l.cell];
    ++l.periods;
    r.periods_integrated = l.periods;
    if (!std::isfinite(th) || !std::isfinite(v) || !(std::abs(th) < o_.divergence_rad)) {
      r.ok = false;
      return true;
    }
    l.ring[Slot(l.periods)] = PeriodRecord{th, v, lo, hi};
    if (l.periods > o_.transient_periods) {
      r.strobe.push_back({th, v});
      l.lo = std::min(l.lo, lo);
      l.hi = std::max(l.hi, hi);
    }
    if (l.periods == o_.transient_periods + o_.sample_periods) {
      r.ok = true;
      r.amplitude_rad = 0.5 * (l.hi - l.lo);
      return true;
    }
    if (o_.early_exit) {
      if (const int n = RepeatingPeriod(l); n > 0) {
        Extend(l, n, &r);
        return true;
      }
    }
    return false;
  }

 private:
  struct Lane {
    std::size_t cell = 0;
    int periods = 0;                 // completed periods
    std::vector<PeriodRecord> ring;  // the last history_ periods, by Slot()
    double lo = 0, hi = 0;           // θ range over the window's periods so far
  };

  [[nodiscard]] std::size_t Slot(int period) const {
    return static_cast<std::size_t>(period) % history_;
  }

  // The smallest n whose last exit_repeats cycles each repeat the cycle before, or 0.
  [[nodiscard]] int RepeatingPeriod(const Lane& l) const {
    for (int n = 1; n <= o_.max_period; ++n) {
      const int span = o_.exit_repeats * n;
      if (l.periods < span + n) break;
      bool repeats = true;
      for (int i = 0; i < span && repeats; ++i) {
        const PeriodRecord& a = l.ring[Slot(l.periods - i)];
        const PeriodRecord& b = l.ring[Slot(l.periods - i - n)];
        const double d =
            std::hypot(a.theta - b.theta, o_.velocity_scale_s * (a.velocity - b.velocity));
        repeats = d < o_.exit_tolerance_rad;
      }
      if (repeats) return n;
    }
    return 0;
  }

  // Completes the window by repeating the last n periods.
  void Extend(const Lane& l, int n, StrobeCellResult* r) const {
    const int p = l.periods;
    double lo = l.lo, hi = l.hi;
    for (int i = 0; i < n; ++i) {
      lo = std::min(lo, l.ring[Slot(p - i)].lo);
      hi = std::max(hi, l.ring[Slot(p - i)].hi);
    }
    for (int q = static_cast<int>(r->strobe.size()) + 1; q <= o_.sample_periods; ++q) {
      const int period = o_.transient_periods + q;  // > p
      const int source = p - (((p - period) % n) + n) % n;
      const PeriodRecord& s = l.ring[Slot(source)];
      r->strobe.push_back({s.theta, s.velocity});
    }
    r->ok = true;
    r->amplitude_rad = 0.5 * (hi - lo);
    r->exit_period = n;
  }

  const std::vector<StrobeCell>& cells_;
  const StrobeCellsOptions& o_;
  std::vector<StrobeCellResult>* results_;
  std::size_t history_;
  std::size_t next_ = 0;
  std::vector<Lane> lanes_;
};

// The cells as swept lanes that all share one drive, for the adaptive kernel: a period of the
// swept kernel is a chunk of the table-driven one.
class SharedDriveLanes final : public SweptLaneSource {
 public:
  SharedDriveLanes(LaneSource* cells, double frequency_hz, double phase_rad)
      : cells_(cells), frequency_hz_(frequency_hz), phase_rad_(phase_rad) {}
  bool Load(int lane, SweptLaneStart* start) override {
    LaneStart s;
    if (!cells_->Load(lane, &s)) return false;
    *start = SweptLaneStart{s.amplitude_1, s.amplitude_2, frequency_hz_, phase_rad_, 0,
                            s.theta,       s.velocity};
    return true;
  }
  void OnExtremum(int, double, bool) override {}
  bool AfterPeriod(int lane, double theta, double velocity, double theta_min,
                   double theta_max) override {
    return cells_->AfterChunk(lane, theta, velocity, theta_min, theta_max);
  }

 private:
  LaneSource* cells_;
  double frequency_hz_, phase_rad_;
};

}  // namespace

std::vector<StrobeCellResult> RunStrobeCells(const KernelCoefficients& k, double frequency_hz,
                                             double phase_rad, const std::vector<StrobeCell>& cells,
                                             const StrobeCellsOptions& options,
                                             StepCounts* counts) {
  std::vector<StrobeCellResult> results(cells.size());
  StrobeSource source(cells, options, &results);
  if (options.method == StepMethod::kDopri5) {
    SharedDriveLanes lanes(&source, frequency_hz, phase_rad);
    if (options.scalar)
      RunSweptLanesAdaptiveScalar(k, options.control, &lanes, counts);
    else
      RunSweptLanesAdaptive(k, options.control, &lanes, counts);
    return results;
  }
  const int steps = StepsPerPeriod(frequency_hz, options);
  const ChunkPlan plan = ChunkPlan::Periodic(frequency_hz, phase_rad, steps);
  if (options.scalar)
    RunLanesScalar(k, plan, &source);
  else
    RunLanes(k, plan, &source);
  if (counts != nullptr) {
    for (const StrobeCellResult& r : results)
      counts->accepted += static_cast<double>(r.periods_integrated) * steps;
  }
  return results;
}

}  // namespace magpend
