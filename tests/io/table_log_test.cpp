// Foreign CSV/TSV/text logs (core/io/table_log): the logs that tests/independent/foreign_logs.py
// writes from a known truth as an Arduino, a DAQ program, a spreadsheet and a serial terminal
// would (values read against the truth within the angle's resolution, the resolution read from
// the data, the notes), then every refusal with its file, line and what to declare.
#include "core/io/table_log.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/io/number.hpp"

namespace magpend {
namespace {

const std::filesystem::path kLogs =
    std::filesystem::path(MAGPEND_SOURCE_DIR) / "tests" / "independent" / "foreign_logs";
constexpr double kPi = std::numbers::pi;

struct Truth {
  std::vector<double> t, theta;
};

Truth ReadTruth(const std::string& name) {
  std::ifstream in(kLogs / (name + ".truth.csv"));
  Truth tr;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    const auto comma = line.find(',');
    tr.t.push_back(*ParseNumber(line.substr(0, comma)));
    tr.theta.push_back(*ParseNumber(line.substr(comma + 1)));
  }
  return tr;
}

// The log's times and angles against the truth: times to 1 µs, angles within `tolerance_rad`.
void ExpectTruth(const EncoderLog& log, const std::string& name, double tolerance_rad) {
  const Truth tr = ReadTruth(name);
  ASSERT_EQ(log.t_s.size(), tr.t.size()) << name;
  const std::vector<double> theta = log.ThetaRad();
  double worst = 0.0;
  for (std::size_t k = 0; k < tr.t.size(); ++k) {
    ASSERT_NEAR(log.t_s[k], tr.t[k], 1e-6) << name << " sample " << k;
    worst = std::max(worst, std::abs(theta[k] - tr.theta[k]));
  }
  EXPECT_LE(worst, tolerance_rad) << name;
  EXPECT_GT(worst, 0.0) << name << ": a quantised angle differs from the truth somewhere";
}

std::string Joined(const std::vector<std::string>& notes) {
  std::string s;
  for (const auto& n : notes) s += n + "\n";
  return s;
}

std::string ErrorOf(const std::string& text, const TableLogFormat& f,
                    const std::string& file = "run.csv") {
  try {
    ParseTableLog(text, file, f);
  } catch (const LogError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string ErrorOfFile(const std::string& name, const TableLogFormat& f) {
  try {
    ReadTableLog(kLogs / name, f);
  } catch (const LogError& e) {
    return e.what();
  }
  return "(no error)";
}

bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TableLogFormat Arduino() {
  TableLogFormat f;
  f.time = "ms";
  f.time_unit = "ms";
  f.angle = "raw";
  f.angle_unit = "counts";
  f.counts_per_rev = 4096;
  f.skip_non_data = true;
  return f;
}

TEST(TableLog, ReadsAnArduinoCaptureSkippingItsFirmwareLinesWhenAsked) {
  const EncoderLog log = ReadTableLog(kLogs / "arduino_as5600.txt", Arduino());
  // Rounded counts: within half a count of the truth.
  ExpectTruth(log, "arduino_as5600", 0.5 * 2 * kPi / 4096 + 1e-9);
  EXPECT_TRUE(log.counter);
  EXPECT_EQ(log.counts_per_rev, 4096);
  EXPECT_EQ(log.drive, "none");
  const std::string notes = Joined(log.notes);
  EXPECT_TRUE(Has(notes,
                  "arduino_as5600.txt: 5 line(s) that are not data rows skipped "
                  "(skip_non_data): line(s) 1, 2, 3, 155, 266"))
      << notes;
  // Irregular sampling: the rate is the median interval, not checked against a stated one.
  EXPECT_TRUE(Has(notes, "is the median interval of the time column (intervals 0.02 to 0.038 s"))
      << notes;
  EXPECT_NEAR(log.sample_rate_hz, 1.0 / 0.029, 3.0);
  EXPECT_EQ(log.metadata.at("table:dialect"),
            "comma-separated with '.' decimals (delimiter comma, decimal point)");
}

TEST(TableLog, RefusesFirmwareLinesByDefaultNamingTheLineAndTheOption) {
  TableLogFormat f = Arduino();
  f.skip_non_data = false;
  std::string e = ErrorOfFile("arduino_as5600.txt", f);
  EXPECT_EQ(e.rfind((kLogs / "arduino_as5600.txt").string() +
                        ":1: 'AS5600 magnetic encoder v1.2' before the header row (line 4) is "
                        "not data; set skip_non_data: true in the spec's table section "
                        "(--skip-non-data on the command line)",
                    0),
            0u)
      << e;
  f.skip_lines = 3;
  e = ErrorOfFile("arduino_as5600.txt", f);
  EXPECT_TRUE(Has(e,
                  "arduino_as5600.txt:155: 'WARN: magnet weak (AGC=128)' is not a data row: "
                  "it has 1 cells, the header row (line 4) 2; set skip_non_data"))
      << e;
}

TEST(TableLog, ReadsADaqExportInDegreesAndReadsTheResolutionFromTheData) {
  TableLogFormat f;
  f.skip_lines = 3;
  f.time = "Time [s]";
  f.angle = "Angle [deg]";
  f.angle_unit = "deg";
  f.current_1 = "Coil 1 [A]";
  f.current_2 = "#4";
  f.sample_rate_hz = 100;
  const EncoderLog log = ReadTableLog(kLogs / "daq_degrees.csv", f);
  // 0.1° steps, printed exactly: the greatest common step, 0.1°, 3600 steps a revolution.
  EXPECT_NEAR(log.counts_per_rev, 3600.0, 1e-6);
  EXPECT_NEAR(*ParseNumber(log.metadata.at("angle_resolution_rad")), 0.1 * kPi / 180, 1e-15);
  ExpectTruth(log, "daq_degrees", 0.05 * kPi / 180 + 1e-9);
  EXPECT_FALSE(log.counter);
  EXPECT_EQ(log.drive, "recorded");
  EXPECT_NEAR(log.i1_a[25], 0.12 * std::sin(2 * kPi * 0.5 * 0.25), 1e-4);
  EXPECT_NEAR(log.i2_a[25], 0.12 * std::sin(2 * kPi * 0.5 * 0.25 + 1.0), 1e-4);
  EXPECT_TRUE(Has(Joined(log.notes),
                  "the angle's resolution, 0.1 deg (0.00174533 rad, 3600 "
                  "steps a revolution), read from the data: the greatest "
                  "common step of the values (printed to 0.1)"))
      << Joined(log.notes);
  // A declared rate is checked against the time column.
  f.sample_rate_hz = 50;
  const std::string e = ErrorOfFile("daq_degrees.csv", f);
  EXPECT_TRUE(Has(e,
                  "daq_degrees.csv:1: declared sample_rate_hz = 50 Hz (an interval of 0.02 s) "
                  "disagrees with the time column, whose samples are 0.01 s apart"))
      << e;
  // The preamble without skip_lines: refused at its first line.
  f.sample_rate_hz = 100;
  f.skip_lines = 0;
  EXPECT_TRUE(Has(ErrorOfFile("daq_degrees.csv", f),
                  "daq_degrees.csv:1: 'Exported by LabLogger 2.3' before the header row (line 4)"));
}

TEST(TableLog, ReadsASemicolonExportWithDecimalCommasDetectedOrDeclared) {
  TableLogFormat f;
  f.time = "Zeit";
  f.angle = "Winkel";
  f.angle_unit = "rad";
  const EncoderLog detected = ReadTableLog(kLogs / "excel_semicolon.csv", f);
  // Radians of a 4000-count encoder printed to 6 decimals: a step fitted to the differences.
  EXPECT_NEAR(detected.counts_per_rev, 4000.0, 0.05);
  ExpectTruth(detected, "excel_semicolon", 0.5 * 2 * kPi / 4000 + 1e-6);
  EXPECT_EQ(detected.metadata.at("table:dialect"),
            "semicolon-separated with ',' decimals (delimiter semicolon, decimal comma)");
  EXPECT_TRUE(Has(Joined(detected.notes), "a common step fitted to the"));
  f.delimiter = "semicolon";
  f.decimal = "comma";
  const EncoderLog declared = ReadTableLog(kLogs / "excel_semicolon.csv", f);
  EXPECT_EQ(declared.counts, detected.counts);
  // Declared otherwise: no dialect reads it, and the message says what to declare.
  f.decimal = "point";
  const std::string e = ErrorOfFile("excel_semicolon.csv", f);
  EXPECT_TRUE(Has(e,
                  "excel_semicolon.csv:1: the table cannot be read with the columns and "
                  "dialect given (line 1: 'Zeit;Winkel'); semicolon-separated with '.' "
                  "decimals (delimiter semicolon, decimal point): no data row"))
      << e;
  EXPECT_TRUE(Has(e,
                  "declare the delimiter and decimal separator (table.delimiter and "
                  "table.decimal, --delimiter and --decimal)"))
      << e;
  // A declared resolution is taken as it is.
  f.decimal = "";
  f.angle_resolution = 2 * kPi / 8000;
  EXPECT_NEAR(ReadTableLog(kLogs / "excel_semicolon.csv", f).counts_per_rev, 8000, 1e-9);
}

TEST(TableLog, ReadsWhitespaceColumnsWithoutTimesAtADeclaredRate) {
  TableLogFormat f;
  f.angle = "#1";
  f.angle_unit = "deg";
  f.current_1 = "#2";
  f.sample_rate_hz = 250;
  const EncoderLog log = ReadTableLog(kLogs / "no_time.txt", f);
  // Degrees of a 4096-count encoder printed to 4 decimals: 0.087890625° fitted.
  EXPECT_NEAR(log.counts_per_rev, 4096.0, 0.5);
  ExpectTruth(log, "no_time", (0.5 * 360 / 4096 + 0.5e-4) * kPi / 180 + 1e-9);
  EXPECT_EQ(log.sample_rate_hz, 250);
  EXPECT_TRUE(Has(Joined(log.notes), "no column for coil 2: its current is taken as 0 A"));
  EXPECT_TRUE(Has(Joined(log.notes), "no time column: samples 1/250 s apart"));
  f.sample_rate_hz = 0;
  EXPECT_EQ(ErrorOfFile("no_time.txt", f),
            (kLogs / "no_time.txt").string() +
                ":1: no time column chosen: name it (table.time in the spec, --time-column on "
                "the command line), or declare the sample rate of a file without times "
                "(table.sample_rate_hz, --sample-rate)");
}

TEST(TableLog, AWrappingCounterIsUnwrappedAndNoted) {
  // A 12-bit absolute encoder whose zero lies inside the swing: 4090, 4095 → 3, 10 and back.
  const std::string text =
      "t_s,raw\n0,4080\n0.01,4090\n0.02,4095\n0.03,3\n0.04,10\n0.05,3\n"
      "0.06,4094\n0.07,4088\n";
  TableLogFormat f;
  f.time = "t_s";
  f.angle = "raw";
  f.counts_per_rev = 4096;
  const EncoderLog log = ParseTableLog(text, "wrap.csv", f);
  const std::vector<double> expected = {4080, 4090, 4095, 4099, 4106, 4099, 4094, 4088};
  EXPECT_EQ(log.counts, expected);
  EXPECT_TRUE(Has(Joined(log.notes),
                  "wrap.csv: the counter wrapped 2 time(s) at 4096 counts "
                  "(first at line 5): unwrapped"));
}

TEST(TableLog, AnAmbiguousDialectIsRefusedWithTheDialectsThatFit) {
  TableLogFormat f;
  f.time = "#1";
  f.angle = "#2";
  f.counts_per_rev = 4000;
  std::string text;
  for (int k = 0; k < 10; ++k) text += std::to_string(k) + ",5," + std::to_string(k) + ",5\n";
  const std::string e = ErrorOf(text, f);
  EXPECT_EQ(e.rfind("run.csv:1: the dialect is ambiguous: '0,5,0,5' is comma-separated with '.' "
                    "decimals (delimiter comma, decimal point), or numbers with decimal commas "
                    "('1,5' one number) separated by commas",
                    0),
            0u)
      << e;
  EXPECT_TRUE(Has(e, "declare the decimal separator: decimal: point (--decimal point)")) << e;
  f.decimal = "point";
  f.sample_rate_hz = 1;
  const EncoderLog log = ParseTableLog(text, "run.csv", f);
  EXPECT_EQ(log.counts[3], 5.0);
  // Comma with decimal comma is refused outright.
  f.delimiter = "comma";
  f.decimal = "comma";
  EXPECT_TRUE(Has(ErrorOf(text, f), "run.csv:1: delimiter comma with decimal comma is ambiguous"));
}

TEST(TableLog, EveryRefusalNamesItsLineColumnAndOption) {
  TableLogFormat f;
  f.time = "t";
  f.angle = "angle";
  f.counts_per_rev = 4000;
  const std::string head = "t,angle\n0.000,1\n0.001,2\n";
  EXPECT_EQ(ErrorOf(head + "0.002,abc\n0.003,4\n", f),
            "run.csv:4: column angle ('angle', #2): 'abc' is not a number; set skip_non_data: "
            "true in the spec's table section (--skip-non-data on the command line) to skip lines "
            "that are not data, or skip_lines (--skip-lines) to skip the first lines");
  EXPECT_TRUE(Has(ErrorOf(head + "0.002,nan\n", f),
                  "run.csv:4: column angle ('angle', #2): nan "
                  "is not finite"));
  EXPECT_TRUE(Has(ErrorOf(head + "\n0.002,3\n", f), "run.csv:4: a blank line among the data"));
  EXPECT_TRUE(
      Has(ErrorOf(head + "# paused\n0.002,3\n", f), "run.csv:4: a comment line ('# paused')"));
  EXPECT_TRUE(Has(ErrorOf(head + "0.002,3,7\n", f),
                  "run.csv:4: '0.002,3,7' is not a data row: it has 3 cells, the header row "
                  "(line 1) 2"));
  EXPECT_TRUE(Has(ErrorOf(head + "0.001,3\n", f),
                  "run.csv:4: time does not increase: t = 0.001 s after 0.001 s"));
  EXPECT_TRUE(Has(ErrorOf(head, f), "(no error)"));
  // Options.
  TableLogFormat g = f;
  g.counts_per_rev = 0;
  EXPECT_TRUE(Has(ErrorOf(head, g), "run.csv:1: angle_unit counts needs counts_per_rev"));
  g = f;
  g.angle = "#0";
  EXPECT_TRUE(Has(ErrorOf(head, g), "run.csv:1: the angle column '#0' is not a column index"));
  g = f;
  g.angle = "";
  EXPECT_TRUE(Has(ErrorOf(head, g), "run.csv:1: no angle column chosen"));
  g = f;
  g.angle = "Angle";
  EXPECT_TRUE(Has(ErrorOf(head, g),
                  "run.csv:1: the table cannot be read with the columns and "
                  "dialect given (line 1: 't,angle')"));
  g = f;
  g.angle = "#1";
  EXPECT_TRUE(Has(ErrorOf(head, g), "run.csv:1: the angle and time columns are the same (#1)"));
  EXPECT_TRUE(Has(ErrorOf("t,angle,angle\n0,1,1\n1,2,2\n", f),
                  "run.csv:1: the column name 'angle' appears 2 times in the header row: choose "
                  "the angle column by index (#k)"));
  EXPECT_TRUE(Has(ErrorOf("t,angle\n0,1\n", f), "run.csv:2: fewer than 2 samples"));
  EXPECT_TRUE(Has(ErrorOf("", f), "run.csv:1: the file is empty"));
  g = f;
  g.angle_unit = "deg";
  g.counts_per_rev = 0;
  EXPECT_TRUE(Has(ErrorOf("t,angle\n0,1\n1,1\n", g),
                  "run.csv:2: the angle's resolution cannot be read from the data"));
}

TEST(TableLog, TheResolutionOfPrintedValues) {
  // Exact prints: the greatest common step.
  auto s = AngleResolution({"10.0", "10.3", "10.7", "11.2", "11.2", "10.9"});
  ASSERT_TRUE(s);
  EXPECT_NEAR(s->step, 0.1, 1e-15);
  s = AngleResolution({"12", "16", "24", "20"});
  ASSERT_TRUE(s);
  EXPECT_EQ(s->step, 4.0);
  // Rounded prints of a 4096-count encoder in degrees, steps of 1 to 40 counts.
  std::vector<std::string> cells;
  long n = 100;
  for (int k = 0; k < 200; ++k) {
    n += 1 + (k * 7) % 40;
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4f", static_cast<double>(n) * 360.0 / 4096.0);
    cells.push_back(buf);
  }
  s = AngleResolution(cells);
  ASSERT_TRUE(s);
  EXPECT_NEAR(s->step, 360.0 / 4096.0, 1e-6);
  EXPECT_FALSE(AngleResolution({"1.0", "1.0"}));
  EXPECT_FALSE(AngleResolution({"1e-3", "2e-3"}));
}

TEST(TableLog, AForeignFileWithoutAFormatIsDescribedWithTheOptionsToGive) {
  EXPECT_FALSE(IsMagpendLog("Zeit;Winkel\n0,1;2,5\n"));
  EXPECT_TRUE(IsMagpendLog("\xEF\xBB\xBF# magpend-log: 1\n"));
  EXPECT_TRUE(IsMagpendLog("# a comment\n# magpend-log: 2\n"));
  const std::string m = ForeignTableMessage("Time [s];Angle\n0,01;2,5\n0,02;2,6\n");
  EXPECT_EQ(m,
            "not a magpend log (no '# magpend-log: 1' line opens it) and no table format given: "
            "its first line of text (line 1) is 'Time [s];Angle', a header row of 2 columns "
            "#1 'Time [s]', #2 'Angle', semicolon-separated with ',' decimals (delimiter "
            "semicolon, decimal comma); name its columns and units, in a spec's logs entry: "
            "table: {time: \"Time [s]\", angle: Angle, angle_unit: deg} (also time_unit, "
            "counts_per_rev, current_1, current_2, delimiter, decimal, skip_lines, "
            "skip_non_data, sample_rate_hz), on the command line: --time-column 'Time [s]' "
            "--angle-column Angle --angle-unit deg (docs/logs.md)");
  EXPECT_TRUE(Has(ForeignTableMessage("1\t2\n3\t4\n"),
                  "'1\t2', data of 2 columns, tab-separated with '.' decimals"));
}

}  // namespace
}  // namespace magpend
