// encoder_log.hpp: encoder logs as a rig writes them: magpend's CSV (version 1); LabVIEW's LVM is
// read by core/io/lvm.hpp into the same EncoderLog.
//
// CSV, version 1: '#'-comment header lines "key: value", then a header row and numeric rows:
//
//   # magpend-log: 1
//   # encoder_counts_per_rev: 4000
//   # sample_rate_hz: 1000
//   # drive: sine                      (none, constant, sine or recorded)
//   # drive_frequency_hz: 3.0          (sine: also drive_amplitude_1_A, drive_amplitude_2_A,
//   t_s,encoder_counts,i1_A,i2_A        drive_phase_rad)
//   0.000,0,0.0,0.0
//
// Required keys: magpend-log (= 1), encoder_counts_per_rev, sample_rate_hz, drive (and the sine
// keys for a sine drive); unknown keys are kept in `metadata`. Required columns: t_s and
// encoder_counts; i1_A and i2_A are optional (NaN when absent); a column name may appear once.
// Columns are separated by ',' and '.' is the decimal point: a file in a spreadsheet's
// semicolon or decimal-comma dialect is refused with a message that names the dialect found.
// CRLF line ends and a UTF-8 byte-order mark are accepted.
//
// The encoder's count 0 is wherever the counter started: θ_measured = counts · 2π/N is the
// pendulum's angle plus an unknown offset (fits identify it, docs/model.md §6), and no
// quantisation convention (floor, round) is assumed.
//
// Checks shared by every reader (CheckSamples): at least 2 samples; time increasing; the header's
// sample rate agrees with the time column (the median interval within 3 times the intervals'
// jitter, 1.4826 MAD, or 0.1 %, whichever is larger) and no gap exceeds 3 intervals. A step of
// the counter that differs from the step before by more than the motion allows (J = max(16,
// 10 × the upper quartile of the counts' second differences) counts: motion changes the step
// by a fraction of a count a sample, quantisation by a count or two) is, by this rule:
//   * a counter wrap when it is one counter range (2^16 or 2^32) off the motion within J:
//     unwrapped;
//   * a glitch when the count comes back to the motion's course (within J per sample) within 10
//     samples (a one-sample spike, a short dropout): the samples are excluded from fits (their
//     counts are replaced by linear interpolation for every other use) and reported in `notes`
//     with their file line; more than 1 % of the samples glitched refuses the log;
//   * otherwise a fault (a step that stays: a lost or miscounted signal): the log is refused.
// Every problem is a LogError "file:line: message". Files are read by ReadLogText: regular files
// only (not a FIFO, device or directory), at most kMaxLogBytes.
//
//   EncoderLog log = ReadEncoderLog("run.csv");   // throws LogError
//   std::vector<double> theta = log.ThetaRad();
#pragma once

#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace magpend {

class LogError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The largest log file read, bytes (256 MiB: an hour at 1 kHz is about 150 MB of text).
inline constexpr std::size_t kMaxLogBytes = std::size_t{256} << 20;

struct EncoderLog {
  std::filesystem::path source;
  std::map<std::string, std::string> metadata;  // every header key, as written
  double counts_per_rev = 4000.0;
  double sample_rate_hz = 1000.0;
  std::string drive = "none";  // none, constant, sine, recorded
  double drive_frequency_hz = 0.0, drive_amplitude_1_a = 0.0, drive_amplitude_2_a = 0.0,
         drive_phase_rad = 0.0;
  std::vector<double> t_s, counts, i1_a, i2_a;  // one entry per sample
  // True for an encoder's counts; false for an angle channel (deg, rad) converted to counts,
  // which no counter quantised or wraps.
  bool counter = true;
  std::vector<std::size_t> excluded;  // samples that fits leave out (glitches), increasing
  // The angle offset θ_measured − θ when known (a spec's angle_offset_rad), rad: fits hold it
  // fixed instead of identifying it, analyses subtract it.
  std::optional<double> known_offset_rad;
  std::vector<std::string> notes;  // what was done to the data (a counter unwrapped, ...)
  // θ_measured from the counts, rad (counts · 2π / counts_per_rev): the angle from wherever the
  // counter's zero is.
  [[nodiscard]] std::vector<double> ThetaRad() const;
};

// Reads magpend's CSV log. Throws LogError (file:line: message).
EncoderLog ReadEncoderLog(const std::filesystem::path& file);
// Parses CSV log text; `file` names it in messages.
EncoderLog ParseEncoderLog(const std::string& text, const std::string& file);
// Writes a CSV log (version 1) atomically; metadata keys other than the known ones are kept.
void WriteEncoderLog(const EncoderLog& log, const std::filesystem::path& file);
std::string FormatEncoderLog(const EncoderLog& log);

// Text helpers of both log readers (CSV here, LVM in lvm.cpp).
namespace log_text {
// `v` with `precision` significant digits, as messages quote values.
std::string Str(double v, int precision = 6);
// `s` without leading and trailing spaces, tabs and carriage returns.
std::string Trim(const std::string& s);
// The cells of `line` between each `sep`, trimmed (an empty line is one empty cell).
std::vector<std::string> Split(const std::string& line, char sep);
// The lines of a log's text: a UTF-8 byte-order mark and each line's '\r' dropped, blank lines at
// the end left out; line k of the file is element k − 1.
std::vector<std::string> Lines(const std::string& text);
}  // namespace log_text

// The text of a log file. Throws LogError "file:1: ..." for anything but a readable regular file
// of at most max_bytes.
std::string ReadLogText(const std::filesystem::path& file, std::size_t max_bytes = kMaxLogBytes);

// For readers: the shared checks above on a log whose t_s, counts (and currents) are filled.
struct SampleCheck {
  std::string file;
  std::vector<int> lines;   // the file line of each sample
  int rate_line = 1;        // the header line that gave log->sample_rate_hz
  std::string rate_source;  // what gave it, e.g. "the header's sample_rate_hz = 1000 Hz"
  bool check_rate = true;   // false when the time column is derived from the rate itself
};
void CheckSamples(EncoderLog* log, const SampleCheck& check);

// "file:line: message" as a LogError.
[[noreturn]] void ThrowLogError(const std::string& file, int line, const std::string& message);

}  // namespace magpend
