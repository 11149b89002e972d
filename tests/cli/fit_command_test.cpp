// `magpend fit` on logs of the virtual rig (richer than the models): a free decay identifies the
// bearing friction the rig was built with, bad logs and names fail clearly, and the binary's JSON
// has the promised shape and exit codes.
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/io/atomic_file.hpp"
#include "core/rig/virtual_rig.hpp"
#include "fits/sigma_fit.hpp"
#include "pipeline/cli/fit_command.hpp"
#include "tests/testing/scratch_dir.hpp"

namespace magpend {
namespace {

namespace fs = std::filesystem;

class FitCommand : public ::testing::Test {
 protected:
  test::ScratchDir scratch_{"fit"};
  const fs::path dir_ = scratch_.path();
};

RigBuild Build() {
  RigBuild b;
  b.pendulum = PaperParameters();
  b.pendulum.sigma_nm_per_a = FitSigmaToModel2(b.pendulum, {}).sigma_nm_per_a;
  return b;
}

TEST_F(FitCommand, AFreeDecayOfTheRigIdentifiesItsBearingFriction) {
  const RigBuild b = Build();
  WriteEncoderLog(SimulateRig(b, RigRun{.duration_s = 15, .initial_state = {0.9, 0.0}}, nullptr),
                  dir_ / "decay.csv");
  FitLogRequest q;
  q.model = ModelKind::kFitted;
  q.logs = {dir_ / "decay.csv"};
  q.options.free = {"beta", "C", "gamma", "Mc", "Ms"};
  q.options.segment_s = 1.0;
  const TrajectoryFitResult r = FitLogs(q);
  ASSERT_TRUE(r.ok) << r.message;
  // The rig's Stribeck levels are the table's × 1.15; its stiffness and gravity the table's.
  for (const auto& p : r.parameters) {
    if (p.name == "Mc") {
      EXPECT_NEAR(p.value, 1.15 * b.pendulum.mc_nm, 0.1 * b.pendulum.mc_nm);
    }
    if (p.name == "Ms") {
      EXPECT_NEAR(p.value, 1.15 * b.pendulum.ms_nm, 0.15 * b.pendulum.ms_nm);
    }
    if (p.name == "C") {
      EXPECT_NEAR(p.value, b.pendulum.c_nm_per_rad, 0.03 * b.pendulum.c_nm_per_rad);
    }
    if (p.name == "gamma") {
      EXPECT_NEAR(p.value, b.pendulum.gamma_nm, 0.03 * b.pendulum.gamma_nm);
    }
  }
  EXPECT_LT(r.rms_residual_rad, 3 * r.noise_rad);
  EXPECT_NE(FormatFit(r).find("95 % interval"), std::string::npos);
}

TEST_F(FitCommand, ABadLogNamesFileAndLine) {
  WriteFileAtomically(dir_ / "bad.csv",
                      "# magpend-log: 1\n# encoder_counts_per_rev: 4000\n# sample_rate_hz: 1000\n"
                      "# drive: none\nt_s,encoder_counts\n0.000,0\n0.001,nan\n");
  FitLogRequest q;
  q.logs = {dir_ / "bad.csv"};
  q.options.free = {"beta"};
  try {
    FitLogs(q);
    ADD_FAILURE() << "no error";
  } catch (const LogError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:7:"), std::string::npos) << e.what();
  }
}

int RunMagpend(const std::string& args, std::string* out) {
  const std::string cmd = std::string(MAGPEND_BINARY) + " " + args + " 2>&1";
  FILE* p = ::popen(cmd.c_str(), "r");
  char buf[4096];
  out->clear();
  while (std::fgets(buf, sizeof buf, p)) out->append(buf);
  const int status = ::pclose(p);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST_F(FitCommand, TheBinaryPrintsJsonAndExitsNonZeroOnFailure) {
  const RigBuild b = Build();
  WriteEncoderLog(SimulateRig(b, RigRun{.duration_s = 4, .initial_state = {0.6, 0.0}}, nullptr),
                  dir_ / "decay.csv");
  std::string out;
  ASSERT_EQ(
      RunMagpend("fit --model 2 --log " + (dir_ / "decay.csv").string() + " --free beta,C --json",
                 &out),
      0)
      << out;
  const auto j = nlohmann::json::parse(out);
  EXPECT_TRUE(j["converged"].get<bool>());
  EXPECT_EQ(j["parameters"]["beta"]["ci95"].size(), 2u);
  EXPECT_FALSE(j["parameters"]["Ms"]["free"].get<bool>());
  // A parameter the model does not have is bad input, refused before the log is fitted.
  EXPECT_EQ(
      RunMagpend("fit --model 2 --log " + (dir_ / "decay.csv").string() + " --free sigma", &out), 2)
      << out;
  EXPECT_NE(out.find("'sigma' is not a parameter of model 2"), std::string::npos) << out;
  WriteFileAtomically(dir_ / "bad.csv", "# magpend-log: 2\n");
  EXPECT_EQ(RunMagpend("fit --log " + (dir_ / "bad.csv").string() + " --free beta", &out), 2)
      << out;
  EXPECT_NE(out.find("bad.csv:1:"), std::string::npos) << out;
}

TEST_F(FitCommand, ReadAnyLogPicksTheReaderAndAForeignFileNeedsItsFormat) {
  const fs::path ours = dir_ / "ours.txt", foreign = dir_ / "foreign.csv";
  WriteFileAtomically(ours,
                      "# magpend-log: 1\n# encoder_counts_per_rev: 4000\n# sample_rate_hz: 1000\n"
                      "# drive: none\nt_s,encoder_counts\n0,1\n0.001,2\n0.002,3\n");
  WriteFileAtomically(foreign, "time;angle\n0,000;1\n0,001;2\n0,002;3\n");
  EXPECT_EQ(ReadAnyLog(ours, LvmChannels{}, TableLogFormat{}).counts.size(), 3u);
  try {
    ReadAnyLog(foreign, LvmChannels{}, TableLogFormat{});
    ADD_FAILURE() << "a foreign file without a format was read";
  } catch (const LogError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind(foreign.string() + ":1: not a magpend log (no '# magpend-log: 1' line opens "
                                         "it) and no table format given: its first line of text "
                                         "(line 1) is 'time;angle', a header row of 2 columns",
                      0),
              0u)
        << m;
    EXPECT_NE(m.find("--time-column time --angle-column angle --angle-unit deg"), std::string::npos)
        << m;
  }
  TableLogFormat t;
  t.time = "time";
  t.angle = "angle";
  t.counts_per_rev = 4000;
  const EncoderLog log = ReadAnyLog(foreign, LvmChannels{}, t);
  EXPECT_EQ(log.counts, (std::vector<double>{1, 2, 3}));
  EXPECT_NEAR(log.t_s[2], 0.002, 1e-12);
  // The command line's table options reach the reader: the log is read, and refused only for
  // the fitted window outside it.
  std::string out;
  EXPECT_EQ(RunMagpend("fit --log " + foreign.string() +
                           " --time-column time --angle-column angle --counts-per-rev 4000 "
                           "--delimiter ';' --decimal comma --free beta --window 100,200",
                       &out),
            2)
      << out;
  EXPECT_NE(out.find("foreign.csv: only 0 samples in the fitted window [100, 200] s (the log "
                     "spans 0 to 0.002 s)"),
            std::string::npos)
      << out;
}

}  // namespace
}  // namespace magpend
