#include "core/analysis/period_map.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <mutex>
#include <numbers>
#include <sstream>

#include "core/ensemble/distributed.hpp"
#include "core/ensemble/tiles.hpp"
#include "core/io/progress.hpp"

namespace magpend {

namespace {

std::vector<double> Linear(double from, double to, int count) {
  std::vector<double> v(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) v[i] = from + (to - from) * i / (count - 1);
  return v;
}

// Cells of the sample grouped by frequency row, so each group shares one kernel run.
struct Sample {
  std::vector<std::size_t> rows;                  // frequency indices
  std::vector<std::vector<std::size_t>> columns;  // amplitude indices per row
  [[nodiscard]] std::size_t size() const {
    std::size_t n = 0;
    for (const auto& c : columns) n += c.size();
    return n;
  }
};

Sample DrawSample(std::size_t nf, std::size_t na, int cells, std::uint64_t* rng) {
  Sample s;
  if (cells <= 0) return s;
  constexpr std::size_t kPerRow = 8;
  const std::size_t rows = std::min(nf, (static_cast<std::size_t>(cells) + kPerRow - 1) / kPerRow);
  s.rows = ChooseIndices(nf, rows, rng);
  std::size_t left = static_cast<std::size_t>(cells);
  for (std::size_t r = 0; r < s.rows.size(); ++r) {
    const std::size_t here = std::min({kPerRow, left, na});
    s.columns.push_back(ChooseIndices(na, here, rng));
    left -= here;
  }
  return s;
}

struct CellOutcome {
  int code = kPeriodFailed;
  double amplitude = 0.0, closure = 0.0;
  int periods = 0, exit_period = 0;
  std::array<double, 2> last = {0.0, 0.0};
};

// One frequency row's chosen cells through the kernel, classified.
std::vector<CellOutcome> RunRow(const KernelCoefficients& k, double f, double phase,
                                const std::vector<double>& amplitudes,
                                std::array<double, 2> initial_state,
                                const StrobeCellsOptions& engine, const StrobeOptions& classify) {
  std::vector<StrobeCell> cells;
  cells.reserve(amplitudes.size());
  for (double a : amplitudes) cells.push_back(StrobeCell{a, a, initial_state});
  const std::vector<StrobeCellResult> runs = RunStrobeCells(k, f, phase, cells, engine);
  std::vector<CellOutcome> out(cells.size());
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const StrobeCellResult& r = runs[i];
    CellOutcome& o = out[i];
    o.periods = r.periods_integrated;
    o.exit_period = r.exit_period;
    if (!r.ok) continue;
    o.code = ClassifyStrobe(r.strobe, r.amplitude_rad, classify, &o.closure);
    o.amplitude = r.amplitude_rad;
    o.last = r.strobe.back();
  }
  return out;
}

}  // namespace

