#include "core/io/lvm.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>

#include "core/io/atomic_file.hpp"
#include "core/io/number.hpp"
#include "core/io/text_encoding.hpp"

namespace magpend {

namespace {

using log_text::Split;
using log_text::Str;
using log_text::Trim;

constexpr const char* kEndOfHeader = "***End_of_Header***";

// The first cell of a line, whichever of tab or comma ends it (before the separator is known).
std::string Key(const std::string& line) { return Trim(line.substr(0, line.find_first_of("\t,"))); }

enum class XColumns { kNo, kOne, kMulti };

// The segment-header tags of NI's specification (a line starting with one opens a segment header).
bool IsSegmentTag(const std::string& key) {
  static const std::set<std::string> kTags = {"Channels",
                                              "Samples",
                                              "Date",
                                              "Time",
                                              "Y_Unit_Label",
                                              "X_Dimension",
                                              "X0",
                                              "Delta_X",
                                              "Notes",
                                              "Test_Name",
                                              "Test_Numbers",
                                              "Test_Series",
                                              "UUT_Name",
                                              "UUT_Serial_Number",
                                              "Hardware_Name",
                                              "Hardware_Config",
                                              "Channel_Notes",
                                              kEndOfHeader};
  return kTags.count(key) > 0;
}

struct Channel {
  std::string name, unit;  // UTF-8
  long declared = -1;      // Samples of the segment header; -1 when not given
  double x0 = 0.0;
  bool has_x0 = false;
  double delta_x = std::numeric_limits<double>::quiet_NaN();
  int value_col = -1, x_col = -1;
  std::vector<double> values, times;
  std::vector<int> lines, rows;
};

struct Segment {
  int number = 0;        // from 1, in file order
  int header_line = 0;   // its header's first line (0: it has none)
  int heading_line = 0;  // the channel names
  int samples_line = 0, delta_line = 0, x0_line = 0, channels_line = 0;
  long channels_declared = -1;
  int comment_col = -1;
  std::size_t heading_cells = 0;
  int rows = 0, first_row_line = 0, last_row_line = 0;
  std::vector<Channel> channels;
};

class Parser {
 public:
  Parser(const std::string& text, std::string file, const LvmChannels& opt)
      : file_(std::move(file)), opt_(opt) {
    const auto enc = ParseTextEncoding(opt.encoding);
    if (!enc)
      throw LogError(file_ + ":1: encoding '" + opt.encoding +
                     "' is not one of: " + TextEncodingChoices());
    encoding_ = *enc;
    lines_ = log_text::Lines(text);
  }

  EncoderLog Parse();

 private:
  [[noreturn]] void Fail(int line, const std::string& message) const {
    ThrowLogError(file_, line, message);
  }
  // Line k (from 0) as UTF-8 text (the header's and headings' text).
  std::string Text(std::size_t k) const;
  bool Blank(const std::string& line) const {
    return line.find_first_not_of(std::string(" \t\r") + sep_) == std::string::npos;
  }
  std::size_t FileHeader(std::size_t first, bool repeated);
  double NumberCell(const std::string& cell, int line, const std::string& what) const;
  long CountCell(const std::string& cell, int line, const std::string& what) const;
  bool IsDataRow(const std::string& line) const;
  std::size_t SegmentHeader(std::size_t k, Segment* s);
  void Heading(std::size_t k, Segment* s);
  void Row(std::size_t k, Segment* s);
  void Times(Segment* s, const Segment* previous);
  std::string ChannelList(const Segment& s) const;
  int Resolve(const Segment& s, const std::string& choice, const std::string& role,
              bool required) const;
  void CheckCounts(const Segment& s);

