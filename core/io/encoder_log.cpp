#include "core/io/encoder_log.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <numbers>
#include <sstream>

#include "core/io/atomic_file.hpp"
#include "core/io/number.hpp"
#include "core/io/text_encoding.hpp"

namespace magpend {

std::vector<double> EncoderLog::ThetaRad() const {
  std::vector<double> th(counts.size());
  const double scale = 2.0 * std::numbers::pi / counts_per_rev;
  for (std::size_t i = 0; i < counts.size(); ++i) th[i] = counts[i] * scale;
  return th;
}

void ThrowLogError(const std::string& file, int line, const std::string& message) {
  throw LogError(file + ":" + std::to_string(line) + ": " + message);
}

namespace log_text {

std::string Str(double v, int precision) {
  std::ostringstream s;
  s.precision(precision);
  s << v;
  return s.str();
}

std::string Trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

std::vector<std::string> Split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const auto at = line.find(sep, start);
    out.push_back(
        Trim(line.substr(start, at == std::string::npos ? std::string::npos : at - start)));
    if (at == std::string::npos) break;
    start = at + 1;
  }
  return out;
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = text.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0;
  while (start <= text.size()) {
    auto end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string l = text.substr(start, end - start);
    if (!l.empty() && l.back() == '\r') l.pop_back();
    lines.push_back(std::move(l));
    start = end + 1;
  }
  while (!lines.empty() && Trim(lines.back()).empty()) lines.pop_back();
  return lines;
}

}  // namespace log_text