PeriodMapResult ComputePeriodMap(const Pendulum& pendulum, double phase_rad,
                                 const PeriodMapOptions& o) {
  std::string why;
  if (!o.IsValid(&why)) throw std::invalid_argument("invalid PeriodMapOptions: " + why);
  PeriodMapResult m;
  m.frequencies_hz = Linear(o.frequency_from_hz, o.frequency_to_hz, o.frequency_count);
  m.amplitudes_a = Linear(o.amplitude_from_a, o.amplitude_to_a, o.amplitude_count);
  const std::size_t nf = m.frequencies_hz.size(), na = m.amplitudes_a.size();
  const std::size_t cells = nf * na;
  m.codes.assign(cells, kPeriodFailed);
  m.amplitude_rad.assign(cells, 0.0);
  m.closure_rad.assign(cells, 0.0);
  m.periods_integrated.assign(cells, 0);
  m.exit_period.assign(cells, 0);
  std::vector<std::array<double, 2>> last(cells, {0.0, 0.0});
  m.threads = TileThreads(o.threads);
  m.method = StepMethodName(o.engine.method);
  m.target = o.engine.scalar ? "scalar (std::)" : EnsembleTarget();
  m.lanes = o.engine.scalar ? 1 : EnsembleLanes();
  const KernelCoefficients k = KernelCoefficientsFor(pendulum);

  // Tiles: one frequency and up to tile_cells amplitudes; low frequencies (more steps per
  // period) first, so the longest tiles do not finish last.
  struct Tile {
    std::size_t fi, a0, a1;
  };
  std::vector<Tile> tiles;
  for (std::size_t fi = 0; fi < nf; ++fi)
    for (std::size_t a0 = 0; a0 < na; a0 += static_cast<std::size_t>(o.tile_cells))
      tiles.push_back({fi, a0, std::min(na, a0 + static_cast<std::size_t>(o.tile_cells))});

  const auto start = std::chrono::steady_clock::now();
  {
    std::unique_ptr<Progress> bar;
    if (!o.progress_label.empty())
      bar = std::make_unique<Progress>(o.progress_label, cells, "cells");
    // Tiles may run in other processes (MPI): each travels back as its cells' outcomes.
    RunDistributedTiles(
        tiles.size(), o.threads,
        [&](std::size_t t, TileBuffer* result) {
          const Tile& tile = tiles[t];
          const std::vector<double> amps(m.amplitudes_a.begin() + static_cast<long>(tile.a0),
                                         m.amplitudes_a.begin() + static_cast<long>(tile.a1));
          result->PutVector(RunRow(k, m.frequencies_hz[tile.fi], phase_rad, amps, o.initial_state,
                                   o.engine, o.classify));
        },
        [&](std::size_t t, TileBuffer* result) {
          const Tile& tile = tiles[t];
          const auto out = result->GetVector<CellOutcome>();
          for (std::size_t i = 0; i < out.size(); ++i) {
            const std::size_t c = m.Index(tile.fi, tile.a0 + i);
            m.codes[c] = out[i].code;
            m.amplitude_rad[c] = out[i].amplitude;
            m.closure_rad[c] = out[i].closure;
            m.periods_integrated[c] = out[i].periods;
            m.exit_period[c] = out[i].exit_period;
            last[c] = out[i].last;
          }
          if (bar) bar->Add(out.size());
        });
  }
  m.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // The attractor map: the cells still unclassified go on to settle_cap_periods, row by row.
  if (o.settle_cap_periods > 0) {
    const auto settle_start = std::chrono::steady_clock::now();
    m.settled_codes = m.codes;
    m.settled_periods = m.periods_integrated;
    std::vector<std::pair<std::size_t, std::vector<std::size_t>>> rows;
    for (std::size_t fi = 0; fi < nf; ++fi) {
      std::vector<std::size_t> cols;
      for (std::size_t ai = 0; ai < na; ++ai)
        if (m.codes[m.Index(fi, ai)] == kPeriodChaotic) cols.push_back(ai);
      m.settle_candidates += static_cast<int>(cols.size());
      if (!cols.empty()) rows.emplace_back(fi, std::move(cols));
    }
    StrobeCellsOptions longer = o.engine;
    longer.transient_periods = o.settle_cap_periods;
    RunDistributedTiles(
        rows.size(), o.threads,
        [&](std::size_t t, TileBuffer* result) {
          std::vector<double> amps;
          for (std::size_t ai : rows[t].second) amps.push_back(m.amplitudes_a[ai]);
          result->PutVector(RunRow(k, m.frequencies_hz[rows[t].first], phase_rad, amps,
                                   o.initial_state, longer, o.classify));
        },
        [&](std::size_t t, TileBuffer* result) {
          const auto out = result->GetVector<CellOutcome>();
          for (std::size_t i = 0; i < out.size(); ++i) {
            const std::size_t c = m.Index(rows[t].first, rows[t].second[i]);
            m.settled_codes[c] = out[i].code;
            m.settled_periods[c] = out[i].periods;
            m.settled_late += out[i].code != kPeriodChaotic;
          }
        });
    m.settle_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - settle_start).count();
  }

  std::uint64_t rng = o.seed;
  // Sensitivity: the sample rerun under each variant (classification tolerance ×10 reclassifies
  // the variant-free rerun, since it changes no trajectory).
  const Sample sample = DrawSample(nf, na, o.sensitivity_sample, &rng);
  if (sample.size() > 0) {
    struct Variant {
      std::string name;
      StrobeCellsOptions engine;
      StrobeOptions classify;
      std::array<double, 2> initial_state;
    };
    std::vector<Variant> variants;
    const auto add = [&](std::string name) {
      variants.push_back({std::move(name), o.engine, o.classify, o.initial_state});
      return &variants.back();
    };
    add("transient x2")->engine.transient_periods = 2 * o.engine.transient_periods;
    add("classification tolerance x10")->classify.tolerance_rad = 10 * o.classify.tolerance_rad;
    if (o.engine.method == StepMethod::kDopri5) {
      // The adaptive engine's counterpart of a halved step: tolerances a tenth (steps about
      // 10^(1/5) = 1.6 times shorter) and the step bound halved.
      Variant* v = add("tolerance /10");
      v->engine.control.rtol = 0.1 * o.engine.control.rtol;
      v->engine.control.atol = 0.1 * o.engine.control.atol;
      v->engine.control.max_step_s = 0.5 * o.engine.control.max_step_s;
    } else {
      Variant* v = add("step halved");
      v->engine.steps_per_period = 2 * o.engine.steps_per_period;
      v->engine.max_step_s = 0.5 * o.engine.max_step_s;
    }
    add("another initial state")->initial_state = o.shifted_initial_state;
    add("early exit off")->engine.early_exit = false;
    std::vector<SensitivityVariant> results(variants.size());
    std::mutex mutex;
    RunDistributedTiles(
        variants.size() * sample.rows.size(), o.threads,
        [&](std::size_t t, TileBuffer* result) {
          const std::size_t vi = t / sample.rows.size(), ri = t % sample.rows.size();
          const Variant& v = variants[vi];
          const std::size_t fi = sample.rows[ri];
          std::vector<double> amps;
          for (std::size_t ai : sample.columns[ri]) amps.push_back(m.amplitudes_a[ai]);
          const auto out = RunRow(k, m.frequencies_hz[fi], phase_rad, amps, v.initial_state,
                                  v.engine, v.classify);
          int kept = 0;
          for (std::size_t i = 0; i < out.size(); ++i)
            kept += out[i].code == m.codes[m.Index(fi, sample.columns[ri][i])];
          result->Put(static_cast<int>(out.size()));
          result->Put(kept);
        },
        [&](std::size_t t, TileBuffer* result) {
          const std::size_t vi = t / sample.rows.size();
          const int compared = result->Get<int>(), kept = result->Get<int>();
          std::lock_guard lock(mutex);
          results[vi].compared += compared;
          results[vi].kept += kept;
        });
    for (std::size_t vi = 0; vi < variants.size(); ++vi) results[vi].name = variants[vi].name;
    m.sensitivity = std::move(results);
  }

  // Reference: SUNDIALS from the same initial state, and the closure of periodic cycles.
  if (o.reference_sample > 0) {
    const auto ref_start = std::chrono::steady_clock::now();
    const std::vector<std::size_t> chosen =
        ChooseIndices(cells, static_cast<std::size_t>(o.reference_sample), &rng);
    m.reference_cells = chosen;
    m.reference_codes.assign(chosen.size(), kPeriodFailed);
    std::vector<double> closure(chosen.size(), -1.0);
    StrobeOptions so = o.classify;
    so.transient_periods = o.engine.transient_periods;
    so.sample_periods = o.engine.sample_periods;
    so.samples_per_period = 0;
    so.solver = o.reference_solver;
    RunDistributedTiles(
        chosen.size(), o.threads,
        [&](std::size_t t, TileBuffer* result) {
          const std::size_t c = chosen[t];
          const double f = m.frequencies_hz[c / na], a = m.amplitudes_a[c % na];
          const Pendulum p(pendulum.kind(), pendulum.parameters(),
                           std::make_shared<SineDrive>(a, a, f, phase_rad));
          const StrobeResult r = Stroboscope(p, 1.0 / f, 0.0, o.initial_state, so);
          result->Put<int>(r.ok ? r.period_code : kPeriodFailed);
          double closed = -1.0;
          const int n = m.codes[c];
          if (n >= 1 && n <= 10) {
            // The map's cycle under the reference: n periods from its last strobe point. A strobe
            // time is a whole number of periods, where the drive's phase is that of t = 0.
            TrajectoryRequest req;
            req.y0 = {last[c][0], last[c][1]};
            req.t_end = n / f;
            const TrajectoryResult tr = Integrate(p, req, o.reference_solver);
            if (tr.ok() && tr.y_final.size() == 2)
              closed = std::hypot(tr.y_final[0] - last[c][0],
                                  o.classify.velocity_scale_s * (tr.y_final[1] - last[c][1]));
            else
              closed = std::numeric_limits<double>::infinity();
          }
          result->Put(closed);
        },
        [&](std::size_t t, TileBuffer* result) {
          m.reference_codes[t] = result->Get<int>();
          closure[t] = result->Get<double>();
        });
    for (std::size_t t = 0; t < chosen.size(); ++t) {
      ++m.reference_compared;
      m.reference_same_class += m.reference_codes[t] == m.codes[chosen[t]];
      if (closure[t] >= 0) {
        ++m.reference_closures;
        m.reference_closed += closure[t] < o.classify.tolerance_rad;
        m.reference_max_closure_rad = std::max(m.reference_max_closure_rad, closure[t]);
      }
    }
    m.reference_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - ref_start).count();
  }
  return m;
}

