#include "core/analysis/basin_structure.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <set>

namespace magpend {
namespace {

// Student's t at 97.5 % for `dof` degrees of freedom.
double StudentT975(int dof) {
  static constexpr double kT[] = {12.706, 4.303, 3.182, 2.776, 2.571,
                                  2.447,  2.365, 2.306, 2.262, 2.228};
  if (dof >= 1 && dof <= 10) return kT[dof - 1];
  return 1.96 + 2.4 / dof;
}

// Whether cell (ix, iy) has a 4-neighbour of another class.
template <class Class>
bool OnBoundary(int ix, int iy, int nx, int ny, const Class& cls) {
  const auto c = cls(ix, iy);
  return (ix > 0 && cls(ix - 1, iy) != c) || (ix + 1 < nx && cls(ix + 1, iy) != c) ||
         (iy > 0 && cls(ix, iy - 1) != c) || (iy + 1 < ny && cls(ix, iy + 1) != c);
}

// Chebyshev distance (cells) of every cell to the nearest cell of `set`; max int where empty.
std::vector<int> DistanceTo(const std::vector<char>& set, int nx, int ny) {
  std::vector<int> d(set.size(), std::numeric_limits<int>::max());
  std::deque<int> queue;
  for (std::size_t k = 0; k < set.size(); ++k)
    if (set[k]) d[k] = 0, queue.push_back(static_cast<int>(k));
  while (!queue.empty()) {
    const int k = queue.front();
    queue.pop_front();
    const int x = k % nx, y = k / nx;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int xx = x + dx, yy = y + dy;
        if (xx < 0 || yy < 0 || xx >= nx || yy >= ny) continue;
        const int kk = yy * nx + xx;
        if (d[kk] > d[k] + 1) d[kk] = d[k] + 1, queue.push_back(kk);
      }
  }
  return d;
}

void Entropies(const std::vector<int>& labels, int nx, int ny, int box, BasinStructure* s) {
  double sum = 0.0, boundary_sum = 0.0;
  for (int by = 0; by + box <= ny; by += box)
    for (int bx = 0; bx + box <= nx; bx += box) {
      std::map<int, int> counts;
      for (int y = by; y < by + box; ++y)
        for (int x = bx; x < bx + box; ++x) ++counts[labels[std::size_t(y) * nx + x]];
      double h = 0.0;
      for (const auto& [label, n] : counts) {
        const double p = static_cast<double>(n) / (box * box);
        h -= p * std::log(p);
      }
      ++s->boxes;
      sum += h;
      if (counts.size() > 1) ++s->boundary_boxes, boundary_sum += h;
    }
  s->entropy = s->boxes > 0 ? sum / s->boxes : 0.0;
  s->boundary_entropy = s->boundary_boxes > 0 ? boundary_sum / s->boundary_boxes : 0.0;
  s->fractal_by_log2 = s->boundary_entropy > std::log(2.0);
}

// The min and max of (lo_in, hi_in) over a window of ±eps cells along x (or along y), cut at
// the grid's edge.
void SlideMinMax(const std::vector<int>& lo_in, const std::vector<int>& hi_in, int nx, int ny,
                 int eps, bool along_x, std::vector<int>* lo, std::vector<int>* hi) {
  lo->resize(lo_in.size());
  hi->resize(hi_in.size());
  const int n = along_x ? nx : ny;
  for (int y = 0; y < ny; ++y)
    for (int x = 0; x < nx; ++x) {
      const int at = along_x ? x : y;
      int a = std::numeric_limits<int>::max(), b = std::numeric_limits<int>::min();
      for (int w = std::max(0, at - eps); w <= std::min(n - 1, at + eps); ++w) {
        const std::size_t k = along_x ? std::size_t(y) * nx + w : std::size_t(w) * nx + x;
        a = std::min(a, lo_in[k]);
        b = std::max(b, hi_in[k]);
      }
      (*lo)[std::size_t(y) * nx + x] = a;
      (*hi)[std::size_t(y) * nx + x] = b;
    }
}

// The share of cells whose (2ε+1)² neighbourhood holds another label (window min ≠ max).
double UncertainShare(const std::vector<int>& labels, int nx, int ny, int eps) {
  std::vector<int> row_lo, row_hi, lo, hi;
  SlideMinMax(labels, labels, nx, ny, eps, true, &row_lo, &row_hi);
  SlideMinMax(row_lo, row_hi, nx, ny, eps, false, &lo, &hi);
  long uncertain = 0;
  for (std::size_t k = 0; k < labels.size(); ++k) uncertain += lo[k] != hi[k];
  return static_cast<double>(uncertain) / labels.size();
}

void UncertaintyExponent(const std::vector<int>& labels, int nx, int ny, int max_eps,
                         BasinStructure* s) {
  std::vector<double> x, y;
  for (int eps = 1; eps <= max_eps; ++eps) {
    const double f = UncertainShare(labels, nx, ny, eps);
    s->epsilons.push_back(eps);
    s->uncertain.push_back(f);
    if (f > 0 && f < 1) x.push_back(std::log(eps)), y.push_back(std::log(f));
  }
  const auto n = static_cast<double>(x.size());
  if (x.size() < 3) return;
  double mx = 0, my = 0;
  for (std::size_t k = 0; k < x.size(); ++k) mx += x[k] / n, my += y[k] / n;
  double sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < x.size(); ++k)
    sxx += (x[k] - mx) * (x[k] - mx), sxy += (x[k] - mx) * (y[k] - my);
  s->alpha = sxy / sxx;
  double ss = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double r = y[k] - (my + s->alpha * (x[k] - mx));
    ss += r * r;
  }
  const double se = std::sqrt(ss / (n - 2) / sxx);
  const double t = StudentT975(static_cast<int>(x.size()) - 2);
  s->alpha_lo = s->alpha - t * se;
  s->alpha_hi = s->alpha + t * se;
  s->dimension = 2.0 - s->alpha;
}

