// Encoder logs (magpend CSV): the round trip, every bad input with its file and line, the
// spreadsheet dialects that are refused, the header's sample rate against the time column, counter
// wraps, glitches and faults, and files that are not regular or too large.
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "core/io/atomic_file.hpp"
#include "core/io/encoder_log.hpp"
#include "tests/testing/scratch_dir.hpp"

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
0.003,30,0.03,0.03
)";

const char* kHeader =
    "# magpend-log: 1\n# encoder_counts_per_rev: 4000\n# sample_rate_hz: 1000\n# drive: none\n"
    "t_s,encoder_counts\n";
constexpr int kHeaderLines = 5;

// A log of n samples at 1 kHz of a swing of ±500 counts at 1.5 Hz; counts(k) may change sample k.
template <class F>
std::string SwingLog(int n, F counts) {
  std::string s = kHeader;
  for (int k = 0; k < n; ++k) {
    const double t = k * 1e-3;
    const double c = std::round(500 * std::sin(2 * std::numbers::pi * 1.5 * t));
    char row[64];
    std::snprintf(row, sizeof row, "%.3f,%.17g\n", t, counts(k, c));
    s += row;
  }
  return s;
}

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
  // No quantisation convention: θ is the count times the count's angle.
  EXPECT_DOUBLE_EQ(log.ThetaRad()[3], 30 * 2 * std::numbers::pi / 4000);
  EXPECT_TRUE(log.notes.empty());
  EXPECT_TRUE(log.excluded.empty());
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

TEST(EncoderLog, AcceptsCrlfAndAByteOrderMark) {
  std::string crlf;
  for (char c : std::string(kLog)) {
    if (c == '\n') crlf += '\r';
    crlf += c;
  }
  const EncoderLog log = ParseEncoderLog("\xEF\xBB\xBF" + crlf, "win.csv");
  ASSERT_EQ(log.t_s.size(), 4u);
  EXPECT_EQ(log.drive, "sine");
  EXPECT_DOUBLE_EQ(log.counts[3], 30.0);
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
      {"0.003,30", "0.009,30", "run.csv:15: gap in time"},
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
      {"t_s,encoder_counts,i1_A,i2_A", "t_s,encoder_counts,i1_A,t_s",
       "run.csv:11: column 't_s' appears twice (columns 1 and 4)"},
      {"# sample_rate_hz: 1000", "# sample_rate_hz: 1000,0",
       "run.csv:4: column 'sample_rate_hz': '1000,0' is not a number (a decimal comma"},
      // A header value in Latin-1 (kept as metadata and printed: it must be UTF-8).
      {"# magpend-log: 1\n", "# magpend-log: 1\n# operator: M\xFCller\n",
       "run.csv:2: the header line 'operator: M\\xFCller' is not valid UTF-8 (byte 0xFC): save the "
       "log as UTF-8"},
  };
  for (const Case& c : cases) {
    const std::string error = ErrorOf(Replace(kLog, c.from, c.to));
    EXPECT_EQ(error.rfind(c.error, 0), 0u) << "got: " << error;
  }
}

TEST(EncoderLog, SpreadsheetDialectsAreRefusedByName) {
  // A semicolon dialect with decimal commas (a German or Polish spreadsheet's export).
  std::string semi =
      "# magpend-log: 1\n# encoder_counts_per_rev: 4000\n# sample_rate_hz: 1000\n"
      "# drive: none\nt_s;encoder_counts;i1_A;i2_A\n0,000;0;0,0;0,0\n";
  std::string e = ErrorOf(semi);
  EXPECT_EQ(e.rfind("run.csv:5: the file is semicolon-separated with decimal commas", 0), 0u) << e;
  // Semicolons with points.
  e = ErrorOf(Replace(semi, "0,000;0;0,0;0,0", "0.000;0;0.0;0.0"));
  EXPECT_EQ(e.rfind("run.csv:5: the file is semicolon-separated:", 0), 0u) << e;
  // Decimal commas in a comma-separated file: more cells than columns.
  e = ErrorOf(Replace(kLog, "0.001,10,0.01,0.01", "0,001,10,0,01,0,01"));
  EXPECT_EQ(e.rfind("run.csv:13: row has 7 cells, the header (line 11) 4: this looks like decimal "
                    "commas",
                    0),
            0u)
      << e;
  // Tabs.
  e = ErrorOf(Replace(kLog, "t_s,encoder_counts,i1_A,i2_A", "t_s\tencoder_counts\ti1_A\ti2_A"));
  EXPECT_NE(e.find("the file is tab-separated"), std::string::npos) << e;
}