namespace {

std::string VerdictFromShare(double share, double holds, double partly) {
  if (share >= holds) return "holds";
  if (share >= partly) return "partly";
  return "does not hold";
}

}  // namespace

PeriodMapResult AttractorMap(const PeriodMapResult& m) {
  PeriodMapResult a = m;
  if (!m.settled_codes.empty()) a.codes = m.settled_codes;
  return a;
}

std::vector<Claim> MapClaimsAt(const PeriodMapResult& m, double phase_rad, double small_a,
                               double split_hz) {
  const bool in_phase = std::abs(std::remainder(phase_rad, 2 * std::numbers::pi)) < 1e-9;
  const bool out_of_phase =
      std::abs(std::remainder(phase_rad - std::numbers::pi, 2 * std::numbers::pi)) < 1e-9;
  std::vector<Claim> claims;
  if (in_phase) claims.push_back(NoOscillationClaim(m, small_a));
  if (out_of_phase) claims.push_back(PeriodOneClaim(m, small_a));
  claims.push_back(SensitivityClaim(m, split_hz));
  return claims;
}

nlohmann::json ClassShares(const std::vector<int>& codes) {
  int counts[13] = {0};
  for (int c : codes) ++counts[std::clamp(c, -1, 11) + 1];
  nlohmann::json shares = nlohmann::json::object();
  for (int code = -1; code <= 11; ++code)
    if (counts[code + 1] > 0)
      shares[std::to_string(code)] = counts[code + 1] / static_cast<double>(codes.size());
  return shares;
}