// The largest Hausdorff distance between the whole boundary and the boundary of one basin
// against all the others merged.
double WadaDistance(const std::vector<int>& labels, int nx, int ny, const std::set<int>& basins) {
  std::vector<char> whole(labels.size(), 0);
  const auto label = [&](int x, int y) { return labels[std::size_t(y) * nx + x]; };
  for (int y = 0; y < ny; ++y)
    for (int x = 0; x < nx; ++x) whole[std::size_t(y) * nx + x] = OnBoundary(x, y, nx, ny, label);
  double worst = 0.0;
  for (const int j : basins) {
    std::vector<char> merged(labels.size(), 0);
    const auto is_j = [&](int x, int y) { return label(x, y) == j; };
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) merged[std::size_t(y) * nx + x] = OnBoundary(x, y, nx, ny, is_j);
    // The merged boundary lies on the whole one; the distance is how far the whole one strays.
    const std::vector<int> d = DistanceTo(merged, nx, ny);
    for (std::size_t k = 0; k < whole.size(); ++k)
      if (whole[k]) worst = std::max(worst, static_cast<double>(d[k]));
  }
  return worst;
}

}  // namespace

bool BasinStructureOptions::IsValid(std::string* why) const {
  if (box < 2) return *why = "box must be >= 2 cells", false;
  if (max_epsilon < 3) return *why = "max_epsilon must be >= 3 cells", false;
  if (!(wada_max_share >= 0 && wada_max_share < 1))
    return *why = "wada_max_share must be in [0, 1)", false;
  return true;
}

BasinStructure StructureOfBasins(const std::vector<int>& labels, int nx, int ny,
                                 const BasinStructureOptions& o) {
  BasinStructure s;
  if (std::string why; !o.IsValid(&why)) return s.message = why, s;
  if (nx < 2 * o.box || ny < 2 * o.box || labels.size() != std::size_t(nx) * std::size_t(ny))
    return s.message = "the grid is too small for boxes of " + std::to_string(o.box) + " cells", s;
  const std::set<int> basins(labels.begin(), labels.end());
  s.basins = static_cast<int>(basins.size());
  if (s.basins < 2) return s.message = "one basin only: no boundary", s;
  Entropies(labels, nx, ny, o.box, &s);
  UncertaintyExponent(labels, nx, ny, std::min(o.max_epsilon, std::min(nx, ny) / 4), &s);
  s.wada_distance = WadaDistance(labels, nx, ny, basins);
  s.wada = s.basins >= 3 && s.wada_distance <= std::max(3.0, o.wada_max_share * std::min(nx, ny));
  s.ok = true;
  return s;
}

}  // namespace magpend