  std::string file_;
  LvmChannels opt_;
  TextEncoding encoding_ = TextEncoding::kUtf8;
  std::vector<std::string> lines_;
  char sep_ = '\t';
  char decimal_ = '.';
  XColumns x_ = XColumns::kOne;
  bool absolute_ = false;
  std::map<std::string, std::string> meta_;
  std::vector<Segment> segments_;
  std::vector<std::string> notes_;  // appended blocks, a file cut short
};

std::string Parser::Text(std::size_t k) const {
  const std::string& raw = lines_[k];
  const int line = static_cast<int>(k) + 1;
  if (encoding_ == TextEncoding::kUtf8) {
    if (const std::optional<Utf8Problem> bad = FindInvalidUtf8(raw)) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", bad->byte);
      Fail(line, "the text '" + PrintableUtf8(Trim(raw)) + "' is not valid UTF-8 (byte " + hex +
                     "): the file was written in a Windows code page; name it with encoding: "
                     "windows-1250 (Polish, Czech, Hungarian, ... systems) or windows-1252 "
                     "(Western Europe) in the spec's lvm section, or --lvm-encoding on the "
                     "command line");
    }
    return raw;
  }
  try {
    return ToUtf8(raw, encoding_);
  } catch (const EncodingError& e) {
    Fail(line, std::string("the text '") + PrintableUtf8(Trim(raw)) + "': " + e.what() +
                   " (is the encoding right?)");
  }
}

double Parser::NumberCell(const std::string& cell, int line, const std::string& what) const {
  std::string c = cell;
  if (decimal_ == ',') {
    if (c.find('.') != std::string::npos)
      Fail(line, what + ": '" + PrintableUtf8(cell) +
                     "' has a '.', but the file's Decimal_Separator is ','");
    std::replace(c.begin(), c.end(), ',', '.');
  }
  NumberError why = NumberError::kNotANumber;
  const std::optional<double> v = ParseNumber(c, &why);
  if (!v && why == NumberError::kNotFinite) Fail(line, what + ": " + cell + " is not finite");
  if (!v) {
    std::string hint;
    if (decimal_ == '.' && cell.find(',') != std::string::npos)
      hint = " (the file's Decimal_Separator is '.', so a ',' cannot be in a number)";
    Fail(line, what + ": '" + PrintableUtf8(cell) + "' is not a number" + hint);
  }
  return *v;
}

// A count of the header (Channels, Samples): a whole number from 0 to 2^53, the largest
// that a double holds exactly and far above any file that fits in memory.
long Parser::CountCell(const std::string& cell, int line, const std::string& what) const {
  constexpr double kMax = 9007199254740992.0;
  const double v = NumberCell(cell, line, what);
  if (!(v >= 0) || v > kMax || v != std::floor(v))
    Fail(line, what + ": '" + PrintableUtf8(cell) +
                   "' must be a whole number from 0 to 9007199254740992 (2^53)");
  return static_cast<long>(v);
}

bool Parser::IsDataRow(const std::string& line) const {
  const std::string first = Trim(line.substr(0, line.find(sep_)));
  if (first.empty()) return true;  // X_Columns No: an empty X cell
  std::string c = first;
  if (decimal_ == ',') std::replace(c.begin(), c.end(), ',', '.');
  NumberError why = NumberError::kNotANumber;
  return ParseNumber(c, &why) || why == NumberError::kNotFinite;
}

// The file header from line `first` (its "LabVIEW Measurement" line) to its end marker; returns
// the index after the marker. A repeated header must keep the format of the first.
std::size_t Parser::FileHeader(std::size_t first, bool repeated) {
  std::size_t end = first + 1;
  while (end < lines_.size() && Key(lines_[end]) != kEndOfHeader) ++end;
  if (end >= lines_.size())
    Fail(static_cast<int>(first) + 1,
         "the file header that starts here has no '***End_of_Header***' line");
  char sep = '\t';
  int sep_line = 0;
  for (std::size_t k = first + 1; k < end; ++k)
    if (Key(lines_[k]) == "Separator") {
      const std::string rest = lines_[k].substr(std::string("Separator").size());
      const std::string v = Trim(rest.substr(rest.empty() ? 0 : 1));
      const std::string value = Trim(v.substr(0, v.find_first_of("\t,")));
      if (value == "Comma")
        sep = ',';
      else if (value != "Tab")
        Fail(static_cast<int>(k) + 1,
             "Separator '" + PrintableUtf8(value) + "' is not one of: Tab, Comma");
      sep_line = static_cast<int>(k) + 1;
    }
  if (repeated && sep != sep_)
    Fail(sep_line, "this repeated file header changes the Separator: split the file at line " +
                       std::to_string(first + 1));
  sep_ = sep;
  char decimal = '.';
  int decimal_line = 0;
  XColumns x = XColumns::kOne;
  for (std::size_t k = first + 1; k < end; ++k) {
    const std::string text = Text(k);
    const std::string key = Key(text);
    if (key.empty()) continue;
    const std::string rest = text.substr(text.find(key) + key.size());
    const std::string raw_value = rest.empty() ? "" : rest.substr(1);
    const auto cells = Split(text, sep_);
    std::string value = cells.size() > 1 ? cells[1] : "";
    const int line = static_cast<int>(k) + 1;
    if (key == "Decimal_Separator") {
      // "Decimal_Separator,," : the value is the character after the separator.
      const std::string v = Trim(raw_value);
      if (v.rfind(',', 0) == 0)
        decimal = ',';
      else if (v.rfind('.', 0) == 0)
        decimal = '.';
      else
        Fail(line, "Decimal_Separator '" + PrintableUtf8(v) + "' is not '.' or ','");
      decimal_line = line;
      value = std::string(1, decimal);
    } else if (key == "X_Columns") {
      if (value == "No")
        x = XColumns::kNo;
      else if (value == "One")
        x = XColumns::kOne;
      else if (value == "Multi")
        x = XColumns::kMulti;
      else
        Fail(line, "X_Columns '" + value + "' is not one of: No, One, Multi");
    } else if (key == "Time_Pref") {
      if (value != "Absolute" && value != "Relative")
        Fail(line, "Time_Pref '" + value + "' is not one of: Absolute, Relative");
      absolute_ = value == "Absolute";
    }
    if (!repeated) meta_["lvm:" + key] = value;
  }
  if (sep == ',' && decimal == ',')
    Fail(decimal_line,
         "Separator Comma with Decimal_Separator ',' is ambiguous (is '1,5' one number or two?): "
         "write the file again with Separator Tab, or with '.' as the decimal separator");
  if (repeated && (decimal != decimal_ || x != x_))
    Fail(static_cast<int>(first) + 1,
         "this repeated file header changes Decimal_Separator or X_Columns: split the file here");
  decimal_ = decimal;
  x_ = x;
  return end + 1;
}

// A segment header from line k to its end marker; returns the index after it.
std::size_t Parser::SegmentHeader(std::size_t k, Segment* s) {
  s->header_line = static_cast<int>(k) + 1;
  std::map<std::string, std::vector<std::string>> values;
  std::map<std::string, int> at;
  for (; k < lines_.size(); ++k) {
    const std::string text = Text(k);
    const std::string key = Trim(text.substr(0, text.find(sep_)));
    if (key == kEndOfHeader) break;
    if (key.empty()) continue;
    auto cells = Split(text, sep_);
    cells.erase(cells.begin());
    while (!cells.empty() && cells.back().empty()) cells.pop_back();
    values[key] = cells;
    at[key] = static_cast<int>(k) + 1;
  }
  if (k >= lines_.size())
    Fail(s->header_line, "the segment header that starts here has no '***End_of_Header***' line");
  s->channels_line = at["Channels"];
  if (values.count("Channels") && !values["Channels"].empty()) {
    s->channels_declared = CountCell(values["Channels"][0], at["Channels"], "Channels");
  }
  // Per channel values, by position; kept until the heading says how many channels there are.
  const auto per = [&](const std::string& key) {
    return values.count(key) ? values[key] : std::vector<std::string>{};
  };
  s->samples_line = at["Samples"];
  s->delta_line = at["Delta_X"];
  s->x0_line = at["X0"];
  const auto samples = per("Samples"), units = per("Y_Unit_Label"), x0 = per("X0"),
             delta = per("Delta_X");
  const std::size_t n = std::max({samples.size(), units.size(), x0.size(), delta.size()});
  s->channels.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    Channel& c = s->channels[j];
    if (j < samples.size() && !samples[j].empty()) {
      c.declared = CountCell(samples[j], s->samples_line, "Samples");
    }
    if (j < units.size()) c.unit = units[j];
    if (j < x0.size() && !x0[j].empty()) {
      c.x0 = NumberCell(x0[j], s->x0_line, "X0");
      c.has_x0 = true;
    }
    if (j < delta.size() && !delta[j].empty())
      c.delta_x = NumberCell(delta[j], s->delta_line, "Delta_X");
  }
  return k + 1;
}

