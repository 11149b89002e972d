// table_log.hpp: foreign CSV/TSV/text logs (an Arduino's serial output, a DAQ program's export,
// a serial-terminal capture), read with a declared column map into an EncoderLog.
//
// What the file holds is declared (TableLogFormat), since such files do not say it:
//   * columns by header name or as "#k" (the k-th, from 1): time (optional), angle, current_1,
//     current_2 (optional, A); without a time column the samples are 1/sample_rate_hz apart;
//   * the angle's unit: counts (an encoder's count; counts_per_rev required), deg or rad;
//   * the time's unit: s or ms;
//   * the delimiter (comma, semicolon, tab, whitespace: runs of spaces and tabs) and the decimal
//     separator (point, comma), each declared or detected. Detection tries every dialect on the
//     header row and the first data lines and takes the one that fits; when several fit and read
//     different values (or a comma-separated file without a header row and without any '.' could
//     hold decimal commas: '1,5,2,5'), the file is refused with the dialects that fit. A
//     comma-separated file with decimal commas cannot be read (is '1,5' one number or two?);
//   * skip_lines lines skipped at the top; then, when a column is chosen by name, the header row
//     is the first line that holds all the names chosen; with columns chosen by index only, the
//     first line is a header row when its chosen cells are not numbers. Cells may be quoted ("").
//   * Lines that are not data rows (firmware messages, blank lines, '#' comments, text before the
//     header row, rows with the wrong number of cells or a chosen cell that is no finite number)
//     are refused (file:line, with what to declare) unless skip_non_data is set: then they are
//     skipped and counted in the log's notes, with the first lines by number. Blank lines at the
//     end of the file are ignored.
// The time must increase. A stated rate (sample_rate_hz with a time column) is checked against
// the time column like a magpend log's header; otherwise the rate is the median interval and
// irregular sampling is accepted (no gap may exceed 3 median intervals). An angle in deg or rad
// is converted to counts of its resolution (counter = false): counts_per_rev = one revolution
// over the resolution, so that fits take the resolution as the angle's quantisation (their noise
// scale, q/√12). The resolution is declared (angle_resolution, in the angle's unit) or read from
// the data (AngleResolution below) and reported in the notes and as metadata
// "angle_resolution_rad". Every problem is a LogError "file:line: message" that names the column
// or the option.
//
//   TableLogFormat f;  f.time = "ms";  f.time_unit = "ms";  f.angle = "#2";  f.angle_unit = "deg";
//   EncoderLog log = ReadTableLog("capture.txt", f);   // throws LogError
#pragma once

#include <compare>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/io/encoder_log.hpp"

namespace magpend {

// How a foreign table is read. Every field at its default means "no format given".
struct TableLogFormat {
  std::string time;                   // column name or "#k"; empty: no time column
  std::string angle;                  // column name or "#k"; required
  std::string current_1, current_2;   // optional, A; without both the log's drive is "none"
  std::string angle_unit = "counts";  // counts, deg or rad
  std::string time_unit = "s";        // s or ms
  double counts_per_rev = 0.0;        // counts: the encoder's counts per revolution (> 0)
  double angle_resolution = 0.0;      // deg/rad: the angle's step in its unit; 0: from the data
  double sample_rate_hz = 0.0;        // required without a time column; else checked when > 0
  std::string delimiter;              // "" (detect), comma, semicolon, tab, whitespace
  std::string decimal;                // "" (detect), point, comma
  int skip_lines = 0;                 // lines skipped at the top of the file
  bool skip_non_data = false;         // skip (and note) lines that are not data rows
  bool operator==(const TableLogFormat&) const = default;
  // True when any field differs from its default: the user gave a format.
  [[nodiscard]] bool Given() const { return !(*this == TableLogFormat{}); }
};

EncoderLog ParseTableLog(const std::string& text, const std::string& file,
                         const TableLogFormat& format);
EncoderLog ReadTableLog(const std::filesystem::path& file, const TableLogFormat& format);

// True when the text is magpend's own log: one of the '#' lines that open it is
// "# magpend-log: ..." (ReadEncoderLog reads it and checks the version).
bool IsMagpendLog(const std::string& text);

// The error for a file that is neither magpend's log nor given a format: what it looks like (its
// header row and dialect, or its first line) and which options to give, with an example of the
// spec's table section and of the command line. Without the line prefix.
std::string ForeignTableMessage(const std::string& text);

// The resolution of a quantised angle from its printed values (cells as written, '.' decimal
// point): every value is o + n·q for a common step q, up to the printed precision. Values printed
// exactly (0.1° steps printed to 0.1°) give q as the greatest common divisor of their
// differences; values rounded in print (a 4096-count encoder printed in degrees to 4 decimals)
// give q fitted to the differences by least squares, when their smallest difference is at least
// ten of the last printed digit. nullopt when no step is found (fewer than 2 distinct values, or
// numbers in exponent notation); `how` tells which rule gave q.
struct AngleStep {
  double step = 0.0;  // in the values' unit
  std::string how;
};
std::optional<AngleStep> AngleResolution(const std::vector<std::string>& cells);

}  // namespace magpend
