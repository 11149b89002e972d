#include "core/io/encoder_log.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <sstream>

#include "core/io/atomic_file.hpp"

namespace magpend {

std::vector<double> EncoderLog::ThetaRad() const {
  std::vector<double> th(counts.size());
  const double scale = 2.0 * std::numbers::pi / counts_per_rev;
  for (std::size_t i = 0; i < counts.size(); ++i) th[i] = counts[i] * scale;
  return th;
}

namespace {

std::string Trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

[[noreturn]] void Fail(const std::string& file, int line, const std::string& message) {
  std::ostringstream ss;
  ss << file << ":" << line << ": " << message;
  throw LogError(ss.str());
}

std::vector<std::string> Split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream ss(line);
  while (std::getline(ss, cell, sep)) out.push_back(Trim(cell));
  if (!line.empty() && line.back() == sep) out.emplace_back();
  return out;
}

// A finite number, or a LogError naming the line and the column.
double Number(const std::string& cell, const std::string& file, int line,
              const std::string& column) {
  double v = 0.0;
  const char* end = cell.data() + cell.size();
  const auto r = std::from_chars(cell.data(), end, v);
  if (cell.empty() || r.ec != std::errc() || r.ptr != end)
    Fail(file, line, "column '" + column + "': '" + cell + "' is not a number");
  if (!std::isfinite(v)) Fail(file, line, "column '" + column + "': " + cell + " is not finite");
  return v;
}

double HeaderNumber(const std::map<std::string, std::string>& meta,
                    const std::map<std::string, int>& lines, const std::string& key,
                    const std::string& file, double min_exclusive) {
  const auto it = meta.find(key);
  if (it == meta.end()) Fail(file, 1, "required header key '" + key + "' is missing");
  const double v = Number(it->second, file, lines.at(key), key);
  if (!(v > min_exclusive)) {
    std::ostringstream ss;
    ss << "header key '" << key << "' = " << v << " must be > " << min_exclusive;
    Fail(file, lines.at(key), ss.str());
  }
  return v;
}

// Checks time and unwraps the counter; `row_lines[k]` is the file line of sample k.
void Validate(EncoderLog* log, const std::vector<int>& row_lines, const std::string& file) {
  if (log->t_s.size() < 2)
    Fail(file, row_lines.empty() ? 1 : row_lines.back(), "fewer than 2 samples");
  const double dt = 1.0 / log->sample_rate_hz;
  for (std::size_t k = 1; k < log->t_s.size(); ++k) {
    const double step = log->t_s[k] - log->t_s[k - 1];
    if (!(step > 0)) {
      std::ostringstream ss;
      ss << "time does not increase: t = " << log->t_s[k] << " s after " << log->t_s[k - 1] << " s";
      Fail(file, row_lines[k], ss.str());
    }
    if (step > 3.0 * dt) {
      std::ostringstream ss;
      ss << "gap in time: " << step << " s between samples, more than 3 sample intervals ("
         << 3.0 * dt << " s at " << log->sample_rate_hz << " Hz)";
      Fail(file, row_lines[k], ss.str());
    }
  }
  // Counter wrap: a step near ±2^bits between two samples (8 revolutions of a 4000-count encoder
  // in one sample for 16 bits: never physical).
  int wraps16 = 0, wraps32 = 0;
  double offset = 0.0;
  double previous = log->counts[0];
  for (std::size_t k = 1; k < log->counts.size(); ++k) {
    const double raw = log->counts[k];
    const double step = raw - previous;
    previous = raw;
    for (const auto& [range, count] :
         {std::pair{4294967296.0, &wraps32}, std::pair{65536.0, &wraps16}}) {
      if (std::abs(std::abs(step) - range) < range / 4) {
        offset -= std::copysign(range, step);
        ++*count;
        break;
      }
    }
    log->counts[k] = raw + offset;
  }
  if (wraps16 > 0)
    log->notes.push_back("the 16-bit encoder counter wrapped " + std::to_string(wraps16) +
                         " times; unwrapped");
  if (wraps32 > 0)
    log->notes.push_back("the 32-bit encoder counter wrapped " + std::to_string(wraps32) +
                         " times; unwrapped");
}

}  // namespace

