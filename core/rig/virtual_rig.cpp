#include "core/rig/virtual_rig.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "core/model/drive.hpp"
#include "core/model/random.hpp"
#include "core/solve/integrator.hpp"
#include "core/solve/ode.hpp"

namespace magpend {

namespace {

constexpr double kPi = std::numbers::pi;

std::vector<SteppedSineDrive::Step> SteppedSine(const RigRun& r) {
  std::vector<SteppedSineDrive::Step> steps;
  for (std::size_t k = 0; k < r.step_t_s.size(); ++k)
    steps.push_back({r.step_t_s[k], r.step_frequency_hz[k], r.step_amplitude_a[k][0],
                     r.step_amplitude_a[k][1]});
  return steps;
}

class Rig final : public OdeSystem {
 public:
  Rig(const RigBuild& b, const RigRun& r) : b_(b), r_(r) {
    eps_ = b.pendulum.Epsilon();
    coil_[0] = b.pendulum.alpha_rad + b.coil_1_angle_error_rad;
    coil_[1] = -b.pendulum.alpha_rad + b.coil_2_angle_error_rad;
    gain_[0] = b.coil_1_gain;
    gain_[1] = b.coil_2_gain;
    if (r.drive == "stepped_sine") stepped_.emplace(SteppedSine(r), r.phase_rad);
  }
  [[nodiscard]] std::size_t Dimension() const override { return 4; }

  // Commanded current of coil k and its time derivative.
  void Command(double t, int k, double* i, double* di) const {
    if (r_.drive == "sine") {
      const double w = 2 * kPi * r_.frequency_hz;
      const double a = k == 0 ? r_.amplitude_1_a : r_.amplitude_2_a;
      const double ph = k == 0 ? 0.0 : r_.phase_rad;
      *i = a * std::sin(w * t - ph);
      *di = a * w * std::cos(w * t - ph);
    } else if (r_.drive == "ramp") {
      const auto kk = static_cast<std::size_t>(k);
      const double slope = (r_.ramp_to_a[kk] - r_.ramp_from_a[kk]) / r_.duration_s;
      *i = r_.ramp_from_a[kk] + slope * t;
      *di = slope;
    } else if (r_.drive == "stepped_sine") {
      const Currents c = stepped_->At(t), dc = stepped_->Slope(t);
      *i = k == 0 ? c.i1_a : c.i2_a;
      *di = k == 0 ? dc.i1_a : dc.i2_a;
    } else if (r_.drive == "profile") {
      const auto& ts = r_.profile_t_s;
      const auto kk = static_cast<std::size_t>(k);
      const auto hi =
          static_cast<std::size_t>(std::upper_bound(ts.begin(), ts.end(), t) - ts.begin());
      if (hi == 0 || hi == ts.size()) {
        *i = r_.profile_a[hi == 0 ? 0 : ts.size() - 1][kk];
        *di = 0.0;
      } else {
        const double slope =
            (r_.profile_a[hi][kk] - r_.profile_a[hi - 1][kk]) / (ts[hi] - ts[hi - 1]);
        *i = r_.profile_a[hi - 1][kk] + slope * (t - ts[hi - 1]);
        *di = slope;
      }
    } else {
      *i = *di = 0.0;
    }
  }

  void Rhs(double t, const double* y, double* dy) const override {
    const PendulumParameters& p = b_.pendulum;
    // The magnet's torque per ampere: the charge law averaged over the magnet's width.
    static constexpr double kNodes[5] = {-0.9061798459386640, -0.5384693101056831, 0.0,
                                         0.5384693101056831, 0.9061798459386640};
    static constexpr double kWeights[5] = {0.2369268850561891, 0.4786286704993665,
                                           0.5688888888888889, 0.4786286704993665,
                                           0.2369268850561891};
    double torque = 0.0;
    for (int k = 0; k < 2; ++k) {
      double g = 0.0;
      for (int n = 0; n < 5; ++n) {
        const double x = y[0] - coil_[k] + kNodes[n] * b_.magnet_half_width_rad;
        const double q = 1.0 + eps_ - std::cos(x);
        g += 0.5 * kWeights[n] * std::sin(x) / (q * std::sqrt(q));
      }
      torque += gain_[k] * p.sigma_nm_per_a * y[2 + k] * g;
    }
    const double v = y[1];
    const double level =
        b_.bearing_friction_scale *
        (p.mc_nm + (p.ms_nm - p.mc_nm) * std::exp(-v * v / (p.vs_rad_per_s * p.vs_rad_per_s)));
    const double friction = p.beta_nm_s_per_rad * v + level * std::tanh(p.chi_s_per_rad * v);
    dy[0] = v;
    dy[1] = (torque - p.c_nm_per_rad * y[0] - p.gamma_nm * std::sin(y[0]) - friction) / p.j_kg_m2;
    for (int k = 0; k < 2; ++k) {
      double ic, dic;
      Command(t, k, &ic, &dic);
      const double volts = std::clamp(b_.resistance_ohm * ic + b_.inductance_h * dic +
                                          b_.amplifier_gain_v_per_a * (ic - y[2 + k]),
                                      -b_.supply_v, b_.supply_v);
      dy[2 + k] = (volts - b_.resistance_ohm * y[2 + k]) / b_.inductance_h;
    }
  }

