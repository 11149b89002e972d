// libFuzzer target: the foreign table reader (core/io/table_log). The first byte picks the format
// (columns by name or index, counts, deg or rad, times in s or ms or none, the dialect detected
// or declared, skip_lines) and whether lines that are not data are skipped; the rest is the file.
// Any input is either a log or a LogError naming the file and line; the description of a file
// without a format never throws.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/io/encoder_log.hpp"
#include "core/io/table_log.hpp"

namespace {

magpend::TableLogFormat Format(std::uint8_t pick) {
  magpend::TableLogFormat f;
  switch (pick % 6) {
    case 0:
      f = {.time = "ms", .angle = "raw", .time_unit = "ms", .counts_per_rev = 4096};
      break;
    case 1:
      f = {.time = "#1", .angle = "#2", .angle_unit = "deg"};
      break;
    case 2:
      f = {.angle = "#1",
           .current_1 = "#2",
           .angle_unit = "rad",
           .sample_rate_hz = 100,
           .delimiter = "whitespace"};
      break;
    case 3:
      f = {.time = "Zeit",
           .angle = "Winkel",
           .angle_unit = "rad",
           .delimiter = "semicolon",
           .decimal = "comma"};
      break;
    case 4:
      f = {.time = "t", .angle = "angle", .counts_per_rev = 4000};
      break;
    default:
      f = {.time = "#1",
           .angle = "Angle [deg]",
           .current_1 = "#3",
           .current_2 = "Coil 2 [A]",
           .angle_unit = "deg",
           .sample_rate_hz = 100,
           .skip_lines = 3};
      break;
  }
  f.skip_non_data = (pick / 6) % 2 == 1;
  return f;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  (void)magpend::IsMagpendLog(text);
  (void)magpend::ForeignTableMessage(text);
  try {
    magpend::ParseTableLog(text, "fuzz.csv", Format(data[0]));
  } catch (const magpend::LogError&) {
  }
  return 0;
}