EncoderLog ParseEncoderLog(const std::string& text, const std::string& file) {
  EncoderLog log;
  log.source = file;
  std::map<std::string, int> key_lines;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  std::vector<std::string> columns;
  int header_line = 0;
  std::vector<int> row_lines;
  std::size_t it = 0, ic = 0, i1 = 0, i2 = 0;
  bool has_i1 = false, has_i2 = false;
  while (std::getline(in, line)) {
    ++number;
    const std::string t = Trim(line);
    if (t.empty()) continue;
    if (t[0] == '#') {
      if (!columns.empty()) Fail(file, number, "header line after the column names");
      const std::string body = Trim(t.substr(1));
      const auto colon = body.find(':');
      if (colon == std::string::npos) continue;  // a plain comment
      std::string value = Trim(body.substr(colon + 1));
      // "value   (comment)": an annotation in parentheses after the value is not part of it.
      if (const auto paren = value.find("  ("); paren != std::string::npos)
        value = Trim(value.substr(0, paren));
      const std::string key = Trim(body.substr(0, colon));
      if (log.metadata.count(key)) Fail(file, number, "header key '" + key + "' appears twice");
      log.metadata[key] = value;
      key_lines[key] = number;
      continue;
    }
    if (columns.empty()) {
      columns = Split(t, ',');
      header_line = number;
      const auto find = [&](const std::string& name, bool required, std::size_t* at) {
        const auto pos = std::find(columns.begin(), columns.end(), name);
        if (pos == columns.end()) {
          if (required) Fail(file, number, "required column '" + name + "' is missing");
          return false;
        }
        *at = static_cast<std::size_t>(pos - columns.begin());
        return true;
      };
      find("t_s", true, &it);
      find("encoder_counts", true, &ic);
      has_i1 = find("i1_A", false, &i1);
      has_i2 = find("i2_A", false, &i2);
      continue;
    }
    const auto cells = Split(t, ',');
    if (cells.size() != columns.size()) {
      std::ostringstream ss;
      ss << "row has " << cells.size() << " cells, the header (line " << header_line << ") "
         << columns.size();
      Fail(file, number, ss.str());
    }
    log.t_s.push_back(Number(cells[it], file, number, "t_s"));
    log.counts.push_back(Number(cells[ic], file, number, "encoder_counts"));
    log.i1_a.push_back(has_i1 ? Number(cells[i1], file, number, "i1_A") : NAN);
    log.i2_a.push_back(has_i2 ? Number(cells[i2], file, number, "i2_A") : NAN);
    row_lines.push_back(number);
  }
  if (!log.metadata.count("magpend-log"))
    Fail(file, 1, "not a magpend log: the header key 'magpend-log' is missing");
  if (log.metadata["magpend-log"] != "1")
    Fail(file, key_lines["magpend-log"],
         "magpend-log version '" + log.metadata["magpend-log"] +
             "' is not supported (this reader knows version 1)");
  if (columns.empty()) Fail(file, number, "no column names (t_s,encoder_counts,...)");
  log.counts_per_rev = HeaderNumber(log.metadata, key_lines, "encoder_counts_per_rev", file, 0);
  log.sample_rate_hz = HeaderNumber(log.metadata, key_lines, "sample_rate_hz", file, 0);
  if (!log.metadata.count("drive")) Fail(file, 1, "required header key 'drive' is missing");
  log.drive = log.metadata["drive"];
  if (log.drive != "none" && log.drive != "constant" && log.drive != "sine" &&
      log.drive != "recorded")
    Fail(file, key_lines["drive"],
         "drive '" + log.drive + "' is not one of: none, constant, sine, recorded");
  if (log.drive == "sine") {
    log.drive_frequency_hz = HeaderNumber(log.metadata, key_lines, "drive_frequency_hz", file, 0);
    log.drive_amplitude_1_a =
        HeaderNumber(log.metadata, key_lines, "drive_amplitude_1_A", file, -1e9);
    log.drive_amplitude_2_a =
        HeaderNumber(log.metadata, key_lines, "drive_amplitude_2_A", file, -1e9);
    log.drive_phase_rad = HeaderNumber(log.metadata, key_lines, "drive_phase_rad", file, -1e9);
  }
  Validate(&log, row_lines, file);
  return log;
}

EncoderLog ReadEncoderLog(const std::filesystem::path& file) {
  return ParseEncoderLog(ReadFile(file), file.string());
}

