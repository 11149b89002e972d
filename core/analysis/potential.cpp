#include "core/analysis/potential.hpp"

#include <algorithm>
#include <cmath>

namespace magpend {

PotentialResult ComputePotential(const Pendulum& pendulum, Currents c,
                                 const PotentialOptions& opt) {
  PotentialResult r;
  std::string why;
  if (!opt.IsValid(&why)) {
    r.ok = false;
    r.message = "invalid potential options: " + why;
    return r;
  }
  const double h = (opt.theta_max_rad - opt.theta_min_rad) / (opt.points - 1);
  double umin = INFINITY, umax = -INFINITY;
  for (int k = 0; k < opt.points; ++k) {
    const double th = k == opt.points - 1 ? opt.theta_max_rad : opt.theta_min_rad + k * h;
    const double u = pendulum.Potential(th, c);
    r.theta_rad.push_back(th);
    r.potential_j.push_back(u);
    umin = std::min(umin, u);
    umax = std::max(umax, u);
  }
  double asym = 0.0;
  for (double th : r.theta_rad)
    if (-th >= opt.theta_min_rad && -th <= opt.theta_max_rad)
      asym = std::max(asym, std::abs(pendulum.Potential(th, c) - pendulum.Potential(-th, c)));
  r.asymmetry = umax > umin ? asym / (umax - umin) : 0.0;

  EquilibriaOptions eo = opt.equilibria;
  eo.theta_min_rad = opt.theta_min_rad;
  eo.theta_max_rad = opt.theta_max_rad;
  r.equilibria = FindEquilibria(pendulum, c, eo);
  const EquilibriaResult& eq = r.equilibria;
  if (!eq.ok) {
    r.ok = false;
    r.message = eq.message;
    return r;
  }
  for (const Equilibrium& e : eq.equilibria) {
    r.extrema.push_back({e.theta_rad, pendulum.Potential(e.theta_rad, c), e.stable, e.label});
    if (e.stable) ++r.wells;
  }
  static const char* kNames[] = {"no well", "monostable", "bistable", "tristable"};
  r.shape = r.wells <= 3 ? kNames[r.wells] : std::to_string(r.wells) + "-stable";
  return r;
}

}  // namespace magpend
