#include "core/io/table_log.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <numeric>

#include "core/io/number.hpp"
#include "core/io/text_encoding.hpp"

namespace magpend {

namespace {

using log_text::Str;
using log_text::Trim;

// A delimiter (',', ';', '\t', or ' ' for runs of blanks) and a decimal separator ('.' or ',').
struct Dialect {
  char sep = ',';
  char decimal = '.';
  bool operator==(const Dialect&) const = default;
};

// In the order detection prefers them when several read the same values.
constexpr Dialect kDialects[] = {{',', '.'},  {';', ','}, {';', '.'}, {'\t', '.'},
                                 {'\t', ','}, {' ', '.'}, {' ', ','}};

std::string SepName(char sep) {
  return sep == ',' ? "comma" : sep == ';' ? "semicolon" : sep == '\t' ? "tab" : "whitespace";
}

std::string DialectName(Dialect d) {
  const std::string sep = d.sep == ','    ? "comma-separated"
                          : d.sep == ';'  ? "semicolon-separated"
                          : d.sep == '\t' ? "tab-separated"
                                          : "whitespace-separated";
  return sep + " with '" + std::string(1, d.decimal) + "' decimals (delimiter " + SepName(d.sep) +
         ", decimal " + (d.decimal == '.' ? "point" : "comma") + ")";
}

// The cells of a line: trimmed, a pair of enclosing double quotes removed.
std::vector<std::string> Cells(const std::string& line, char sep) {
  std::vector<std::string> out;
  if (sep == ' ') {
    std::size_t k = 0;
    while (true) {
      k = line.find_first_not_of(" \t\r", k);
      if (k == std::string::npos) break;
      const std::size_t end = std::min(line.find_first_of(" \t\r", k), line.size());
      out.push_back(line.substr(k, end - k));
      k = end;
    }
  } else {
    out = log_text::Split(line, sep);
  }
  for (std::string& c : out)
    if (c.size() >= 2 && c.front() == '"' && c.back() == '"') c = Trim(c.substr(1, c.size() - 2));
  return out;
}

// A cell in the dialect's decimal point as magpend's number text ('.'), or nullopt when it cannot
// be one (a '.' in a decimal-comma cell).
std::optional<std::string> AsPointDecimal(const std::string& cell, char decimal) {
  if (decimal == '.') return cell;
  if (cell.find('.') != std::string::npos) return std::nullopt;
  std::string c = cell;
  std::replace(c.begin(), c.end(), ',', '.');
  return c;
}

std::optional<double> CellNumber(const std::string& cell, char decimal, NumberError* why) {
  const auto c = AsPointDecimal(cell, decimal);
  if (!c) {
    if (why) *why = NumberError::kNotANumber;
    return std::nullopt;
  }
  return ParseNumber(*c, why);
}

bool Blank(const std::string& line) { return Trim(line).empty(); }

// A line as messages quote it: trimmed, at most 120 bytes, printable.
std::string Excerpt(const std::string& line) {
  const std::string t = Trim(line);
  return PrintableUtf8(t.size() > 120 ? t.substr(0, 120) + "..." : t);
}
bool Comment(const std::string& line) { return Trim(line).rfind('#', 0) == 0; }

// "#k" as k − 1, or -1 for a name; -2 for a malformed index.
int IndexChoice(const std::string& choice) {
  if (choice.empty() || choice[0] != '#') return -1;
  int k = 0;
  const auto r = std::from_chars(choice.data() + 1, choice.data() + choice.size(), k);
  if (r.ec != std::errc() || r.ptr != choice.data() + choice.size() || k < 1 || k > 100000)
    return -2;
  return k - 1;
}

std::string Quoted(const std::vector<std::string>& cells) {
  std::string s;
  for (std::size_t j = 0; j < cells.size(); ++j)
    s += (j ? ", " : "") + std::string("#") + std::to_string(j + 1) + " '" +
         PrintableUtf8(cells[j]) + "'";
  return s;
}

// The columns chosen, by role.
struct Role {
  std::string name;    // "time", "angle", "current_1", "current_2"
  std::string choice;  // as given
  int column = -1;     // resolved, from 0
};

// One dialect tried on the head of the file.
struct Trial {
  Dialect dialect;
  bool fits = false;
  std::string why;        // when not
  int header = -1;        // the header row's index, or -1
  std::size_t cells = 0;  // per data row
  int first_data = -1;    // the first data row's index
  std::vector<std::string> header_cells;
  std::vector<Role> roles;
  std::vector<std::pair<int, std::vector<double>>> sample;  // (line index, chosen values)
  bool any_point = false;                                   // a '.' in a chosen cell of the sample
};

class TableParser {
 public:
  TableParser(const std::string& text, std::string file, const TableLogFormat& f)
      : file_(std::move(file)), f_(f), lines_(log_text::Lines(text)) {}
  EncoderLog Parse();

