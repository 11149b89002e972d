// scratch_dir.hpp: a scratch folder for one test: created empty, unique, removed at the end.
//
// The folder is <temp>/magpend-<tag>-<Suite>.<Test>-XXXXXX (mkdtemp: unique even when ctest runs
// the same test binary in several processes at once). The destructor removes it with everything
// in it, unless the environment variable MAGPEND_KEEP_TEST_DIRS is set (to anything but "" or
// "0"): then it stays, and its path is printed on stderr for a look at what the test wrote.
//
//   class Cli : public ::testing::Test {
//    protected:
//     test::ScratchDir scratch_{"cli"};
//     const std::filesystem::path dir_ = scratch_.path();
//   };
//   TEST_F(Cli, WritesAResult) { RunExperiment(spec, dir_); ... dir_ / "pot" / "result.json" ... }
#pragma once

#include <stdlib.h>  // mkdtemp (POSIX)

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include <gtest/gtest.h>

namespace magpend::test {

class ScratchDir {
 public:
  // `tag` names the tests' area in the folder's name ("cli", "fit"); the running test's suite
  // and name follow when there is one. Throws std::runtime_error when no folder can be made.
  explicit ScratchDir(std::string_view tag = "test") {
    std::string name = "magpend-";
    name.append(tag);
    if (const ::testing::TestInfo* t = ::testing::UnitTest::GetInstance()->current_test_info())
      name.append("-").append(t->test_suite_name()).append(".").append(t->name());
    for (char& c : name)  // parameterised tests have '/' in their names
      if (c == '/' || c == ' ') c = '_';
    std::string pattern = (std::filesystem::temp_directory_path() / name).string() + "-XXXXXX";
    std::vector<char> buffer(pattern.begin(), pattern.end());
    buffer.push_back('\0');
    if (::mkdtemp(buffer.data()) == nullptr)
      throw std::runtime_error("cannot create a scratch folder " + pattern);
    path_ = buffer.data();
  }

  ~ScratchDir() {
    if (Keep()) {
      std::cerr << "kept scratch folder " << path_.string() << "\n";
      return;
    }
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }

  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  [[nodiscard]] std::filesystem::path operator/(const std::filesystem::path& p) const {
    return path_ / p;
  }

  // MAGPEND_KEEP_TEST_DIRS is set to something other than "" and "0".
  [[nodiscard]] static bool Keep() {
    const char* keep = std::getenv("MAGPEND_KEEP_TEST_DIRS");
    return keep != nullptr && std::string_view(keep) != "" && std::string_view(keep) != "0";
  }

 private:
  std::filesystem::path path_;
};

}  // namespace magpend::test
