// atomic_file.hpp: write a file so that it either appears complete or not at all.
//
// The content goes to a temporary file beside the target (same directory, so the final rename is
// atomic on POSIX file systems), is flushed and fsync'd, and is then renamed over the target. An
// interrupted run leaves at most a `*.tmp-<pid>` file, never a truncated target.
//
//   magpend::WriteFileAtomically("build/out/fig02a/result.json", json.dump(2));
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string_view>

namespace magpend {

// Thrown when a file cannot be written; the message names the path and the system error.
class FileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Creates parent directories as needed. Throws FileError on any failure (the target is untouched).
void WriteFileAtomically(const std::filesystem::path& path, std::string_view content);

// Whether WriteFileAtomically writes (default) or does nothing: the ranks of an MPI job other
// than rank 0 compute what rank 0 writes and write nothing themselves.
void SetOutputsWritten(bool on);
bool OutputsWritten();

// Reads a whole file. Throws FileError when it cannot be opened or read.
std::string ReadFile(const std::filesystem::path& path);

}  // namespace magpend