// The heading row at line k: channel names and the columns of values and times.
void Parser::Heading(std::size_t k, Segment* s) {
  s->heading_line = static_cast<int>(k) + 1;
  auto cells = Split(Text(k), sep_);
  s->heading_cells = cells.size();
  std::size_t end = cells.size();
  if (end > 0 && cells[end - 1] == "Comment") s->comment_col = static_cast<int>(--end);
  while (end > 0 && cells[end - 1].empty() && s->comment_col < 0) --end;
  std::vector<std::pair<int, int>> cols;  // (x column, value column) per channel
  if (x_ == XColumns::kOne) {
    for (std::size_t j = 1; j < end; ++j) cols.push_back({0, static_cast<int>(j)});
  } else if (x_ == XColumns::kMulti) {
    if (end % 2 != 0)
      Fail(s->heading_line,
           "with X_Columns Multi every channel has an X column before it, but "
           "the heading has " +
               std::to_string(end) + " columns");
    for (std::size_t j = 0; j < end; j += 2)
      cols.push_back({static_cast<int>(j), static_cast<int>(j + 1)});
  } else {
    const std::size_t first = end > 0 && cells[0] == "X_Value" ? 1 : 0;
    for (std::size_t j = first; j < end; ++j) cols.push_back({-1, static_cast<int>(j)});
  }
  if (s->channels_declared >= 0 && static_cast<long>(cols.size()) != s->channels_declared)
    Fail(s->heading_line, "the heading names " + std::to_string(cols.size()) +
                              " channels, the segment header (line " +
                              std::to_string(s->channels_line) + ") " +
                              std::to_string(s->channels_declared));
  if (cols.empty()) Fail(s->heading_line, "the heading names no channel");
  s->channels.resize(std::max(s->channels.size(), cols.size()));
  s->channels.resize(cols.size());
  for (std::size_t j = 0; j < cols.size(); ++j) {
    Channel& c = s->channels[j];
    c.x_col = cols[j].first;
    c.value_col = cols[j].second;
    c.name = cells[static_cast<std::size_t>(c.value_col)];
  }
}

