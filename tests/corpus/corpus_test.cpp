// The bad-input corpus (tests/corpus/cases.txt): every malformed spec, log and command line gets
// its expected exit status and message, within its time limit, without a sanitizer report and
// without writing into the corpus folder. One ctest test per case.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/testing/scratch_dir.hpp"

namespace magpend {
namespace {

namespace fs = std::filesystem;

const fs::path kCorpus = fs::path(MAGPEND_SOURCE_DIR) / "tests" / "corpus";
// Generous for a sanitizer build on a loaded machine; a case that takes this long has hung.
constexpr int kLimitSeconds = 90;

struct Case {
  std::string name, requires_tag, expected_output, command;
  int expected_status = 0;
  int line = 0;  // in cases.txt
};

std::string Trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t") - a + 1);
}

// "name [requires: tag] | status | expected output | command" (the command may contain '|').
std::vector<Case> LoadCases() {
  std::vector<Case> out;
  std::ifstream in(kCorpus / "cases.txt");
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (Trim(line).empty() || Trim(line)[0] == '#') continue;
    Case c;
    c.line = number;
    std::vector<std::string> fields;
    std::size_t from = 0;
    for (int k = 0; k < 3; ++k) {
      const auto bar = line.find(" | ", from);
      if (bar == std::string::npos) break;
      fields.push_back(line.substr(from, bar - from));
      from = bar + 3;
    }
    if (fields.size() != 3) {
      c.name = "malformed_line_" + std::to_string(number);
      c.expected_status = -1;
      out.push_back(c);
      continue;
    }
    c.command = line.substr(from);
    c.name = Trim(fields[0]);
    if (const auto bracket = c.name.find(" ["); bracket != std::string::npos) {
      c.requires_tag = Trim(c.name.substr(bracket + 2, c.name.find(']') - bracket - 2));
      c.name = c.name.substr(0, bracket);
    }
    c.expected_status = std::atoi(fields[1].c_str());
    c.expected_output = Trim(fields[2]);
    out.push_back(c);
  }
  return out;
}

struct Ran {
  int status = -1;  // exit status, or -1
  int signal = 0;   // the signal that ended it, or 0
  bool timed_out = false;
  std::string output;  // stdout and stderr, at most 1 MiB
};

// Runs `command` with /bin/sh in `dir`, its own process group killed at the time limit.
Ran RunShell(const std::string& command, const fs::path& dir,
             const std::map<std::string, std::string>& env) {
  Ran r;
  int fds[2];
  if (::pipe(fds) != 0) return r;
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setpgid(0, 0);
    ::dup2(fds[1], 1);
    ::dup2(fds[1], 2);
    ::close(fds[0]);
    ::close(fds[1]);
    const int null = ::open("/dev/null", O_RDONLY);
    ::dup2(null, 0);
    if (::chdir(dir.c_str()) != 0) ::_exit(127);
    for (const auto& [k, v] : env) ::setenv(k.c_str(), v.c_str(), 1);
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(fds[1]);
  ::setpgid(pid, pid);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(kLimitSeconds);
  char buf[4096];
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                          deadline - std::chrono::steady_clock::now())
                          .count();
    if (left <= 0) {
      r.timed_out = true;
      ::kill(-pid, SIGKILL);
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(left)) <= 0) continue;
    const ssize_t n = ::read(fds[0], buf, sizeof buf);
    if (n <= 0) break;
    if (r.output.size() < (1u << 20)) r.output.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (r.timed_out) {
    ::kill(-pid, SIGKILL);  // anything the shell left behind
  } else if (WIFEXITED(status)) {
    r.status = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    r.signal = WTERMSIG(status);
  }
  return r;
}

// Every file of the corpus folder with its size and modification time.
std::map<std::string, std::pair<std::uintmax_t, long>> Listing() {
  std::map<std::string, std::pair<std::uintmax_t, long>> out;
  for (const auto& e : fs::recursive_directory_iterator(kCorpus)) {
    struct stat st {};
    if (::lstat(e.path().c_str(), &st) != 0) continue;
    out[e.path().string()] = {static_cast<std::uintmax_t>(st.st_size),
                              static_cast<long>(st.st_mtim.tv_sec)};
  }
  return out;
}

// gtest prints a case by its name (not its bytes) where it lists a parameter.
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class Corpus : public ::testing::TestWithParam<Case> {};

TEST_P(Corpus, GivesTheExpectedStatusAndMessage) {
  const Case& c = GetParam();
  ASSERT_GE(c.expected_status, 0) << "cases.txt:" << c.line << ": not name | status | output | "
                                  << "command";
  if (!c.requires_tag.empty())
    GTEST_SKIP() << c.requires_tag << " (the rewritten log readers are not merged yet)";
  test::ScratchDir scratch("corpus");
  const auto before = Listing();
  const Ran r = RunShell(c.command, kCorpus,
                         {{"MAGPEND", MAGPEND_BINARY},
                          {"OUT", scratch.path().string()},
                          {"MAGPEND_NO_PROGRESS", "1"}});
  const std::string where = "cases.txt:" + std::to_string(c.line) + ": " + c.command;
  ASSERT_FALSE(r.timed_out) << where << "\nran past " << kLimitSeconds << " s";
  ASSERT_EQ(r.signal, 0) << where << "\nkilled by signal " << r.signal << " ("
                         << ::strsignal(r.signal) << ")\n"
                         << r.output;
  EXPECT_EQ(r.status, c.expected_status) << where << "\n" << r.output;
  EXPECT_NE(r.output.find(c.expected_output), std::string::npos)
      << where << "\nexpected to find: " << c.expected_output << "\nin:\n"
      << r.output;
  for (const char* report : {"AddressSanitizer", "LeakSanitizer", "runtime error:",
                             "terminate called", "Segmentation fault", "std::bad_alloc"})
    EXPECT_EQ(r.output.find(report), std::string::npos) << where << "\n" << r.output;
  EXPECT_EQ(Listing(), before) << where << "\nwrote into the corpus folder";
}

std::string CaseName(const ::testing::TestParamInfo<Case>& info) {
  std::string s = info.param.name;
  for (char& ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return s;
}

INSTANTIATE_TEST_SUITE_P(Cases, Corpus, ::testing::ValuesIn(LoadCases()), CaseName);

TEST(CorpusFile, HasAtLeast150CasesWithUniqueNames) {
  const std::vector<Case> cases = LoadCases();
  EXPECT_GE(cases.size(), 150u);
  std::map<std::string, int> seen;
  for (const Case& c : cases) EXPECT_EQ(seen[c.name]++, 0) << c.name << " appears twice";
}

}  // namespace
}  // namespace magpend
