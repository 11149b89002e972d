#include "core/analysis/lyapunov_data.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace magpend {

bool DataLyapunovOptions::IsValid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(horizon_s > 0) || !std::isfinite(horizon_s)) return fail("horizon_s must be > 0");
  if (!(exclusion_s >= 0) || !std::isfinite(exclusion_s)) return fail("exclusion_s must be >= 0");
  if (!(min_distance >= 0) || !std::isfinite(min_distance))
    return fail("min_distance must be >= 0");
  if (max_references < 10) return fail("max_references must be >= 10");
  if (!(fit_from >= 0 && fit_from < fit_to && fit_to <= 1))
    return fail("0 <= fit_from < fit_to <= 1 is violated");
  return true;
}

namespace {

double Distance(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t d = 0; d < a.size(); ++d) s += (a[d] - b[d]) * (a[d] - b[d]);
  return std::sqrt(s);
}

// Least-squares slope of y[k] against k over [from, to].
double Slope(const std::vector<double>& y, std::size_t from, std::size_t to) {
  const double n = static_cast<double>(to - from + 1);
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t k = from; k <= to; ++k) {
    const double x = static_cast<double>(k);
    sx += x, sy += y[k], sxx += x * x, sxy += x * y[k];
  }
  const double den = n * sxx - sx * sx;
  return den > 0 ? (n * sxy - sx * sy) / den : 0.0;
}

}  // namespace

DataLyapunovResult LyapunovFromSamples(const std::vector<std::vector<double>>& x, double dt_s,
                                       int phases, const DataLyapunovOptions& o) {
  DataLyapunovResult r;
  std::string why;
  if (!o.IsValid(&why)) return r.message = why, r;
  if (!(dt_s > 0) || !std::isfinite(dt_s)) return r.message = "dt_s must be > 0", r;
  if (phases < 1) return r.message = "phases must be >= 1", r;
  const auto K = static_cast<std::size_t>(std::llround(o.horizon_s / dt_s));
  const auto W = static_cast<std::size_t>(
      std::ceil((o.exclusion_s > 0 ? o.exclusion_s : o.horizon_s) / dt_s - 1e-9));
  if (K < 2) return r.message = "horizon_s must span at least 2 samples", r;
  if (x.size() < K + 10 * static_cast<std::size_t>(phases) + W)
    return r.message = "too few samples (" + std::to_string(x.size()) + ") for the horizon of " +
                       std::to_string(K) + " samples and the exclusion window",
           r;
  const std::size_t dim = x.front().size();
  for (const auto& v : x)
    if (v.size() != dim || dim == 0) return r.message = "samples of unequal or zero dimension", r;
  const std::size_t last = x.size() - K;  // references and neighbours start before it
  const std::size_t stride =
      std::max<std::size_t>(1, last / static_cast<std::size_t>(o.max_references));
  const auto P = static_cast<std::size_t>(phases);
  std::vector<double> sum(K + 1, 0.0);
  std::vector<int> count(K + 1, 0);
  for (std::size_t j = 0; j < last; j += stride) {
    std::size_t best = last;
    double dbest = std::numeric_limits<double>::infinity();
    for (std::size_t i = j % P; i < last; i += P) {
      if ((i > j ? i - j : j - i) < W) continue;
      const double d = Distance(x[i], x[j]);
      if (d < dbest) dbest = d, best = i;
    }
    if (best == last) continue;
    ++r.pairs;
    for (std::size_t k = 0; k <= K; ++k) {
      const double d = std::max(Distance(x[j + k], x[best + k]), o.min_distance);
      if (d > 0) sum[k] += std::log(d), ++count[k];
    }
  }
  if (r.pairs < 10) return r.message = "fewer than 10 neighbour pairs", r;
  std::vector<double> y(K + 1);
  for (std::size_t k = 0; k <= K; ++k) {
    y[k] = count[k] > 0 ? sum[k] / count[k] : (k > 0 ? y[k - 1] : 0.0);
    r.divergence.push_back({static_cast<double>(k) * dt_s, y[k]});
  }
  const double top = *std::max_element(y.begin(), y.end());
  r.rise = top - y[0];
  r.initial_distance = std::exp(y[0]);
  std::size_t from = 0, to = K;
  if (r.rise >= 1.0) {
    const std::size_t peak =
        static_cast<std::size_t>(std::max_element(y.begin(), y.end()) - y.begin());
    while (from < peak && y[from] < y[0] + o.fit_from * r.rise) ++from;
    to = from;
    while (to < peak && y[to] < y[0] + o.fit_to * r.rise) ++to;
    if (to < from + 2) to = std::min(K, from + 2);
  }
  r.exponent_per_s = Slope(y, from, to) / dt_s;
  r.fit_from_s = static_cast<double>(from) * dt_s;
  r.fit_to_s = static_cast<double>(to) * dt_s;
  r.ok = true;
  return r;
}

}  // namespace magpend
