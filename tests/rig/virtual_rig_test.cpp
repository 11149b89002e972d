// The virtual rig: deterministic, physical (free decay near the small-oscillation frequency, the
// supply clipping the coil current), and its logs are valid logs.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "core/rig/virtual_rig.hpp"
#include "fits/sigma_fit.hpp"

namespace magpend {
namespace {

RigBuild Build() {
  RigBuild b;
  b.pendulum = PaperParameters();
  b.pendulum.sigma_nm_per_a = FitSigmaToModel2(b.pendulum, {}).sigma_nm_per_a;
  return b;
}

TEST(VirtualRig, SameSeedSameLogOtherSeedOtherJitter) {
  RigBuild b = Build();
  RigRun r{.drive = "sine",
           .frequency_hz = 3.0,
           .amplitude_1_a = 0.5,
           .amplitude_2_a = 0.5,
           .duration_s = 0.5,
           .initial_state = {0.2, 0.0}};
  const EncoderLog a = SimulateRig(b, r, nullptr);
  const EncoderLog again = SimulateRig(b, r, nullptr);
  EXPECT_EQ(a.t_s, again.t_s);
  EXPECT_EQ(a.counts, again.counts);
  EXPECT_EQ(a.i1_a, again.i1_a);
  b.seed = 2;
  const EncoderLog other = SimulateRig(b, r, nullptr);
  EXPECT_NE(a.t_s, other.t_s);
  ASSERT_EQ(a.t_s.size(), 501u);
}

TEST(VirtualRig, FreeDecayRingsNearTheSmallOscillationFrequency) {
  const RigBuild b = Build();
  nlohmann::json truth;
  const EncoderLog log = SimulateRig(
      b, RigRun{.drive = "none", .duration_s = 6.0, .initial_state = {0.15, 0.0}}, &truth);
  // Upward zero crossings of the counts give the period.
  std::vector<double> up;
  for (std::size_t k = 1; k < log.counts.size(); ++k)
    if (log.counts[k - 1] < 0 && log.counts[k] >= 0) up.push_back(log.t_s[k]);
  ASSERT_GE(up.size(), 5u);
  const double f = (up.size() - 1) / (up.back() - up.front());
  const PendulumParameters& p = b.pendulum;
  const double f0 = std::sqrt((p.c_nm_per_rad + p.gamma_nm) / p.j_kg_m2) / (2 * std::numbers::pi);
  EXPECT_NEAR(f, f0, 0.05 * f0);  // no current, no magnetic torque: the mechanical frequency
  // It decays: the last swing is smaller than the first.
  double first = 0, last = 0;
  for (std::size_t k = 0; k < 600; ++k) first = std::max(first, std::abs(log.counts[k]));
  for (std::size_t k = log.counts.size() - 600; k < log.counts.size(); ++k)
    last = std::max(last, std::abs(log.counts[k]));
  EXPECT_LT(last, 0.7 * first);
  EXPECT_EQ(truth["seed"], 1);
  // Counts are whole numbers and the log reads back through the parser.
  for (double c : log.counts) EXPECT_EQ(c, std::floor(c));
  const EncoderLog back = ParseEncoderLog(FormatEncoderLog(log), "rig.csv");
  EXPECT_EQ(back.counts, log.counts);
  EXPECT_EQ(back.metadata.at("source"), "virtual rig (magpend), not a measurement");
}

TEST(VirtualRig, TheSupplyClipsTheCoilCurrent) {
  // A 4 A command needs 42 V across 10.6 Ω: the 30 V supply caps the current at 30/10.6 A.
  const RigBuild b = Build();
  const EncoderLog log = SimulateRig(
      b,
      RigRun{
          .drive = "ramp", .ramp_from_a = {4.0, 4.0}, .ramp_to_a = {4.0, 4.0}, .duration_s = 0.2},
      nullptr);
  double tail = 0;
  for (std::size_t k = log.i1_a.size() - 50; k < log.i1_a.size(); ++k) tail += log.i1_a[k] / 50;
  EXPECT_NEAR(tail, b.supply_v / b.resistance_ohm, 0.01);
}

TEST(VirtualRig, RejectsAnUnknownDrive) {
  EXPECT_THROW(SimulateRig(Build(), RigRun{.drive = "square"}, nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace magpend
