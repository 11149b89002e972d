#include "core/analysis/basins.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <numbers>
#include <sstream>

#include "core/ensemble/distributed.hpp"
#include "core/ensemble/kernel.hpp"
#include "core/ensemble/tiles.hpp"
#include "core/io/progress.hpp"

namespace magpend {

double BasinOptions::CheckInterval() const {
  return method == StepMethod::kDopri5 ? check_interval_s : check_steps * step_s;
}

namespace {

// The wells of U between consecutive unstable equilibria, and the capture test.
class Wells {
 public:
  Wells(const Pendulum& p, Currents c, const EquilibriaResult& eq, std::vector<std::size_t>* stable)
      : p_(p), c_(c) {
    std::vector<double> stable_theta;
    for (std::size_t i = 0; i < eq.equilibria.size(); ++i) {
      const Equilibrium& e = eq.equilibria[i];
      if (e.stable) {
        stable->push_back(i);
        stable_theta.push_back(e.theta_rad);
      } else {
        tops_.push_back(e.theta_rad);
        barrier_.push_back(p.Potential(e.theta_rad, c));
      }
    }
    // Well w lies between tops_[w−1] and tops_[w]; it is usable for the exit when it holds
    // exactly one stable equilibrium (always, for non-degenerate equilibria).
    label_.assign(tops_.size() + 1, kBasinNone);
    std::vector<int> count(tops_.size() + 1, 0);
    for (std::size_t s = 0; s < stable_theta.size(); ++s) {
      const std::size_t w = WellOf(stable_theta[s]);
      ++count[w];
      label_[w] = static_cast<int>(s);
    }
    for (std::size_t w = 0; w < count.size(); ++w)
      if (count[w] != 1) label_[w] = kBasinNone;
  }

  // The label of a state that can no longer leave its well, or kBasinNone.
  [[nodiscard]] int Captured(double theta, double velocity) const {
    const std::size_t w = WellOf(theta);
    if (label_[w] == kBasinNone) return kBasinNone;
    double barrier = std::numeric_limits<double>::infinity();
    if (w > 0) barrier = std::min(barrier, barrier_[w - 1]);
    if (w < tops_.size()) barrier = std::min(barrier, barrier_[w]);
    return p_.Energy(theta, velocity, c_) < barrier ? label_[w] : kBasinNone;
  }

 private:
  [[nodiscard]] std::size_t WellOf(double theta) const {
    return static_cast<std::size_t>(std::upper_bound(tops_.begin(), tops_.end(), theta) -
                                    tops_.begin());
  }
  const Pendulum& p_;
  Currents c_;
  std::vector<double> tops_, barrier_;
  std::vector<int> label_;
};

struct CellStart {
  double theta, velocity;
};

class BasinSource final : public LaneSource {
 public:
  BasinSource(const std::vector<CellStart>& cells, const Wells& wells, const BasinOptions& o,
              Currents c, std::vector<int>* labels, std::vector<float>* times)
      : cells_(cells), wells_(wells), o_(o), c_(c), labels_(labels), times_(times) {
    max_chunks_ = static_cast<long>(std::ceil(o.max_time_s / o.CheckInterval() - 1e-9));
  }

  bool Load(int lane, LaneStart* start) override {
    if (lanes_.size() <= static_cast<std::size_t>(lane)) lanes_.resize(lane + 1);
    while (next_ < cells_.size()) {
      const std::size_t i = next_++;
      const CellStart& s = cells_[i];
      (*times_)[i] = 0.0f;
      if (!std::isfinite(s.theta) || !std::isfinite(s.velocity)) {
        (*labels_)[i] = kBasinDiverged;
        continue;
      }
      if (o_.energy_exit) {
        if (const int label = wells_.Captured(s.theta, s.velocity); label != kBasinNone) {
          (*labels_)[i] = label;
          continue;
        }
      }
      lanes_[lane] = {i, 0};
      *start = LaneStart{c_.i1_a, c_.i2_a, s.theta, s.velocity};
      return true;
    }
    return false;
  }

  bool AfterChunk(int lane, double th, double v, double, double) override {
    auto& [cell, chunks] = lanes_[lane];
    ++chunks;
    (*times_)[cell] = static_cast<float>(static_cast<double>(chunks) * o_.CheckInterval());
    if (!std::isfinite(th) || !std::isfinite(v) || !(std::abs(th) < 1e3)) {
      (*labels_)[cell] = kBasinDiverged;
      return true;
    }
    const bool last = chunks >= max_chunks_;
    if (o_.energy_exit || last) {
      const int label = wells_.Captured(th, v);
      if (label != kBasinNone || last) {
        (*labels_)[cell] = label;
        return true;
      }
    }
    return false;
  }

