// `magpend run` over several specs: a spec that fails (a bad log, an output that cannot be
// written) fails alone, with a failed result.json where one can be written, the others run, and
// the exit status says whether an input was bad (2) or a computation failed (1).
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/io/atomic_file.hpp"
#include "pipeline/cli/runner.hpp"
#include "tests/testing/scratch_dir.hpp"

namespace magpend {
namespace {

namespace fs = std::filesystem;

int RunMagpend(const std::string& args, std::string* out) {
  const std::string cmd = std::string(MAGPEND_BINARY) + " " + args + " 2>&1";
  FILE* p = ::popen(cmd.c_str(), "r");
  char buf[4096];
  out->clear();
  while (std::fgets(buf, sizeof buf, p)) out->append(buf);
  const int status = ::pclose(p);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

class EachSpec : public ::testing::Test {
 protected:
  void Spec(const std::string& id, const std::string& body) {
    WriteFileAtomically(dir_ / (id + ".yaml"), "id: " + id + "\n" + body);
  }
  std::string Path(const std::string& id) { return (dir_ / (id + ".yaml")).string(); }
  test::ScratchDir scratch_{"each"};
  const fs::path dir_ = scratch_.path();
};

constexpr const char* kPotential =
    "model: 1\nparameters: {sigma_nm_per_a: 1.5e-3}\n"
    "drive: {kind: constant, current_1_a: 1, current_2_a: 1}\n"
    "analysis: {kind: potential, points: 51}\nrender: {enabled: false}\n";

TEST_F(EachSpec, ABadLogFailsItsSpecAloneWithExitTwoAndTheOthersRun) {
  Spec("first", kPotential);
  WriteFileAtomically(dir_ / "bad.csv", "# magpend-log: 1\nnot,a,log\n");
  Spec("logs",
       "model: 1\ndrive: {kind: constant}\nanalysis: {kind: logs, logs: [{file: bad.csv}]}"
       "\nrender: {enabled: false}\n");
  Spec("missing",
       "model: 1\ndrive: {kind: constant}\n"
       "analysis: {kind: logs, logs: [{file: gone.csv}]}\nrender: {enabled: false}\n");
  Spec("last", kPotential);
  std::string out;
  const std::string args = "run -q --out " + (dir_ / "out").string() + " " + Path("first") + " " +
                           Path("logs") + " " + Path("missing") + " " + Path("last");
  EXPECT_EQ(RunMagpend(args, &out), 2) << out;
  EXPECT_NE(out.find("logs: FAILED (bad input): reading the logs failed: " +
                     (dir_ / "bad.csv").string() + ":2: required column 't_s' is missing"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("missing: FAILED (bad input): reading the logs failed: no log file"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("2 of 4 specs failed"), std::string::npos) << out;
  for (const char* id : {"first", "last"})
    EXPECT_EQ(nlohmann::json::parse(ReadFile(dir_ / "out" / id / "result.json"))["status"], "ok");
  // The failed spec's folder says it failed: nothing in it looks complete.
  const auto failed = nlohmann::json::parse(ReadFile(dir_ / "out/logs/result.json"));
  EXPECT_EQ(failed["status"], "failed");
  EXPECT_NE(failed["message"].get<std::string>().find("required column 't_s'"), std::string::npos);
}

TEST_F(EachSpec, AnOutputThatCannotBeWrittenFailsOnlyThatSpec) {
  Spec("blocked", kPotential);
  Spec("fine", kPotential);
  fs::create_directories(dir_ / "out");
  WriteFileAtomically(dir_ / "out/blocked", "a file where the folder would go\n");
  std::string out;
  EXPECT_EQ(RunMagpend(
                "run --out " + (dir_ / "out").string() + " " + Path("blocked") + " " + Path("fine"),
                &out),
            1)
      << out;
  EXPECT_NE(out.find("blocked: FAILED: cannot create directory"), std::string::npos) << out;
  EXPECT_NE(out.find("fine: ok ->"), std::string::npos) << out;
}

TEST_F(EachSpec, AnExceptionInsideARunBecomesAFailedResult) {
  // A composite whose panel folder holds a result.json that is not JSON: the parser's exception
  // ends that run only, with its reason in result.json.
  Spec("comp", "compose: {panels: [broken]}\nrender: {enabled: false}\n");
  WriteFileAtomically(dir_ / "out/broken/result.json", "{not json");
  const RunOutcome o = RunExperiment(LoadSpec(Path("comp")), dir_ / "out");
  EXPECT_FALSE(o.ok);
  EXPECT_NE(o.message.find("the run stopped: "), std::string::npos) << o.message;
  const auto j = nlohmann::json::parse(ReadFile(dir_ / "out/comp/result.json"));
  EXPECT_EQ(j["status"], "failed");
  EXPECT_EQ(j["kind"], "composite");
}

}  // namespace
}  // namespace magpend