void Parser::Row(std::size_t k, Segment* s) {
  const int line = static_cast<int>(k) + 1;
  const auto cells = Split(lines_[k], sep_);
  if (s->comment_col < 0 && cells.size() > s->heading_cells &&
      std::any_of(cells.begin() + static_cast<std::ptrdiff_t>(s->heading_cells), cells.end(),
                  [](const std::string& c) { return !c.empty(); }))
    Fail(line, "row has " + std::to_string(cells.size()) + " cells, the heading (line " +
                   std::to_string(s->heading_line) + ") " + std::to_string(s->heading_cells));
  const auto cell = [&](int col) {
    return col >= 0 && static_cast<std::size_t>(col) < cells.size() &&
                   (s->comment_col < 0 || col < s->comment_col)
               ? cells[static_cast<std::size_t>(col)]
               : std::string();
  };
  for (Channel& c : s->channels) {
    const std::string v = cell(c.value_col);
    if (v.empty()) continue;
    c.values.push_back(NumberCell(v, line, "channel '" + c.name + "'"));
    if (c.x_col >= 0) {
      const std::string x = cell(c.x_col);
      if (x.empty()) Fail(line, "channel '" + c.name + "' has a value but no X value (time)");
      c.times.push_back(NumberCell(x, line, "X value of channel '" + c.name + "'"));
    }
    c.lines.push_back(line);
    c.rows.push_back(s->rows);
  }
  if (s->rows == 0) s->first_row_line = line;
  s->last_row_line = line;
  ++s->rows;
}

// X_Columns No: each channel's k-th sample at X0 + k·Delta_X (a segment without its own header
// goes on from the previous one's last sample). Rows beyond a channel's Samples are further
// blocks of Samples rows under the same header (LabVIEW appending with one header only): with
// X_Columns No their times go on by Delta_X, which is X0 advanced by Samples·Delta_X a block;
// with X columns the times are the file's, unless a block's X values start again (at or before
// the block before it ends): then each such block b (from 0) is moved by b·Samples·Delta_X.
void Parser::Times(Segment* s, const Segment* previous) {
  if (x_ != XColumns::kNo) {
    int restarted = 0;
    for (Channel& c : s->channels) {
      if (c.declared <= 0 || static_cast<long>(c.times.size()) <= c.declared || !(c.delta_x > 0))
        continue;
      const auto block = static_cast<std::size_t>(c.declared);
      int moved = 0;
      for (std::size_t b = 1; b * block < c.times.size(); ++b) {
        const std::size_t first = b * block;
        if (c.times[first] > c.times[first - 1]) continue;
        const double shift = static_cast<double>(first) * c.delta_x;
        for (std::size_t k = first; k < std::min(first + block, c.times.size()); ++k)
          c.times[k] += shift;
        ++moved;
      }
      restarted = std::max(restarted, moved);
    }
    if (restarted > 0)
      notes_.push_back(file_ + ":" + std::to_string(s->heading_line) + ": segment " +
                       std::to_string(s->number) + ": the X values of " +
                       std::to_string(restarted) +
                       " appended block(s) start again; each is taken to follow the block before "
                       "it (its X values moved by its first sample's index times Delta_X)");
    return;
  }
  for (std::size_t j = 0; j < s->channels.size(); ++j) {
    Channel& c = s->channels[j];
    if (!c.has_x0 && previous != nullptr && j < previous->channels.size()) {
      const Channel& p = previous->channels[j];
      if (!std::isfinite(c.delta_x)) c.delta_x = p.delta_x;
      if (!p.times.empty()) {
        c.x0 = p.times.back() + p.delta_x;
        c.has_x0 = true;
      }
    }
    c.times.resize(c.values.size());
    for (std::size_t k = 0; k < c.values.size(); ++k)
      c.times[k] = c.x0 + static_cast<double>(k) * c.delta_x;
  }
}