TEST(EncoderLog, AHeaderRateThatDisagreesWithTheTimeColumnIsAnError) {
  const std::string log = SwingLog(400, [](int, double c) { return c; });
  EXPECT_NO_THROW(ParseEncoderLog(log, "run.csv"));
  const std::string e = ErrorOf(Replace(log, "# sample_rate_hz: 1000", "# sample_rate_hz: 1"));
  EXPECT_EQ(e.rfind("run.csv:3: the header's sample_rate_hz = 1 Hz (an interval of 1 s) disagrees "
                    "with the time column, whose samples are 0.001 s apart (1000 Hz",
                    0),
            0u)
      << e;
  // 0.5 % off is an error too; 0.05 % (a clock's tolerance) is not.
  EXPECT_NE(ErrorOf(Replace(log, "# sample_rate_hz: 1000", "# sample_rate_hz: 1005")), "");
  EXPECT_EQ(ErrorOf(Replace(log, "# sample_rate_hz: 1000", "# sample_rate_hz: 1000.5")), "");
}

TEST(EncoderLog, A16BitCounterWrapIsUnwrappedAndSaid) {
  // The swing shifted to sit across the 16-bit counter's wrap: 65536 + c read as c when c < 0.
  const std::string text = SwingLog(1000, [](int, double c) { return c < 0 ? c + 65536 : c; });
  const EncoderLog log = ParseEncoderLog(text, "w.csv");
  ASSERT_EQ(log.notes.size(), 1u);
  EXPECT_NE(log.notes[0].find("16-bit encoder counter wrapped"), std::string::npos) << log.notes[0];
  const double q = 2 * std::numbers::pi / 4000;
  for (std::size_t k = 0; k < log.counts.size(); ++k)
    ASSERT_NEAR(log.counts[k], std::round(500 * std::sin(2 * std::numbers::pi * 1.5 * k * 1e-3)),
                1e-9)
        << k << " " << log.counts[k] * q;
}

TEST(EncoderLog, AStepThatStaysAndIsNoCounterRangeIsRefused) {
  // 50 000 counts is not 2^16 = 65 536: a fault, not a wrap.
  const std::string text = SwingLog(600, [](int k, double c) { return k >= 300 ? c + 50000 : c; });
  const std::string e = ErrorOf(text);
  EXPECT_EQ(e.rfind("run.csv:" + std::to_string(kHeaderLines + 301) +
                        ": the encoder count jumps by 49996 (from 159 on line 305 to 50155) and "
                        "does not come back",
                    0),
            0u)
      << e;
  EXPECT_NE(e.find("not a counter wrap"), std::string::npos) << e;
  EXPECT_NE(e.find("cut it before this line"), std::string::npos) << e;
}

TEST(EncoderLog, AOneSampleSpikeIsExcludedAndReportedByLine) {
  const std::string text = SwingLog(600, [](int k, double c) { return k == 250 ? c + 60000 : c; });
  const EncoderLog log = ParseEncoderLog(text, "spike.csv");
  ASSERT_EQ(log.excluded.size(), 1u);
  EXPECT_EQ(log.excluded[0], 250u);
  ASSERT_EQ(log.notes.size(), 1u);
  EXPECT_EQ(log.notes[0].rfind("spike.csv:" + std::to_string(kHeaderLines + 251) +
                                   ": a glitch of 60000 counts off the motion over 1 sample(s)",
                               0),
            0u)
      << log.notes[0];
  // Interpolated for other uses: between its neighbours.
  EXPECT_NEAR(log.counts[250], 0.5 * (log.counts[249] + log.counts[251]), 1e-9);
  // More than 1 % of the samples glitched: refused.
  const std::string many =
      SwingLog(600, [](int k, double c) { return k % 50 == 10 ? c + 60000 : c; });
  EXPECT_NE(ErrorOf(many).find("samples are glitches"), std::string::npos) << ErrorOf(many);
}

class LogFile : public ::testing::Test {
 protected:
  test::ScratchDir scratch_{"io"};
  const std::filesystem::path dir_ = scratch_.path();
  static std::string ReadError(const std::filesystem::path& p) {
    try {
      ReadEncoderLog(p);
    } catch (const LogError& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(LogFile, OnlyRegularFilesOfLimitedSizeAreRead) {
  WriteFileAtomically(dir_ / "ok.csv", kLog);
  EXPECT_EQ(ReadEncoderLog(dir_ / "ok.csv").t_s.size(), 4u);
  const std::string fifo = (dir_ / "pipe.csv").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(ReadError(fifo), fifo +
                                 ":1: is a FIFO (named pipe): logs are read from regular files "
                                 "only (copy the data to a file first)");
  EXPECT_NE(ReadError(dir_).find(":1: is a directory"), std::string::npos) << ReadError(dir_);
  EXPECT_NE(ReadError("/dev/null").find("/dev/null:1: is a character device"), std::string::npos);
  EXPECT_NE(ReadError(dir_ / "none.csv").find("none.csv:1: cannot open: No such file"),
            std::string::npos);
  // Too large (a sparse file: no disk used).
  const std::string big = (dir_ / "big.csv").string();
  { std::ofstream(big) << "x"; }
  ASSERT_EQ(::truncate(big.c_str(), static_cast<off_t>(kMaxLogBytes) + 1), 0);
  EXPECT_NE(ReadError(big).find("big.csv:1: the file has 268435457 bytes, more than the 268435456 "
                                "a log may have (256 MiB)"),
            std::string::npos)
      << ReadError(big);
}

}  // namespace
}  // namespace magpend
