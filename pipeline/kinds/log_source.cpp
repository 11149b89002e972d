#include "pipeline/kinds/log_source.hpp"

#include "core/io/utf8.hpp"

namespace magpend {

std::string CheckLogFile(const std::filesystem::path& file, bool missing_ok) {
  // Appends instead of operator+ chains: GCC 12 gives a false -Wrestrict on "literal" + string&&.
  const std::string name = file.string();
  std::string why;
  if (!IsValidUtf8(name))
    return why.append("the path '").append(name).append("' is not valid UTF-8");
  std::error_code ec;
  const auto st = std::filesystem::status(file, ec);
  if (st.type() == std::filesystem::file_type::not_found)
    return missing_ok ? why : why.append("no log file '").append(name).append("'");
  if (ec) return why.append("cannot read '").append(name).append("': ").append(ec.message());
  if (st.type() != std::filesystem::file_type::regular)
    return why.append("'")
        .append(name)
        .append("' is not a regular file (a log is a file, not a ")
        .append(FileTypeName(st.type()))
        .append(")");
  return why;
}

const char* FileTypeName(std::filesystem::file_type t) {
  using std::filesystem::file_type;
  switch (t) {
    case file_type::directory:
      return "directory";
    case file_type::fifo:
      return "FIFO";
    case file_type::character:
      return "character device";
    case file_type::block:
      return "block device";
    case file_type::socket:
      return "socket";
    case file_type::regular:
      return "regular file";
    default:
      return "special file";
  }
}

}  // namespace magpend