std::string Parser::ChannelList(const Segment& s) const {
  std::string out;
  for (std::size_t j = 0; j < s.channels.size(); ++j) {
    const Channel& c = s.channels[j];
    out += (j ? ", #" : "#") + std::to_string(j + 1) + " '" + c.name + "' (" +
           (c.unit.empty() ? "no unit" : c.unit) + ", " + std::to_string(c.values.size()) +
           " samples)";
  }
  return out;
}

// The index of the channel `choice` ("#k" or a name) in segment s, or -1 when not required and
// not chosen.
int Parser::Resolve(const Segment& s, const std::string& choice, const std::string& role,
                    bool required) const {
  const int line = s.heading_line;
  if (choice.empty()) {
    if (!required) return -1;
    Fail(line, "no " + role +
                   " channel chosen: name it (lvm.angle in the spec, --lvm-angle on "
                   "the command line) by name or as #index; the channels of segment " +
                   std::to_string(s.number) + ": " + ChannelList(s));
  }
  if (choice[0] == '#') {
    int k = 0;
    const auto r = std::from_chars(choice.data() + 1, choice.data() + choice.size(), k);
    if (r.ec != std::errc() || r.ptr != choice.data() + choice.size() || k < 1 ||
        k > static_cast<int>(s.channels.size()))
      Fail(line, "the " + role + " channel '" + choice + "' is not one of #1..#" +
                     std::to_string(s.channels.size()) + "; the channels: " + ChannelList(s));
    return k - 1;
  }
  int found = -1;
  for (std::size_t j = 0; j < s.channels.size(); ++j)
    if (s.channels[j].name == choice) {
      if (found >= 0)
        Fail(line, "the channel name '" + choice + "' appears twice (#" +
                       std::to_string(found + 1) + " and #" + std::to_string(j + 1) +
                       "): choose the " + role + " channel by index");
      found = static_cast<int>(j);
    }
  if (found < 0)
    Fail(line, "the " + role + " channel '" + PrintableUtf8(choice) + "' is not in segment " +
                   std::to_string(s.number) + "; its channels: " + ChannelList(s));
  return found;
}

// The rows against the segment header's Samples: more rows are appended blocks of Samples rows
// each (noted), fewer rows, or a last block short of Samples, a file cut short (noted, read as
// it is); rows for a channel whose Samples is 0 are refused.
void Parser::CheckCounts(const Segment& s) {
  const Channel* appended = nullptr;
  const Channel* cut = nullptr;
  for (const Channel& c : s.channels) {
    if (c.declared < 0 || c.declared == static_cast<long>(c.values.size())) continue;
    if (c.declared == 0)
      Fail(s.samples_line,
           "Samples says channel '" + c.name + "' has 0 samples, but the rows of segment " +
               std::to_string(s.number) + " (lines " + std::to_string(s.first_row_line) + "-" +
               std::to_string(s.last_row_line) + ") hold " + std::to_string(c.values.size()) +
               ": the file is edited");
    const long n = static_cast<long>(c.values.size());
    if (n > c.declared && appended == nullptr) appended = &c;
    if (n % c.declared != 0 && cut == nullptr) cut = &c;
  }
  const auto lines = [](const Channel& c, std::size_t from, std::size_t to) {
    return "lines " + std::to_string(c.lines[from]) + "-" + std::to_string(c.lines[to - 1]);
  };
  if (appended != nullptr) {
    const Channel& c = *appended;
    const auto block = static_cast<std::size_t>(c.declared);
    const std::size_t blocks = (c.values.size() + block - 1) / block;
    notes_.push_back(file_ + ":" + std::to_string(s.samples_line) + ": segment " +
                     std::to_string(s.number) + " holds " + std::to_string(c.values.size()) +
                     " samples of channel '" + c.name + "' (" + lines(c, 0, c.values.size()) +
                     ") under a header whose Samples is " + std::to_string(c.declared) +
                     ": read as " + std::to_string(blocks) + " blocks of " +
                     std::to_string(c.declared) +
                     " under the one header (LabVIEW appending with one header only), in order");
  }
  if (cut != nullptr) {
    const Channel& c = *cut;
    const auto block = static_cast<std::size_t>(c.declared);
    const std::size_t from = c.values.size() / block * block;
    notes_.push_back(
        file_ + ":" + std::to_string(c.lines.empty() ? s.heading_line : c.lines.back()) +
        ": warning: the file is cut short: segment " + std::to_string(s.number) +
        (c.values.size() > block ? "'s last appended block" : "") + " holds " +
        std::to_string(c.values.size() - from) + " samples of channel '" + c.name + "'" +
        (c.values.size() > from ? " (" + lines(c, from, c.values.size()) + ")" : "") +
        ", its header's Samples (line " + std::to_string(s.samples_line) + ") " +
        std::to_string(c.declared) + "; read as it is");
  }
}