Claim NoOscillationClaim(const PeriodMapResult& m, double small_a) {
  Claim c;
  c.number = 5;
  int cells = 0, still = 0, total_still = 0;
  const std::size_t na = m.amplitudes_a.size();
  for (std::size_t i = 0; i < m.codes.size(); ++i) {
    total_still += m.codes[i] == kPeriodStill;
    const double a = m.amplitudes_a[i % na];
    if (a > 0 && a <= small_a) {
      ++cells;
      still += m.codes[i] == kPeriodStill;
    }
  }
  const double share = cells > 0 ? double(still) / cells : 0.0;
  c.verdict = cells > 0 ? VerdictFromShare(share, 0.9, 0.5) : "not computed";
  c.evidence = {{"small_amplitude_a", small_a},
                {"small_amplitude_cells", cells},
                {"small_amplitude_no_oscillation_share", share},
                {"no_oscillation_share", double(total_still) / m.codes.size()},
                {"rule",
                 "holds when >= 90% of cells with 0 < Im <= small_amplitude_a are code 0, "
                 "partly when >= 50%"}};
  return c;
}

Claim PeriodOneClaim(const PeriodMapResult& m, double small_a) {
  Claim c;
  c.number = 6;
  const std::size_t na = m.amplitudes_a.size();
  int cells = 0, p1 = 0, rows_all_p1 = 0, rows = 0;
  nlohmann::json not_p1 = nlohmann::json::array();
  for (std::size_t fi = 0; fi < m.frequencies_hz.size(); ++fi) {
    bool all = true, any = false;
    for (std::size_t ai = 0; ai < na; ++ai) {
      const double a = m.amplitudes_a[ai];
      if (!(a > 0 && a <= small_a)) continue;
      any = true;
      ++cells;
      const bool is_p1 = m.codes[m.Index(fi, ai)] == 1;
      p1 += is_p1;
      all = all && is_p1;
    }
    if (!any) continue;
    ++rows;
    rows_all_p1 += all;
    if (!all && not_p1.size() < 20) not_p1.push_back(m.frequencies_hz[fi]);
  }
  const double row_share = rows > 0 ? double(rows_all_p1) / rows : 0.0;
  const double cell_share = cells > 0 ? double(p1) / cells : 0.0;
  c.verdict = rows == 0           ? "not computed"
              : row_share >= 0.95 ? "holds"
              : cell_share >= 0.5 ? "partly"
                                  : "does not hold";
  c.evidence = {{"small_amplitude_a", small_a},
                {"small_amplitude_cells", cells},
                {"period_1_share", cell_share},
                {"frequencies_all_period_1_share", row_share},
                {"frequencies_not_all_period_1_hz_first_20", not_p1},
                {"rule",
                 "holds when at >= 95% of frequencies every cell with 0 < Im <= "
                 "small_amplitude_a is period 1; partly when >= 50% of those cells are"}};
  return c;
}