namespace {

using log_text::Str;
using log_text::Trim;

// A finite number, or a LogError naming the line and the column (with a hint when the cell would
// be a number with '.' for its ',').
double Number(const std::string& cell, const std::string& file, int line,
              const std::string& column) {
  NumberError why = NumberError::kNotANumber;
  const std::optional<double> v = ParseNumber(cell, &why);
  if (!v && why == NumberError::kNotFinite)
    ThrowLogError(file, line, "column '" + column + "': " + cell + " is not finite");
  if (!v) {
    std::string comma = cell;
    std::replace(comma.begin(), comma.end(), ',', '.');
    const std::string hint = comma != cell && ParseNumber(comma)
                                 ? " (a decimal comma: magpend logs write '.' as the decimal point)"
                                 : "";
    ThrowLogError(file, line,
                  "column '" + column + "': '" + PrintableUtf8(cell) + "' is not a number" + hint);
  }
  return *v;
}

double HeaderNumber(const std::map<std::string, std::string>& meta,
                    const std::map<std::string, int>& lines, const std::string& key,
                    const std::string& file, double min_exclusive,
                    double max = std::numeric_limits<double>::infinity(),
                    const std::string& why_max = "") {
  const auto it = meta.find(key);
  if (it == meta.end()) ThrowLogError(file, 1, "required header key '" + key + "' is missing");
  const double v = Number(it->second, file, lines.at(key), key);
  if (!(v > min_exclusive))
    ThrowLogError(file, lines.at(key),
                  "header key '" + key + "' = " + Str(v) + " must be > " + Str(min_exclusive));
  if (v > max)
    ThrowLogError(file, lines.at(key),
                  "header key '" + key + "' = " + Str(v) + " violates " + key + " <= " + Str(max) +
                      ": " + why_max);
  return v;
}

double Median(std::vector<double> v) {
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

// The header's sample interval against the time column (see the header).
void CheckRate(const EncoderLog& log, const SampleCheck& c) {
  std::vector<double> steps(log.t_s.size() - 1);
  for (std::size_t k = 1; k < log.t_s.size(); ++k) steps[k - 1] = log.t_s[k] - log.t_s[k - 1];
  const double median = Median(steps);
  std::vector<double> dev(steps.size());
  for (std::size_t k = 0; k < steps.size(); ++k) dev[k] = std::abs(steps[k] - median);
  const double jitter = 1.4826 * Median(dev);
  const double header = 1.0 / log.sample_rate_hz;
  if (std::abs(header - median) <= std::max(3.0 * jitter, 1e-3 * median)) return;
  ThrowLogError(c.file, c.rate_line,
                c.rate_source + " (an interval of " + Str(header) +
                    " s) disagrees with the time column, whose samples are " + Str(median) +
                    " s apart (" + Str(1.0 / median) + " Hz: the median of " +
                    std::to_string(steps.size()) + " intervals, jitter " + Str(jitter, 3) +
                    " s, lines " + std::to_string(c.lines.front()) + "-" +
                    std::to_string(c.lines.back()) + "); correct the header or the time column");
}

// Wraps, glitches and faults of the counter (see the header). A sample's step is compared with
// the step before it (the motion changes its step by a fraction of a count a sample; quantisation
// by a count or two), so J bounds the second differences of the counts.
void CheckJumps(EncoderLog* log, const SampleCheck& c) {
  std::vector<double>& n = log->counts;
  const std::size_t size = n.size();
  const std::vector<double> raw = n;
  std::vector<double> second;
  for (std::size_t k = 2; k < size; ++k)
    second.push_back(std::abs(raw[k] - 2 * raw[k - 1] + raw[k - 2]));
  double q75 = 0.0;  // the upper quartile: robust to glitches up to a tenth of the samples
  if (!second.empty()) {
    std::sort(second.begin(), second.end());
    q75 = second[static_cast<std::size_t>(0.75 * static_cast<double>(second.size() - 1))];
  }
  const double limit = std::max(16.0, 10.0 * q75);
  constexpr std::size_t kMaxGlitch = 10;
  int wraps16 = 0, wraps32 = 0;
  double shift = 0.0;     // what the unwrapped wraps add from here on
  double previous = 0.0;  // the last accepted step
  std::size_t glitched = 0;
  for (std::size_t k = 1; k < size; ++k) {
    const double step = raw[k] - raw[k - 1];
    if (std::abs(step - previous) <= limit) {
      n[k] = raw[k] + shift;
      previous = step;
      continue;
    }
    bool wrapped = false;
    if (log->counter)
      for (const auto& [range, count] :
           {std::pair{65536.0, &wraps16}, std::pair{4294967296.0, &wraps32}}) {
        const double unwrapped = step - std::copysign(range, step);
        if (std::abs(unwrapped - previous) <= limit) {
          shift -= std::copysign(range, step);
          ++*count;
          wrapped = true;
          previous = unwrapped;
          break;
        }
      }
    if (wrapped) {
      n[k] = raw[k] + shift;
      continue;
    }
    // A glitch when the count returns to the motion's course within kMaxGlitch samples.
    std::size_t back = 0;
    for (std::size_t m = 1; m <= kMaxGlitch && k + m < size; ++m) {
      const double course = raw[k - 1] + static_cast<double>(m + 1) * previous;
      if (std::abs(raw[k + m] - course) <= limit * static_cast<double>(m + 1)) {
        back = k + m;
        break;
      }
    }
    if (back == 0)
      ThrowLogError(
          c.file, c.lines[k],
          "the encoder count jumps by " + Str(step, 10) + " (from " + Str(raw[k - 1], 12) +
              " on line " + std::to_string(c.lines[k - 1]) + " to " + Str(raw[k], 12) +
              ") and does not come back: not a counter wrap (a 16-bit counter wraps by 65536, a "
              "32-bit one by 4294967296) and faster than the motion allows (its step changes "
              "by at most " +
              Str(limit) +
              " counts a sample elsewhere), so a lost or miscounted "
              "encoder signal; the log is refused: cut it before this line or repair the jump");
    const double a = raw[k - 1] + shift, b = raw[back] + shift;
    for (std::size_t j = k; j < back; ++j) {
      const double u = static_cast<double>(j - k + 1) / static_cast<double>(back - k + 1);
      n[j] = a + u * (b - a);
      log->excluded.push_back(j);
    }
    glitched += back - k;
    log->notes.push_back(c.file + ":" + std::to_string(c.lines[k]) + ": a glitch of " +
                         Str(std::round(step - previous), 10) + " counts off the motion over " +
                         std::to_string(back - k) + " sample(s) (lines " +
                         std::to_string(c.lines[k]) + "-" + std::to_string(c.lines[back - 1]) +
                         ") excluded from fits and interpolated");
    n[back] = b;
    previous = (raw[back] - raw[k - 1]) / static_cast<double>(back - k + 1);
    k = back;
  }
  if (static_cast<double>(glitched) > 0.01 * static_cast<double>(size))
    ThrowLogError(c.file, c.lines[log->excluded.front()],
                  std::to_string(glitched) + " of " + std::to_string(size) +
                      " samples are glitches (jumps of the count that come back; more than 1 %, "
                      "the first here): the encoder signal is not usable as it is");
  if (wraps16 > 0)
    log->notes.push_back("the 16-bit encoder counter wrapped " + std::to_string(wraps16) +
                         " times; unwrapped");
  if (wraps32 > 0)
    log->notes.push_back("the 32-bit encoder counter wrapped " + std::to_string(wraps32) +
                         " times; unwrapped");
}

// Which spreadsheet dialect a CSV header row is in, or "" for magpend's own.
std::string CsvDialect(const std::string& header_row, const std::string& first_row) {
  if (header_row.find(';') != std::string::npos)
    return first_row.find(',') != std::string::npos
               ? "semicolon-separated with decimal commas (a spreadsheet's export on a system "
                 "that writes ',' as the decimal point)"
               : "semicolon-separated";
  if (header_row.find('\t') != std::string::npos) return "tab-separated";
  return "";
}

// A sine run's current columns against the header's drive frequency: the share of a channel's
// variance at that frequency (its projection on cos and sin of 2πft). A sinusoid over two periods
// or more gives above 0.8 (leakage, clipping's harmonics, 2 mA of noise on 20 mA), a header of
// another run near 0; below 0.5 the log is refused, with the channel's own frequency from its
// zero crossings. Channels with a header amplitude under 20 mA, or under two periods, are not
// checked.
void CheckDriveFrequency(const EncoderLog& log, const std::string& file, int line) {
  const double f = log.drive_frequency_hz;
  const std::size_t n = log.t_s.size();
  if (n < 8 || (log.t_s.back() - log.t_s.front()) * f < 2.0) return;
  const std::pair<const char*, const std::vector<double>*> channels[] = {{"i1_A", &log.i1_a},
                                                                         {"i2_A", &log.i2_a}};
  const double amplitudes[] = {log.drive_amplitude_1_a, log.drive_amplitude_2_a};
  for (int c = 0; c < 2; ++c) {
    const std::vector<double>& i = *channels[c].second;
    if (std::abs(amplitudes[c]) < 0.02 || i.size() != n || !std::isfinite(i[0])) continue;
    double mean = 0;
    for (double x : i) mean += x / static_cast<double>(n);
    double re = 0, im = 0, var = 0;
    int crossings = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const double x = i[k] - mean, w = 2.0 * std::numbers::pi * f * log.t_s[k];
      re += x * std::cos(w);
      im += x * std::sin(w);
      var += x * x;
      if (k > 0 && (i[k - 1] - mean < 0) != (x < 0)) ++crossings;
    }
    const double share = var > 0 ? 2.0 * (re * re + im * im) / (static_cast<double>(n) * var) : 1;
    if (share >= 0.5) continue;
    const double own = crossings / (2.0 * (log.t_s.back() - log.t_s.front()));
    ThrowLogError(file, line,
                  std::string("the current column ") + channels[c].first +
                      " does not oscillate at the header's drive_frequency_hz = " + Str(f) +
                      " Hz: " + Str(100.0 * share, 3) +
                      " % of its variance is at that frequency, and its zero crossings say about " +
                      Str(own, 4) + " Hz (the header of another run?)");
  }
}

}  // namespace