EncoderLog Parser::Parse() {
  if (lines_.empty() || Trim(lines_[0]).rfind("LabVIEW Measurement", 0) != 0)
    Fail(1, "not an LVM file: the first line is not 'LabVIEW Measurement'");
  if (opt_.angle_unit != "counts" && opt_.angle_unit != "deg" && opt_.angle_unit != "rad")
    Fail(1, "angle unit '" + opt_.angle_unit + "' is not one of: counts, deg, rad");
  if (!(opt_.counts_per_rev > 0)) Fail(1, "counts_per_rev must be > 0");
  std::size_t k = FileHeader(0, false);
  Segment* current = nullptr;
  bool block_ended = true;  // a blank line (or a header) since the last row
  bool expect_heading = false;
  while (k < lines_.size()) {
    const std::string& l = lines_[k];
    if (Blank(l)) {
      block_ended = true;
      ++k;
      continue;
    }
    const std::string key = Trim(l.substr(0, l.find(sep_)));
    if (key.rfind("LabVIEW Measurement", 0) == 0) {
      k = FileHeader(k, true);
      block_ended = true;
      continue;
    }
    if (key == "***Start_Special***") {
      while (k < lines_.size() &&
             Trim(lines_[k].substr(0, lines_[k].find(sep_))) != "***End_Special***")
        ++k;
      ++k;
      continue;
    }
    if (expect_heading) {
      if (IsDataRow(l))
        Fail(static_cast<int>(k) + 1,
             "a row of numbers where the channel names "
             "of the segment should be");
      Heading(k, current);
      expect_heading = false;
      block_ended = false;
      ++k;
      continue;
    }
    if (IsDataRow(l)) {
      if (current == nullptr)
        Fail(static_cast<int>(k) + 1, "a row of numbers before any channel names");
      if (block_ended && current->rows > 0) {
        // Rows after a blank line without a header: a segment that goes on with the same
        // channels (Multi_Headings No).
        Segment next;
        next.number = current->number + 1;
        next.heading_line = current->heading_line;
        next.heading_cells = current->heading_cells;
        next.comment_col = current->comment_col;
        for (const Channel& c : current->channels) {
          Channel n;
          n.name = c.name;
          n.unit = c.unit;
          n.delta_x = c.delta_x;
          n.x_col = c.x_col;
          n.value_col = c.value_col;
          next.channels.push_back(n);
        }
        segments_.push_back(std::move(next));
        current = &segments_.back();
      }
      Row(k, current);
      block_ended = false;
      ++k;
      continue;
    }
    Segment s;
    s.number = static_cast<int>(segments_.size()) + 1;
    segments_.push_back(std::move(s));
    current = &segments_.back();
    if (IsSegmentTag(key)) {
      k = SegmentHeader(k, current);
      expect_heading = true;
    } else {
      Heading(k, current);  // a heading without a segment header
      ++k;
    }
    block_ended = false;
  }
  if (expect_heading)
    Fail(static_cast<int>(lines_.size()), "a segment header without channel names after it");
  if (segments_.empty()) Fail(static_cast<int>(lines_.size()), "no data segment after the header");
  for (std::size_t j = 0; j < segments_.size(); ++j) {
    Times(&segments_[j], j > 0 ? &segments_[j - 1] : nullptr);
    CheckCounts(segments_[j]);
  }

  // The segments read.
  std::vector<const Segment*> used;
  if (opt_.segment < 0 || opt_.segment > static_cast<int>(segments_.size()))
    Fail(1, "segment " + std::to_string(opt_.segment) + " asked, but the file has " +
                std::to_string(segments_.size()) + " (1.." + std::to_string(segments_.size()) +
                ", or 0 for all)");
  for (const Segment& s : segments_)
    if (opt_.segment == 0 || s.number == opt_.segment) used.push_back(&s);

  EncoderLog log;
  log.source = file_;
  log.metadata = meta_;
  log.counts_per_rev = opt_.counts_per_rev;
  log.counter = opt_.angle_unit == "counts";
  double to_counts = 1.0;
  if (opt_.angle_unit == "deg") to_counts = opt_.counts_per_rev / 360.0;
  if (opt_.angle_unit == "rad") to_counts = opt_.counts_per_rev / (2.0 * std::numbers::pi);
  const bool with_1 = !opt_.current_1.empty(), with_2 = !opt_.current_2.empty();
  log.drive = with_1 || with_2 ? "recorded" : "none";
  std::vector<int> lines;
  double delta = std::numeric_limits<double>::quiet_NaN();
  int delta_line = 0;
  std::string angle_name;
  for (const Segment* s : used) {
    const int ia = Resolve(*s, opt_.angle, "angle", true);
    const int i1 = Resolve(*s, opt_.current_1, "coil 1 current", false);
    const int i2 = Resolve(*s, opt_.current_2, "coil 2 current", false);
    const Channel& a = s->channels[static_cast<std::size_t>(ia)];
    angle_name = a.name;
    if (a.values.empty())
      Fail(s->heading_line, "the angle channel '" + a.name + "' has no samples in segment " +
                                std::to_string(s->number) + "; the channels: " + ChannelList(*s));
    for (int i : {ia, i1, i2}) {
      if (i < 0) continue;
      const Channel& c = s->channels[static_cast<std::size_t>(i)];
      const bool need = x_ == XColumns::kNo;
      if ((need || std::isfinite(c.delta_x)) && !(c.delta_x > 0))
        Fail(s->delta_line > 0 ? s->delta_line : s->heading_line,
             "Delta_X of channel '" + c.name + "' is " +
                 (std::isfinite(c.delta_x) ? Str(c.delta_x) : std::string("missing")) +
                 ": the sample interval must be > 0" +
                 (need ? " (with X_Columns No the times come from X0 and Delta_X)" : ""));
    }
    if (std::isfinite(a.delta_x)) {
      if (std::isfinite(delta) && std::abs(a.delta_x - delta) > 1e-9 * delta)
        Fail(s->delta_line, "Delta_X of '" + a.name + "' in segment " + std::to_string(s->number) +
                                " is " + Str(a.delta_x) + " s, in the first segment read " +
                                Str(delta) + " s: one log has one sample rate");
      if (!std::isfinite(delta)) delta = a.delta_x, delta_line = s->delta_line;
    }
    // A file cut short may end in a row with some of its cells: the samples read are the
    // rows that hold every channel used.
    std::size_t n = a.values.size();
    const auto cut = [](const Channel& c) {
      return c.declared > 0 && static_cast<long>(c.values.size()) % c.declared != 0;
    };
    for (int i : {i1, i2}) {
      if (i < 0) continue;
      const Channel& c = s->channels[static_cast<std::size_t>(i)];
      const std::size_t m = std::min(n, c.values.size());
      const Channel& longer = c.values.size() > a.values.size() ? c : a;
      const bool tail = (cut(a) || cut(c)) && m > 0 && longer.values.size() == m + 1 &&
                        longer.rows[m] == s->rows - 1;
      if (c.values.size() != a.values.size() && !tail)
        Fail(s->heading_line, "channel '" + c.name + "' has " + std::to_string(c.values.size()) +
                                  " samples in segment " + std::to_string(s->number) +
                                  ", the angle channel '" + a.name + "' " +
                                  std::to_string(a.values.size()) +
                                  ": angle and currents must be sampled together");
      if (c.values.size() != a.values.size()) {
        const std::string note = file_ + ":" + std::to_string(longer.lines[m]) +
                                 ": warning: the last row of segment " + std::to_string(s->number) +
                                 " is incomplete (the file is cut short): left out";
        if (notes_.empty() || notes_.back() != note) notes_.push_back(note);
      }
      n = std::min(n, m);
    }
    for (int i : {i1, i2}) {
      if (i < 0) continue;
      const Channel& c = s->channels[static_cast<std::size_t>(i)];
      for (std::size_t j = 0; j < n; ++j) {
        const double dt = std::isfinite(a.delta_x) ? a.delta_x : 1e-3;
        const bool same = x_ == XColumns::kOne ? c.rows[j] == a.rows[j]
                                               : std::abs(c.times[j] - a.times[j]) <= 0.01 * dt;
        if (!same)
          Fail(c.lines[j], "the sample of channel '" + c.name +
                               "' is not at the time of the "
                               "angle's (line " +
                               std::to_string(a.lines[j]) +
                               "): angle and currents must be sampled together");
      }
    }
    for (std::size_t j = 0; j < n; ++j) {
      log.t_s.push_back(a.times[j]);
      log.counts.push_back(a.values[j] * to_counts);
      log.i1_a.push_back(i1 >= 0 ? s->channels[static_cast<std::size_t>(i1)].values[j]
                                 : (with_1 || with_2 ? 0.0 : NAN));
      log.i2_a.push_back(i2 >= 0 ? s->channels[static_cast<std::size_t>(i2)].values[j]
                                 : (with_1 || with_2 ? 0.0 : NAN));
      lines.push_back(a.lines[j]);
    }
  }
  if (with_1 != with_2)
    log.notes.push_back(std::string("no channel for coil ") + (with_1 ? "2" : "1") +
                        ": its current is taken as 0 A");
  log.notes.insert(log.notes.begin(), notes_.begin(), notes_.end());
  if (absolute_ && !log.t_s.empty()) {
    const double t0 = log.t_s.front();
    for (double& t : log.t_s) t -= t0;
    log.notes.push_back(
        "Time_Pref Absolute: times made relative to the first sample (t0 = " + Str(t0, 17) + " s)");
  }
  SampleCheck check{.file = file_, .lines = lines, .rate_line = 1, .rate_source = ""};
  if (std::isfinite(delta)) {
    log.sample_rate_hz = 1.0 / delta;
    check.rate_line = delta_line;
    check.rate_source =
        "the header's Delta_X = " + Str(delta) + " s of channel '" + angle_name + "'";
    check.check_rate = x_ != XColumns::kNo;
  } else {
    if (log.t_s.size() >= 2) {
      std::vector<double> steps;
      for (std::size_t j = 1; j < log.t_s.size(); ++j) steps.push_back(log.t_s[j] - log.t_s[j - 1]);
      std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2),
                       steps.end());
      const double m = steps[steps.size() / 2];
      if (m > 0) log.sample_rate_hz = 1.0 / m;
    }
    check.check_rate = false;
  }
  CheckSamples(&log, check);
  return log;
}

}  // namespace