std::string FormatEncoderLog(const EncoderLog& log) {
  std::ostringstream out;
  out.precision(17);
  std::map<std::string, std::string> meta = log.metadata;
  const auto num = [](double v) {
    std::ostringstream s;
    s.precision(17);
    s << v;
    return s.str();
  };
  meta.erase("magpend-log");
  meta["encoder_counts_per_rev"] = num(log.counts_per_rev);
  meta["sample_rate_hz"] = num(log.sample_rate_hz);
  meta["drive"] = log.drive;
  if (log.drive == "sine") {
    meta["drive_frequency_hz"] = num(log.drive_frequency_hz);
    meta["drive_amplitude_1_A"] = num(log.drive_amplitude_1_a);
    meta["drive_amplitude_2_A"] = num(log.drive_amplitude_2_a);
    meta["drive_phase_rad"] = num(log.drive_phase_rad);
  }
  out << "# magpend-log: 1\n";
  for (const auto& [k, v] : meta) out << "# " << k << ": " << v << "\n";
  out << "t_s,encoder_counts,i1_A,i2_A\n";
  for (std::size_t k = 0; k < log.t_s.size(); ++k) {
    out << log.t_s[k] << "," << log.counts[k];
    for (const auto* col : {&log.i1_a, &log.i2_a}) {
      out << ",";
      if (k < col->size() && std::isfinite((*col)[k]))
        out << (*col)[k];
      else
        out << "0";
    }
    out << "\n";
  }
  return out.str();
}

void WriteEncoderLog(const EncoderLog& log, const std::filesystem::path& file) {
  WriteFileAtomically(file, FormatEncoderLog(log));
}

EncoderLog ParseLvm(const std::string& text, const std::string& file, const LvmChannels& ch) {
  if (ch.angle.empty()) throw LogError(file + ": no LVM channel named as the angle");
  if (ch.angle_unit != "counts" && ch.angle_unit != "deg" && ch.angle_unit != "rad")
    throw LogError(file + ": angle unit '" + ch.angle_unit + "' is not one of: counts, deg, rad");
  EncoderLog log;
  log.source = file;
  log.counts_per_rev = ch.counts_per_rev;
  log.drive = "recorded";
  std::istringstream in(text);
  std::string line;
  int number = 0;
  char sep = '\t';
  int headers_done = 0;
  bool first = true;
  double delta_x = 0.0;
  std::vector<std::string> columns;
  std::vector<int> row_lines;
  std::size_t it = 0, ia = 0, i1 = 0, i2 = 0;
  bool has_i1 = false, has_i2 = false;
  double angle_to_counts = 1.0;
  if (ch.angle_unit == "deg") angle_to_counts = ch.counts_per_rev / 360.0;
  if (ch.angle_unit == "rad") angle_to_counts = ch.counts_per_rev / (2.0 * std::numbers::pi);
  // The header ends at the last "***End_of_Header***" before the channel names; LabVIEW writes one
  // for the file and one per segment.
  std::vector<std::string> lines;
  while (std::getline(in, line)) lines.push_back(line);
  int last_end = -1;
  for (std::size_t k = 0; k < lines.size(); ++k)
    if (Trim(lines[k]).rfind("***End_of_Header***", 0) == 0) last_end = static_cast<int>(k);
  for (std::size_t k = 0; k < lines.size(); ++k) {
    number = static_cast<int>(k) + 1;
    const std::string t = Trim(lines[k]);
    if (first) {
      first = false;
      if (t.rfind("LabVIEW Measurement", 0) != 0)
        Fail(file, number, "not an LVM file: the first line is not 'LabVIEW Measurement'");
      continue;
    }
    if (static_cast<int>(k) <= last_end) {
      if (t.rfind("***End_of_Header***", 0) == 0) {
        ++headers_done;
        continue;
      }
      const auto kv = Split(t, t.find('\t') != std::string::npos ? '\t' : ',');
      if (kv.size() >= 2 && kv[0] == "Separator") sep = kv[1] == "Comma" ? ',' : '\t';
      if (kv.size() >= 2 && kv[0] == "Delta_X" && !kv[1].empty())
        delta_x = Number(kv[1], file, number, "Delta_X");
      if (kv.size() >= 2) log.metadata["lvm:" + kv[0]] = kv[1];
      continue;
    }
    if (t.empty()) continue;
    if (columns.empty()) {
      if (headers_done == 0) Fail(file, number, "no '***End_of_Header***' line");
      columns = Split(t, sep);
      const auto find = [&](const std::string& name, bool required, std::size_t* at) {
        if (name.empty()) return false;
        const auto pos = std::find(columns.begin(), columns.end(), name);
        if (pos == columns.end()) {
          if (required) Fail(file, number, "channel '" + name + "' is not among the LVM columns");
          return false;
        }
        *at = static_cast<std::size_t>(pos - columns.begin());
        return true;
      };
      find(ch.time, true, &it);
      find(ch.angle, true, &ia);
      has_i1 = find(ch.current_1, true, &i1);
      has_i2 = find(ch.current_2, true, &i2);
      continue;
    }
    const auto cells = Split(t, sep);
    // LabVIEW appends an empty "Comment" cell; only the named columns must be there.
    const std::size_t need = std::max({it, ia, has_i1 ? i1 : 0, has_i2 ? i2 : 0}) + 1;
    if (cells.size() < need) Fail(file, number, "row has too few cells");
    log.t_s.push_back(Number(cells[it], file, number, ch.time));
    log.counts.push_back(Number(cells[ia], file, number, ch.angle) * angle_to_counts);
    log.i1_a.push_back(has_i1 ? Number(cells[i1], file, number, ch.current_1) : NAN);
    log.i2_a.push_back(has_i2 ? Number(cells[i2], file, number, ch.current_2) : NAN);
    row_lines.push_back(number);
  }
  if (columns.empty()) Fail(file, number, "no channel names after the header");
  if (delta_x > 0) {
    log.sample_rate_hz = 1.0 / delta_x;
  } else if (log.t_s.size() >= 2) {
    log.sample_rate_hz = (log.t_s.size() - 1) / (log.t_s.back() - log.t_s.front());
  }
  if (ch.angle_unit == "counts") {
    Validate(&log, row_lines, file);
  } else {
    // Angles in degrees or radians do not wrap like a counter; only time is checked.
    const auto counts = log.counts;
    Validate(&log, row_lines, file);
    log.counts = counts;
    log.notes.clear();
  }
  return log;
}