 private:
  const std::vector<CellStart>& cells_;
  const Wells& wells_;
  const BasinOptions& o_;
  Currents c_;
  std::vector<int>* labels_;
  std::vector<float>* times_;
  long max_chunks_ = 1;
  std::size_t next_ = 0;
  std::vector<std::pair<std::size_t, long>> lanes_;
};

// Labels of `cells` on the calling thread; adaptive step counts are added to *counts.
void RunCells(const KernelCoefficients& k, const Wells& wells, const BasinOptions& o, Currents c,
              const std::vector<CellStart>& cells, std::vector<int>* labels,
              std::vector<float>* times, StepCounts* counts = nullptr) {
  labels->assign(cells.size(), kBasinNone);
  times->assign(cells.size(), 0.0f);
  BasinSource source(cells, wells, o, c, labels, times);
  if (o.method == StepMethod::kDopri5) {
    if (o.scalar)
      RunLanesAdaptiveScalar(k, o.control, o.check_interval_s, &source, counts);
    else
      RunLanesAdaptive(k, o.control, o.check_interval_s, &source, counts);
    return;
  }
  const ChunkPlan plan = ChunkPlan::Constant(o.step_s, o.check_steps);
  if (o.scalar)
    RunLanesScalar(k, plan, &source);
  else
    RunLanes(k, plan, &source);
}

std::vector<double> Centres(double from, double to, int count) {
  std::vector<double> v(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) v[i] = from + (to - from) * (i + 0.5) / count;
  return v;
}

// True when I1 = I2, the grid is symmetric about the origin and so are the stable equilibria.
bool Symmetric(Currents c, const BasinOptions& o, const BasinResult& b) {
  if (c.i1_a != c.i2_a) return false;
  const double scale_t = std::max(1.0, std::abs(o.theta_max_rad));
  const double scale_v = std::max(1.0, std::abs(o.velocity_max_rad_per_s));
  if (std::abs(o.theta_min_rad + o.theta_max_rad) > 1e-12 * scale_t ||
      std::abs(o.velocity_min_rad_per_s + o.velocity_max_rad_per_s) > 1e-12 * scale_v)
    return false;
  const std::size_t n = b.stable.size();
  for (std::size_t l = 0; l < n; ++l) {
    const double a = b.equilibria.equilibria[b.stable[l]].theta_rad;
    const double m = b.equilibria.equilibria[b.stable[n - 1 - l]].theta_rad;
    if (std::abs(a + m) > 1e-9) return false;
  }
  return true;
}

}  // namespace

BasinResult ComputeBasins(const Pendulum& pendulum, const BasinOptions& o) {
  std::string why;
  if (!o.IsValid(&why)) throw std::invalid_argument("invalid BasinOptions: " + why);
  if (!pendulum.drive().IsConstant())
    throw std::invalid_argument("basins need constant currents (a constant drive)");
  const Currents c = pendulum.drive().At(0.0);
  BasinResult b;
  b.thetas_rad = Centres(o.theta_min_rad, o.theta_max_rad, o.theta_count);
  b.velocities_rad_per_s =
      Centres(o.velocity_min_rad_per_s, o.velocity_max_rad_per_s, o.velocity_count);
  b.equilibria = FindEquilibria(pendulum, c, o.equilibria);
  if (!b.equilibria.ok) throw std::invalid_argument("equilibria: " + b.equilibria.message);
  const Wells wells(pendulum, c, b.equilibria, &b.stable);
  const KernelCoefficients k = KernelCoefficientsFor(pendulum);
  b.threads = TileThreads(o.threads);
  b.target = o.scalar ? "scalar (std::)" : EnsembleTarget();
  b.lanes = o.scalar ? 1 : EnsembleLanes();

  const std::size_t nt = b.thetas_rad.size(), nv = b.velocities_rad_per_s.size();
  b.labels.assign(nt * nv, kBasinNone);
  b.capture_time_s.assign(nt * nv, 0.0f);
  const auto start = std::chrono::steady_clock::now();
  {
    std::unique_ptr<Progress> bar;
    if (!o.progress_label.empty())
      bar = std::make_unique<Progress>(o.progress_label, nt * nv, "cells");
    b.mirrored = o.use_symmetry && Symmetric(c, o, b);
    // With the mirror symmetry only the rows θ̇0 < 0 (and a middle row) are integrated.
    const std::size_t rows = b.mirrored ? (nv + 1) / 2 : nv;
    std::vector<double> accepted(rows, 0.0), rejected(rows, 0.0);  // per row (stores run at once)
    // Rows may run in other processes (MPI): each travels back as its labels and times.
    RunDistributedTiles(
        rows, o.threads,
        [&](std::size_t vi, TileBuffer* result) {
          std::vector<CellStart> cells(nt);
          for (std::size_t ti = 0; ti < nt; ++ti)
            cells[ti] = {b.thetas_rad[ti], b.velocities_rad_per_s[vi]};
          std::vector<int> labels;
          std::vector<float> times;
          StepCounts counts;
          RunCells(k, wells, o, c, cells, &labels, &times, &counts);
          result->PutVector(labels);
          result->PutVector(times);
          result->Put<double>(counts.accepted);
          result->Put<double>(counts.rejected);
        },
        [&](std::size_t vi, TileBuffer* result) {
          const auto labels = result->GetVector<int>();
          const auto times = result->GetVector<float>();
          accepted[vi] = result->Get<double>();
          rejected[vi] = result->Get<double>();
          std::copy(labels.begin(), labels.end(), b.labels.begin() + static_cast<long>(vi * nt));
          std::copy(times.begin(), times.end(),
                    b.capture_time_s.begin() + static_cast<long>(vi * nt));
          if (bar) bar->Add(b.mirrored && vi != nv - 1 - vi ? 2 * nt : nt);
        });
    for (std::size_t vi = 0; vi < rows; ++vi) {
      b.accepted_steps += accepted[vi];
      b.rejected_steps += rejected[vi];
    }
    if (b.mirrored) {
      // (θ, θ̇) → (−θ, −θ̇) maps the system onto itself and stable equilibrium l onto S − 1 − l.
      const int last = static_cast<int>(b.stable.size()) - 1;
      for (std::size_t vi = nv - rows; vi < nv; ++vi) {
        for (std::size_t ti = 0; ti < nt; ++ti) {
          const std::size_t from = (nv - 1 - vi) * nt + (nt - 1 - ti), to = vi * nt + ti;
          if (vi == nv - 1 - vi && ti <= nt - 1 - ti) continue;  // middle row: computed half
          const int l = b.labels[from];
          b.labels[to] = l >= 0 ? last - l : l;
          b.capture_time_s[to] = b.capture_time_s[from];
        }
      }
    }
  }
  b.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  b.fractions.assign(b.stable.size(), 0.0);
  double instant = 0, time_sum = 0;
  for (std::size_t i = 0; i < b.labels.size(); ++i) {
    const int l = b.labels[i];
    if (l >= 0) b.fractions[static_cast<std::size_t>(l)] += 1;
    b.none_fraction += l == kBasinNone;
    b.diverged_fraction += l == kBasinDiverged;
    instant += b.capture_time_s[i] == 0.0f;
    time_sum += b.capture_time_s[i];
  }
  const double n = static_cast<double>(b.labels.size());
  for (double& f : b.fractions) f /= n;
  b.none_fraction /= n;
  b.diverged_fraction /= n;
  b.instant_fraction = instant / n;
  b.mean_capture_time_s = time_sum / n;

  std::uint64_t state = o.seed;
  if (o.exit_check_sample > 0) {
    // The exit's effect: the same cells integrated for the whole time limit.
    const auto chosen =
        ChooseIndices(b.labels.size(), static_cast<std::size_t>(o.exit_check_sample), &state);
    BasinOptions off = o;
    off.energy_exit = false;
    std::vector<CellStart> cells;
    for (std::size_t i : chosen)
      cells.push_back({b.thetas_rad[i % nt], b.velocities_rad_per_s[i / nt]});
    std::vector<int> labels;
    std::vector<float> times;
    RunCells(k, wells, off, c, cells, &labels, &times);
    b.exit_check_compared = static_cast<int>(chosen.size());
    for (std::size_t j = 0; j < chosen.size(); ++j)
      b.exit_check_agree += labels[j] == b.labels[chosen[j]];
  }
  if (o.reference_sample > 0) {
    const auto ref_start = std::chrono::steady_clock::now();
    const auto chosen =
        ChooseIndices(b.labels.size(), static_cast<std::size_t>(o.reference_sample), &state);
    std::vector<int> ref(chosen.size(), kBasinNone);
    RunDistributedTiles(
        chosen.size(), o.threads,
        [&](std::size_t j, TileBuffer* result) {
          const std::size_t i = chosen[j];
          TrajectoryRequest req;
          req.y0 = {b.thetas_rad[i % nt], b.velocities_rad_per_s[i / nt]};
          req.t_end = o.reference_time_s;
          const TrajectoryResult tr = Integrate(pendulum, req, o.reference_solver);
          result->Put<int>(tr.ok() && tr.y_final.size() == 2
                               ? wells.Captured(tr.y_final[0], tr.y_final[1])
                               : kBasinDiverged);
        },
        [&](std::size_t j, TileBuffer* result) { ref[j] = result->Get<int>(); });
    b.reference_compared = static_cast<int>(chosen.size());
    for (std::size_t j = 0; j < chosen.size(); ++j)
      b.reference_agree += ref[j] == b.labels[chosen[j]];
    b.reference_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - ref_start).count();
  }
  return b;
}

EquilibriumBasin BasinOf(const BasinResult& b, std::size_t i) {
  EquilibriumBasin e;
  e.fraction = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t l = 0; l < b.stable.size(); ++l)
    if (b.stable[l] == i) {
      e.label = static_cast<int>(l);
      e.fraction = b.fractions[l];
    }
  return e;
}

}  // namespace magpend
