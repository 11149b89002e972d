// kernel.cpp: the vector kernel, compiled once per SIMD target by Highway (foreach_target
// re-includes this file), with the scalar baseline and the dispatch at the end. See kernel.hpp.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "core/ensemble/kernel.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <hwy/contrib/math/math-inl.h>
#include <hwy/highway.h>
#include <type_traits>

#include "core/ensemble/dopri.hpp"
#include "core/ensemble/hermite.hpp"
#include "core/ensemble/kernel.hpp"

// foreach_target includes this file once per target: what lies outside HWY_NAMESPACE is guarded.
#ifndef MAGPEND_KERNEL_CONSTANT_CURRENT_SOURCE
#define MAGPEND_KERNEL_CONSTANT_CURRENT_SOURCE
namespace magpend::kernel_detail {

// A LaneSource (constant currents) as the adaptive kernel's SweptLaneSource: each lane's period is
// the report interval, its amplitudes are its currents, and it has no extrema to report.
class ConstantCurrentSource final : public SweptLaneSource {
 public:
  ConstantCurrentSource(LaneSource* source, double interval_s)
      : source_(source), frequency_hz_(1.0 / interval_s) {}
  bool Load(int lane, SweptLaneStart* out) override {
    LaneStart s;
    if (!source_->Load(lane, &s)) return false;
    *out = SweptLaneStart{s.amplitude_1, s.amplitude_2, frequency_hz_, 0.0, 1, s.theta, s.velocity};
    return true;
  }
  void OnExtremum(int, double, bool) override {}
  bool AfterPeriod(int lane, double theta, double velocity, double lo, double hi) override {
    return source_->AfterChunk(lane, theta, velocity, lo, hi);
  }

 private:
  LaneSource* source_;
  double frequency_hz_;
};

}  // namespace magpend::kernel_detail
#endif

