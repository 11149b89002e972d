// LabVIEW LVM files as LabVIEW writes them, case by case: separators and decimal commas,
// X_Columns No / One / Multi, several segments, empty fields, a Comment column, Samples checked,
// CRLF and a byte-order mark, names in a Windows code page, channels by name or index, and every
// refusal with its file, line and what to do.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/io/lvm.hpp"
#include "core/io/number.hpp"

namespace magpend {
namespace {

// An LVM file: the file header's extra lines, then segments of rows (cells tab-separated; the
// writer replaces tabs by the separator).
struct Lvm {
  char sep = '\t';
  std::string decimal = ".";
  std::string x_columns = "One";
  std::string extra;  // more file header lines
  std::string text;   // built
};

// A file header with the given separator, decimal separator and X_Columns.
std::string FileHeader(char sep, const std::string& decimal, const std::string& x_columns,
                       const std::string& extra = "") {
  std::string s = std::string("LabVIEW Measurement") + sep + "\nWriter_Version" + sep +
                  "2\nReader_Version" + sep + "2\nSeparator" + sep +
                  (sep == '\t' ? "Tab" : "Comma") + "\nDecimal_Separator" + sep + decimal +
                  "\nMulti_Headings" + sep + "Yes\nX_Columns" + sep + x_columns + "\nTime_Pref" +
                  sep + "Relative\nOperator" + sep + "lab\n" + extra + "***End_of_Header***" + sep +
                  "\n" + sep + "\n";
  return s;
}

std::string WithSep(std::string s, char sep) {
  for (char& c : s)
    if (c == '\t') c = sep;
  return s;
}

// A segment header for three channels (Angle in counts, I1, I2 in A).
std::string SegmentHeader(long samples, const std::string& x0, const std::string& dx) {
  const std::string n = std::to_string(samples);
  return "Channels\t3\t\t\t\nSamples\t" + n + "\t" + n + "\t" + n +
         "\t\nY_Unit_Label\tcounts\tA\tA\t\nX_Dimension\tTime\tTime\tTime\t\nX0\t" + x0 + "\t" +
         x0 + "\t" + x0 + "\t\nDelta_X\t" + dx + "\t" + dx + "\t" + dx +
         "\t\n***End_of_Header***\t\t\t\t\n";
}

// Rows of a swing of ±300 counts at 2 Hz, sampled at 1 kHz from sample `first`: with X_Columns
// One the time first, with No an empty X cell; values with `decimal` as the decimal point.
std::string Rows(int first, int n, const std::string& x_columns, const std::string& decimal,
                 const std::string& comment = "") {
  std::string s;
  for (int k = first; k < first + n; ++k) {
    const double t = k * 1e-3;
    char buf[160];
    const double c = std::round(300 * std::sin(2 * std::numbers::pi * 2 * t));
    if (x_columns == "No")
      std::snprintf(buf, sizeof buf, "\t%.0f\t%.6f\t%.6f", c, 0.1 * std::sin(t), -0.2);
    else if (x_columns == "Multi")
      std::snprintf(buf, sizeof buf, "%.6f\t%.0f\t%.6f\t%.6f\t%.6f\t%.6f", t, c, t,
                    0.1 * std::sin(t), t, -0.2);
    else
      std::snprintf(buf, sizeof buf, "%.6f\t%.0f\t%.6f\t%.6f", t, c, 0.1 * std::sin(t), -0.2);
    std::string row = buf;
    if (decimal == ",")
      for (char& ch : row)
        if (ch == '.') ch = ',';
    if (!comment.empty() && k == first) row += "\t" + comment;
    s += row + "\n";
  }
  return s;
}

const std::string kHeading = "X_Value\tAngle\tI1\tI2\tComment\n";
const std::string kMultiHeading = "X_Value\tAngle\tX_Value\tI1\tX_Value\tI2\tComment\n";

LvmChannels Channels() {
  LvmChannels ch;
  ch.angle = "Angle";
  ch.current_1 = "I1";
  ch.current_2 = "I2";
  return ch;
}

std::string ErrorOf(const std::string& text, const LvmChannels& ch = Channels()) {
  try {
    ParseLvm(text, "run.lvm", ch);
  } catch (const LogError& e) {
    return e.what();
  }
  return "";
}

void ExpectSwing(const EncoderLog& log, int n) {
  ASSERT_EQ(log.t_s.size(), static_cast<std::size_t>(n));
  for (int k = 0; k < n; k += 37) {
    const double t = k * 1e-3;
    EXPECT_NEAR(log.t_s[k], t, 1e-9) << k;
    EXPECT_DOUBLE_EQ(log.counts[k], std::round(300 * std::sin(2 * std::numbers::pi * 2 * t)));
    EXPECT_NEAR(log.i1_a[k], 0.1 * std::sin(t), 1e-6);
    EXPECT_DOUBLE_EQ(log.i2_a[k], -0.2);
  }
  EXPECT_NEAR(log.sample_rate_hz, 1000.0, 1e-6);
}

TEST(Lvm, RoundTripsThroughItsWriter) {
  EncoderLog log;
  log.counts_per_rev = 4000;
  log.sample_rate_hz = 1000;
  log.metadata["seed"] = "3";
  for (int k = 0; k < 200; ++k) {
    log.t_s.push_back(k * 1e-3 + (k % 3) * 1e-6);
    log.counts.push_back(k * 7 - 100);
    log.i1_a.push_back(0.25 + k * 1e-3);
    log.i2_a.push_back(-0.5);
  }
  const EncoderLog back = ParseLvm(FormatLvm(log), "w.lvm", WrittenLvmChannels(4000));
  ASSERT_EQ(back.t_s.size(), 200u);
  EXPECT_DOUBLE_EQ(back.sample_rate_hz, 1000.0);
  EXPECT_EQ(back.drive, "recorded");
  EXPECT_EQ(back.metadata.at("lvm:Description"), "seed: 3");
  for (std::size_t k = 0; k < 200; ++k) {
    EXPECT_DOUBLE_EQ(back.t_s[k], log.t_s[k]);
    EXPECT_DOUBLE_EQ(back.counts[k], log.counts[k]);
    EXPECT_DOUBLE_EQ(back.i1_a[k], log.i1_a[k]);
  }
}

TEST(Lvm, ReadsXColumnsOneWithTabsAndPoints) {
  const std::string text = FileHeader('\t', ".", "One") + SegmentHeader(500, "0", "0.001") +
                           kHeading + Rows(0, 500, "One", ".", "first row's comment, with a comma");
  ExpectSwing(ParseLvm(text, "run.lvm", Channels()), 500);
}

TEST(Lvm, ReadsDecimalCommasWithXColumnsNo) {
  // As a Polish or German Windows writes it: Delta_X 3,906250E-5 s (25.6 kHz), no time column.
  std::string text = FileHeader('\t', ",", "No") +
                     SegmentHeader(500, "0,0000000000000000E+0", "1,000000E-3") + kHeading +
                     Rows(0, 500, "No", ",");
  ExpectSwing(ParseLvm(text, "pl.lvm", Channels()), 500);
  text = FileHeader('\t', ",", "No") + SegmentHeader(3, "0", "3,906250E-5") + kHeading +
         "\t1\t0,5\t0\n\t2\t0,5\t0\n\t3\t0,5\t0\n";
  const EncoderLog fast = ParseLvm(text, "fast.lvm", Channels());
  EXPECT_NEAR(fast.sample_rate_hz, 25600.0, 1e-6);
  EXPECT_DOUBLE_EQ(fast.t_s[2], 2 * 3.906250e-5);
  EXPECT_DOUBLE_EQ(fast.i1_a[1], 0.5);
}

TEST(Lvm, ReadsCommaSeparatedWithPointsAndRefusesCommaWithDecimalComma) {
  const std::string text = FileHeader(',', ".", "One") +
                           WithSep(SegmentHeader(500, "0", "0.001") + kHeading, ',') +
                           WithSep(Rows(0, 500, "One", "."), ',');
  ExpectSwing(ParseLvm(text, "comma.lvm", Channels()), 500);
  const std::string e = ErrorOf(FileHeader(',', ",", "One") +
                                WithSep(SegmentHeader(2, "0", "0.001") + kHeading, ','));
  EXPECT_EQ(e.rfind("run.lvm:5: Separator Comma with Decimal_Separator ',' is ambiguous", 0), 0u)
      << e;
}

TEST(Lvm, ReadsXColumnsMulti) {
  const std::string text = FileHeader('\t', ".", "Multi") + SegmentHeader(500, "0", "0.001") +
                           kMultiHeading + Rows(0, 500, "Multi", ".");
  ExpectSwing(ParseLvm(text, "multi.lvm", Channels()), 500);
}

TEST(Lvm, ConcatenatesSegmentsEachWithItsHeaderOrPicksOne) {
  const std::string text = FileHeader('\t', ",", "No") + SegmentHeader(300, "0", "1E-3") +
                           kHeading + Rows(0, 300, "No", ",") + "\n" +
                           SegmentHeader(200, "0,3", "1E-3") + kHeading + Rows(300, 200, "No", ",");
  ExpectSwing(ParseLvm(text, "two.lvm", Channels()), 500);
  LvmChannels second = Channels();
  second.segment = 2;
  const EncoderLog log = ParseLvm(text, "two.lvm", second);
  ASSERT_EQ(log.t_s.size(), 200u);
  EXPECT_NEAR(log.t_s[0], 0.3, 1e-12);
  second.segment = 3;
  EXPECT_NE(ErrorOf(text, second).find("segment 3 asked, but the file has 2"), std::string::npos);
  // A second segment that starts over in time cannot continue the first.
  const std::string again = FileHeader('\t', ".", "One") + SegmentHeader(300, "0", "0.001") +
                            kHeading + Rows(0, 300, "One", ".") + "\n" +
                            SegmentHeader(200, "0", "0.001") + kHeading + Rows(0, 200, "One", ".");
  const std::string e = ErrorOf(again);
  EXPECT_NE(e.find("time does not increase"), std::string::npos) << e;
}

TEST(Lvm, ReadsASegmentWithoutItsOwnHeaderAfterABlankLine) {
  const std::string text = FileHeader('\t', ".", "No") + SegmentHeader(300, "0", "0.001") +
                           kHeading + Rows(0, 300, "No", ".") + "\n" + Rows(300, 200, "No", ".");
  ExpectSwing(ParseLvm(text, "cont.lvm", Channels()), 500);
}

TEST(Lvm, AcceptsARepeatedFileHeaderAndSkipsSpecialBlocks) {
  const std::string text =
      FileHeader('\t', ".", "One") + SegmentHeader(300, "0", "0.001") + kHeading +
      Rows(0, 300, "One", ".") + "\n" + FileHeader('\t', ".", "One") +
      "***Start_Special***\nanything\there\n***End_Special***\n" +
      SegmentHeader(200, "0.3", "0.001") + kHeading + Rows(300, 200, "One", ".");
  ExpectSwing(ParseLvm(text, "append.lvm", Channels()), 500);
}

TEST(Lvm, ReadsChannelsWithNoSamplesAndCountsTheSamples) {
  // A fourth channel, Spare, with no samples at all (its fields are empty).
  const std::string header =
      "Channels\t4\t\t\t\t\nSamples\t3\t3\t3\t0\t\nY_Unit_Label\tcounts\tA\tA\tV\t\n"
      "X0\t0\t0\t0\t0\t\nDelta_X\t0.001\t0.001\t0.001\t0.001\t\n***End_of_Header***\t\n";
  const std::string heading = "X_Value\tAngle\tI1\tI2\tSpare\tComment\n";
  const std::string rows = "0.000\t1\t0.1\t0.2\t\n0.001\t2\t0.1\t0.2\t\tok\n0.002\t3\t0.1\t0.2\n";
  const std::string text = FileHeader('\t', ".", "One") + header + heading + rows;
  const EncoderLog log = ParseLvm(text, "spare.lvm", Channels());
  ASSERT_EQ(log.t_s.size(), 3u);
  EXPECT_DOUBLE_EQ(log.counts[2], 3.0);
  LvmChannels spare = Channels();
  spare.angle = "Spare";
  std::string e = ErrorOf(text, spare);
  EXPECT_NE(e.find("the angle channel 'Spare' has no samples in segment 1"), std::string::npos)
      << e;
  // Fewer rows than Samples: the file is cut short, read with a warning naming the lines.
  const EncoderLog cut = ParseLvm(FileHeader('\t', ".", "One") + SegmentHeader(501, "0", "0.001") +
                                      kHeading + Rows(0, 500, "One", "."),
                                  "run.lvm", Channels());
  ExpectSwing(cut, 500);
  ASSERT_FALSE(cut.notes.empty());
  EXPECT_EQ(cut.notes[0],
            "run.lvm:519: warning: the file is cut short: segment 1 holds 500 samples of channel "
            "'Angle' (lines 20-519), its header's Samples (line 13) 501; read as it is");
  // Rows for a channel whose Samples is 0 are refused.
  e = ErrorOf(FileHeader('\t', ".", "One") + SegmentHeader(0, "0", "0.001") + kHeading +
              Rows(0, 5, "One", "."));
  EXPECT_EQ(e.rfind("run.lvm:13: Samples says channel 'Angle' has 0 samples, but the rows of "
                    "segment 1 (lines 20-24) hold 5: the file is edited",
                    0),
            0u)
      << e;
}

TEST(Lvm, RowsBeyondSamplesAreBlocksAppendedUnderOneHeader) {
  // X_Columns No: the blocks' times go on from X0 by Delta_X.
  const EncoderLog no = ParseLvm(FileHeader('\t', ".", "No") + SegmentHeader(200, "0", "0.001") +
                                     kHeading + Rows(0, 500, "No", "."),
                                 "run.lvm", Channels());
  ExpectSwing(no, 500);
  ASSERT_EQ(no.notes.size(), 2u);
  EXPECT_EQ(no.notes[0],
            "run.lvm:13: segment 1 holds 500 samples of channel 'Angle' (lines 20-519) under a "
            "header whose Samples is 200: read as 3 blocks of 200 under the one header (LabVIEW "
            "appending with one header only), in order");
  EXPECT_EQ(no.notes[1],
            "run.lvm:519: warning: the file is cut short: segment 1's last appended block holds "
            "100 samples of channel 'Angle' (lines 420-519), its header's Samples (line 13) 200; "
            "read as it is");
  // X_Columns One with each block's X values starting again at X0: moved to follow on.
  std::string rows;
  for (int b = 0; b < 3; ++b) {
    std::string block = Rows(b * 100, 100, "One", ".");
    // The X values as the block's own: from 0.
    std::string shifted;
    std::istringstream in(block);
    int k = 0;
    for (std::string line; std::getline(in, line); ++k) {
      char t[32];
      std::snprintf(t, sizeof t, "%.6f", k * 1e-3);
      shifted += t + line.substr(line.find('\t')) + "\n";
    }
    rows += shifted;
  }
  const EncoderLog one =
      ParseLvm(FileHeader('\t', ".", "One") + SegmentHeader(100, "0", "0.001") + kHeading + rows,
               "run.lvm", Channels());
  ExpectSwing(one, 300);
  EXPECT_EQ(one.notes.at(0),
            "run.lvm:19: segment 1: the X values of 2 appended block(s) start again; each is "
            "taken to follow the block before it (its X values moved by its first sample's index "
            "times Delta_X)");
}

// Logs written by tests/independent/foreign_logs.py from a known swing.
const std::filesystem::path kForeign =
    std::filesystem::path(MAGPEND_SOURCE_DIR) / "tests" / "independent" / "foreign_logs";

void ExpectForeignTruth(const EncoderLog& log, const std::string& name) {
  std::ifstream in(kForeign / (name + ".truth.csv"));
  std::string line;
  std::getline(in, line);
  std::size_t k = 0;
  const std::vector<double> theta = log.ThetaRad();
  for (; std::getline(in, line); ++k) {
    ASSERT_LT(k, log.t_s.size()) << name;
    const auto comma = line.find(',');
    EXPECT_NEAR(log.t_s[k], *ParseNumber(line.substr(0, comma)), 1e-9) << name << " " << k;
    // Rounded counts: within half a count.
    EXPECT_NEAR(theta[k], *ParseNumber(line.substr(comma + 1)), 0.5 * 2 * std::numbers::pi / 4000)
        << name << " " << k;
  }
  EXPECT_EQ(k, log.t_s.size()) << name;
}

TEST(Lvm, ReadsLabViewsOneHeaderAppendsAndATruncatedFileFromIndependentCode) {
  const LvmChannels ch = Channels();
  const EncoderLog no = ReadLvm(kForeign / "append.lvm", ch);
  ExpectForeignTruth(no, "append");
  EXPECT_NE(no.notes.at(0).find("read as 3 blocks of 100 under the one header"), std::string::npos)
      << no.notes.at(0);
  const EncoderLog one = ReadLvm(kForeign / "append_x.lvm", ch);
  ExpectForeignTruth(one, "append_x");
  EXPECT_NE(one.notes.at(0).find("the X values of 2 appended block(s) start again"),
            std::string::npos)
      << one.notes.at(0);
  const EncoderLog cut = ReadLvm(kForeign / "truncated.lvm", ch);
  ExpectForeignTruth(cut, "truncated");
  const std::string file = (kForeign / "truncated.lvm").string();
  ASSERT_EQ(cut.notes.size(), 2u);
  EXPECT_EQ(cut.notes[0], file +
                              ":203: warning: the file is cut short: segment 1 holds 180 "
                              "samples of channel 'Angle' (lines 24-203), its header's Samples "
                              "(line 15) 250; read as it is");
  EXPECT_EQ(cut.notes[1], file +
                              ":203: warning: the last row of segment 1 is incomplete (the "
                              "file is cut short): left out");
}

TEST(Lvm, AcceptsCrlfAndAByteOrderMark) {
  std::string text = FileHeader('\t', ",", "No") + SegmentHeader(500, "0", "1E-3") + kHeading +
                     Rows(0, 500, "No", ",");
  std::string crlf = "\xEF\xBB\xBF";
  for (char c : text) {
    if (c == '\n') crlf += '\r';
    crlf += c;
  }
  ExpectSwing(ParseLvm(crlf, "win.lvm", Channels()), 500);
}

TEST(Lvm, NamesInAWindowsCodePageNeedTheEncodingAndPrintInUtf8) {
  // "Kąt" and "Prąd 1" in Windows-1250 (ą = 0xB9).
  const std::string heading =
      "X_Value\tK\xB9t\tPr\xB9"
      "d 1\tI2\tComment\n";
  const std::string text = FileHeader('\t', ",", "No") + SegmentHeader(500, "0", "1E-3") + heading +
                           Rows(0, 500, "No", ",");
  LvmChannels ch;
  ch.angle = "Kąt";
  ch.current_1 = "Prąd 1";
  ch.current_2 = "I2";
  std::string e = ErrorOf(text, ch);
  EXPECT_EQ(e.rfind("run.lvm:19: the text 'X_Value\tK\\xB9t\tPr\\xB9d 1\tI2\tComment' is not valid "
                    "UTF-8 (byte 0xB9): the file was written in a Windows code page; name it with "
                    "encoding: windows-1250",
                    0),
            0u)
      << e;
  ch.encoding = "windows-1250";
  ExpectSwing(ParseLvm(text, "pl.lvm", ch), 500);
  // Messages name the channels in UTF-8.
  ch.angle = "Theta";
  e = ErrorOf(text, ch);
  EXPECT_NE(e.find("#1 'Kąt' (counts, 500 samples), #2 'Prąd 1' (A, 500 samples)"),
            std::string::npos)
      << e;
  // Windows-1252: é = 0xE9.
  const std::string west = FileHeader('\t', ".", "One") + SegmentHeader(500, "0", "0.001") +
                           "X_Value\tAngle\tI1\tCourant \xE9lectrique\tComment\n" +
                           Rows(0, 500, "One", ".");
  LvmChannels fr = Channels();
  fr.current_2 = "Courant électrique";
  fr.encoding = "windows-1252";
  ExpectSwing(ParseLvm(west, "fr.lvm", fr), 500);
}

TEST(Lvm, ChannelsByIndexAndTheListWhenNoneIsChosen) {
  const std::string text = FileHeader('\t', ".", "One") + SegmentHeader(500, "0", "0.001") +
                           kHeading + Rows(0, 500, "One", ".");
  LvmChannels ch;
  ch.angle = "#1";
  ch.current_1 = "#2";
  ch.current_2 = "#3";
  ExpectSwing(ParseLvm(text, "idx.lvm", ch), 500);
  ch.angle = "";
  std::string e = ErrorOf(text, ch);
  EXPECT_EQ(e,
            "run.lvm:19: no angle channel chosen: name it (lvm.angle in the spec, --lvm-angle "
            "on the command line) by name or as #index; the channels of segment 1: #1 'Angle' "
            "(counts, 500 samples), #2 'I1' (A, 500 samples), #3 'I2' (A, 500 samples)");
  ch.angle = "#4";
  e = ErrorOf(text, ch);
  EXPECT_NE(e.find("the angle channel '#4' is not one of #1..#3"), std::string::npos) << e;
  // Without current channels the log is a free run.
  LvmChannels angle_only;
  angle_only.angle = "Angle";
  const EncoderLog log = ParseLvm(text, "free.lvm", angle_only);
  EXPECT_EQ(log.drive, "none");
  EXPECT_TRUE(std::isnan(log.i1_a[0]));
}

TEST(Lvm, DeltaXMustBePositiveAndAgreeWithTheTimeColumn) {
  std::string e = ErrorOf(FileHeader('\t', ".", "No") + SegmentHeader(500, "0", "0") + kHeading +
                          Rows(0, 500, "No", "."));
  EXPECT_EQ(
      e.rfind("run.lvm:17: Delta_X of channel 'Angle' is 0: the sample interval must be > 0", 0),
      0u)
      << e;
  e = ErrorOf(FileHeader('\t', ".", "One") + SegmentHeader(500, "0", "-0.001") + kHeading +
              Rows(0, 500, "One", "."));
  EXPECT_NE(e.find("Delta_X of channel 'Angle' is -0.001"), std::string::npos) << e;
  // A header rate of 1 Hz over data sampled at 1 kHz.
  e = ErrorOf(FileHeader('\t', ".", "One") + SegmentHeader(500, "0", "1") + kHeading +
              Rows(0, 500, "One", "."));
  EXPECT_EQ(e.rfind("run.lvm:17: the header's Delta_X = 1 s of channel 'Angle' (an interval of 1 "
                    "s) disagrees with the time column, whose samples are 0.001 s apart (1000 Hz",
                    0),
            0u)
      << e;
}

TEST(Lvm, BadRowsAndHeadersNameTheirLine) {
  const std::string ok = FileHeader('\t', ".", "One") + SegmentHeader(3, "0", "0.001") + kHeading;
  std::string e = ErrorOf(ok + "0.000\t1\t0.1\t0.2\n0.001\tx\t0.1\t0.2\n0.002\t3\t0.1\t0.2\n");
  EXPECT_EQ(e, "run.lvm:21: channel 'Angle': 'x' is not a number");
  e = ErrorOf(ok + "0.000\t1\t0.1\t0.2\n0.001\t1,5\t0.1\t0.2\n0.002\t3\t0.1\t0.2\n");
  EXPECT_NE(e.find("the file's Decimal_Separator is '.'"), std::string::npos) << e;
  e = ErrorOf(std::string("LabVIEW\n") + ok);
  EXPECT_EQ(e, "run.lvm:1: not an LVM file: the first line is not 'LabVIEW Measurement'");
  e = ErrorOf("LabVIEW Measurement\t\nSeparator\tSpace\n***End_of_Header***\t\n");
  EXPECT_EQ(e, "run.lvm:2: Separator 'Space' is not one of: Tab, Comma");
  e = ErrorOf("LabVIEW Measurement\t\nSeparator\tTab\n");
  EXPECT_EQ(e.rfind("run.lvm:1: the file header that starts here has no '***End_of_Header***'", 0),
            0u)
      << e;
  // Without a Comment column, a row may not have more cells than the heading.
  const std::string bare =
      FileHeader('\t', ".", "One") + SegmentHeader(2, "0", "0.001") + "X_Value\tAngle\tI1\tI2\n";
  e = ErrorOf(bare + "0.000\t1\t0.1\t0.2\t9\n0.001\t2\t0.1\t0.2\n");
  EXPECT_EQ(e, "run.lvm:20: row has 5 cells, the heading (line 19) 4");
}

TEST(Lvm, AbsoluteTimesBecomeRelativeAndDegreesAreNoCounter) {
  std::string text = FileHeader('\t', ".", "No") + SegmentHeader(500, "3.7e9", "0.001") + kHeading +
                     Rows(0, 500, "No", ".");
  text.replace(text.find("Time_Pref\tRelative"), 18, "Time_Pref\tAbsolute");
  LvmChannels deg = Channels();
  deg.angle_unit = "deg";
  const EncoderLog log = ParseLvm(text, "abs.lvm", deg);
  EXPECT_DOUBLE_EQ(log.t_s[0], 0.0);
  EXPECT_NEAR(log.t_s[499], 0.499, 1e-6);
  EXPECT_FALSE(log.counter);
  // 300 "counts" of the channel are 300 degrees.
  const double th = log.ThetaRad()[125];
  EXPECT_NEAR(th,
              std::round(300 * std::sin(2 * std::numbers::pi * 2 * 0.125)) * std::numbers::pi / 180,
              1e-12);
  ASSERT_FALSE(log.notes.empty());
  EXPECT_NE(log.notes.back().find("Time_Pref Absolute"), std::string::npos);
}

}  // namespace
}  // namespace magpend
