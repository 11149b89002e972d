// lvm.hpp: LabVIEW Measurement files (.lvm), read as LabVIEW writes them, into an EncoderLog.
//
// The format (NI's "Specification for the LabVIEW Measurement File"): a file header from
// "LabVIEW Measurement" to "***End_of_Header***" (Separator Tab or Comma, Decimal_Separator '.'
// or ',', X_Columns No / One / Multi, Multi_Headings, Time_Pref, Operator, Description, ...),
// then data segments. A segment has its own header (Channels, Samples, Y_Unit_Label, X0,
// Delta_X, ... one value per channel) to a second "***End_of_Header***", a heading row of
// channel names and rows of numbers; without Multi_Headings a later segment has rows only,
// after a blank line. This reader takes:
//   * Separator Tab or Comma and Decimal_Separator '.' or ','; Comma with ',' is ambiguous and
//     refused;
//   * X_Columns One (the first column is every channel's time), Multi (an X column before each
//     channel), No (no times: the heading still starts with an empty X_Value column, and each
//     channel's k-th sample of a segment is at X0 + k·Delta_X from that segment's header);
//   * several segments, concatenated in file order (time must go on increasing; `segment` picks
//     one), a repeated file header (LabVIEW appending to a file) and special blocks
//     (***Start_Special*** .. ***End_Special***, skipped);
//   * channels with no samples in a row (empty fields), a trailing Comment column (free text,
//     never parsed), CRLF line ends, a UTF-8 byte-order mark;
//   * the Samples counts against the rows: more rows are further blocks of Samples rows under the
//     same header (LabVIEW appending with one header only), read in order and noted: with
//     X_Columns No each block's X0 is the header's advanced by Samples·Delta_X a block (the k-th
//     sample of the segment at X0 + k·Delta_X); with X columns the times are the file's, but a
//     block whose X values start again is moved by its first sample's index times Delta_X.
//     Fewer rows (or a last block short of Samples) is a file cut short: read with a warning in
//     the notes naming the lines, a last row without a used channel's cell left out;
//   * channel names and units in UTF-8 or in the Windows code page of the system that wrote the
//     file (`encoding`: the file does not say which; names that are not valid UTF-8 are an error
//     asking for it); messages print names in UTF-8;
//   * Time_Pref Absolute: times made relative to the first sample (noted).
// Channels are chosen by name or as "#k" (the k-th channel of a segment, from 1). With no angle
// channel chosen, or one that is not there, the error lists the channels with their units.
// Delta_X must be > 0 for the channels used; with X columns it must agree with them (the shared
// checks of encoder_log.hpp, which also unwrap the counter and find glitches). Every problem is a
// LogError "file:line: message".
//
//   LvmChannels ch;  ch.angle = "Encoder";  ch.current_1 = "#2";  ch.encoding = "windows-1250";
//   EncoderLog log = ReadLvm("run.lvm", ch);
#pragma once

#include <filesystem>
#include <string>

#include "core/io/encoder_log.hpp"

namespace magpend {

// Which LVM channels are what, and how to read the file.
struct LvmChannels {
  std::string angle;                  // name or "#k"; required (the error lists the channels)
  std::string angle_unit = "counts";  // counts, deg or rad; deg/rad are converted to counts
  std::string current_1, current_2;   // optional, A; without both the log's drive is "none"
  double counts_per_rev = 4000.0;     // the encoder's resolution (also the noise scale of deg/rad)
  std::string encoding = "utf-8";     // of the names: utf-8, windows-1250, windows-1252
  int segment = 0;                    // 0: every segment, concatenated; k >= 1: the k-th only
};

EncoderLog ParseLvm(const std::string& text, const std::string& file, const LvmChannels& channels);
EncoderLog ReadLvm(const std::filesystem::path& file, const LvmChannels& channels);

// An LVM file of the log as LabVIEW writes one (Separator Tab, X_Columns One, one segment;
// channels Encoder in counts, I1, I2 in A, and a Comment column; the metadata in Description),
// written atomically. WrittenLvmChannels() reads it back.
std::string FormatLvm(const EncoderLog& log);
void WriteLvm(const EncoderLog& log, const std::filesystem::path& file);
LvmChannels WrittenLvmChannels(double counts_per_rev);

}  // namespace magpend
