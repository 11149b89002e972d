// Encoder logs: the CSV round trip, LVM, and every bad input with its file and line.
#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "core/io/encoder_log.hpp"

namespace magpend {
namespace {

const char* kLog = R"(# magpend-log: 1
# encoder_counts_per_rev: 4000
# alpha_rad: 0.5235987755982988
# sample_rate_hz: 1000
# drive: sine                      (or: none, constant, recorded)
# drive_frequency_hz: 3.0
# drive_amplitude_1_A: 0.5
# drive_amplitude_2_A: 0.5
# drive_phase_rad: 0
# rig: virtual, seed 7
t_s,encoder_counts,i1_A,i2_A
0.000,0,0.0,0.0
0.001,10,0.01,0.01
0.002,20,0.02,0.02
0.003,1000,0.03,0.03
)";

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

std::string ErrorOf(const std::string& text) {
  try {
    ParseEncoderLog(text, "run.csv");
  } catch (const LogError& e) {
    return e.what();
  }
  return "";
}

TEST(EncoderLog, ReadsHeaderColumnsAndKeepsUnknownKeys) {
  const EncoderLog log = ParseEncoderLog(kLog, "run.csv");
  EXPECT_EQ(log.drive, "sine");
  EXPECT_DOUBLE_EQ(log.drive_frequency_hz, 3.0);
  EXPECT_DOUBLE_EQ(log.counts_per_rev, 4000.0);
  ASSERT_EQ(log.t_s.size(), 4u);
  EXPECT_EQ(log.metadata.at("rig"), "virtual, seed 7");
  EXPECT_EQ(log.metadata.at("alpha_rad"), "0.5235987755982988");
  EXPECT_NEAR(log.ThetaRad()[3], 1000 * 2 * std::numbers::pi / 4000, 1e-15);
  EXPECT_TRUE(log.notes.empty());
}

TEST(EncoderLog, RoundTripsThroughItsOwnWriter) {
  const EncoderLog a = ParseEncoderLog(kLog, "run.csv");
  const EncoderLog b = ParseEncoderLog(FormatEncoderLog(a), "again.csv");
  EXPECT_EQ(a.t_s, b.t_s);
  EXPECT_EQ(a.counts, b.counts);
  EXPECT_EQ(a.i1_a, b.i1_a);
  EXPECT_EQ(b.metadata.at("rig"), "virtual, seed 7");
  EXPECT_DOUBLE_EQ(b.drive_amplitude_2_a, 0.5);
}

TEST(EncoderLog, BadInputNamesFileLineAndProblem) {
  struct Case {
    const char* from;
    const char* to;
    const char* error;  // the message starts with this
  };
  const Case cases[] = {
      {"0.002,20,", "0.002,x20,", "run.csv:14: column 'encoder_counts': 'x20' is not a number"},
      {"0.002,20,0.02", "0.002,20,nan", "run.csv:14: column 'i1_A': nan is not finite"},
      {"0.002,20,", "0.001,20,", "run.csv:14: time does not increase"},
      {"0.003,1000", "0.009,1000", "run.csv:15: gap in time"},
      {"t_s,encoder_counts", "t_s,counts",
       "run.csv:11: required column 'encoder_counts' is missing"},
      {"# sample_rate_hz: 1000\n", "",
       "run.csv:1: required header key 'sample_rate_hz' is missing"},
      {"# drive_frequency_hz: 3.0\n", "",
       "run.csv:1: required header key 'drive_frequency_hz' is missing"},
      {"0.002,20,0.02,0.02", "0.002,20,0.02",
       "run.csv:14: row has 3 cells, the header (line 11) 4"},
      {"# magpend-log: 1", "# magpend-log: 2",
       "run.csv:1: magpend-log version '2' is not supported (this reader knows version 1)"},
      {"# encoder_counts_per_rev: 4000", "# encoder_counts_per_rev: 0",
       "run.csv:2: header key 'encoder_counts_per_rev' = 0 must be > 0"},
  };
  for (const Case& c : cases) {
    const std::string error = ErrorOf(Replace(kLog, c.from, c.to));
    EXPECT_EQ(error.rfind(c.error, 0), 0u) << "got: " << error;
  }
}

TEST(EncoderLog, A16BitCounterWrapIsUnwrappedAndSaid) {
  // 65530 → 4 is +10 counts through the 16-bit wrap; then back down through it.
  const std::string text =
      Replace(Replace(Replace(kLog, "0.000,0,", "0.000,65520,"), "0.001,10,", "0.001,65530,"),
              "0.002,20,", "0.002,4,");
  const EncoderLog log = ParseEncoderLog(Replace(text, "0.003,1000,", "0.003,65534,"), "w.csv");
  EXPECT_DOUBLE_EQ(log.counts[2], 65540.0);
  EXPECT_DOUBLE_EQ(log.counts[3], 65534.0);
  ASSERT_EQ(log.notes.size(), 1u);
  EXPECT_NE(log.notes[0].find("16-bit encoder counter wrapped 2 times"), std::string::npos);
}

const char* kLvm =
    "LabVIEW Measurement\t\nWriter_Version\t2\nSeparator\tTab\nDecimal_Separator\t.\n"
    "***End_of_Header***\t\n\nChannels\t3\nDelta_X\t0.001\t0.001\t0.001\n"
    "***End_of_Header***\t\nX_Value\tAngle\tI1\tI2\tComment\n"
    "0.000\t0.0\t0.1\t-0.1\t\n0.001\t0.9\t0.1\t-0.1\t\n0.002\t1.8\t0.1\t-0.1\n";

TEST(EncoderLog, LvmRoundTripsThroughItsWriter) {
  EncoderLog log;
  log.counts_per_rev = 4000;
  log.sample_rate_hz = 1000;
  log.metadata["seed"] = "3";
  for (int k = 0; k < 50; ++k) {
    log.t_s.push_back(k * 1e-3 + (k % 3) * 1e-6);
    log.counts.push_back(k * 7 - 100);
    log.i1_a.push_back(0.25 + k * 1e-3);
    log.i2_a.push_back(-0.5);
  }
  const EncoderLog back = ParseLvm(FormatLvm(log), "w.lvm", WrittenLvmChannels(4000));
  ASSERT_EQ(back.t_s.size(), 50u);
  EXPECT_DOUBLE_EQ(back.sample_rate_hz, 1000.0);
  for (std::size_t k = 0; k < 50; ++k) {
    EXPECT_DOUBLE_EQ(back.t_s[k], log.t_s[k]);
    EXPECT_DOUBLE_EQ(back.counts[k], log.counts[k]);
    EXPECT_DOUBLE_EQ(back.i1_a[k], log.i1_a[k]);
  }
}

TEST(EncoderLog, ReadsLvmWithMappedChannelsInDegrees) {
  const LvmChannels ch{.time = "X_Value",
                       .angle = "Angle",
                       .angle_unit = "deg",
                       .current_1 = "I1",
                       .current_2 = "I2"};
  const EncoderLog log = ParseLvm(kLvm, "run.lvm", ch);
  ASSERT_EQ(log.t_s.size(), 3u);
  EXPECT_DOUBLE_EQ(log.sample_rate_hz, 1000.0);
  EXPECT_NEAR(log.ThetaRad()[2], 1.8 * std::numbers::pi / 180, 1e-15);
  EXPECT_DOUBLE_EQ(log.i2_a[1], -0.1);
  EXPECT_EQ(log.drive, "recorded");
  const LvmChannels missing{.time = "X_Value",
                            .angle = "Theta",
                            .angle_unit = "deg",
                            .current_1 = "",
                            .current_2 = "",
                            .counts_per_rev = 4000.0};
  try {
    ParseLvm(kLvm, "run.lvm", missing);
    FAIL() << "a missing channel must be an error";
  } catch (const LogError& e) {
    EXPECT_STREQ(e.what(), "run.lvm:10: channel 'Theta' is not among the LVM columns");
  }
  EXPECT_THROW(ParseLvm(std::string("LabVIEW\n") + kLvm, "x.lvm", ch), LogError);
}

}  // namespace
}  // namespace magpend