void CheckSamples(EncoderLog* log, const SampleCheck& c) {
  if (log->t_s.size() < 2)
    ThrowLogError(c.file, c.lines.empty() ? 1 : c.lines.back(), "fewer than 2 samples");
  for (std::size_t k = 1; k < log->t_s.size(); ++k) {
    if (!(log->t_s[k] > log->t_s[k - 1]))
      ThrowLogError(c.file, c.lines[k],
                    "time does not increase: t = " + Str(log->t_s[k]) + " s after " +
                        Str(log->t_s[k - 1]) + " s");
  }
  if (c.check_rate) CheckRate(*log, c);
  const double dt = 1.0 / log->sample_rate_hz;
  for (std::size_t k = 1; k < log->t_s.size(); ++k) {
    const double step = log->t_s[k] - log->t_s[k - 1];
    if (step > 3.0 * dt)
      ThrowLogError(c.file, c.lines[k],
                    "gap in time: " + Str(step) +
                        " s between samples, more than 3 sample intervals (" + Str(3.0 * dt) +
                        " s at " + Str(log->sample_rate_hz) + " Hz)");
  }
  CheckJumps(log, c);
}

std::string ReadLogText(const std::filesystem::path& file, std::size_t max_bytes) {
  const std::string name = file.string();
  // O_NONBLOCK: opening a FIFO must not wait for a writer; the type is checked on the open file.
  const int fd = ::open(name.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) ThrowLogError(name, 1, std::string("cannot open: ") + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int e = errno;
    ::close(fd);
    ThrowLogError(name, 1, std::string("cannot read: ") + std::strerror(e));
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    const char* what = S_ISDIR(st.st_mode)    ? "a directory"
                       : S_ISFIFO(st.st_mode) ? "a FIFO (named pipe)"
                       : S_ISCHR(st.st_mode)  ? "a character device"
                       : S_ISBLK(st.st_mode)  ? "a block device"
                       : S_ISSOCK(st.st_mode) ? "a socket"
                                              : "not a regular file";
    ThrowLogError(name, 1,
                  std::string("is ") + what +
                      ": logs are read from regular files only (copy the data to a file first)");
  }
  if (static_cast<std::uint64_t>(st.st_size) > max_bytes) {
    ::close(fd);
    ThrowLogError(name, 1,
                  "the file has " + std::to_string(st.st_size) + " bytes, more than the " +
                      std::to_string(max_bytes) + " a log may have (" +
                      std::to_string(max_bytes >> 20) +
                      " MiB): split it, or cut it to the runs you analyse");
  }
  std::string text(static_cast<std::size_t>(st.st_size), '\0');
  std::size_t got = 0;
  while (got < text.size()) {
    const ssize_t r = ::read(fd, text.data() + got, text.size() - got);
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) {
      const int e = errno;
      ::close(fd);
      ThrowLogError(name, 1, std::string("cannot read: ") + std::strerror(e));
    }
    if (r == 0) break;
    got += static_cast<std::size_t>(r);
  }
  ::close(fd);
  text.resize(got);
  return text;
}