Claim SensitivityClaim(const PeriodMapResult& m, double split_hz) {
  Claim c;
  c.number = 7;
  const std::size_t nf = m.frequencies_hz.size(), na = m.amplitudes_a.size();
  long pairs[2] = {0, 0}, changes[2] = {0, 0};  // [0] below or at split, [1] above
  for (std::size_t fi = 0; fi < nf; ++fi) {
    for (std::size_t ai = 0; ai < na; ++ai) {
      const int code = m.codes[m.Index(fi, ai)];
      const int side = m.frequencies_hz[fi] > split_hz ? 1 : 0;
      if (ai + 1 < na) {
        ++pairs[side];
        changes[side] += code != m.codes[m.Index(fi, ai + 1)];
      }
      if (fi + 1 < nf && (m.frequencies_hz[fi + 1] > split_hz ? 1 : 0) == side) {
        ++pairs[side];
        changes[side] += code != m.codes[m.Index(fi + 1, ai)];
      }
    }
  }
  const double below = pairs[0] > 0 ? double(changes[0]) / pairs[0] : 0.0;
  const double above = pairs[1] > 0 ? double(changes[1]) / pairs[1] : 0.0;
  const double ratio = below > 0 ? above / below : (above > 0 ? INFINITY : 1.0);
  c.verdict = pairs[0] == 0 || pairs[1] == 0 ? "not computed"
              : ratio >= 1.5                 ? "holds"
              : ratio > 1.0                  ? "partly"
                                             : "does not hold";
  c.evidence = {{"split_hz", split_hz},
                {"neighbour_change_rate_above", above},
                {"neighbour_change_rate_below", below},
                {"ratio", std::isfinite(ratio) ? nlohmann::json(ratio) : nlohmann::json("inf")},
                {"rule",
                 "share of neighbouring cells (in f or Im) with different classes above "
                 "split_hz against below it: holds at a ratio >= 1.5, partly above 1"}};
  return c;
}

Claim NoOscillationGrowsClaim(const NoOscillationView& smaller, const NoOscillationView& larger) {
  Claim c;
  c.number = 5;
  const double s_share = smaller.no_oscillation_share;
  const double l_share = larger.no_oscillation_share;
  const double s_small = smaller.small_amplitude_no_oscillation_share;
  const double l_small = larger.small_amplitude_no_oscillation_share;
  // A share that is not defined (NaN) decides nothing.
  if (!(s_share >= 0 && l_share >= 0 && s_small >= 0 && l_small >= 0)) return c;
  const bool none_at_small = s_small >= 0.9 && l_small >= 0.9;
  const bool grows = l_share > s_share;
  c.verdict = none_at_small && grows     ? "holds"
              : (none_at_small || grows) ? "partly"
                                         : "does not hold";
  c.evidence = {{"alpha_smaller_rad", smaller.alpha_rad},
                {"alpha_larger_rad", larger.alpha_rad},
                {"no_oscillation_share_smaller_alpha", s_share},
                {"no_oscillation_share_larger_alpha", l_share},
                {"small_amplitude_no_oscillation_share_smaller_alpha", s_small},
                {"small_amplitude_no_oscillation_share_larger_alpha", l_small},
                {"rule",
                 "holds when both maps have >= 90% code 0 at small Im and the share of "
                 "code-0 cells is larger at the larger α; partly when one of the two"}};
  return c;
}

}  // namespace magpend
