// The trajectory fit's Jacobian (forward sensitivities of the RK4 segments, fits/shooting.cpp),
// through Ceres' Problem::Evaluate, against the same residuals written again here with jets
// (to 1e-9 of each entry), for model 1 with free coil angles, model 2 with α₂ tied to α₁ and no
// slot free; and the residuals with and without the Jacobian bit for bit the same (the cost
// Ceres compares across steps).
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include "fits/shooting.hpp"

namespace magpend {
namespace {

using namespace fit_slot;  // NOLINT: the slots name the parameters
using shooting::kNumParams;

constexpr double kPi = std::numbers::pi;

// A 0.6 s log at 1 kHz: a swing through both coils' peaks, two sine currents, a few samples with
// reduced weight (as the Huber rounds leave them).
shooting::LogData Log() {
  shooting::LogData d;
  for (int k = 0; k <= 600; ++k) {
    const double t = 1e-3 * k;
    d.t.push_back(t);
    d.theta.push_back(0.7 * std::sin(2 * kPi * 1.3 * t));
    d.velocity.push_back(0.7 * 2 * kPi * 1.3 * std::cos(2 * kPi * 1.3 * t));
    d.i1.push_back(0.9 * std::sin(2 * kPi * 2.0 * t));
    d.i2.push_back(-0.7 * std::cos(2 * kPi * 2.0 * t + 0.3));
    d.mask.push_back(1.0);
    d.weight.push_back(k % 97 == 5 ? 0.3 : 1.0);
  }
  d.acceleration.assign(d.t.size(), 0.0);
  return d;
}

double Values(int slot) {
  static const double v[kNumParams] = {6.787e-4, 2.0e-4, 0.0174, 0.058,  2.6e-4, 6.8e-4, 0.456,
                                       3.73,     0.527,  0.521,  6.0e-4, 0.0032, 0.0425, 0.0182};
  return v[slot];
}

// The reference: one segment's residuals written again here with ceres::Jet, directions
// 0..9 the free slots, then the offset, the start state and the next segment's start state;
// the same scheme (RK4 substeps with linear currents, residuals at the samples, continuity
// rows) with every derivative from the jets, to compare the sensitivities against.
using J = ceres::Jet<double, 16>;
constexpr int kOffsetDirection = 10, kStartDirection = 11, kNextDirection = 13;

std::vector<J> ReferenceResiduals(const shooting::Shared& sh, const shooting::Segment& seg,
                                  const std::vector<int>& free, const double* x, double offset,
                                  const double* start, const double* next) {
  J p[kNumParams];
  for (int k = 0; k < kNumParams; ++k) p[k] = J(x[k] * sh.scale[k]);
  for (std::size_t j = 0; j < free.size(); ++j)
    p[free[j]] = J(x[free[j]], static_cast<int>(j)) * sh.scale[free[j]];
  const ModelCoefficients<J> m = shooting::CoefficientsFromSlots(p, sh.tied_alpha);
  const J off(offset, kOffsetDirection);
  J th(start[0], kStartDirection), om(start[1], kStartDirection + 1);
  const shooting::LogData& d = *seg.data;
  const auto accel = [&](const J& theta, const J& velocity, double i1, double i2) {
    return eom::Acceleration(sh.model, m, theta, velocity, i1, i2);
  };
  std::vector<J> r;
  for (int k = seg.first;; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    if (k < seg.last || seg.final)
      r.push_back((th + off - d.theta[kk]) * (sh.inv_sigma * d.weight[kk]));
    if (k == seg.last) break;
    const double h = (d.t[kk + 1] - d.t[kk]) / sh.substeps;
    for (int sub = 0; sub < sh.substeps; ++sub) {
      const auto current = [&](const std::vector<double>& i, double frac) {
        return i[kk] + (sub + frac) * (i[kk + 1] - i[kk]) / sh.substeps;
      };
      const double a1 = current(d.i1, 0), a2 = current(d.i2, 0);
      const double m1 = current(d.i1, 0.5), m2 = current(d.i2, 0.5);
      const double e1 = current(d.i1, 1), e2 = current(d.i2, 1);
      const J v1 = om, a_1 = accel(th, om, a1, a2);
      const J v2 = om + 0.5 * h * a_1, a_2 = accel(th + 0.5 * h * v1, v2, m1, m2);
      const J v3 = om + 0.5 * h * a_2, a_3 = accel(th + 0.5 * h * v2, v3, m1, m2);
      const J v4 = om + h * a_3, a_4 = accel(th + h * v3, v4, e1, e2);
      th += (h / 6.0) * (v1 + 2.0 * v2 + 2.0 * v3 + v4);
      om += (h / 6.0) * (a_1 + 2.0 * a_2 + 2.0 * a_3 + a_4);
    }
  }
  if (next != nullptr) {
    r.push_back((th - J(next[0], kNextDirection)) * sh.inv_c_theta);
    r.push_back((om - J(next[1], kNextDirection + 1)) * sh.inv_c_velocity);
  }
  return r;
}

struct Case {
  std::string name;
  ModelKind model;
  bool tied;
  std::vector<int> free;
};

void CheckJacobian(const Case& c) {
  SCOPED_TRACE(c.name);
  const std::vector<shooting::LogData> data = {Log()};
  shooting::Shared sh{};
  sh.model = c.model;
  sh.inv_sigma = 1.0 / 4.5e-4;
  sh.substeps = 4;
  sh.tied_alpha = c.tied;
  sh.inv_c_theta = 10.0 / 4.5e-4;
  sh.inv_c_velocity = 1.0 / 4.5e-4;
  std::vector<double> x0(kNumParams);
  for (int k = 0; k < kNumParams; ++k) {
    sh.scale[k] = Values(k);
    sh.lower[k] = 0.1;
    sh.upper[k] = 10.0;
    x0[static_cast<std::size_t>(k)] = 1.0 + 0.01 * k;  // off the scale, so that x·scale ≠ scale
  }
  shooting::Shooting s = shooting::CutSegments(data, 0.25, x0);
  ASSERT_EQ(s.segments.size(), 2u);  // 250 samples, then 350 with the tail
  // Start states off the log, so that the continuity residuals are not 0.
  for (std::size_t k = 0; k < s.segments.size(); ++k) {
    s.state(k)[0] += 0.01;
    s.state(k)[1] -= 0.05;
  }
  *s.offset(0) = 0.002;
  shooting::Freedom f;
  f.slot.assign(kNumParams, false);
  for (int k : c.free) f.slot[static_cast<std::size_t>(k)] = true;
  f.offset = {true};
  ceres::Problem problem;
  shooting::BuildProblem(sh, f, &s, &problem);

  // Columns: the free slots (the SubsetManifold's tangent space), the offset, each start state.
  ceres::Problem::EvaluateOptions eo;
  if (!c.free.empty()) eo.parameter_blocks.push_back(s.x());  // else constant: no columns
  eo.parameter_blocks.push_back(s.offset(0));
  for (std::size_t k = 0; k < s.segments.size(); ++k) eo.parameter_blocks.push_back(s.state(k));
  double cost = 0.0, cost_plain = 0.0;
  std::vector<double> r, r_plain;
  ceres::CRSMatrix jac;
  ASSERT_TRUE(problem.Evaluate(eo, &cost, &r, nullptr, &jac));
  ASSERT_TRUE(problem.Evaluate(eo, &cost_plain, &r_plain, nullptr, nullptr));
  ASSERT_EQ(r.size(), r_plain.size());
  for (std::size_t i = 0; i < r.size(); ++i) ASSERT_EQ(r[i], r_plain[i]) << "row " << i;
  EXPECT_EQ(cost, cost_plain);

  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(jac.num_rows, jac.num_cols);
  for (int i = 0; i < jac.num_rows; ++i)
    for (int p = jac.rows[static_cast<std::size_t>(i)];
         p < jac.rows[static_cast<std::size_t>(i) + 1]; ++p)
      dense(i, jac.cols[static_cast<std::size_t>(p)]) = jac.values[static_cast<std::size_t>(p)];
  const int nfree = static_cast<int>(c.free.size());
  ASSERT_EQ(jac.num_cols, nfree + 1 + 2 * static_cast<int>(s.segments.size()));
  Eigen::MatrixXd reference = Eigen::MatrixXd::Zero(jac.num_rows, jac.num_cols);
  int row = 0;
  for (std::size_t k = 0; k < s.segments.size(); ++k) {
    const shooting::Segment& seg = s.segments[k];
    const std::vector<J> r = ReferenceResiduals(sh, seg, c.free, s.x(), *s.offset(0), s.state(k),
                                                seg.final ? nullptr : s.state(k + 1));
    for (const J& v : r) {
      EXPECT_NEAR(v.a, r_plain[static_cast<std::size_t>(row)],
                  1e-12 * std::max(1.0, std::abs(v.a)));
      for (int j = 0; j < nfree; ++j) reference(row, j) = v.v[j];
      reference(row, nfree) = v.v[kOffsetDirection];
      const int state_col = nfree + 1 + 2 * static_cast<int>(k);
      reference(row, state_col) = v.v[kStartDirection];
      reference(row, state_col + 1) = v.v[kStartDirection + 1];
      if (!seg.final) {
        reference(row, state_col + 2) = v.v[kNextDirection];
        reference(row, state_col + 3) = v.v[kNextDirection + 1];
      }
      ++row;
    }
  }
  ASSERT_EQ(row, jac.num_rows);
  double worst = 0.0;
  for (int col = 0; col < jac.num_cols; ++col) {
    const double column_scale = reference.col(col).cwiseAbs().maxCoeff();
    ASSERT_GT(column_scale, 0.0) << "column " << col << " is zero";
    for (int i = 0; i < jac.num_rows; ++i) {
      const double err = std::abs(dense(i, col) - reference(i, col)) /
                         (std::abs(reference(i, col)) + 1e-12 * column_scale);
      worst = std::max(worst, err);
      ASSERT_LT(err, 1e-9) << "row " << i << ", column " << col << ": " << dense(i, col)
                           << " against " << reference(i, col);
    }
  }
  char text[32];
  std::snprintf(text, sizeof text, "%.2e", worst);
  ::testing::Test::RecordProperty("worst_relative_" + c.name, text);
}

TEST(SegmentJacobian, MatchesCentralDifferencesOfTheResiduals) {
  CheckJacobian({"model_1_free_angles",
                 ModelKind::kCharges,
                 false,
                 {kBeta, kAlpha1, kAlpha2, kSigma, kEpsilon}});
  CheckJacobian({"model_2_tied_angles",
                 ModelKind::kFitted,
                 true,
                 {kJ, kC, kGamma, kMc, kMs, kVs, kChi, kAlpha1, kA, kB}});
  CheckJacobian({"model_1_no_slot_free", ModelKind::kCharges, false, {}});
}

}  // namespace
}  // namespace magpend
