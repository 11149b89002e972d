#include "core/io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

namespace magpend {
namespace {

[[noreturn]] void Fail(const std::string& what, const std::filesystem::path& path) {
  throw FileError(what + " '" + path.string() + "': " + std::strerror(errno));
}

bool outputs_written = true;

}  // namespace

void SetOutputsWritten(bool on) { outputs_written = on; }
bool OutputsWritten() { return outputs_written; }

void WriteFileAtomically(const std::filesystem::path& path, std::string_view content) {
  if (!outputs_written) return;
  std::error_code ec;
  if (path.has_parent_path()) {
    std::filesystem::create_directories(path.parent_path(), ec);
    if (ec)
      throw FileError("cannot create directory '" + path.parent_path().string() +
                      "': " + ec.message());
  }
  const std::filesystem::path tmp = path.string() + ".tmp-" + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) Fail("cannot create", tmp);
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      ::close(fd);
      ::unlink(tmp.c_str());
      Fail("cannot write", tmp);
    }
    done += static_cast<std::size_t>(n);
  }
  // fsync before rename: otherwise a crash can leave the new name pointing at empty blocks.
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    ::unlink(tmp.c_str());
    Fail("cannot flush", tmp);
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    ::unlink(tmp.c_str());
    Fail("cannot rename onto", path);
  }
}

std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) Fail("cannot open", path);
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) Fail("cannot read", path);
  return ss.str();
}

}  // namespace magpend