 private:
  [[noreturn]] void Fail(int line, const std::string& message) const {
    ThrowLogError(file_, line, message);
  }
  void CheckOptions() const;
  std::vector<Role> Roles() const;
  bool Resolve(const std::vector<std::string>& header, std::vector<Role>* roles,
               std::string* why) const;
  bool DataCells(const std::vector<std::string>& cells, const Trial& t,
                 std::vector<double>* values) const;
  Trial Try(Dialect d) const;
  Trial Detect() const;
  std::string NonDataReason(int k, const Trial& t, const std::vector<std::string>& cells) const;
  double Resolution(const std::vector<std::string>& angle_cells, Dialect d, int line,
                    std::string* how) const;

  std::string file_;
  TableLogFormat f_;
  std::vector<std::string> lines_;
};

const char* kSkipHint =
    "; set skip_non_data: true in the spec's table section (--skip-non-data on the command line) "
    "to skip lines that are not data, or skip_lines (--skip-lines) to skip the first lines";

void TableParser::CheckOptions() const {
  const auto bad = [&](const std::string& m) { Fail(1, m); };
  if (f_.angle.empty()) {
    std::string head;
    for (std::size_t k = static_cast<std::size_t>(std::max(f_.skip_lines, 0)); k < lines_.size();
         ++k)
      if (!Blank(lines_[k])) {
        head = "; line " + std::to_string(k + 1) + " of the file: '" + Excerpt(lines_[k]) + "'";
        break;
      }
    bad("no angle column chosen: name it (table.angle in the spec, --angle-column on the command "
        "line) by header name or as #k (the k-th column, from 1)" +
        head);
  }
  if (f_.angle_unit != "counts" && f_.angle_unit != "deg" && f_.angle_unit != "rad")
    bad("angle_unit '" + f_.angle_unit + "' is not one of: counts, deg, rad");
  if (f_.time_unit != "s" && f_.time_unit != "ms")
    bad("time_unit '" + f_.time_unit + "' is not one of: s, ms");
  if (!f_.delimiter.empty() && f_.delimiter != "comma" && f_.delimiter != "semicolon" &&
      f_.delimiter != "tab" && f_.delimiter != "whitespace")
    bad("delimiter '" + f_.delimiter + "' is not one of: comma, semicolon, tab, whitespace");
  if (!f_.decimal.empty() && f_.decimal != "point" && f_.decimal != "comma")
    bad("decimal '" + f_.decimal + "' is not one of: point, comma");
  if (f_.delimiter == "comma" && f_.decimal == "comma")
    bad("delimiter comma with decimal comma is ambiguous (is '1,5' one number or two?): export "
        "the file with another delimiter (semicolon, tab) or with '.' as the decimal point");
  if (!(f_.counts_per_rev >= 0) || !std::isfinite(f_.counts_per_rev))
    bad("counts_per_rev must be > 0");
  if (f_.angle_unit == "counts" && !(f_.counts_per_rev > 0))
    bad("angle_unit counts needs counts_per_rev, the encoder's counts per revolution "
        "(table: {counts_per_rev: 4000} in the spec, --counts-per-rev 4000 on the command line)");
  if (!(f_.angle_resolution >= 0) || !std::isfinite(f_.angle_resolution))
    bad("angle_resolution must be > 0");
  if (f_.angle_unit == "counts" && f_.angle_resolution > 0)
    bad("angle_resolution is for an angle in deg or rad (counts are steps of one count)");
  if (!(f_.sample_rate_hz >= 0) || !std::isfinite(f_.sample_rate_hz))
    bad("sample_rate_hz must be > 0");
  if (f_.time.empty() && !(f_.sample_rate_hz > 0))
    bad("no time column chosen: name it (table.time in the spec, --time-column on the command "
        "line), or declare the sample rate of a file without times (table.sample_rate_hz, "
        "--sample-rate)");
  if (f_.skip_lines < 0) bad("skip_lines must be >= 0");
  for (const Role& r : Roles())
    if (IndexChoice(r.choice) == -2)
      bad("the " + r.name + " column '" + PrintableUtf8(r.choice) +
          "' is not a column index #1, #2, ... (or a name)");
}

std::vector<Role> TableParser::Roles() const {
  std::vector<Role> roles;
  const std::pair<const char*, const std::string*> all[] = {{"angle", &f_.angle},
                                                            {"time", &f_.time},
                                                            {"current_1", &f_.current_1},
                                                            {"current_2", &f_.current_2}};
  for (const auto& [name, choice] : all)
    if (!choice->empty()) roles.push_back({name, *choice, IndexChoice(*choice)});
  return roles;
}

// Names resolved in the header row (indices as they are); false with *why when one is missing.
bool TableParser::Resolve(const std::vector<std::string>& header, std::vector<Role>* roles,
                          std::string* why) const {
  for (Role& r : *roles) {
    if (IndexChoice(r.choice) >= 0) continue;
    const auto at = std::find(header.begin(), header.end(), r.choice);
    if (at == header.end()) {
      *why = "the " + r.name + " column '" + PrintableUtf8(r.choice) + "' is not in the header row";
      return false;
    }
    r.column = static_cast<int>(at - header.begin());
  }
  return true;
}

// The chosen values of a data row; false when it is none (too few cells, a chosen cell that is no
// finite number).
bool TableParser::DataCells(const std::vector<std::string>& cells, const Trial& t,
                            std::vector<double>* values) const {
  values->clear();
  if (t.cells > 0 && cells.size() != t.cells) return false;
  for (const Role& r : t.roles) {
    if (r.column < 0 || static_cast<std::size_t>(r.column) >= cells.size()) return false;
    const auto v =
        CellNumber(cells[static_cast<std::size_t>(r.column)], t.dialect.decimal, nullptr);
    if (!v) return false;
    values->push_back(*v);
  }
  return true;
}

Trial TableParser::Try(Dialect d) const {
  Trial t;
  t.dialect = d;
  t.roles = Roles();
  const bool names = std::any_of(t.roles.begin(), t.roles.end(),
                                 [](const Role& r) { return IndexChoice(r.choice) < 0; });
  std::size_t need = 0;
  for (const Role& r : t.roles) need = std::max(need, static_cast<std::size_t>(r.column + 1));
  const std::size_t start = static_cast<std::size_t>(f_.skip_lines);
  std::size_t k = start;
  if (names) {
    constexpr std::size_t kSearch = 1000;
    for (; k < lines_.size() && k < start + kSearch; ++k) {
      if (Blank(lines_[k]) || Comment(lines_[k])) continue;
      std::string why;
      std::vector<Role> roles = t.roles;
      const auto cells = Cells(lines_[k], d.sep);
      if (Resolve(cells, &roles, &why)) {
        t.header = static_cast<int>(k);
        t.header_cells = cells;
        t.roles = roles;
        break;
      }
    }
    if (t.header < 0) {
      t.why = "no line holds the column names chosen";
      return t;
    }
    t.cells = t.header_cells.size();
    for (const Role& r : t.roles)
      if (static_cast<std::size_t>(r.column) >= t.cells) {
        t.why = "the header row has " + std::to_string(t.cells) + " cells";
        return t;
      }
    k = static_cast<std::size_t>(t.header) + 1;
  } else {
    while (k < lines_.size() && (Blank(lines_[k]) || Comment(lines_[k]))) ++k;
    if (k < lines_.size()) {
      const auto cells = Cells(lines_[k], d.sep);
      std::vector<double> v;
      if (cells.size() >= need && !DataCells(cells, t, &v)) {
        t.header = static_cast<int>(k);
        t.header_cells = cells;
        t.cells = cells.size();
        ++k;
      }
    }
  }
  int candidates = 0;
  for (; k < lines_.size() && candidates < 20; ++k) {
    if (Blank(lines_[k]) || Comment(lines_[k])) continue;
    ++candidates;
    const auto cells = Cells(lines_[k], d.sep);
    std::vector<double> v;
    if (cells.size() < std::max<std::size_t>(need, 1)) continue;
    if (t.cells == 0) {
      Trial probe = t;
      probe.cells = cells.size();
      if (!DataCells(cells, probe, &v)) continue;
      t.cells = cells.size();
    } else if (!DataCells(cells, t, &v)) {
      continue;
    }
    if (t.first_data < 0) t.first_data = static_cast<int>(k);
    for (const Role& r : t.roles)
      if (cells[static_cast<std::size_t>(r.column)].find('.') != std::string::npos)
        t.any_point = true;
    t.sample.emplace_back(static_cast<int>(k), v);
  }
  if (t.sample.empty() || 2 * static_cast<int>(t.sample.size()) < candidates) {
    t.why = t.sample.empty() ? "no data row" : "fewer than half the lines are data rows";
    return t;
  }
  t.fits = true;
  return t;
}

Trial TableParser::Detect() const {
  std::vector<Trial> tried, fit;
  for (const Dialect d : kDialects) {
    if (!f_.delimiter.empty() && SepName(d.sep) != f_.delimiter) continue;
    if (!f_.decimal.empty() && (d.decimal == '.') != (f_.decimal == "point")) continue;
    tried.push_back(Try(d));
    if (tried.back().fits) fit.push_back(tried.back());
  }
  const int first = f_.skip_lines + 1;
  if (fit.empty()) {
    std::string why;
    for (const Trial& t : tried) why += "; " + DialectName(t.dialect) + ": " + t.why;
    std::string head;
    for (std::size_t k = static_cast<std::size_t>(f_.skip_lines); k < lines_.size(); ++k)
      if (!Blank(lines_[k])) {
        head = " (line " + std::to_string(k + 1) + ": '" + Excerpt(lines_[k]) + "')";
        break;
      }
    if (lines_.size() <= static_cast<std::size_t>(f_.skip_lines))
      Fail(std::max(1, static_cast<int>(lines_.size())),
           "no data: the file has " + std::to_string(lines_.size()) + " lines and skip_lines is " +
               std::to_string(f_.skip_lines));
    Fail(first, "the table cannot be read with the columns and dialect given" + head + why +
                    ": check the column names (a header row must hold them) or indices, and "
                    "declare the delimiter and decimal separator (table.delimiter and "
                    "table.decimal, --delimiter and --decimal)");
  }
  // Dialects that read different values from the same lines.
  std::vector<const Trial*> differ;
  for (const Trial& t : fit)
    if (t.sample != fit.front().sample || t.header != fit.front().header) differ.push_back(&t);
  if (!differ.empty()) {
    std::string names;
    for (const Trial& t : fit) names += "; " + DialectName(t.dialect);
    Fail(fit.front().first_data + 1,
         "the dialect is ambiguous: these read the file differently" + names +
             ": declare the delimiter and the decimal separator (table.delimiter, table.decimal; "
             "--delimiter, --decimal)");
  }
  const Trial& t = fit.front();
  if (t.dialect.sep == ',' && f_.decimal.empty() && t.header < 0 && !t.any_point)
    Fail(t.first_data + 1,
         "the dialect is ambiguous: '" + Excerpt(lines_[static_cast<std::size_t>(t.first_data)]) +
             "' is " + DialectName(t.dialect) +
             ", or numbers with decimal commas ('1,5' one number) separated by commas; without "
             "a header row to count the columns and without a '.' in the data, declare the "
             "decimal separator: decimal: point (--decimal point) when the commas separate "
             "columns");
  return t;
}

std::string TableParser::NonDataReason(int k, const Trial& t,
                                       const std::vector<std::string>& cells) const {
  const std::string& l = lines_[static_cast<std::size_t>(k)];
  if (t.header >= 0 && k < t.header)
    return (Blank(l) ? std::string("a blank line") : "'" + Excerpt(l) + "'") +
           " before the header row (line " + std::to_string(t.header + 1) + ") is not data";
  if (Blank(l)) return "a blank line among the data";
  if (Comment(l)) return "a comment line ('" + Excerpt(l) + "') among the data";
  if (cells.size() != t.cells)
    return "'" + Excerpt(l) + "' is not a data row: it has " + std::to_string(cells.size()) +
           " cells, the " +
           (t.header >= 0 ? "header row (line " + std::to_string(t.header + 1) + ")"
                          : "first data row (line " + std::to_string(t.first_data + 1) + ")") +
           " " + std::to_string(t.cells);
  for (const Role& r : t.roles) {
    const std::string& c = cells[static_cast<std::size_t>(r.column)];
    NumberError why = NumberError::kNotANumber;
    if (CellNumber(c, t.dialect.decimal, &why)) continue;
    const std::string col = "column " + r.name + " ('" + PrintableUtf8(r.choice) + "', #" +
                            std::to_string(r.column + 1) + "): ";
    if (why == NumberError::kNotFinite) return col + c + " is not finite";
    std::string hint;
    if (t.dialect.decimal == ',' && c.find('.') != std::string::npos)
      hint = " (the decimal separator is ',': declare decimal point if '.' is the decimal point)";
    return col + "'" + PrintableUtf8(c) + "' is not a number" + hint;
  }
  return "not a data row";
}

double TableParser::Resolution(const std::vector<std::string>& cells, Dialect d, int line,
                               std::string* how) const {
  const double rev = f_.angle_unit == "deg" ? 360.0 : 2.0 * std::numbers::pi;
  if (f_.angle_resolution > 0) {
    *how = "declared";
    return f_.angle_resolution;
  }
  if (f_.counts_per_rev > 0) {
    *how = "one revolution over the declared counts_per_rev " + Str(f_.counts_per_rev);
    return rev / f_.counts_per_rev;
  }
  std::vector<std::string> point;
  point.reserve(cells.size());
  for (const std::string& c : cells) point.push_back(*AsPointDecimal(c, d.decimal));
  const std::optional<AngleStep> s = AngleResolution(point);
  if (!s || !(s->step > 0))
    Fail(line, "the angle's resolution cannot be read from the data (" +
                   std::string(s ? "no step" : "fewer than 2 distinct values, or exponents") +
                   "): declare it (table.angle_resolution in the spec, --angle-resolution on "
                   "the command line, in the angle's unit)");
  *how = "read from the data: " + s->how;
  return s->step;
}

EncoderLog TableParser::Parse() {
  CheckOptions();
  if (lines_.empty() || (lines_.size() == 1 && Blank(lines_[0]))) Fail(1, "the file is empty");
  const Trial t = Detect();
  for (std::size_t a = 0; a < t.roles.size(); ++a)
    for (std::size_t b = a + 1; b < t.roles.size(); ++b)
      if (t.roles[a].column == t.roles[b].column)
        Fail(t.header >= 0 ? t.header + 1 : 1, "the " + t.roles[a].name + " and " +
                                                   t.roles[b].name + " columns are the same (#" +
                                                   std::to_string(t.roles[a].column + 1) + ")");
  if (t.header >= 0)
    for (const Role& r : t.roles) {
      if (IndexChoice(r.choice) >= 0) continue;
      const auto n = std::count(t.header_cells.begin(), t.header_cells.end(), r.choice);
      if (n > 1)
        Fail(t.header + 1, "the column name '" + PrintableUtf8(r.choice) + "' appears " +
                               std::to_string(n) + " times in the header row: choose the " +
                               r.name + " column by index (#k)");
    }
  const auto role = [&](const std::string& name) -> const Role* {
    for (const Role& r : t.roles)
      if (r.name == name) return &r;
    return nullptr;
  };
  const Role* time = role("time");
  const Role* angle = role("angle");
  const Role* cur1 = role("current_1");
  const Role* cur2 = role("current_2");
  const auto at = [&](const Role* r) {
    return static_cast<std::size_t>(
        std::find_if(t.roles.begin(), t.roles.end(), [&](const Role& x) { return &x == r; }) -
        t.roles.begin());
  };

  EncoderLog log;
  log.source = file_;
  std::vector<int> lines, skipped;
  std::vector<std::string> angle_cells;
  const double time_scale = f_.time_unit == "ms" ? 1e-3 : 1.0;
  const bool with_1 = cur1 != nullptr, with_2 = cur2 != nullptr;
  for (std::size_t k = static_cast<std::size_t>(f_.skip_lines); k < lines_.size(); ++k) {
    const int line = static_cast<int>(k) + 1;
    if (static_cast<int>(k) == t.header) continue;
    const auto cells = Cells(lines_[k], t.dialect.sep);
    std::vector<double> v;
    const bool data = (t.header < 0 || static_cast<int>(k) > t.header) && !Blank(lines_[k]) &&
                      !Comment(lines_[k]) && DataCells(cells, t, &v);
    if (!data) {
      if (!f_.skip_non_data) Fail(line, NonDataReason(static_cast<int>(k), t, cells) + kSkipHint);
      skipped.push_back(line);
      continue;
    }
    log.t_s.push_back(time ? v[at(time)] * time_scale : 0.0);
    log.counts.push_back(v[at(angle)]);
    angle_cells.push_back(cells[static_cast<std::size_t>(angle->column)]);
    log.i1_a.push_back(with_1 ? v[at(cur1)] : (with_2 ? 0.0 : NAN));
    log.i2_a.push_back(with_2 ? v[at(cur2)] : (with_1 ? 0.0 : NAN));
    lines.push_back(line);
  }
  log.metadata["table:dialect"] = DialectName(t.dialect);
  if (t.header >= 0) {
    std::string h;
    for (const std::string& c : t.header_cells) h += (h.empty() ? "" : " | ") + c;
    log.metadata["table:header"] = h;
  }
  if (!skipped.empty()) {
    std::string list;
    for (std::size_t j = 0; j < skipped.size() && j < 5; ++j)
      list += (j ? ", " : "") + std::to_string(skipped[j]);
    if (skipped.size() > 5) list += " and " + std::to_string(skipped.size() - 5) + " more";
    log.notes.push_back(file_ + ": " + std::to_string(skipped.size()) +
                        " line(s) that are not data rows skipped (skip_non_data): line(s) " + list);
  }
  if (with_1 != with_2)
    log.notes.push_back(std::string("no column for coil ") + (with_1 ? "2" : "1") +
                        ": its current is taken as 0 A");
  log.drive = with_1 || with_2 ? "recorded" : "none";

  SampleCheck check{.file = file_, .lines = lines, .rate_line = 1, .rate_source = ""};
  if (log.t_s.size() < 2)
    Fail(lines.empty() ? static_cast<int>(lines_.size()) : lines.back(), "fewer than 2 samples");
  if (!time) {
    log.sample_rate_hz = f_.sample_rate_hz;
    for (std::size_t j = 0; j < log.t_s.size(); ++j)
      log.t_s[j] = static_cast<double>(j) / f_.sample_rate_hz;
    check.check_rate = false;
    log.notes.push_back("no time column: samples 1/" + Str(f_.sample_rate_hz) +
                        " s apart (the declared sample_rate_hz)");
  } else if (f_.sample_rate_hz > 0) {
    log.sample_rate_hz = f_.sample_rate_hz;
    check.rate_source = "declared sample_rate_hz = " + Str(f_.sample_rate_hz) + " Hz";
  } else {
    std::vector<double> steps;
    for (std::size_t j = 1; j < log.t_s.size(); ++j) steps.push_back(log.t_s[j] - log.t_s[j - 1]);
    std::vector<double> sorted = steps;
    std::sort(sorted.begin(), sorted.end());
    const double median = sorted[sorted.size() / 2];
    if (median > 0) log.sample_rate_hz = 1.0 / median;
    check.check_rate = false;
    log.notes.push_back("the sample rate, " + Str(log.sample_rate_hz) +
                        " Hz, is the median interval of the time column (intervals " +
                        Str(sorted.front()) + " to " + Str(sorted.back()) +
                        " s; no rate declared, so irregular sampling is accepted)");
  }

  if (f_.angle_unit == "counts") {
    log.counts_per_rev = f_.counts_per_rev;
    log.counter = true;
    // A counter that wraps (a 12-bit absolute encoder's 4095 → 0): a step of more than half a
    // revolution between two samples is a wrap, not motion, and is undone.
    const double rev = f_.counts_per_rev;
    double shift = 0;
    int wraps = 0;
    std::size_t first = 0;
    for (std::size_t j = 1; j < log.counts.size(); ++j) {
      const double raw_step = log.counts[j] + shift - log.counts[j - 1];
      if (std::abs(raw_step) > rev / 2) {
        const double turns = std::round(raw_step / rev);
        shift -= turns * rev;
        if (wraps++ == 0) first = j;
      }
      log.counts[j] += shift;
    }
    if (wraps > 0)
      log.notes.push_back(file_ + ": the counter wrapped " + std::to_string(wraps) +
                          " time(s) at " + Str(rev) + " counts (first at line " +
                          std::to_string(lines[first]) +
                          "): unwrapped (a step of more than half a revolution between two "
                          "samples is taken as a wrap)");
  } else {
    std::string how;
    const double step = Resolution(angle_cells, t.dialect, lines.front(), &how);
    const double rev = f_.angle_unit == "deg" ? 360.0 : 2.0 * std::numbers::pi;
    log.counts_per_rev = rev / step;
    log.counter = false;
    for (double& c : log.counts) c /= step;
    const double step_rad = step * 2.0 * std::numbers::pi / rev;
    log.metadata["angle_resolution_rad"] = Str(step_rad, 17);
    log.notes.push_back("the angle's resolution, " + Str(step, 10) + " " + f_.angle_unit + " (" +
                        Str(step_rad, 6) + " rad, " + Str(log.counts_per_rev, 10) +
                        " steps a revolution), " + how + ": the fits' quantisation step");
  }
  CheckSamples(&log, check);
  return log;
}

// The digits of a printed decimal number as an integer in units of 10^-digits; false for
// exponents, or too many digits for 64 bits.
bool ScaledInteger(const std::string& cell, int digits, std::int64_t* out) {
  std::size_t k = 0;
  const bool negative = !cell.empty() && cell[0] == '-';
  if (negative) k = 1;
  std::int64_t v = 0;
  int frac = -1;
  for (; k < cell.size(); ++k) {
    const char c = cell[k];
    if (c == '.') {
      if (frac >= 0) return false;
      frac = 0;
      continue;
    }
    if (c < '0' || c > '9') return false;
    if (frac >= 0) ++frac;
    if (v > (INT64_MAX - 9) / 10) return false;
    v = v * 10 + (c - '0');
  }
  for (int j = std::max(frac, 0); j < digits; ++j) {
    if (v > INT64_MAX / 10) return false;
    v *= 10;
  }
  *out = negative ? -v : v;
  return true;
}

}  // namespace

std::optional<AngleStep> AngleResolution(const std::vector<std::string>& cells) {
  int digits = 0;
  for (const std::string& c : cells) {
    if (c.find_first_of("eE") != std::string::npos) return std::nullopt;
    const auto dot = c.find('.');
    if (dot != std::string::npos) digits = std::max(digits, static_cast<int>(c.size() - dot - 1));
  }
  if (digits > 15) return std::nullopt;
  std::vector<std::int64_t> m(cells.size());
  for (std::size_t k = 0; k < cells.size(); ++k)
    if (!ScaledInteger(cells[k], digits, &m[k])) return std::nullopt;
  std::vector<double> steps;
  std::int64_t g = 0;
  for (std::size_t k = 1; k < m.size(); ++k) {
    // Differences of values below 2^62 in magnitude cannot overflow.
    if (std::abs(static_cast<double>(m[k])) > 4e18 ||
        std::abs(static_cast<double>(m[k - 1])) > 4e18)
      return std::nullopt;
    const std::int64_t d = m[k] > m[k - 1] ? m[k] - m[k - 1] : m[k - 1] - m[k];
    if (d == 0) continue;
    g = std::gcd(g, d);
    steps.push_back(static_cast<double>(d));
  }
  if (steps.empty()) return std::nullopt;
  const double unit = std::pow(10.0, -digits);
  const std::string printed = "printed to " + Str(unit);
  std::sort(steps.begin(), steps.end());
  const double smallest = steps.front();
  if (smallest < 10.0 * static_cast<double>(g))
    return AngleStep{static_cast<double>(g) * unit,
                     "the greatest common step of the values (" + printed + ")"};
  // Rounded in print: q fitted to the steps, each a whole number of q within the print's
  // rounding (one unit of the last digit for a difference of two values); the smallest step may
  // be a few q.
  constexpr double kTolerance = 1.5;
  for (int split = 1; split <= 8; ++split) {
    double q = smallest / split;
    if (q < 10.0) break;
    double snd = 0.0, snn = 0.0;
    std::size_t misfits = 0;
    for (double d : steps) {
      const double n = std::round(d / q);
      if (n >= 1 && std::abs(d - n * q) <= kTolerance) {
        snd += n * d;
        snn += n * n;
        q = snd / snn;
      } else {
        ++misfits;
      }
    }
    if (static_cast<double>(misfits) <= 0.01 * static_cast<double>(steps.size()))
      return AngleStep{q * unit, "a common step fitted to the " + std::to_string(steps.size()) +
                                     " steps between consecutive values (" + printed + ")"};
  }
  return AngleStep{static_cast<double>(g) * unit,
                   "no common step above the print's precision: the greatest common step of the "
                   "values as printed (" +
                       printed + ")"};
}

bool IsMagpendLog(const std::string& text) {
  for (const std::string& l : log_text::Lines(text)) {
    const std::string t = Trim(l);
    if (t.empty()) continue;
    if (t[0] != '#') return false;
    const std::string body = Trim(t.substr(1));
    if (body.rfind("magpend-log", 0) == 0) return true;
  }
  return false;
}

std::string ForeignTableMessage(const std::string& text) {
  const std::vector<std::string> lines = log_text::Lines(text);
  std::size_t first = 0;
  while (first < lines.size() && (Blank(lines[first]) || Comment(lines[first]))) ++first;
  std::string found = "the file is empty";
  std::vector<std::string> names;
  if (first < lines.size()) {
    found = "its first line of text (line " + std::to_string(first + 1) + ") is '" +
            Excerpt(lines[first]) + "'";
    // The first dialect that splits the next lines into as many numbers as this line has cells.
    for (const Dialect d : kDialects) {
      const auto head = Cells(lines[first], d.sep);
      if (head.size() < 2) continue;
      int rows = 0;
      bool ok = true;
      for (std::size_t k = first + 1; k < lines.size() && rows < 5 && ok; ++k) {
        if (Blank(lines[k])) continue;
        const auto cells = Cells(lines[k], d.sep);
        ok = cells.size() == head.size();
        for (const std::string& c : cells) ok = ok && CellNumber(c, d.decimal, nullptr);
        ++rows;
      }
      if (!ok || rows == 0) continue;
      bool numeric = true;
      for (const std::string& c : head) numeric = numeric && CellNumber(c, d.decimal, nullptr);
      found +=
          numeric ? ", data of " + std::to_string(head.size()) + " columns"
                  : ", a header row of " + std::to_string(head.size()) + " columns " + Quoted(head);
      found += ", " + DialectName(d);
      if (!numeric) names = head;
      break;
    }
  }
  const std::string time = names.size() >= 2 ? names[0] : "#1";
  const std::string angle = names.size() >= 2 ? names[1] : "#2";
  const auto yaml = [](const std::string& s) {
    return s.find_first_of(" :#[]{},'\"") == std::string::npos && !s.empty() && s[0] != '#'
               ? s
               : "\"" + s + "\"";
  };
  const auto shell = [](const std::string& s) {
    return s.find_first_of(" #'\"$()[];&|<>*?\\") == std::string::npos ? s : "'" + s + "'";
  };
  return "not a magpend log (no '# magpend-log: 1' line opens it) and no table format given: " +
         found +
         "; name its columns and units, in a spec's logs entry: table: {time: " + yaml(time) +
         ", angle: " + yaml(angle) +
         ", angle_unit: deg} (also time_unit, counts_per_rev, current_1, current_2, delimiter, "
         "decimal, skip_lines, skip_non_data, sample_rate_hz), on the command line: "
         "--time-column " +
         shell(time) + " --angle-column " + shell(angle) + " --angle-unit deg (docs/logs.md)";
}

EncoderLog ParseTableLog(const std::string& text, const std::string& file,
                         const TableLogFormat& format) {
  return TableParser(text, file, format).Parse();
}

EncoderLog ReadTableLog(const std::filesystem::path& file, const TableLogFormat& format) {
  return ParseTableLog(ReadLogText(file), file.string(), format);
}

}  // namespace magpend
