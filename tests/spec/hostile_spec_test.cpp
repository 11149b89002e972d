// Hostile specs: every limit of the reader (size, UTF-8, one document, nesting, aliases, cost)
// and every null, empty or repeated thing is a diagnostic with its position, never a crash, a
// hang or a silent default.
#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "core/io/atomic_file.hpp"
#include "pipeline/spec/spec.hpp"
#include "tests/testing/scratch_dir.hpp"

namespace magpend {
namespace {

using namespace std::string_literals;

std::vector<Diagnostic> Diagnose(const std::string& text) {
  try {
    ParseSpec(text, "t.yaml");
  } catch (const SpecError& e) {
    return e.diagnostics();
  }
  return {};
}

// The one diagnostic of `text`, as "file:line:col: key: message".
std::string Only(const std::string& text) {
  const auto d = Diagnose(text);
  EXPECT_EQ(d.size(), 1u) << text;
  return d.empty() ? "" : d[0].ToString();
}

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

bool StartsWith(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

const char* kHead = "id: h\nmodel: 1\nparameters: {sigma_nm_per_a: 1.5e-3}\n";

TEST(HostileSpec, NullSectionsAreRefusedAtTheirKey) {
  std::string d = Only(std::string(kHead) + "drive: {kind: constant}\nanalysis: null\n");
  EXPECT_TRUE(StartsWith(d, "t.yaml:5:1: analysis: expected a mapping")) << d;
  EXPECT_NE(d.find("empty value (null)"), std::string::npos) << d;
  d = Only(std::string(kHead) + "drive:\nanalysis: {kind: equilibria}\n");
  EXPECT_TRUE(StartsWith(d, "t.yaml:4:1: drive: expected a mapping")) << d;
  d = Only(std::string(kHead) + "drive: {kind: constant, current_1_a: ~}\n" +
           "analysis: {kind: equilibria}\n");
  EXPECT_TRUE(StartsWith(d, "t.yaml:4:25: drive.current_1_a: expected a number, got an empty"))
      << d;
  d = Only(std::string(kHead) + "title:\ndrive: {kind: constant}\nanalysis: {kind: equilibria}\n");
  EXPECT_TRUE(StartsWith(d, "t.yaml:4:1: title: expected a string, got an empty value")) << d;
}

TEST(HostileSpec, EmptyAndRepeatedListsAreRefused) {
  const std::string fit = "id: f\nmodel: 2\nanalysis: {kind: fit, logs: [{experiment: r}], ";
  std::string d = Only(fit + "free: []}\n");
  EXPECT_TRUE(StartsWith(d,
                         "t.yaml:3:54: analysis.free: expected a list of strings, got an "
                         "empty list"))
      << d;
  d = Only(fit + "free: [beta, beta]}\n");
  EXPECT_NE(d.find("analysis.free[1]: 'beta' is listed twice"), std::string::npos) << d;
  d = Only(
      "id: f\nmodel: 2\nanalysis: {kind: fit, logs: [{experiment: r, runs: [0, 0]}], "
      "free: [beta]}\n");
  EXPECT_NE(d.find("analysis.logs[0].runs[1]: 0 is listed twice"), std::string::npos) << d;
  d = Only(
      "id: f\nmodel: 2\nanalysis: {kind: fit, logs: [{experiment: r}, {experiment: r}], "
      "free: [beta]}\n");
  EXPECT_NE(d.find("analysis.logs[1]: names a log that an earlier entry"), std::string::npos) << d;
  d = Only(std::string(kHead) + "drive: {kind: constant}\nanalysis: {kind: equilibria}\n" +
           "render: {formats: [png, png]}\n");
  EXPECT_NE(d.find("render.formats[1]: 'png' is listed twice"), std::string::npos) << d;
  // Colours may repeat (two series drawn alike).
  EXPECT_TRUE(Diagnose(std::string(kHead) + "drive: {kind: constant}\n" +
                       "analysis: {kind: equilibria}\nrender: {colors: ['#000000', '#000000']}\n")
                  .empty());
}

TEST(HostileSpec, IntegersAreRangeCheckedBeforeConversion) {
  // 3e9 became run -2147483648, and a negative index read outside the rig's truth.
  const std::string d = Only(
      "id: l\nmodel: 1\ndrive: {kind: constant}\n"
      "analysis: {kind: logs, logs: [{experiment: rig, runs: [3e9]}]}\n");
  EXPECT_NE(d.find("analysis.logs[0].runs[0]: 3e+09 violates 0 <= runs[0] <= 100000"),
            std::string::npos)
      << d;
  EXPECT_NE(Only(std::string(kHead) + "drive: {kind: constant}\n" +
                 "analysis: {kind: equilibria, grid_points: 1e300}\n")
                .find("violates 3 <= grid_points"),
            std::string::npos);
}

TEST(HostileSpec, TextMustBeUtf8AndIsPlacedByLineAndColumn) {
  std::string d = Only("id: u\ntitle: \"M\xfcnchen\"\n");
  EXPECT_TRUE(StartsWith(d, "t.yaml:2:10: invalid UTF-8 byte 0xFC")) << d;
  d = Only("\xff\xfei\0d\0"s);
  EXPECT_NE(d.find("UTF-16 byte-order mark"), std::string::npos) << d;
  // Overlong forms and surrogates are not UTF-8 either; real multibyte text is.
  EXPECT_NE(Only("id: u\nnote: \"\xc0\xaf\"\n").find("0xC0"), std::string::npos);
  EXPECT_NE(Only("id: u\nnote: \"\xed\xa0\x80\"\n").find("0xED"), std::string::npos);
  EXPECT_TRUE(Diagnose(std::string(kHead) + "title: \"θ̇ ∈ [−π, π] 🙂\"\n" +
                       "drive: {kind: constant}\nanalysis: {kind: equilibria}\n")
                  .empty());
}

TEST(HostileSpec, ASecondDocumentIsRefusedAtItsMarker) {
  const std::string body =
      std::string(kHead) + "drive: {kind: constant}\n" + "analysis: {kind: equilibria}\n";
  EXPECT_TRUE(StartsWith(Only(body + "---\nid: other\n"), "t.yaml:6:1: a second YAML document"));
  EXPECT_TRUE(StartsWith(Only(body + "---\n"), "t.yaml:6:1: a second YAML document"));
  EXPECT_TRUE(Diagnose("---\n" + body).empty());  // a marker before the only document is fine
  EXPECT_TRUE(Diagnose(body + "...\n").empty());
}

TEST(HostileSpec, NestingAliasesAndSizeAreBounded) {
  std::string deep = "id: d\nx: ";
  for (int k = 0; k < 100000; ++k) deep += '[';
  EXPECT_NE(Only(deep).find("nested too deeply"), std::string::npos);
  std::string indented = "id: d\n";
  for (int k = 0; k < 40; ++k) indented += std::string(k, ' ') + "k:\n";
  EXPECT_NE(Only(indented).find("nested deeper than 32 levels"), std::string::npos);
  EXPECT_NE(Only("id: a\nx: &a [*a]\n").find("nested deeper than 32 levels"), std::string::npos);
  // A "billion laughs": nine levels of nine aliases each.
  std::string laughs = "id: a\na0: &a0 [1, 1, 1, 1, 1, 1, 1, 1, 1]\n";
  for (int k = 1; k < 9; ++k) {
    laughs += "a" + std::to_string(k) + ": &a" + std::to_string(k) + " [";
    for (int j = 0; j < 9; ++j) laughs += (j ? ", *a" : "*a") + std::to_string(k - 1);
    laughs += "]\n";
  }
  EXPECT_NE(Only(laughs).find("more than 200000 YAML nodes"), std::string::npos);
  EXPECT_NE(Only(std::string(kMaxSpecBytes + 1, '#')).find("larger than the 1048576 allowed"),
            std::string::npos);
  // A million unknown keys: the first hundred are listed, then how many more.
  std::string many = std::string(kHead) + "drive: {kind: constant}\nanalysis: {kind: equilibria}\n";
  for (int k = 0; k < 500; ++k) many += "extra_" + std::to_string(k) + ": 1\n";
  const auto d = Diagnose(many);
  ASSERT_EQ(d.size(), 101u);
  EXPECT_NE(d.back().message.find("and 400 more problems"), std::string::npos);
  // A title longer than a title.
  EXPECT_NE(Only(std::string(kHead) + "title: " + std::string(600, 'x') +
                 "\ndrive: {kind: constant}\nanalysis: {kind: equilibria}\n")
                .find("title: a text of 600 bytes is longer than the 500 allowed"),
            std::string::npos);
}

TEST(HostileSpec, ARunawayEstimateIsRefusedWithItsNumbersAndTheLimitCanBeRaised) {
  const std::string basins =
      std::string(kHead) + "drive: {kind: constant}\n" +
      "analysis: {kind: basins, theta_rad: {from: -3, to: 3, count: 100000}, "
      "velocity_rad_per_s: {from: -1, to: 1, count: 100000}}\n";
  std::string d = Only(basins);
  EXPECT_TRUE(StartsWith(
      d,
      "t.yaml:5:11: analysis: estimated at about 6e+14 integration steps "
      "(1e+10 cells × at most 6e+04 dopri5 steps (at kernel_rtol 1e-07, kernel_max_step_s 0.02)), "
      "more than the limit of "
      "2e+11"))
      << d;
  EXPECT_NE(d.find("MAGPEND_MAX_STEPS"), std::string::npos);
  // Raised for the steps, the memory (10^10 table rows) is still too much.
  d = Only(basins + "limits: {max_steps: 1e15}\n");
  EXPECT_NE(d.find("estimated to need about"), std::string::npos) << d;
  EXPECT_NE(d.find("limits.max_memory_mb"), std::string::npos) << d;
  // A page of 500 × 500 mm at 1200 dpi.
  d = Only(std::string(kHead) + "drive: {kind: constant}\nanalysis: {kind: equilibria}\n" +
           "render: {width_mm: 500, height_mm: 500, dpi: 1200}\n");
  EXPECT_TRUE(StartsWith(d,
                         "t.yaml:6:9: render: the figure would be drawn on about 5.58e+08 "
                         "pixels"))
      << d;
  // The environment sets the default; the spec's own limits win over it.
  const std::string traj = std::string(kHead) + "drive: {kind: constant}\n" +
                           "analysis: {kind: trajectory, initial_state: [0, 0], duration_s: 100}\n";
  ::setenv("MAGPEND_MAX_STEPS", "1e4", 1);
  EXPECT_NE(Only(traj).find("more than the limit of 1e+04"), std::string::npos);
  EXPECT_TRUE(Diagnose(traj + "limits: {max_steps: 1e6}\n").empty());
  ::setenv("MAGPEND_MAX_STEPS", "lots", 1);
  EXPECT_NE(Only(traj).find("MAGPEND_MAX_STEPS='lots' is not a positive number"),
            std::string::npos);
  ::unsetenv("MAGPEND_MAX_STEPS");
  EXPECT_TRUE(Diagnose(traj).empty());
}

TEST(HostileSpec, WhatThe3DFiguresDrawMustExistInTheRun) {
  const std::string forced =
      "id: f\nmodel: 1\nparameters: {sigma_nm_per_a: 1.5e-3}\n"
      "drive: {kind: sine, amplitude_1_a: 1, amplitude_2_a: 1, frequency_hz: 2}\n"
      "analysis: {kind: forced_response, initial_states: [[0, 0], [1, 0]], transient_periods: 10, "
      "sample_periods: 20}\n";
  std::string d = Only(forced + "render: {figure: snapshot, scene: {response: 2}}\n");
  EXPECT_NE(d.find("render.scene.response: 2: the experiment has 2 initial states (0 to 1)"),
            std::string::npos)
      << d;
  d = Only(forced + "render: {figure: snapshot, scene: {times_s: [1]}}\n");
  EXPECT_NE(d.find("render.scene.times_s: 1 s is outside the drawn run [5.00195, 15] s"),
            std::string::npos)
      << d;
  EXPECT_TRUE(Diagnose(forced + "render: {figure: snapshot, scene: {times_s: [6, 15]}}\n").empty());
}

TEST(HostileSpec, OnlyRegularFilesAreReadAsSpecs) {
  test::ScratchDir dir("hostile");
  const auto refused = [](const std::filesystem::path& p) {
    try {
      LoadSpec(p);
    } catch (const SpecError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  // A FIFO would block the open, /dev/zero would never end.
  ASSERT_EQ(::mkfifo((dir / "fifo.yaml").c_str(), 0600), 0);
  EXPECT_NE(refused(dir / "fifo.yaml")
                .find("not a regular file (a spec is a YAML file, not a "
                      "FIFO)"),
            std::string::npos);
  EXPECT_NE(refused("/dev/zero").find("not a character device"), std::string::npos);
  EXPECT_NE(refused(dir.path()).find("not a directory"), std::string::npos);
  WriteFileAtomically(dir / "big.yaml", std::string(kMaxSpecBytes + 10, '#'));
  EXPECT_NE(refused(dir / "big.yaml").find("larger than the 1048576 allowed"), std::string::npos);
  WriteFileAtomically(dir / "\xfc.yaml", "id: x\n");
  EXPECT_NE(refused(dir / "\xfc.yaml").find("file name is not valid UTF-8"), std::string::npos);
  EXPECT_THROW(LoadSpec(dir / "missing.yaml"), FileError);
}

TEST(HostileSpec, ALogThatIsNoRegularFileIsRefusedAtValidation) {
  test::ScratchDir dir("hostile");
  ASSERT_EQ(::mkfifo((dir / "run.csv").c_str(), 0600), 0);
  const std::string spec =
      "id: l\nmodel: 1\ndrive: {kind: constant}\n"
      "analysis: {kind: logs, logs: [{file: run.csv}]}\n";
  try {
    ParseSpec(spec, (dir / "l.yaml").string());
    FAIL();
  } catch (const SpecError& e) {
    EXPECT_NE(std::string(e.what()).find(":4:38: analysis.logs[0].file: '"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("is not a regular file (a log is a file, not a FIFO)"),
              std::string::npos)
        << e.what();
  }
  // A missing log is the run's problem (it may be copied in first).
  EXPECT_NO_THROW(ParseSpec(Replace(spec, "run.csv", "later.csv"), (dir / "l.yaml").string()));
}

}  // namespace
}  // namespace magpend