 private:
  const RigBuild& b_;
  const RigRun& r_;
  double eps_ = 0.0;
  double coil_[2], gain_[2];
  std::optional<SteppedSineDrive> stepped_;
};

}  // namespace

EncoderLog SimulateRig(const RigBuild& b, const RigRun& r, nlohmann::json* truth) {
  std::string why;
  if (!b.pendulum.IsValid(&why)) throw std::invalid_argument("rig: " + why);
  if (!b.pendulum.HasSigma())
    throw std::invalid_argument("rig: the magnet strength sigma is unset");
  if (r.drive != "none" && r.drive != "sine" && r.drive != "ramp" && r.drive != "profile" &&
      r.drive != "stepped_sine")
    throw std::invalid_argument("rig: drive '" + r.drive +
                                "' is not one of: none, sine, ramp, profile, stepped_sine");
  if (r.drive == "stepped_sine") {
    if (r.step_frequency_hz.size() != r.step_t_s.size() ||
        r.step_amplitude_a.size() != r.step_t_s.size())
      throw std::invalid_argument(
          "rig: a stepped sine needs a frequency and two amplitudes per step");
    try {
      SteppedSineDrive(SteppedSine(r), r.phase_rad);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("rig: ").append(e.what()));
    }
  }
  if (r.drive == "profile") {
    bool increasing = !r.profile_t_s.empty() && r.profile_t_s.size() == r.profile_a.size();
    for (std::size_t k = 1; increasing && k < r.profile_t_s.size(); ++k)
      increasing = r.profile_t_s[k] > r.profile_t_s[k - 1];
    if (!increasing)
      throw std::invalid_argument(
          "rig: a profile needs as many knots as times, at increasing times");
  }
  if (!(r.duration_s > 0) || !(b.sample_rate_hz > 0) || !(b.counts_per_rev > 0) ||
      !(b.inductance_h > 0) || !(b.resistance_ohm > 0) || !(b.supply_v > 0) || !(b.jitter_s >= 0) ||
      b.jitter_s > 0.2 / b.sample_rate_hz)
    throw std::invalid_argument(
        "rig: duration, sample rate, counts, L, R and supply must be > 0, jitter in [0, 0.2/rate]");
  const Rig rig(b, r);
  SplitMix64 noise(b.seed);
  const auto samples = static_cast<std::size_t>(std::floor(r.duration_s * b.sample_rate_hz)) + 1;
  TrajectoryRequest req;
  double i0[2], d0[2];
  rig.Command(0.0, 0, &i0[0], &d0[0]);
  rig.Command(0.0, 1, &i0[1], &d0[1]);
  req.y0 = {r.initial_state[0], r.initial_state[1], i0[0], i0[1]};
  std::vector<double> times(samples);
  for (std::size_t k = 0; k < samples; ++k) {
    const double nominal = static_cast<double>(k) / b.sample_rate_hz;
    times[k] = k == 0 ? 0.0 : nominal + b.jitter_s * std::clamp(noise.Normal(), -4.0, 4.0);
  }
  req.t_end = times.back() + 0.5 / b.sample_rate_hz;
  req.output_times.assign(times.begin() + 1, times.end());
  IntegratorOptions o;
  o.method = Method::kCvodeBdf;
  o.rtol = 1e-9;
  o.atol = 1e-11;
  o.max_step = 0.25 / b.sample_rate_hz;
  const TrajectoryResult tr = Integrate(rig, req, o);
  if (!tr.ok() || tr.states.size() != req.output_times.size())
    throw std::runtime_error("rig: integration failed: " + tr.message);