HWY_BEFORE_NAMESPACE();
namespace magpend {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Vectors processed together: two independent dependency chains keep the FMA units busy while
// one waits on a long math latency.
constexpr int kUnroll = 2;

// sin x and cos x with one range reduction (fdlibm's kernels on [−π/4, π/4]; x = kπ/2 + r with
// π/2 in three parts, exact for |k| < 2^20, i.e. |x| < 1.6e6 rad; the kernel stops runs at 1e3).
// With kWithCos false only the sine is formed (the same bits); both polynomials are still needed,
// since the sine of an odd quadrant is the cosine polynomial.
template <bool kWithCos = true, class D, class V = hn::Vec<D>>
HWY_INLINE void SinCos(D d, V x, V* sin_x, V* cos_x) {
  const V k = hn::Round(hn::Mul(x, hn::Set(d, 0.63661977236758134308)));
  V r = hn::NegMulAdd(k, hn::Set(d, 1.57079632673412561417e+00), x);
  r = hn::NegMulAdd(k, hn::Set(d, 6.07710050630396597660e-11), r);
  r = hn::NegMulAdd(k, hn::Set(d, 2.02226624879595063154e-21), r);
  const V z = hn::Mul(r, r);
  V ps = hn::Set(d, 1.58969099521155010221e-10);
  ps = hn::MulAdd(ps, z, hn::Set(d, -2.50507602534068634195e-08));
  ps = hn::MulAdd(ps, z, hn::Set(d, 2.75573137070700676789e-06));
  ps = hn::MulAdd(ps, z, hn::Set(d, -1.98412698298579493134e-04));
  ps = hn::MulAdd(ps, z, hn::Set(d, 8.33333333332248946124e-03));
  ps = hn::MulAdd(ps, z, hn::Set(d, -1.66666666666666324348e-01));
  const V sr = hn::MulAdd(hn::Mul(ps, z), r, r);
  V pc = hn::Set(d, -1.13596475577881948265e-11);
  pc = hn::MulAdd(pc, z, hn::Set(d, 2.08757232129817482790e-09));
  pc = hn::MulAdd(pc, z, hn::Set(d, -2.75573143513906633035e-07));
  pc = hn::MulAdd(pc, z, hn::Set(d, 2.48015872894767294178e-05));
  pc = hn::MulAdd(pc, z, hn::Set(d, -1.38888888888741095749e-03));
  pc = hn::MulAdd(pc, z, hn::Set(d, 4.16666666666666019037e-02));
  const V cr = hn::MulAdd(hn::Mul(pc, z), z, hn::NegMulAdd(hn::Set(d, 0.5), z, hn::Set(d, 1.0)));
  // Quadrant n = k mod 4: (sin, cos) = (s, c), (c, −s), (−s, −c), (−c, s).
  const V n = hn::Sub(k, hn::Mul(hn::Set(d, 4.0), hn::Floor(hn::Mul(k, hn::Set(d, 0.25)))));
  const auto odd =
      hn::Eq(hn::Sub(n, hn::Mul(hn::Set(d, 2.0), hn::Floor(hn::Mul(n, hn::Set(d, 0.5))))),
             hn::Set(d, 1.0));
  const V s1 = hn::IfThenElse(odd, cr, sr);
  const auto neg_s = hn::Ge(n, hn::Set(d, 2.0));
  *sin_x = hn::IfThenElse(neg_s, hn::Neg(s1), s1);
  if constexpr (kWithCos) {
    const V c1 = hn::IfThenElse(odd, sr, cr);
    const auto neg_c = hn::And(hn::Ge(n, hn::Set(d, 1.0)), hn::Le(n, hn::Set(d, 2.0)));
    *cos_x = hn::IfThenElse(neg_c, hn::Neg(c1), c1);
  }
}

// exp(x) for x <= 0 (arguments below −700 give exp(−700) ≈ 1e−304, zero for the model): x =
// n ln 2 + r with |r| <= ln2/2, Highway's degree-12 minimax polynomial for e^r, and 2^n built
// from the integer bits of n + 1.5·2^52 (no float–integer conversions, which cost shuffles).
template <class D, class V = hn::Vec<D>>
HWY_INLINE V ExpNonPositive(D d, V x) {
  const hn::RebindToSigned<D> di;
  x = hn::Max(x, hn::Set(d, -700.0));
  const V magic = hn::Set(d, 6755399441055744.0);  // 1.5·2^52
  const V t = hn::MulAdd(x, hn::Set(d, 1.442695040888963407359924681), magic);
  const V n = hn::Sub(t, magic);  // round(x / ln 2)
  V r = hn::MulAdd(n, hn::Set(d, -0.6931471805596629565116018), x);
  r = hn::MulAdd(n, hn::Set(d, -0.28235290563031577122588448175e-12), r);
  V p = hn::Set(d, +2.08860621107283687536341e-9);
  p = hn::MulAdd(p, r, hn::Set(d, +2.51112930892876518610661e-8));
  p = hn::MulAdd(p, r, hn::Set(d, +2.75573911234900471893338e-7));
  p = hn::MulAdd(p, r, hn::Set(d, +2.75572362911928827629423e-6));
  p = hn::MulAdd(p, r, hn::Set(d, +2.4801587159235472998791e-5));
  p = hn::MulAdd(p, r, hn::Set(d, +0.000198412698960509205564975));
  p = hn::MulAdd(p, r, hn::Set(d, +0.00138888888889774492207962));
  p = hn::MulAdd(p, r, hn::Set(d, +0.00833333333331652721664984));
  p = hn::MulAdd(p, r, hn::Set(d, +0.0416666666666665047591422));
  p = hn::MulAdd(p, r, hn::Set(d, +0.166666666666666851703837));
  p = hn::MulAdd(p, r, hn::Set(d, +0.5));
  const V er = hn::Add(hn::MulAdd(p, hn::Mul(r, r), r), hn::Set(d, 1.0));
  // bits(t) = 0x4338000000000000 + n; (n + 1023) << 52 is 2^n.
  const auto bits =
      hn::Add(hn::BitCast(di, t), hn::Set(di, int64_t{1023} - int64_t{0x4338000000000000}));
  return hn::Mul(er, hn::BitCast(d, hn::ShiftLeft<52>(bits)));
}

// kLaw is k.law as a template argument (law 2 is the approximate model), so that each kernel below
// is compiled once per force law with no branch on the law and no unused term in its loop.
template <int kLaw, class D, class V = hn::Vec<D>>
HWY_INLINE V Acceleration(D d, const KernelCoefficients& k, V th, V v, V i1, V i2) {
  constexpr bool kApproximate = kLaw == 2;
  // Only what the model reads: sin θ and cos θ for law 0 (the charges' torque and gravity), sin θ
  // alone for law 1 (gravity), neither for law 2 (the approximate model's cubic restoring torque).
  V s = hn::Zero(d), c = hn::Zero(d);
  if constexpr (kLaw == 0)
    SinCos(d, th, &s, &c);
  else if constexpr (!kApproximate)
    SinCos<false>(d, th, &s, &c);
  // Stribeck friction (models 1, 2): tanh(χθ̇) = sign · (1 − e)/(1 + e), e = exp(−2χ|θ̇|); the
  // division is shared with model 1's torque below.
  V tanh_num = hn::Zero(d), tanh_den = hn::Set(d, 1.0), level = hn::Zero(d);
  if constexpr (!kApproximate) {
    const V cv = hn::Mul(hn::Set(d, k.chi), v);
    const V e2 = ExpNonPositive(d, hn::Mul(hn::Set(d, -2.0), hn::Abs(cv)));
    tanh_num = hn::CopySign(hn::Sub(hn::Set(d, 1.0), e2), cv);
    tanh_den = hn::Add(hn::Set(d, 1.0), e2);
    const V e = ExpNonPositive(d, hn::Mul(hn::Set(d, -k.inv_vs2), hn::Mul(v, v)));
    level = hn::MulAdd(hn::Set(d, k.dm), e, hn::Set(d, k.mc));
  }
  V magnetic, tanh;
  if constexpr (kLaw == 0) {
    const V ca = hn::Set(d, k.cos_a), sa = hn::Set(d, k.sin_a);
    // sin(θ ∓ α) and cos(θ ∓ α) from one sine and cosine of θ.
    const V sx1 = hn::MulSub(s, ca, hn::Mul(c, sa));
    const V cx1 = hn::MulAdd(c, ca, hn::Mul(s, sa));
    const V sx2 = hn::MulAdd(s, ca, hn::Mul(c, sa));
    const V cx2 = hn::MulSub(c, ca, hn::Mul(s, sa));
    const V q1 = hn::Sub(hn::Set(d, k.one_plus_eps), cx1);
    const V q2 = hn::Sub(hn::Set(d, k.one_plus_eps), cx2);
    // g = sin x / q^{3/2} for both coils and tanh with one division:
    // r = 1 / (q1^{3/2} q2^{3/2} (1 + e)).
    const V p1 = hn::Mul(q1, hn::Sqrt(q1)), p2 = hn::Mul(q2, hn::Sqrt(q2));
    const V p12 = hn::Mul(p1, p2);
    const V r = hn::Div(hn::Set(d, 1.0), hn::Mul(p12, tanh_den));
    const V rg = hn::Mul(r, tanh_den);
    const V g1 = hn::Mul(hn::Mul(sx1, p2), rg);
    const V g2 = hn::Mul(hn::Mul(sx2, p1), rg);
    tanh = hn::Mul(tanh_num, hn::Mul(p12, r));
    magnetic = hn::Mul(hn::Set(d, k.sigma), hn::MulAdd(i1, g1, hn::Mul(i2, g2)));
  } else if constexpr (kLaw == 1) {
    const V x1 = hn::Sub(th, hn::Set(d, k.alpha));
    const V x2 = hn::Add(th, hn::Set(d, k.alpha));
    const V nb = hn::Set(d, -k.inv_b);
    const V g1 = hn::Mul(x1, ExpNonPositive(d, hn::Mul(nb, hn::Mul(x1, x1))));
    const V g2 = hn::Mul(x2, ExpNonPositive(d, hn::Mul(nb, hn::Mul(x2, x2))));
    magnetic = hn::Mul(hn::Set(d, k.two_a_over_b), hn::MulAdd(i1, g1, hn::Mul(i2, g2)));
    tanh = hn::Div(tanh_num, tanh_den);
  } else {
    const V x1 = hn::Sub(th, hn::Set(d, k.alpha));
    const V x2 = hn::Add(th, hn::Set(d, k.alpha));
    const V mu2 = hn::Set(d, k.mu2);
    const V g1 = hn::Div(x1, hn::MulAdd(x1, x1, mu2));
    const V g2 = hn::Div(x2, hn::MulAdd(x2, x2, mu2));
    magnetic = hn::Mul(hn::Set(d, k.eta), hn::MulAdd(i1, g1, hn::Mul(i2, g2)));
    tanh = hn::Zero(d);
  }
  V restoring, friction;
  if constexpr (kApproximate) {
    const V cubic = hn::Mul(hn::Set(d, 1.0 / 6.0), hn::Mul(th, hn::Mul(th, th)));
    restoring = hn::MulAdd(hn::Set(d, k.c), th, hn::Mul(hn::Set(d, k.gamma), hn::Sub(th, cubic)));
    friction = hn::Mul(hn::Set(d, k.linear_friction), v);
  } else {
    restoring = hn::MulAdd(hn::Set(d, k.c), th, hn::Mul(hn::Set(d, k.gamma), s));
    friction = hn::MulAdd(hn::Set(d, k.beta), v, hn::Mul(level, tanh));
  }
  return hn::Mul(hn::Set(d, k.inv_j), hn::Sub(hn::Sub(magnetic, restoring), friction));
}

// Calls f with the force law as a std::integral_constant.
template <class F>
HWY_INLINE void ForLaw(int law, const F& f) {
  switch (law) {
    case 0:
      f(std::integral_constant<int, 0>{});
      break;
    case 1:
      f(std::integral_constant<int, 1>{});
      break;
    default:
      f(std::integral_constant<int, 2>{});
      break;
  }
}

template <int kLaw>
void RunLanesBody(const KernelCoefficients& k, const ChunkPlan& plan, LaneSource* source) {
  const hn::ScalableTag<double> d;
  using V = hn::Vec<decltype(d)>;
  const int w = static_cast<int>(hn::Lanes(d));
  const int lanes = kUnroll * w;
  std::vector<double> buf(static_cast<std::size_t>(lanes) * 8);
  double* th_a = buf.data();
  double* v_a = th_a + lanes;
  double* a1_a = v_a + lanes;
  double* a2_a = a1_a + lanes;
  double* lo_a = a2_a + lanes;
  double* hi_a = lo_a + lanes;
  std::vector<char> active(static_cast<std::size_t>(lanes), 0);
  int running = 0;
  const auto load = [&](int lane) {
    LaneStart s;
    if (source->Load(lane, &s)) {
      th_a[lane] = s.theta;
      v_a[lane] = s.velocity;
      a1_a[lane] = s.amplitude_1;
      a2_a[lane] = s.amplitude_2;
      if (!active[lane]) ++running;
      active[lane] = 1;
    } else {
      // An idle lane integrates the pendulum at rest, which stays finite; its results are unused.
      th_a[lane] = v_a[lane] = a1_a[lane] = a2_a[lane] = 0.0;
      if (active[lane]) --running;
      active[lane] = 0;
    }
  };
  for (int lane = 0; lane < lanes; ++lane) load(lane);

  const double h = plan.step_s;
  const V half = hn::Set(d, 0.5 * h), full = hn::Set(d, h), sixth = hn::Set(d, h / 6.0);
  const V two = hn::Set(d, 2.0);
  while (running > 0) {
    V th[kUnroll], v[kUnroll], a1[kUnroll], a2[kUnroll], lo[kUnroll], hi[kUnroll];
    for (int u = 0; u < kUnroll; ++u) {
      th[u] = hn::LoadU(d, th_a + u * w);
      v[u] = hn::LoadU(d, v_a + u * w);
      a1[u] = hn::LoadU(d, a1_a + u * w);
      a2[u] = hn::LoadU(d, a2_a + u * w);
      lo[u] = hi[u] = th[u];
    }
    for (int j = 0; j < plan.steps; ++j) {
      const double* d1 = plan.drive_1.data() + 3 * j;
      const double* d2 = plan.drive_2.data() + 3 * j;
      const V s10 = hn::Set(d, d1[0]), s11 = hn::Set(d, d1[1]), s12 = hn::Set(d, d1[2]);
      const V s20 = hn::Set(d, d2[0]), s21 = hn::Set(d, d2[1]), s22 = hn::Set(d, d2[2]);
      for (int u = 0; u < kUnroll; ++u) {
        const V i1m = hn::Mul(a1[u], s11), i2m = hn::Mul(a2[u], s21);
        const V k1 =
            Acceleration<kLaw>(d, k, th[u], v[u], hn::Mul(a1[u], s10), hn::Mul(a2[u], s20));
        const V th2 = hn::MulAdd(half, v[u], th[u]);
        const V v2 = hn::MulAdd(half, k1, v[u]);
        const V k2 = Acceleration<kLaw>(d, k, th2, v2, i1m, i2m);
        const V th3 = hn::MulAdd(half, v2, th[u]);
        const V v3 = hn::MulAdd(half, k2, v[u]);
        const V k3 = Acceleration<kLaw>(d, k, th3, v3, i1m, i2m);
        const V th4 = hn::MulAdd(full, v3, th[u]);
        const V v4 = hn::MulAdd(full, k3, v[u]);
        const V k4 = Acceleration<kLaw>(d, k, th4, v4, hn::Mul(a1[u], s12), hn::Mul(a2[u], s22));
        th[u] = hn::MulAdd(sixth, hn::Add(hn::MulAdd(two, hn::Add(v2, v3), v[u]), v4), th[u]);
        v[u] = hn::MulAdd(sixth, hn::Add(hn::MulAdd(two, hn::Add(k2, k3), k1), k4), v[u]);
        lo[u] = hn::Min(lo[u], th[u]);
        hi[u] = hn::Max(hi[u], th[u]);
      }
    }
    for (int u = 0; u < kUnroll; ++u) {
      hn::StoreU(th[u], d, th_a + u * w);
      hn::StoreU(v[u], d, v_a + u * w);
      hn::StoreU(lo[u], d, lo_a + u * w);
      hn::StoreU(hi[u], d, hi_a + u * w);
    }
    for (int lane = 0; lane < lanes; ++lane) {
      if (active[lane] && source->AfterChunk(lane, th_a[lane], v_a[lane], lo_a[lane], hi_a[lane]))
        load(lane);
    }
  }
}

void RunLanesImpl(const KernelCoefficients& k, const ChunkPlan& plan, LaneSource* source) {
  ForLaw(k.law, [&](auto law) { RunLanesBody<decltype(law)::value>(k, plan, source); });
}

template <int kLaw>
void AccelerationsBody(const KernelCoefficients& k, std::size_t n, const double* theta,
                       const double* velocity, const double* i1, const double* i2, double* out) {
  const hn::ScalableTag<double> d;
  const std::size_t w = hn::Lanes(d);
  // Partial vectors are padded with the pendulum at rest.
  std::vector<double> buf(5 * w);
  double *th_a = buf.data(), *v_a = th_a + w, *i1_a = v_a + w, *i2_a = i1_a + w, *a_a = i2_a + w;
  for (std::size_t j = 0; j < n; j += w) {
    const std::size_t m = n - j < w ? n - j : w;
    for (std::size_t l = 0; l < w; ++l) {
      th_a[l] = l < m ? theta[j + l] : 0.0;
      v_a[l] = l < m ? velocity[j + l] : 0.0;
      i1_a[l] = l < m ? i1[j + l] : 0.0;
      i2_a[l] = l < m ? i2[j + l] : 0.0;
    }
    hn::StoreU(Acceleration<kLaw>(d, k, hn::LoadU(d, th_a), hn::LoadU(d, v_a), hn::LoadU(d, i1_a),
                                  hn::LoadU(d, i2_a)),
               d, a_a);
    for (std::size_t l = 0; l < m; ++l) out[j + l] = a_a[l];
  }
}

void AccelerationsImpl(const KernelCoefficients& k, std::size_t n, const double* theta,
                       const double* velocity, const double* i1, const double* i2, double* out) {
  ForLaw(k.law, [&](auto law) {
    AccelerationsBody<decltype(law)::value>(k, n, theta, velocity, i1, i2, out);
  });
}

// RunSweptLanes: lanes with their own drive (see kernel.hpp). Steps run in lockstep until some
// lane ends a period; then every vector is stored, those lanes are reported (and reloaded when
// finished), and the run goes on.
template <int kLaw>
void RunSweptLanesBody(const KernelCoefficients& k, SweptLaneSource* source) {
  const hn::ScalableTag<double> d;
  using V = hn::Vec<decltype(d)>;
  const int w = static_cast<int>(hn::Lanes(d));
  const int lanes = kUnroll * w;
  constexpr int kFields = 13;
  std::vector<double> buf(static_cast<std::size_t>(lanes) * kFields);
  double* const th_a = buf.data();
  double* const v_a = th_a + lanes;
  double* const a1_a = v_a + lanes;
  double* const a2_a = a1_a + lanes;
  double* const n_a = a2_a + lanes;   // steps per period
  double* const j_a = n_a + lanes;    // steps done in the current period
  double* const h_a = j_a + lanes;    // step, s
  double* const cp_a = h_a + lanes;   // cos φ
  double* const sp_a = cp_a + lanes;  // sin φ
  double* const s0_a = sp_a + lanes;  // sin and cos of the drive phase at the step's start
  double* const c0_a = s0_a + lanes;
  double* const lo_a = c0_a + lanes;
  double* const hi_a = lo_a + lanes;
  std::vector<double> old_th(static_cast<std::size_t>(w)), old_v(old_th.size()),
      new_th(old_th.size()), new_v(old_th.size()), step(old_th.size());
  std::vector<char> active(static_cast<std::size_t>(lanes), 0);
  int running = 0;
  const auto reset_period = [&](int lane) {
    j_a[lane] = 0.0;
    s0_a[lane] = 0.0;
    c0_a[lane] = 1.0;
    lo_a[lane] = hi_a[lane] = th_a[lane];
  };
  const auto load = [&](int lane) {
    SweptLaneStart s;
    if (source->Load(lane, &s)) {
      th_a[lane] = s.theta;
      v_a[lane] = s.velocity;
      a1_a[lane] = s.amplitude_1;
      a2_a[lane] = s.amplitude_2;
      n_a[lane] = static_cast<double>(std::max(1, s.steps_per_period));
      h_a[lane] = 1.0 / (s.frequency_hz * n_a[lane]);
      cp_a[lane] = std::cos(s.phase_rad);
      sp_a[lane] = std::sin(s.phase_rad);
      if (!active[lane]) ++running;
      active[lane] = 1;
    } else {
      // An idle lane integrates the pendulum at rest under no drive; its results are unused.
      th_a[lane] = v_a[lane] = a1_a[lane] = a2_a[lane] = 0.0;
      n_a[lane] = 64.0;
      h_a[lane] = 1.0 / 64.0;
      cp_a[lane] = 1.0;
      sp_a[lane] = 0.0;
      if (active[lane]) --running;
      active[lane] = 0;
    }
    reset_period(lane);
  };
  for (int lane = 0; lane < lanes; ++lane) load(lane);

  const V zero = hn::Zero(d), one = hn::Set(d, 1.0), two = hn::Set(d, 2.0);
  const V half_c = hn::Set(d, 0.5), sixth_c = hn::Set(d, 1.0 / 6.0);
  const V two_pi = hn::Set(d, 2.0 * 3.14159265358979323846);
  while (running > 0) {
    V th[kUnroll], v[kUnroll], a1[kUnroll], a2[kUnroll], nn[kUnroll], jj[kUnroll], h[kUnroll],
        cp[kUnroll], sp[kUnroll], s0[kUnroll], c0[kUnroll], lo[kUnroll], hi[kUnroll];
    for (int u = 0; u < kUnroll; ++u) {
      const int o = u * w;
      th[u] = hn::LoadU(d, th_a + o);
      v[u] = hn::LoadU(d, v_a + o);
      a1[u] = hn::LoadU(d, a1_a + o);
      a2[u] = hn::LoadU(d, a2_a + o);
      nn[u] = hn::LoadU(d, n_a + o);
      jj[u] = hn::LoadU(d, j_a + o);
      h[u] = hn::LoadU(d, h_a + o);
      cp[u] = hn::LoadU(d, cp_a + o);
      sp[u] = hn::LoadU(d, sp_a + o);
      s0[u] = hn::LoadU(d, s0_a + o);
      c0[u] = hn::LoadU(d, c0_a + o);
      lo[u] = hn::LoadU(d, lo_a + o);
      hi[u] = hn::LoadU(d, hi_a + o);
    }
    // Vectors without an active lane are not stepped (a chain left alone on its worker then
    // runs at the speed of one vector; active lanes' arithmetic is unchanged).
    bool live[kUnroll];
    for (int u = 0; u < kUnroll; ++u) {
      live[u] = false;
      for (int l = 0; l < w; ++l) live[u] = live[u] || active[u * w + l];
    }
    for (bool period_end = false; !period_end;) {
      for (int u = 0; u < kUnroll; ++u) {
        if (!live[u]) continue;
        const V half = hn::Mul(half_c, h[u]);
        V sh, ch, s1, c1;
        SinCos(d, hn::Div(hn::Mul(two_pi, hn::Add(jj[u], half_c)), nn[u]), &sh, &ch);
        SinCos(d, hn::Div(hn::Mul(two_pi, hn::Add(jj[u], one)), nn[u]), &s1, &c1);
        // sin(x − φ) = sin x cos φ − cos x sin φ.
        const V i10 = hn::Mul(a1[u], s0[u]);
        const V i20 = hn::Mul(a2[u], hn::MulSub(s0[u], cp[u], hn::Mul(c0[u], sp[u])));
        const V i1m = hn::Mul(a1[u], sh);
        const V i2m = hn::Mul(a2[u], hn::MulSub(sh, cp[u], hn::Mul(ch, sp[u])));
        const V i11 = hn::Mul(a1[u], s1);
        const V i21 = hn::Mul(a2[u], hn::MulSub(s1, cp[u], hn::Mul(c1, sp[u])));
        const V k1 = Acceleration<kLaw>(d, k, th[u], v[u], i10, i20);
        const V th2 = hn::MulAdd(half, v[u], th[u]);
        const V v2 = hn::MulAdd(half, k1, v[u]);
        const V k2 = Acceleration<kLaw>(d, k, th2, v2, i1m, i2m);
        const V th3 = hn::MulAdd(half, v2, th[u]);
        const V v3 = hn::MulAdd(half, k2, v[u]);
        const V k3 = Acceleration<kLaw>(d, k, th3, v3, i1m, i2m);
        const V th4 = hn::MulAdd(h[u], v3, th[u]);
        const V v4 = hn::MulAdd(h[u], k3, v[u]);
        const V k4 = Acceleration<kLaw>(d, k, th4, v4, i11, i21);
        const V sixth = hn::Mul(sixth_c, h[u]);
        const V th_new =
            hn::MulAdd(sixth, hn::Add(hn::MulAdd(two, hn::Add(v2, v3), v[u]), v4), th[u]);
        const V v_new = hn::MulAdd(sixth, hn::Add(hn::MulAdd(two, hn::Add(k2, k3), k1), k4), v[u]);
        const auto turns = hn::Or(hn::And(hn::Gt(v[u], zero), hn::Le(v_new, zero)),
                                  hn::And(hn::Lt(v[u], zero), hn::Ge(v_new, zero)));
        if (!hn::AllFalse(d, turns)) {
          hn::StoreU(th[u], d, old_th.data());
          hn::StoreU(v[u], d, old_v.data());
          hn::StoreU(th_new, d, new_th.data());
          hn::StoreU(v_new, d, new_v.data());
          hn::StoreU(h[u], d, step.data());
          for (int l = 0; l < w; ++l) {
            double extremum = 0.0;
            if (active[u * w + l] && HermiteExtremum(old_th[l], old_v[l], new_th[l], new_v[l],
                                                     step[l], &extremum, nullptr))
              source->OnExtremum(u * w + l, extremum, old_v[l] > 0);
          }
        }
        th[u] = th_new;
        v[u] = v_new;
        lo[u] = hn::Min(lo[u], th_new);
        hi[u] = hn::Max(hi[u], th_new);
        s0[u] = s1;
        c0[u] = c1;
        jj[u] = hn::Add(jj[u], one);
        period_end = period_end || !hn::AllFalse(d, hn::Ge(jj[u], nn[u]));
      }
    }
    for (int u = 0; u < kUnroll; ++u) {
      const int o = u * w;
      hn::StoreU(th[u], d, th_a + o);
      hn::StoreU(v[u], d, v_a + o);
      hn::StoreU(jj[u], d, j_a + o);
      hn::StoreU(s0[u], d, s0_a + o);
      hn::StoreU(c0[u], d, c0_a + o);
      hn::StoreU(lo[u], d, lo_a + o);
      hn::StoreU(hi[u], d, hi_a + o);
    }
    for (int lane = 0; lane < lanes; ++lane) {
      if (j_a[lane] < n_a[lane]) continue;
      if (active[lane] &&
          source->AfterPeriod(lane, th_a[lane], v_a[lane], lo_a[lane], hi_a[lane])) {
        load(lane);
      } else {
        reset_period(lane);
      }
    }
  }
}

void RunSweptLanesImpl(const KernelCoefficients& k, SweptLaneSource* source) {
  ForLaw(k.law, [&](auto law) { RunSweptLanesBody<decltype(law)::value>(k, source); });
}

// RunSweptLanesAdaptive: the Dormand–Prince 5(4) pair with a step per lane (see kernel.hpp and
// dopri.hpp, whose scalar formulas this mirrors). Steps run in lockstep, each lane accepting or
// rejecting its own, until some lane ends a period; then every vector is stored, those lanes are
// reported (and reloaded when finished), and the run goes on. With kConstant (RunLanesAdaptive)
// the currents are the amplitudes themselves, no sine is formed, the period is only the report
// interval (so it does not bound the step) and no extrema are located.
template <int kLaw, bool kConstant>
void RunSweptLanesAdaptiveBody(const KernelCoefficients& k, const StepControl& c,
                               SweptLaneSource* source, StepCounts* counts) {
  const hn::ScalableTag<double> d;
  using V = hn::Vec<decltype(d)>;
  const int w = static_cast<int>(hn::Lanes(d));
  const int lanes = kUnroll * w;
  // Per-lane fields, one row of `lanes` doubles each.
  enum Field {
    kTh,         // θ, rad
    kV,          // θ̇, rad/s
    kAcc,        // θ̈ at the state (FSAL), rad/s²
    kAmp1,       // A1, A
    kAmp2,       // A2, A
    kOmega,      // 2π/T, rad/s
    kPeriod,     // T, s
    kMaxStep,    // min(max_step_s, T/8), s
    kCosPhi,     // cos φ
    kSinPhi,     // sin φ
    kTau,        // time within the current period, s
    kH,          // proposed step, s
    kLogPrev,    // ln of the last accepted error
    kRejected,   // 1 when the last step was rejected
    kLo,         // min θ over the period's step points
    kHi,         // max θ
    kEnds,       // 1 when the last step ended a period
    kActive,     // 1 for a lane with a trajectory
    kFresh,      // 1 when θ̈ at the state is still to be computed (just loaded)
    kNAccepted,  // accepted steps of active lanes
    kNRejected,  // rejected steps of active lanes
    kFields
  };
  std::vector<double> buf(static_cast<std::size_t>(lanes) * kFields, 0.0);
  const auto row = [&](int field) { return buf.data() + static_cast<std::size_t>(field) * lanes; };
  std::vector<double> old_th(static_cast<std::size_t>(w)), old_v(old_th.size()),
      new_th(old_th.size()), new_v(old_th.size()), step(old_th.size()), turn(old_th.size());
  int running = 0;
  const auto reset_period = [&](int lane) {
    row(kEnds)[lane] = 0.0;
    row(kLo)[lane] = row(kHi)[lane] = row(kTh)[lane];
  };
  const auto load = [&](int lane) {
    SweptLaneStart s;
    const bool was_active = row(kActive)[lane] != 0.0;
    const bool found = source->Load(lane, &s);
    if (!found) {
      // An idle lane integrates the pendulum at rest under no drive; its results are unused.
      s = SweptLaneStart{};
      s.amplitude_1 = s.amplitude_2 = s.theta = s.velocity = 0.0;
      s.frequency_hz = 1.0;
      s.phase_rad = 0.0;
    }
    const double period = 1.0 / s.frequency_hz;
    row(kTh)[lane] = s.theta;
    row(kV)[lane] = s.velocity;
    row(kAmp1)[lane] = s.amplitude_1;
    row(kAmp2)[lane] = s.amplitude_2;
    row(kOmega)[lane] = 2.0 * 3.14159265358979323846 * s.frequency_hz;
    row(kPeriod)[lane] = period;
    row(kMaxStep)[lane] = kConstant ? c.max_step_s : dopri::MaxStep(c, period);
    row(kCosPhi)[lane] = std::cos(s.phase_rad);
    row(kSinPhi)[lane] = std::sin(s.phase_rad);
    row(kTau)[lane] = 0.0;
    row(kH)[lane] = std::min(c.first_step_s, row(kMaxStep)[lane]);
    row(kLogPrev)[lane] = std::log(dopri::kMinPrevError);
    row(kRejected)[lane] = 0.0;
    row(kActive)[lane] = found ? 1.0 : 0.0;
    row(kFresh)[lane] = 1.0;
    running += int(found) - int(was_active);
    reset_period(lane);
  };
  for (int lane = 0; lane < lanes; ++lane) load(lane);

  const V zero = hn::Zero(d), one = hn::Set(d, 1.0), half = hn::Set(d, 0.5);
  const V rtol = hn::Set(d, c.rtol), atol = hn::Set(d, c.atol);
  const V inv_safety = hn::Set(d, 1.0 / c.safety);
  const V q_min = hn::Set(d, 1.0 / c.max_factor), q_max = hn::Set(d, 1.0 / c.min_factor);
  const V min_step = hn::Set(d, c.min_step_s), stretch = hn::Set(d, dopri::kStretch);
  const V min_error = hn::Set(d, dopri::kMinError), inf = hn::Inf(d);
  const V log_min_prev = hn::Set(d, std::log(dopri::kMinPrevError));
  const auto C = [&](double x) { return hn::Set(d, x); };
  V f[kFields][kUnroll];
  while (running > 0) {
    for (int field = 0; field < kFields; ++field)
      for (int u = 0; u < kUnroll; ++u) f[field][u] = hn::LoadU(d, row(field) + u * w);
    bool live[kUnroll];
    for (int u = 0; u < kUnroll; ++u) {
      live[u] = !hn::AllTrue(d, hn::Eq(f[kActive][u], zero));
      // θ̈ at the start state of lanes just loaded (drive phase 0: i1 = 0, i2 = −A2 sin φ).
      const auto fresh = hn::Ne(f[kFresh][u], zero);
      if (!hn::AllFalse(d, fresh)) {
        const V a0 = kConstant
                         ? Acceleration<kLaw>(d, k, f[kTh][u], f[kV][u], f[kAmp1][u], f[kAmp2][u])
                         : Acceleration<kLaw>(d, k, f[kTh][u], f[kV][u], zero,
                                              hn::Neg(hn::Mul(f[kAmp2][u], f[kSinPhi][u])));
        f[kAcc][u] = hn::IfThenElse(fresh, a0, f[kAcc][u]);
        f[kFresh][u] = zero;
      }
    }
    for (bool period_end = false; !period_end;) {
      for (int u = 0; u < kUnroll; ++u) {
        if (!live[u]) continue;
        const V th = f[kTh][u], v = f[kV][u], a1 = f[kAcc][u], tau = f[kTau][u];
        const V rest = hn::Sub(f[kPeriod][u], tau);
        const auto ends = hn::Ge(hn::Mul(stretch, f[kH][u]), rest);
        const V h = hn::IfThenElse(ends, rest, f[kH][u]);
        const V amp1 = f[kAmp1][u], amp2 = f[kAmp2][u], om = f[kOmega][u];
        const V cp = f[kCosPhi][u], sp = f[kSinPhi][u];
        // θ̈ at stage (θ_i, θ̇_i) and time τ + c_i h; sin(x − φ) = sin x cos φ − cos x sin φ.
        const auto acc = [&](V th_i, V v_i, double ci) {
          if constexpr (kConstant) return Acceleration<kLaw>(d, k, th_i, v_i, amp1, amp2);
          V sx, cx;
          SinCos(d, hn::Mul(om, hn::MulAdd(C(ci), h, tau)), &sx, &cx);
          return Acceleration<kLaw>(d, k, th_i, v_i, hn::Mul(amp1, sx),
                                    hn::Mul(amp2, hn::MulSub(sx, cp, hn::Mul(cx, sp))));
        };
        const V v1 = v;
        const V th2 = hn::MulAdd(h, hn::Mul(C(dopri::kA21), v1), th);
        const V v2 = hn::MulAdd(h, hn::Mul(C(dopri::kA21), a1), v);
        const V a2 = acc(th2, v2, dopri::kC2);
        const V th3 =
            hn::MulAdd(h, hn::MulAdd(C(dopri::kA32), v2, hn::Mul(C(dopri::kA31), v1)), th);
        const V v3 = hn::MulAdd(h, hn::MulAdd(C(dopri::kA32), a2, hn::Mul(C(dopri::kA31), a1)), v);
        const V a3 = acc(th3, v3, dopri::kC3);
        const auto sum3 = [&](double b1, V x1, double b2, V x2, double b3, V x3) {
          return hn::MulAdd(C(b3), x3, hn::MulAdd(C(b2), x2, hn::Mul(C(b1), x1)));
        };
        const V th4 = hn::MulAdd(h, sum3(dopri::kA41, v1, dopri::kA42, v2, dopri::kA43, v3), th);
        const V v4 = hn::MulAdd(h, sum3(dopri::kA41, a1, dopri::kA42, a2, dopri::kA43, a3), v);
        const V a4 = acc(th4, v4, dopri::kC4);
        const V th5 = hn::MulAdd(
            h,
            hn::MulAdd(C(dopri::kA54), v4, sum3(dopri::kA51, v1, dopri::kA52, v2, dopri::kA53, v3)),
            th);
        const V v5 = hn::MulAdd(
            h,
            hn::MulAdd(C(dopri::kA54), a4, sum3(dopri::kA51, a1, dopri::kA52, a2, dopri::kA53, a3)),
            v);
        const V a5 = acc(th5, v5, dopri::kC5);
        const V th6 = hn::MulAdd(
            h,
            hn::MulAdd(C(dopri::kA65), v5,
                       hn::MulAdd(C(dopri::kA64), v4,
                                  sum3(dopri::kA61, v1, dopri::kA62, v2, dopri::kA63, v3))),
            th);
        const V v6 = hn::MulAdd(
            h,
            hn::MulAdd(C(dopri::kA65), a5,
                       hn::MulAdd(C(dopri::kA64), a4,
                                  sum3(dopri::kA61, a1, dopri::kA62, a2, dopri::kA63, a3))),
            v);
        // Stages 6 and 7 are both at the step's end: one drive evaluation for the two.
        V i1e = amp1, i2e = amp2;
        if constexpr (!kConstant) {
          V sx, cx;
          SinCos(d, hn::Mul(om, hn::Add(h, tau)), &sx, &cx);
          i1e = hn::Mul(amp1, sx);
          i2e = hn::Mul(amp2, hn::MulSub(sx, cp, hn::Mul(cx, sp)));
        }
        const V a6 = Acceleration<kLaw>(d, k, th6, v6, i1e, i2e);
        const V th7 = hn::MulAdd(
            h,
            hn::MulAdd(C(dopri::kA76), v6,
                       hn::MulAdd(C(dopri::kA75), v5,
                                  sum3(dopri::kA71, v1, dopri::kA73, v3, dopri::kA74, v4))),
            th);
        const V v7 = hn::MulAdd(
            h,
            hn::MulAdd(C(dopri::kA76), a6,
                       hn::MulAdd(C(dopri::kA75), a5,
                                  sum3(dopri::kA71, a1, dopri::kA73, a3, dopri::kA74, a4))),
            v);
        const V a7 = Acceleration<kLaw>(d, k, th7, v7, i1e, i2e);
        const V e_th = hn::Mul(
            h, hn::MulAdd(
                   C(dopri::kE7), v7,
                   hn::MulAdd(C(dopri::kE6), v6,
                              hn::MulAdd(C(dopri::kE5), v5,
                                         sum3(dopri::kE1, v1, dopri::kE3, v3, dopri::kE4, v4)))));
        const V e_v = hn::Mul(
            h, hn::MulAdd(
                   C(dopri::kE7), a7,
                   hn::MulAdd(C(dopri::kE6), a6,
                              hn::MulAdd(C(dopri::kE5), a5,
                                         sum3(dopri::kE1, a1, dopri::kE3, a3, dopri::kE4, a4)))));
        const V st = hn::MulAdd(rtol, hn::Max(hn::Abs(th), hn::Abs(th7)), atol);
        const V sv = hn::MulAdd(rtol, hn::Max(hn::Abs(v), hn::Abs(v7)), atol);
        const V et = hn::Div(e_th, st), ev = hn::Div(e_v, sv);
        const V err = hn::Sqrt(hn::Mul(half, hn::MulAdd(et, et, hn::Mul(ev, ev))));
        // The controller (dopri::Update).
        const auto bad = hn::And(hn::Gt(err, one), hn::Lt(err, inf));
        const auto accepted = hn::Or(hn::Not(bad), hn::Le(h, min_step));
        const V le = hn::Log(d, hn::IfThenElse(hn::Gt(err, min_error), err, min_error));
        V q = hn::Mul(hn::Exp(d, hn::MulSub(C(dopri::kExponent), le,
                                            hn::Mul(C(dopri::kPrevExponent), f[kLogPrev][u]))),
                      inv_safety);
        q = hn::Min(hn::Max(q, q_min), q_max);
        q = hn::IfThenElse(hn::Ne(f[kRejected][u], zero), hn::Max(q, one), q);
        V h_next = hn::Div(h, q);
        h_next = hn::IfThenElse(ends, hn::Max(h_next, f[kH][u]), h_next);
        if (!hn::AllTrue(d, accepted)) {
          const V qr = hn::Min(
              hn::Mul(hn::Exp(d, hn::Mul(C(dopri::kRejectExponent), le)), inv_safety), q_max);
          h_next = hn::IfThenElse(accepted, h_next, hn::Div(h, qr));
        }
        f[kH][u] = hn::Min(h_next, f[kMaxStep][u]);
        f[kLogPrev][u] = hn::IfThenElse(accepted, hn::Max(le, log_min_prev), f[kLogPrev][u]);
        f[kRejected][u] = hn::IfThenElseZero(hn::Not(accepted), one);
        f[kNAccepted][u] = hn::Add(f[kNAccepted][u], hn::IfThenElseZero(accepted, f[kActive][u]));
        f[kNRejected][u] = hn::Add(f[kNRejected][u], hn::IfThenElse(accepted, zero, f[kActive][u]));
        // Accepted lanes move on.
        const auto turns = hn::And(accepted, hn::Or(hn::And(hn::Gt(v, zero), hn::Le(v7, zero)),
                                                    hn::And(hn::Lt(v, zero), hn::Ge(v7, zero))));
        if (!kConstant && !hn::AllFalse(d, turns)) {
          hn::StoreU(th, d, old_th.data());
          hn::StoreU(v, d, old_v.data());
          hn::StoreU(th7, d, new_th.data());
          hn::StoreU(v7, d, new_v.data());
          hn::StoreU(h, d, step.data());
          hn::StoreU(hn::IfThenElseZero(turns, f[kActive][u]), d, turn.data());
          for (int l = 0; l < w; ++l) {
            double extremum = 0.0;
            if (turn[l] != 0.0 && HermiteExtremum(old_th[l], old_v[l], new_th[l], new_v[l], step[l],
                                                  &extremum, nullptr))
              source->OnExtremum(u * w + l, extremum, old_v[l] > 0);
          }
        }
        const auto ended = hn::And(accepted, ends);
        f[kTh][u] = hn::IfThenElse(accepted, th7, th);
        f[kV][u] = hn::IfThenElse(accepted, v7, v);
        f[kAcc][u] = hn::IfThenElse(accepted, a7, a1);
        f[kTau][u] =
            hn::IfThenElse(accepted, hn::IfThenElseZero(hn::Not(ends), hn::Add(tau, h)), tau);
        f[kLo][u] = hn::Min(f[kLo][u], f[kTh][u]);
        f[kHi][u] = hn::Max(f[kHi][u], f[kTh][u]);
        f[kEnds][u] = hn::IfThenElseZero(ended, one);
        period_end = period_end || !hn::AllFalse(d, ended);
      }
    }
    for (int field = 0; field < kFields; ++field)
      for (int u = 0; u < kUnroll; ++u) hn::StoreU(f[field][u], d, row(field) + u * w);
    for (int lane = 0; lane < lanes; ++lane) {
      if (row(kEnds)[lane] == 0.0) continue;
      if (row(kActive)[lane] != 0.0 && source->AfterPeriod(lane, row(kTh)[lane], row(kV)[lane],
                                                           row(kLo)[lane], row(kHi)[lane])) {
        const double n_accepted = row(kNAccepted)[lane], n_rejected = row(kNRejected)[lane];
        load(lane);
        row(kNAccepted)[lane] = n_accepted;
        row(kNRejected)[lane] = n_rejected;
      } else {
        reset_period(lane);
      }
    }
  }
  if (counts != nullptr) {
    for (int lane = 0; lane < lanes; ++lane) {
      counts->accepted += row(kNAccepted)[lane];
      counts->rejected += row(kNRejected)[lane];
    }
  }
}

void RunSweptLanesAdaptiveImpl(const KernelCoefficients& k, const StepControl& c,
                               SweptLaneSource* source, StepCounts* counts) {
  ForLaw(k.law, [&](auto law) {
    RunSweptLanesAdaptiveBody<decltype(law)::value, false>(k, c, source, counts);
  });
}

void RunLanesAdaptiveImpl(const KernelCoefficients& k, const StepControl& c, double interval_s,
                          LaneSource* source, StepCounts* counts) {
  kernel_detail::ConstantCurrentSource swept(source, interval_s);
  ForLaw(k.law, [&](auto law) {
    RunSweptLanesAdaptiveBody<decltype(law)::value, true>(k, c, &swept, counts);
  });
}

int LanesImpl() { return kUnroll * static_cast<int>(hn::Lanes(hn::ScalableTag<double>())); }

}  // namespace HWY_NAMESPACE
}  // namespace magpend
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include <algorithm>
#include <cmath>
#include <numbers>