EncoderLog ParseLvm(const std::string& text, const std::string& file, const LvmChannels& ch) {
  return Parser(text, file, ch).Parse();
}

EncoderLog ReadLvm(const std::filesystem::path& file, const LvmChannels& channels) {
  return ParseLvm(ReadLogText(file), file.string(), channels);
}

std::string FormatLvm(const EncoderLog& log) {
  std::ostringstream out;
  out.precision(17);
  const LvmChannels ch = WrittenLvmChannels(log.counts_per_rev);
  const std::size_t n = log.t_s.size();
  const double dx = 1.0 / log.sample_rate_hz;
  std::string description;
  for (const auto& [k, v] : log.metadata)
    description += (description.empty() ? "" : "; ") + k + ": " + v;
  out << "LabVIEW Measurement\t\nWriter_Version\t2\nReader_Version\t2\nSeparator\tTab\n"
         "Decimal_Separator\t.\nMulti_Headings\tNo\nX_Columns\tOne\nTime_Pref\tRelative\n"
         "Operator\tmagpend\n";
  if (!description.empty()) out << "Description\t" << description << "\n";
  out << kEndOfHeader << "\t\n\t\nChannels\t3\t\t\t\nSamples\t" << n << "\t" << n << "\t" << n
      << "\t\nY_Unit_Label\tcounts\tA\tA\t\nX_Dimension\tTime\tTime\tTime\t\nX0\t"
      << log.t_s.front() << "\t" << log.t_s.front() << "\t" << log.t_s.front() << "\t\nDelta_X\t"
      << dx << "\t" << dx << "\t" << dx << "\t\n"
      << kEndOfHeader << "\t\t\t\t\nX_Value\t" << ch.angle << "\t" << ch.current_1 << "\t"
      << ch.current_2 << "\tComment\n";
  for (std::size_t k = 0; k < n; ++k) {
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
  return LvmChannels{.angle = "Encoder",
                     .angle_unit = "counts",
                     .current_1 = "I1",
                     .current_2 = "I2",
                     .counts_per_rev = counts_per_rev};
}

}  // namespace magpend
