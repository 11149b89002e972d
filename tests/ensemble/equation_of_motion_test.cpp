// The one definition of the equation of motion (core/model/equation_of_motion.hpp) against its
// users: the double Pendulum bit for bit (against the formulas it has always used), the vector
// kernel's own form on every compiled target (its own sin, cos and exp, FMA), and the Jet
// instantiation's derivatives against finite differences.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>
#include <type_traits>
#include <vector>

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include "core/ensemble/kernel.hpp"
#include "core/model/equation_of_motion.hpp"
#include "core/model/pendulum.hpp"
#include "core/model/random.hpp"

namespace magpend {
namespace {

constexpr ModelKind kModels[] = {ModelKind::kCharges, ModelKind::kFitted, ModelKind::kApproximate};

// The table's parameters, each scaled by a random factor in [1/2, 2], α in (0.05, 1.5), ε
// sometimes overridden, both readings of η.
PendulumParameters RandomParameters(SplitMix64& rng) {
  PendulumParameters p = PaperParameters();
  const auto f = [&] { return std::exp(std::log(2.0) * (2 * rng.Uniform() - 1)); };
  p.a_nm_rad_per_a *= f();
  p.b_rad2 *= f();
  p.j_kg_m2 *= f();
  p.gamma_nm *= f();
  p.beta_nm_s_per_rad *= f();
  p.c_nm_per_rad *= f();
  p.mc_nm *= f();
  p.ms_nm *= f();
  p.vs_rad_per_s *= f();
  p.chi_s_per_rad *= f();
  p.alpha_rad = 0.05 + 1.45 * rng.Uniform();
  p.sigma_nm_per_a = 1.57e-3 * f();
  if (rng.Uniform() < 0.3) p.epsilon_override = 1e-3 + 2e-2 * rng.Uniform();
  p.eta_reading = rng.Uniform() < 0.5 ? EtaReading::kPrinted : EtaReading::kPeakMatched;
  return p;
}

struct State {
  double theta, velocity, i1, i2;
};

// States over the range the sweeps visit, with the delicate places sampled on purpose: on a
// coil's axis (x ≈ 0, where model 1's torque is sharpest), slow motion (where the Stribeck term
// turns over) and zero currents.
std::vector<State> RandomStates(SplitMix64& rng, double alpha, int n) {
  std::vector<State> s;
  for (int k = 0; k < n; ++k) {
    State st{-4 + 8 * rng.Uniform(), -15 + 30 * rng.Uniform(), -2 + 4 * rng.Uniform(),
             -2 + 4 * rng.Uniform()};
    switch (k % 5) {
      case 1:
        st.theta = (k % 2 ? alpha : -alpha) + 1e-3 * (2 * rng.Uniform() - 1);
        break;
      case 2:
        st.velocity = 0.05 * (2 * rng.Uniform() - 1);
        break;
      case 3:
        st.i1 = st.i2 = 0.0;
        break;
      case 4:
        if (k % 3 == 0) st.velocity = 1e-7 * (2 * rng.Uniform() - 1);
        break;
      default:
        break;
    }
    s.push_back(st);
  }
  return s;
}

// ---- The double model against the formulas Pendulum has always used -------------------------

// Pendulum's torque, friction, restoring torque and Rhs as written before they were templates
// (including the operation order): the double model must give exactly these numbers.
double ReferenceLaw(ModelKind kind, const PendulumParameters& p, double x) {
  switch (kind) {
    case ModelKind::kCharges: {
      const double q = 1.0 + p.Epsilon() - std::cos(x);
      return p.sigma_nm_per_a * std::sin(x) / (q * std::sqrt(q));
    }
    case ModelKind::kFitted:
      return 2.0 * p.a_nm_rad_per_a * x / p.b_rad2 * std::exp(-x * x / p.b_rad2);
    case ModelKind::kApproximate:
      break;
  }
  const auto rc = ApproximateModelCoefficients(p.sigma_nm_per_a, p.Epsilon(), p.eta_reading);
  return rc.eta * x / (x * x + rc.mu_rad * rc.mu_rad);
}

double ReferenceMagnetic(ModelKind kind, const PendulumParameters& p, double theta, Currents c) {
  const double a = p.alpha_rad;
  return c.i1_a * ReferenceLaw(kind, p, theta - a) + c.i2_a * ReferenceLaw(kind, p, theta + a);
}

double ReferenceRestoring(ModelKind kind, const PendulumParameters& p, double theta) {
  const double g =
      kind == ModelKind::kApproximate ? theta - theta * theta * theta / 6.0 : std::sin(theta);
  return p.c_nm_per_rad * theta + p.gamma_nm * g;
}

double ReferenceFriction(ModelKind kind, const PendulumParameters& q, double v) {
  if (kind == ModelKind::kApproximate) return (q.beta_nm_s_per_rad + q.chi_s_per_rad * q.ms_nm) * v;
  const double e = std::exp(-v * v / (q.vs_rad_per_s * q.vs_rad_per_s));
  return q.beta_nm_s_per_rad * v +
         (q.mc_nm + (q.ms_nm - q.mc_nm) * e) * std::tanh(q.chi_s_per_rad * v);
}

double ReferenceAcceleration(ModelKind kind, const PendulumParameters& p, double theta, double v,
                             Currents c) {
  return (ReferenceMagnetic(kind, p, theta, c) - ReferenceRestoring(kind, p, theta) -
          ReferenceFriction(kind, p, v)) /
         p.j_kg_m2;
}

TEST(EquationOfMotion, PendulumIsBitIdenticalToItsFormerFormulas) {
  SplitMix64 rng(11);
  for (int trial = 0; trial < 40; ++trial) {
    const PendulumParameters p = RandomParameters(rng);
    for (ModelKind kind : kModels) {
      for (const State& s : RandomStates(rng, p.alpha_rad, 50)) {
        const Currents c{s.i1, s.i2};
        const Pendulum pend(kind, p, std::make_shared<ConstantDrive>(c));
        const double y[2] = {s.theta, s.velocity};
        double dy[2];
        pend.Rhs(0.0, y, dy);
        ASSERT_EQ(dy[0], s.velocity);
        ASSERT_EQ(dy[1], ReferenceAcceleration(kind, p, s.theta, s.velocity, c))
            << "model " << ModelName(kind) << " θ " << s.theta << " θ̇ " << s.velocity;
        ASSERT_EQ(pend.MagneticTorque(s.theta, c), ReferenceMagnetic(kind, p, s.theta, c));
        ASSERT_EQ(pend.RestoringTorque(s.theta), ReferenceRestoring(kind, p, s.theta));
        ASSERT_EQ(pend.FrictionTorque(s.velocity), ReferenceFriction(kind, p, s.velocity));
        ASSERT_EQ(pend.law().Torque(s.theta), ReferenceLaw(kind, p, s.theta));
        // The template itself, as the fits and the scalar ensemble baseline call it.
        ASSERT_EQ(
            eom::Acceleration(kind, ModelCoefficientsFor(kind, p), s.theta, s.velocity, s.i1, s.i2),
            dy[1]);
      }
    }
  }
}

// ---- The vector kernel against the definition ------------------------------------------------

// Σ|terms| / J: the size of the numbers the acceleration is the difference of. Errors of the
// kernel's math scale with it, not with the (possibly cancelling) sum.
double TermScale(ModelKind kind, const ModelCoefficients<double>& m, const State& s) {
  const double th = s.theta, v = s.velocity;
  const double gravity = kind == ModelKind::kApproximate ? th - th * th * th / 6.0 : std::sin(th);
  const double friction =
      std::abs(m.beta * v) + std::abs(eom::FrictionTorque(kind, m, v) - m.beta * v);
  return (std::abs(s.i1 * eom::CoilTorque(kind, m, th - m.alpha_1)) +
          std::abs(s.i2 * eom::CoilTorque(kind, m, th + m.alpha_2)) + std::abs(m.c * th) +
          std::abs(m.gamma * gravity) + friction) /
         m.j;
}

// The kernel's error is bounded by kRelative × Σ|terms|/J plus, for the Stribeck term, an absolute
// kAbsolute × Ms/J. Measured (40 random parameter sets × 101 states per model, every target):
//  * model 1 up to 8e-14 Σ|terms|/J: the kernel forms sin(θ ∓ α) and cos(θ ∓ α) from one sine and
//    cosine of θ, so they carry absolute errors of ~1e-16, and near a coil's axis (x → 0,
//    q = 1+ε−cos x → ε) g's relative error grows like 1e-16/|x| and 1e-16/ε;
//  * models 2 and hb up to 1.1e-15 Σ|terms|/J (the kernel's exp, FMA, the product with 1/J);
//  * the Stribeck term: tanh(χθ̇) = (1 − e)/(1 + e) with e = exp(−2χ|θ̇|) has an absolute error of
//    a unit in 1's last bit however small tanh is, so at slow motion the error relative to the
//    friction grows like 1e-16/(χ|θ̇|) (7e-12 at θ̇ = 1e-7 rad/s) while the absolute error stays
//    below 2e-16 Ms/J.
// Relative to θ̈ itself no bound exists: the terms cancel where θ̈ crosses zero.
constexpr double kRelative = 1e-12;
constexpr double kAbsolute = 1e-15;

TEST(EquationOfMotion, VectorKernelMatchesTheDefinitionOnEveryTarget) {
  for (const std::string& target : EnsembleTargets()) {
    ASSERT_TRUE(ForceEnsembleTarget(target));
    SplitMix64 rng(23);
    double worst[3] = {0, 0, 0};  // max |Δ| / (Σ|terms|/J) per model
    for (int trial = 0; trial < 40; ++trial) {
      const PendulumParameters p = RandomParameters(rng);
      for (int mi = 0; mi < 3; ++mi) {
        const ModelKind kind = kModels[mi];
        const Pendulum pend(kind, p, std::make_shared<ConstantDrive>(Currents{}));
        const KernelCoefficients k = KernelCoefficientsFor(pend);
        const ModelCoefficients<double>& m = pend.coefficients();
        const std::vector<State> states = RandomStates(rng, p.alpha_rad, 101);
        const std::size_t n = states.size();
        std::vector<double> th(n), v(n), i1(n), i2(n), got(n);
        for (std::size_t j = 0; j < n; ++j) {
          th[j] = states[j].theta;
          v[j] = states[j].velocity;
          i1[j] = states[j].i1;
          i2[j] = states[j].i2;
        }
        KernelAccelerations(k, n, th.data(), v.data(), i1.data(), i2.data(), got.data());
        for (std::size_t j = 0; j < n; ++j) {
          const State& s = states[j];
          const double want = eom::Acceleration(kind, m, s.theta, s.velocity, s.i1, s.i2);
          const double scale = TermScale(kind, m, s);
          const double err = std::abs(got[j] - want);
          const double stribeck =
              kind == ModelKind::kApproximate ? 0.0 : kAbsolute * std::max(m.mc, m.ms) / m.j;
          EXPECT_LE(err, kRelative * scale + stribeck)
              << target << " model " << ModelName(kind) << " θ " << s.theta << " θ̇ " << s.velocity
              << " i " << s.i1 << ", " << s.i2 << ": " << got[j] << " vs " << want;
          if (std::abs(s.velocity) > 1e-2 || kind == ModelKind::kApproximate)
            worst[mi] = std::max(worst[mi], err / scale);
        }
      }
    }
    // Friction alone (θ = 0, no currents) from fast to creeping motion.
    double worst_friction = 0;  // max |Δ| / (Ms/J)
    for (ModelKind kind : {ModelKind::kCharges, ModelKind::kFitted}) {
      PendulumParameters p = PaperParameters();
      p.sigma_nm_per_a = 1.57e-3;
      const Pendulum pend(kind, p, std::make_shared<ConstantDrive>(Currents{}));
      const ModelCoefficients<double>& m = pend.coefficients();
      std::vector<double> th(28, 0.0), v(28), zero(28, 0.0), got(28);
      for (int e = 0; e < 14; ++e) v[2 * e] = -(v[2 * e + 1] = 1.2345 * std::pow(10.0, -e));
      KernelAccelerations(KernelCoefficientsFor(pend), v.size(), th.data(), v.data(), zero.data(),
                          zero.data(), got.data());
      for (std::size_t j = 0; j < v.size(); ++j) {
        const double err = std::abs(got[j] - eom::Acceleration(kind, m, 0.0, v[j], 0.0, 0.0));
        EXPECT_LE(err, kAbsolute * m.ms / m.j) << target << " θ̇ " << v[j];
        worst_friction = std::max(worst_friction, err / (m.ms / m.j));
      }
    }
    std::printf(
        "  %s: max |Δθ̈| / (Σ|terms|/J) at |θ̇| > 0.01: model 1 %.2g, model 2 %.2g, "
        "model hb %.2g; friction alone max |Δθ̈| / (Ms/J) %.2g\n",
        target.c_str(), worst[0], worst[1], worst[2], worst_friction);
  }
  ForceEnsembleTarget("");
}

// ---- Jets: the derivatives of the definition --------------------------------------------------

// x = (θ, θ̇, J, β, C, γ, Mc, Ms, vs, χ, α, σ, ε, a, b, η, μ).
constexpr int kInputs = 17;

template <class T>
T AccelerationOf(ModelKind kind, const T* x, double i1, double i2) {
  ModelCoefficients<T> m;
  m.j = x[2];
  m.beta = x[3];
  m.c = x[4];
  m.gamma = x[5];
  m.mc = x[6];
  m.ms = x[7];
  m.vs = x[8];
  m.chi = x[9];
  m.alpha_1 = x[10];
  m.alpha_2 = x[10];
  m.sigma = x[11];
  m.epsilon = x[12];
  m.a = x[13];
  m.b = x[14];
  m.eta = x[15];
  m.mu = x[16];
  return eom::Acceleration(kind, m, x[0], x[1], i1, i2);
}

TEST(EquationOfMotion, JetDerivativesMatchFiniteDifferences) {
  using Jet = ceres::Jet<double, kInputs>;
  SplitMix64 rng(31);
  for (int trial = 0; trial < 10; ++trial) {
    const PendulumParameters p = RandomParameters(rng);
    for (ModelKind kind : kModels) {
      const ModelCoefficients<double> m = ModelCoefficientsFor(kind, p);
      for (const State& s : RandomStates(rng, p.alpha_rad, 20)) {
        const double x[kInputs] = {s.theta,   s.velocity, m.j,  m.beta, m.c,       m.gamma,
                                   m.mc,      m.ms,       m.vs, m.chi,  m.alpha_1, m.sigma,
                                   m.epsilon, m.a,        m.b,  m.eta,  m.mu};
        Jet xj[kInputs];
        for (int k = 0; k < kInputs; ++k) xj[k] = Jet(x[k], k);
        const Jet a = AccelerationOf(kind, xj, s.i1, s.i2);
        const double value = AccelerationOf(kind, x, s.i1, s.i2);
        const double scale = TermScale(kind, m, s);
        // Jet division multiplies by the reciprocal: the value agrees to rounding, not bits.
        EXPECT_NEAR(a.a, value, 1e-14 * scale);
        for (int k = 0; k < kInputs; ++k) {
          // Central differences, h = 1e-6 of the input's size (θ, θ̇: of 1 rad, 1 rad/s):
          // truncation and rounding both near 1e-10 of scale/size.
          const double size = k < 2 ? std::max(1.0, std::abs(x[k])) : std::abs(x[k]);
          if (size == 0.0) {
            EXPECT_EQ(a.v[k], 0.0) << "input " << k;  // an unused law's parameters
            continue;
          }
          const double h = 1e-6 * size;
          double up[kInputs], down[kInputs];
          std::copy(x, x + kInputs, up);
          std::copy(x, x + kInputs, down);
          up[k] += h;
          down[k] -= h;
          const double fd =
              (AccelerationOf(kind, up, s.i1, s.i2) - AccelerationOf(kind, down, s.i1, s.i2)) /
              (2 * h);
          EXPECT_NEAR(a.v[k], fd, 1e-6 * (std::abs(fd) + scale / size))
              << "model " << ModelName(kind) << " input " << k << " θ " << s.theta << " θ̇ "
              << s.velocity;
        }
      }
    }
  }
}

}  // namespace
}  // namespace magpend