namespace magpend {

HWY_EXPORT(RunLanesImpl);
HWY_EXPORT(LanesImpl);
HWY_EXPORT(AccelerationsImpl);
HWY_EXPORT(RunSweptLanesImpl);
HWY_EXPORT(RunSweptLanesAdaptiveImpl);
HWY_EXPORT(RunLanesAdaptiveImpl);

KernelCoefficients KernelCoefficientsFor(const Pendulum& pendulum) {
  const PendulumParameters& p = pendulum.parameters();
  KernelCoefficients k;
  k.inv_j = 1.0 / p.j_kg_m2;
  k.c = p.c_nm_per_rad;
  k.gamma = p.gamma_nm;
  k.beta = p.beta_nm_s_per_rad;
  k.mc = p.mc_nm;
  k.dm = p.ms_nm - p.mc_nm;
  k.inv_vs2 = 1.0 / (p.vs_rad_per_s * p.vs_rad_per_s);
  k.chi = p.chi_s_per_rad;
  k.linear_friction = p.beta_nm_s_per_rad + p.chi_s_per_rad * p.ms_nm;
  k.alpha = p.alpha_rad;
  k.model = pendulum.kind();
  k.coefficients = pendulum.coefficients();
  k.sin_a = std::sin(p.alpha_rad);
  k.cos_a = std::cos(p.alpha_rad);
  switch (pendulum.kind()) {
    case ModelKind::kCharges:
      k.law = 0;
      k.sigma = p.sigma_nm_per_a;
      k.one_plus_eps = 1.0 + p.Epsilon();
      break;
    case ModelKind::kFitted:
      k.law = 1;
      k.two_a_over_b = 2.0 * p.a_nm_rad_per_a / p.b_rad2;
      k.inv_b = 1.0 / p.b_rad2;
      break;
    case ModelKind::kApproximate: {
      k.law = 2;
      const auto rc = ApproximateModelCoefficients(p.sigma_nm_per_a, p.Epsilon(), p.eta_reading);
      k.eta = rc.eta;
      k.mu2 = rc.mu_rad * rc.mu_rad;
      break;
    }
  }
  return k;
}

ChunkPlan ChunkPlan::Periodic(double frequency_hz, double phase_rad, int steps) {
  ChunkPlan p;
  p.steps = steps;
  p.step_s = 1.0 / (frequency_hz * steps);
  p.drive_1.resize(3 * static_cast<std::size_t>(steps));
  p.drive_2.resize(p.drive_1.size());
  for (int j = 0; j < steps; ++j) {
    for (int s = 0; s < 3; ++s) {
      // Phase ωt of stage s of step j, from the index: 2π (j + s/2) / steps.
      const double phase = 2.0 * std::numbers::pi * (j + 0.5 * s) / steps;
      p.drive_1[3 * j + s] = std::sin(phase);
      p.drive_2[3 * j + s] = std::sin(phase - phase_rad);
    }
  }
  return p;
}

ChunkPlan ChunkPlan::Constant(double step_s, int steps) {
  ChunkPlan p;
  p.steps = steps;
  p.step_s = step_s;
  p.drive_1.assign(3 * static_cast<std::size_t>(steps), 1.0);
  p.drive_2 = p.drive_1;
  return p;
}

namespace {

double ScalarAcceleration(const KernelCoefficients& k, double th, double v, double i1, double i2) {
  return eom::Acceleration(k.model, k.coefficients, th, v, i1, i2);
}

}  // namespace

void RunLanesScalar(const KernelCoefficients& k, const ChunkPlan& plan, LaneSource* source) {
  const double h = plan.step_s;
  LaneStart s;
  while (source->Load(0, &s)) {
    double th = s.theta, v = s.velocity;
    for (bool done = false; !done;) {
      double lo = th, hi = th;
      for (int j = 0; j < plan.steps; ++j) {
        const double* d1 = plan.drive_1.data() + 3 * j;
        const double* d2 = plan.drive_2.data() + 3 * j;
        const double k1 =
            ScalarAcceleration(k, th, v, s.amplitude_1 * d1[0], s.amplitude_2 * d2[0]);
        const double th2 = th + 0.5 * h * v, v2 = v + 0.5 * h * k1;
        const double k2 =
            ScalarAcceleration(k, th2, v2, s.amplitude_1 * d1[1], s.amplitude_2 * d2[1]);
        const double th3 = th + 0.5 * h * v2, v3 = v + 0.5 * h * k2;
        const double k3 =
            ScalarAcceleration(k, th3, v3, s.amplitude_1 * d1[1], s.amplitude_2 * d2[1]);
        const double th4 = th + h * v3, v4 = v + h * k3;
        const double k4 =
            ScalarAcceleration(k, th4, v4, s.amplitude_1 * d1[2], s.amplitude_2 * d2[2]);
        th += h / 6.0 * (v + 2.0 * (v2 + v3) + v4);
        v += h / 6.0 * (k1 + 2.0 * (k2 + k3) + k4);
        lo = std::min(lo, th);
        hi = std::max(hi, th);
      }
      done = source->AfterChunk(0, th, v, lo, hi);
    }
  }
}

void RunSweptLanesScalar(const KernelCoefficients& k, SweptLaneSource* source) {
  SweptLaneStart s;
  while (source->Load(0, &s)) {
    const int n = std::max(1, s.steps_per_period);
    const double h = 1.0 / (s.frequency_hz * n);
    double th = s.theta, v = s.velocity;
    for (bool done = false; !done;) {
      double lo = th, hi = th;
      for (int j = 0; j < n; ++j) {
        double i1[3], i2[3];
        for (int st = 0; st < 3; ++st) {
          const double phase = 2.0 * std::numbers::pi * (j + 0.5 * st) / n;
          i1[st] = s.amplitude_1 * std::sin(phase);
          i2[st] = s.amplitude_2 * std::sin(phase - s.phase_rad);
        }
        const double k1 = ScalarAcceleration(k, th, v, i1[0], i2[0]);
        const double th2 = th + 0.5 * h * v, v2 = v + 0.5 * h * k1;
        const double k2 = ScalarAcceleration(k, th2, v2, i1[1], i2[1]);
        const double th3 = th + 0.5 * h * v2, v3 = v + 0.5 * h * k2;
        const double k3 = ScalarAcceleration(k, th3, v3, i1[1], i2[1]);
        const double th4 = th + h * v3, v4 = v + h * k3;
        const double k4 = ScalarAcceleration(k, th4, v4, i1[2], i2[2]);
        const double th_new = th + h / 6.0 * (v + 2.0 * (v2 + v3) + v4);
        const double v_new = v + h / 6.0 * (k1 + 2.0 * (k2 + k3) + k4);
        double extremum = 0.0;
        if (HermiteExtremum(th, v, th_new, v_new, h, &extremum, nullptr))
          source->OnExtremum(0, extremum, v > 0);
        th = th_new;
        v = v_new;
        lo = std::min(lo, th);
        hi = std::max(hi, th);
      }
      done = source->AfterPeriod(0, th, v, lo, hi);
    }
  }
}

namespace {

// RunSweptLanesAdaptiveScalar, and with kConstant RunLanesAdaptiveScalar (see the vector body).
template <bool kConstant>
void AdaptiveScalar(const KernelCoefficients& k, const StepControl& c, SweptLaneSource* source,
                    StepCounts* counts) {
  SweptLaneStart s;
  StepCounts n;
  while (source->Load(0, &s)) {
    const double period = 1.0 / s.frequency_hz;
    const double omega = 2.0 * std::numbers::pi * s.frequency_hz;
    const double max_step = kConstant ? c.max_step_s : dopri::MaxStep(c, period);
    double tau = 0.0, h = 0.0;
    // θ̈ at (θ, θ̇) and time t within the period.
    const auto acc_at = [&](double th, double v, double t) {
      if constexpr (kConstant) return ScalarAcceleration(k, th, v, s.amplitude_1, s.amplitude_2);
      const double phase = omega * t;
      return ScalarAcceleration(k, th, v, s.amplitude_1 * std::sin(phase),
                                s.amplitude_2 * std::sin(phase - s.phase_rad));
    };
    const auto stage = [&](double th, double v, double ci) { return acc_at(th, v, tau + ci * h); };
    double th = s.theta, v = s.velocity, a = acc_at(th, v, 0.0);
    dopri::Controller control;
    control.h = std::min(c.first_step_s, max_step);
    for (bool done = false; !done;) {
      double lo = th, hi = th;
      for (bool ended = false; !ended;) {
        bool ends = false;
        h = dopri::TrialStep(control.h, tau, period, &ends);
        dopri::StepResult<double> r;
        dopri::Step(stage, th, v, a, h, &r);
        const double err = dopri::ScaledError(c.rtol, c.atol, th, v, r.theta, r.velocity,
                                              r.error_theta, r.error_velocity);
        if (!dopri::Update(c, max_step, h, ends, err, &control)) {
          ++n.rejected;
          continue;
        }
        ++n.accepted;
        double extremum = 0.0;
        if (!kConstant && HermiteExtremum(th, v, r.theta, r.velocity, h, &extremum, nullptr))
          source->OnExtremum(0, extremum, v > 0);
        th = r.theta;
        v = r.velocity;
        a = r.acceleration;
        tau = ends ? 0.0 : tau + h;
        lo = std::min(lo, th);
        hi = std::max(hi, th);
        ended = ends;
      }
      done = source->AfterPeriod(0, th, v, lo, hi);
    }
  }
  if (counts != nullptr) {
    counts->accepted += n.accepted;
    counts->rejected += n.rejected;
  }
}

}  // namespace

void RunSweptLanesAdaptiveScalar(const KernelCoefficients& k, const StepControl& c,
                                 SweptLaneSource* source, StepCounts* counts) {
  AdaptiveScalar<false>(k, c, source, counts);
}

void RunLanesAdaptiveScalar(const KernelCoefficients& k, const StepControl& c, double interval_s,
                            LaneSource* source, StepCounts* counts) {
  kernel_detail::ConstantCurrentSource swept(source, interval_s);
  AdaptiveScalar<true>(k, c, &swept, counts);
}

void RunLanesAdaptive(const KernelCoefficients& k, const StepControl& control, double interval_s,
                      LaneSource* source, StepCounts* counts) {
  HWY_DYNAMIC_DISPATCH(RunLanesAdaptiveImpl)(k, control, interval_s, source, counts);
}

void RunSweptLanesAdaptive(const KernelCoefficients& k, const StepControl& control,
                           SweptLaneSource* source, StepCounts* counts) {
  HWY_DYNAMIC_DISPATCH(RunSweptLanesAdaptiveImpl)(k, control, source, counts);
}

void RunSweptLanes(const KernelCoefficients& k, SweptLaneSource* source) {
  HWY_DYNAMIC_DISPATCH(RunSweptLanesImpl)(k, source);
}

void RunLanes(const KernelCoefficients& k, const ChunkPlan& plan, LaneSource* source) {
  HWY_DYNAMIC_DISPATCH(RunLanesImpl)(k, plan, source);
}

void KernelAccelerations(const KernelCoefficients& k, std::size_t n, const double* theta,
                         const double* velocity, const double* i1, const double* i2, double* out) {
  HWY_DYNAMIC_DISPATCH(AccelerationsImpl)(k, n, theta, velocity, i1, i2, out);
}

int EnsembleLanes() { return HWY_DYNAMIC_DISPATCH(LanesImpl)(); }

std::string EnsembleTarget() {
  // The best target both compiled in and supported (what dynamic dispatch picks).
  const auto targets = hwy::SupportedAndGeneratedTargets();
  return targets.empty() ? "SCALAR" : hwy::TargetName(targets.front());
}

std::vector<std::string> EnsembleTargets() {
  std::vector<std::string> names;
  for (const int64_t t : hwy::SupportedAndGeneratedTargets()) names.push_back(hwy::TargetName(t));
  return names;
}

bool ForceEnsembleTarget(const std::string& name) {
  hwy::SetSupportedTargetsForTest(0);  // the search below sees every supported target
  if (name.empty()) return true;
  for (const int64_t t : hwy::SupportedAndGeneratedTargets()) {
    if (name == hwy::TargetName(t)) {
      hwy::SetSupportedTargetsForTest(t);
      return true;
    }
  }
  return false;  // left unrestricted
}

}  // namespace magpend
#endif  // HWY_ONCE