EncoderLog ParseEncoderLog(const std::string& input, const std::string& file) {
  EncoderLog log;
  log.source = file;
  std::map<std::string, int> key_lines;
  const bool bom = input.rfind("\xEF\xBB\xBF", 0) == 0;
  std::istringstream in(bom ? input.substr(3) : input);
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
      if (!columns.empty()) ThrowLogError(file, number, "header line after the column names");
      const std::string body = Trim(t.substr(1));
      const auto colon = body.find(':');
      if (colon == std::string::npos) continue;  // a plain comment
      // Header values are kept (metadata) and printed: they must be text in UTF-8.
      if (const std::optional<Utf8Problem> bad = FindInvalidUtf8(body)) {
        char hex[8];
        std::snprintf(hex, sizeof hex, "0x%02X", bad->byte);
        ThrowLogError(file, number,
                      std::string("the header line '")
                          .append(PrintableUtf8(body))
                          .append("' is not valid UTF-8 (byte ")
                          .append(hex)
                          .append("): save the log as UTF-8 (it was written in another encoding, "
                                  "e.g. a Windows code page)"));
      }
      std::string value = Trim(body.substr(colon + 1));
      // "value   (comment)": an annotation in parentheses after the value is not part of it.
      if (const auto paren = value.find("  ("); paren != std::string::npos)
        value = Trim(value.substr(0, paren));
      const std::string key = Trim(body.substr(0, colon));
      if (log.metadata.count(key))
        ThrowLogError(file, number, "header key '" + key + "' appears twice");
      log.metadata[key] = value;
      key_lines[key] = number;
      continue;
    }
    if (columns.empty()) {
      header_line = number;
      columns = log_text::Split(t, ',');
      for (std::size_t a = 0; a < columns.size(); ++a)
        for (std::size_t b = a + 1; b < columns.size(); ++b)
          if (columns[a] == columns[b])
            ThrowLogError(file, number,
                          "column '" + PrintableUtf8(columns[a]) + "' appears twice (columns " +
                              std::to_string(a + 1) + " and " + std::to_string(b + 1) +
                              "): every column name may appear once");
      const auto find = [&](const std::string& name, bool required, std::size_t* at) {
        const auto pos = std::find(columns.begin(), columns.end(), name);
        if (pos == columns.end()) {
          if (required) {
            // Say which dialect the file is in when it is not magpend's own.
            std::string next;
            while (std::getline(in, next) && Trim(next).empty()) {
            }
            const std::string dialect = CsvDialect(t, next);
            ThrowLogError(file, number,
                          dialect.empty()
                              ? "required column '" + name + "' is missing"
                              : "the file is " + dialect +
                                    ": magpend logs separate columns by ',' and write '.' as "
                                    "the decimal point (export with those settings)");
          }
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
    const auto cells = log_text::Split(t, ',');
    if (cells.size() != columns.size()) {
      std::string hint;
      if (cells.size() > columns.size())
        hint =
            ": this looks like decimal commas in a comma-separated file (a spreadsheet's export "
            "on a system that writes ',' as the decimal point); magpend logs write '.'";
      ThrowLogError(file, number,
                    "row has " + std::to_string(cells.size()) + " cells, the header (line " +
                        std::to_string(header_line) + ") " + std::to_string(columns.size()) + hint);
    }
    log.t_s.push_back(Number(cells[it], file, number, "t_s"));
    log.counts.push_back(Number(cells[ic], file, number, "encoder_counts"));
    // A count is a whole number below 2^53, where doubles still hold every integer; a current
    // beyond ±100 A is no coil's (a spec's drive stays within ±10 A).
    if (std::abs(log.counts.back()) > 9007199254740992.0)
      ThrowLogError(file, number,
                    "column 'encoder_counts': " + cells[ic] +
                        " violates |encoder_counts| <= 2^53 (9.007e+15), beyond which counts are "
                        "no longer whole numbers");
    log.i1_a.push_back(has_i1 ? Number(cells[i1], file, number, "i1_A") : NAN);
    log.i2_a.push_back(has_i2 ? Number(cells[i2], file, number, "i2_A") : NAN);
    for (const auto& [name, v] :
         {std::pair{"i1_A", log.i1_a.back()}, std::pair{"i2_A", log.i2_a.back()}})
      if (std::abs(v) > 100.0)
        ThrowLogError(file, number,
                      "column '" + std::string(name) + "': " + Str(v) + " A violates |" + name +
                          "| <= 100 (A): no coil of a pendulum rig "
                          "carries it (a spec's drive stays within ±10 A)");
    row_lines.push_back(number);
  }
  if (!log.metadata.count("magpend-log"))
    ThrowLogError(file, 1, "not a magpend log: the header key 'magpend-log' is missing");
  if (log.metadata["magpend-log"] != "1")
    ThrowLogError(file, key_lines["magpend-log"],
                  "magpend-log version '" + log.metadata["magpend-log"] +
                      "' is not supported (this reader knows version 1)");
  if (columns.empty()) ThrowLogError(file, number, "no column names (t_s,encoder_counts,...)");
  // Counts a revolution between a 1-count "encoder" and 2^32 (no counter has more), a rate
  // below 10 MHz, a drive within a spec's bounds (±10 A, 1 kHz).
  log.counts_per_rev = HeaderNumber(log.metadata, key_lines, "encoder_counts_per_rev", file, 0,
                                    4294967296.0, "no encoder counts more than 2^32 a revolution");
  if (log.counts_per_rev < 4)
    ThrowLogError(file, key_lines["encoder_counts_per_rev"],
                  "header key 'encoder_counts_per_rev' = " + Str(log.counts_per_rev) +
                      " violates 4 <= encoder_counts_per_rev: an encoder counts at least one "
                      "quadrature cycle (4 counts) a revolution");
  log.sample_rate_hz = HeaderNumber(log.metadata, key_lines, "sample_rate_hz", file, 0, 1e7,
                                    "no encoder log is sampled faster than 10 MHz");
  if (!log.metadata.count("drive"))
    ThrowLogError(file, 1, "required header key 'drive' is missing");
  log.drive = log.metadata["drive"];
  if (log.drive != "none" && log.drive != "constant" && log.drive != "sine" &&
      log.drive != "recorded")
    ThrowLogError(file, key_lines["drive"],
                  "drive '" + log.drive + "' is not one of: none, constant, sine, recorded");
  if (log.drive == "sine") {
    log.drive_frequency_hz = HeaderNumber(log.metadata, key_lines, "drive_frequency_hz", file, 0,
                                          1e3, "a spec's drive is at most 1000 Hz");
    for (const auto& [key, value] : {std::pair{"drive_amplitude_1_A", &log.drive_amplitude_1_a},
                                     std::pair{"drive_amplitude_2_A", &log.drive_amplitude_2_a}}) {
      *value = HeaderNumber(log.metadata, key_lines, key, file, -1e9);
      if (std::abs(*value) > 10.0)
        ThrowLogError(file, key_lines[key],
                      "header key '" + std::string(key) + "' = " + Str(*value) +
                          " violates -10 <= " + key +
                          " <= 10 (A), a spec's bound on the coil currents");
    }
    log.drive_phase_rad = HeaderNumber(log.metadata, key_lines, "drive_phase_rad", file, -1e9);
  }
  CheckSamples(&log, SampleCheck{.file = file,
                                 .lines = row_lines,
                                 .rate_line = key_lines["sample_rate_hz"],
                                 .rate_source = "the header's sample_rate_hz = " +
                                                log.metadata["sample_rate_hz"] + " Hz"});
  if (log.drive == "sine") CheckDriveFrequency(log, file, key_lines["drive_frequency_hz"]);
  return log;
}

EncoderLog ReadEncoderLog(const std::filesystem::path& file) {
  return ParseEncoderLog(ReadLogText(file), file.string());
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

}  // namespace magpend