std::string FormatLvm(const EncoderLog& log) {
  std::ostringstream out;
  out.precision(17);
  const LvmChannels ch = WrittenLvmChannels(log.counts_per_rev);
  out << "LabVIEW Measurement\t\nWriter_Version\t2\nReader_Version\t2\nSeparator\tTab\n"
         "Decimal_Separator\t.\nMultiple_Headers\tNo\nX_Columns\tOne\nTime_Pref\tRelative\n"
         "Operator\tmagpend\n";
  for (const auto& [k, v] : log.metadata) out << "Description\t" << k << ": " << v << "\n";
  out << "***End_of_Header***\t\n\nChannels\t3\nSamples\t" << log.t_s.size() << "\t"
      << log.t_s.size() << "\t" << log.t_s.size() << "\nDelta_X\t" << 1.0 / log.sample_rate_hz
      << "\t" << 1.0 / log.sample_rate_hz << "\t" << 1.0 / log.sample_rate_hz
      << "\n***End_of_Header***\t\n"
      << ch.time << "\t" << ch.angle << "\t" << ch.current_1 << "\t" << ch.current_2
      << "\tComment\n";
  for (std::size_t k = 0; k < log.t_s.size(); ++k) {
    out << log.t_s[k] << "\t" << log.counts[k];
    for (const auto* col : {&log.i1_a, &log.i2_a})
      out << "\t" << (k < col->size() && std::isfinite((*col)[k]) ? (*col)[k] : 0.0);
    out << "\n";
  }
  return out.str();
}

void WriteLvm(const EncoderLog& log, const std::filesystem::path& file) {
  WriteFileAtomically(file, FormatLvm(log));
}

LvmChannels WrittenLvmChannels(double counts_per_rev) {
  return LvmChannels{.time = "X_Value",
                     .angle = "Encoder",
                     .angle_unit = "counts",
                     .current_1 = "I1",
                     .current_2 = "I2",
                     .counts_per_rev = counts_per_rev};
}

EncoderLog ReadLvm(const std::filesystem::path& file, const LvmChannels& channels) {
  return ParseLvm(ReadFile(file), file.string(), channels);
}

}  // namespace magpend
