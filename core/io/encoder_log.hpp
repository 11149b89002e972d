// encoder_log.hpp: encoder logs as a rig writes them: magpend's CSV (version 1) and LabVIEW's LVM.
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
// encoder_counts; i1_A and i2_A are optional (NaN when absent). LVM: the LabVIEW Measurement text
// format (header to "***End_of_Header***", Separator Tab or Comma, the channel-name row after the
// last header, X_Value as time), with the spec naming the channels.
//
// Every problem is a LogError "file:line: message": a missing key or column, a non-numeric or NaN
// cell, a ragged row, time that does not increase or has a gap of more than 3 sample intervals.
// A counter that wraps (16- or 32-bit: a step of about ±2^16 or ±2^32 counts between samples) is
// unwrapped and reported in `notes`.
//
//   EncoderLog log = ReadEncoderLog("run.csv");   // throws LogError
//   std::vector<double> theta = log.ThetaRad();
#pragma once

#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace magpend {

class LogError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct EncoderLog {
  std::filesystem::path source;
  std::map<std::string, std::string> metadata;  // every header key, as written
  double counts_per_rev = 4000.0;
  double sample_rate_hz = 1000.0;
  std::string drive = "none";  // none, constant, sine, recorded
  double drive_frequency_hz = 0.0, drive_amplitude_1_a = 0.0, drive_amplitude_2_a = 0.0,
         drive_phase_rad = 0.0;
  std::vector<double> t_s, counts, i1_a, i2_a;  // one entry per sample
  std::vector<std::string> notes;  // what was done to the data (e.g. a counter unwrapped)
  // θ from the counts, rad (counts · 2π / counts_per_rev).
  [[nodiscard]] std::vector<double> ThetaRad() const;
};

// Reads magpend's CSV log. Throws LogError (file:line: message) or FileError.
EncoderLog ReadEncoderLog(const std::filesystem::path& file);
// Parses CSV log text; `file` names it in messages.
EncoderLog ParseEncoderLog(const std::string& text, const std::string& file);
// Writes a CSV log (version 1) atomically; metadata keys other than the known ones are kept.
void WriteEncoderLog(const EncoderLog& log, const std::filesystem::path& file);
std::string FormatEncoderLog(const EncoderLog& log);

// Which LVM channels are what.
struct LvmChannels {
  std::string time = "X_Value";
  std::string angle;                  // required
  std::string angle_unit = "counts";  // counts, deg or rad
  std::string current_1, current_2;   // optional
  double counts_per_rev = 4000.0;     // for angle_unit counts; deg/rad are converted to counts
};
EncoderLog ParseLvm(const std::string& text, const std::string& file, const LvmChannels& channels);
EncoderLog ReadLvm(const std::filesystem::path& file, const LvmChannels& channels);
// An LVM file of the log (Tab separated; channels X_Value, Encoder in counts, I1, I2 in A; the
// metadata as Description lines), written atomically. WrittenLvmChannels() reads it back.
std::string FormatLvm(const EncoderLog& log);
void WriteLvm(const EncoderLog& log, const std::filesystem::path& file);
LvmChannels WrittenLvmChannels(double counts_per_rev);

}  // namespace magpend