  EncoderLog log;
  log.counts_per_rev = b.counts_per_rev;
  log.sample_rate_hz = b.sample_rate_hz;
  log.drive =
      r.drive == "ramp" || r.drive == "profile" || r.drive == "stepped_sine" ? "recorded" : r.drive;
  if (r.drive == "sine") {
    log.drive_frequency_hz = r.frequency_hz;
    log.drive_amplitude_1_a = r.amplitude_1_a;
    log.drive_amplitude_2_a = r.amplitude_2_a;
    log.drive_phase_rad = r.phase_rad;
  }
  log.metadata["source"] = "virtual rig (magpend), not a measurement";
  {
    std::ostringstream alpha;  // round-trip exact, as every number of the log
    alpha.precision(17);
    alpha << b.pendulum.alpha_rad;
    log.metadata["alpha_rad"] = alpha.str();
  }
  log.metadata["seed"] = std::to_string(b.seed);
  const double q = 2.0 * kPi / b.counts_per_rev;
  for (std::size_t k = 0; k < samples; ++k) {
    const double th = k == 0 ? req.y0[0] : tr.states[k - 1][0];
    const double i1 = k == 0 ? req.y0[2] : tr.states[k - 1][2];
    const double i2 = k == 0 ? req.y0[3] : tr.states[k - 1][3];
    log.t_s.push_back(times[k]);
    log.counts.push_back(std::floor(th / q));
    log.i1_a.push_back(i1 + b.current_noise_a * noise.Normal());
    log.i2_a.push_back(i2 + b.current_noise_a * noise.Normal());
  }
  if (truth != nullptr) {
    const PendulumParameters& q = b.pendulum;
    const double fs = b.bearing_friction_scale;
    const nlohmann::json equivalent = {{"J", q.j_kg_m2},
                                       {"beta", q.beta_nm_s_per_rad},
                                       {"C", q.c_nm_per_rad},
                                       {"gamma", q.gamma_nm},
                                       {"Mc", q.mc_nm * fs},
                                       {"Ms", q.ms_nm * fs},
                                       {"vs", q.vs_rad_per_s},
                                       {"chi", q.chi_s_per_rad},
                                       {"alpha_1", q.alpha_rad + b.coil_1_angle_error_rad},
                                       {"alpha_2", q.alpha_rad - b.coil_2_angle_error_rad},
                                       {"sigma", q.sigma_nm_per_a},
                                       {"epsilon", q.Epsilon()},
                                       {"offset", -0.5 * 2.0 * kPi / b.counts_per_rev}};
    *truth = {{"source", "virtual rig"},
              {"model_equivalent", equivalent},
              {"pendulum", ParametersToJson(b.pendulum)},
              {"coil_1_angle_error_rad", b.coil_1_angle_error_rad},
              {"coil_2_angle_error_rad", b.coil_2_angle_error_rad},
              {"coil_1_gain", b.coil_1_gain},
              {"coil_2_gain", b.coil_2_gain},
              {"magnet_half_width_rad", b.magnet_half_width_rad},
              {"inductance_h", b.inductance_h},
              {"resistance_ohm", b.resistance_ohm},
              {"supply_v", b.supply_v},
              {"amplifier_gain_v_per_a", b.amplifier_gain_v_per_a},
              {"bearing_friction_scale", b.bearing_friction_scale},
              {"counts_per_rev", b.counts_per_rev},
              {"sample_rate_hz", b.sample_rate_hz},
              {"jitter_s", b.jitter_s},
              {"current_noise_a", b.current_noise_a},
              {"seed", b.seed},
              {"run",
               {{"drive", r.drive},
                {"frequency_hz", r.frequency_hz},
                {"amplitude_1_a", r.amplitude_1_a},
                {"amplitude_2_a", r.amplitude_2_a},
                {"phase_rad", r.phase_rad},
                {"ramp_from_a", r.ramp_from_a},
                {"ramp_to_a", r.ramp_to_a},
                {"profile_t_s", r.profile_t_s},
                {"profile_a", r.profile_a},
                {"step_t_s", r.step_t_s},
                {"step_frequency_hz", r.step_frequency_hz},
                {"step_amplitude_a", r.step_amplitude_a},
                {"duration_s", r.duration_s},
                {"initial_state", r.initial_state}}}};
  }
  return log;
}

}  // namespace magpend
