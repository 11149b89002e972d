#include "reports/compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "core/analysis/tables.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/csv.hpp"
#include "core/io/format.hpp"
#include "core/io/json_file.hpp"
#include "renderers/plot/renderer.hpp"
#include "reports/html.hpp"

namespace magpend::report {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

// Provenance that differs between two runs of the same spec and says nothing about the result.
bool Volatile(const std::string& key) {
  return key == "run_time_s" || key == "seconds" || key == "host" || key == "git_revision" ||
         key == "magpend_version";
}

std::string Number(double v) {
  if (std::isnan(v)) return "NaN";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string Show(const json& v) {
  if (v.is_null()) return "null";
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_float()) return Number(v.get<double>());
  const std::string s = v.dump();
  return s.size() > 60 ? s.substr(0, 57) + "…" : s;
}

bool EndsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// What a value under `key` is, for the listing.
std::string CategoryOf(const std::string& key, const json& v) {
  if (key == "verdict") return "verdict";
  if (key == "period" || key == "period_code" || EndsWith(key, "_code") || key == "period_name")
    return "period code";
  if (key == "basin_fraction" || EndsWith(key, "fraction") || key == "fractions")
    return "basin fraction";
  if (key == "class" || key == "shape" || key == "label" || key == "kind" || key == "status")
    return "class";
  return v.is_string() ? "text" : "number";
}

// An array element's name: "[claim=3]" for the claims, "[label=a]", "[id=…]", else "[i]".
std::string ElementName(const json& element, std::size_t i) {
  if (element.is_object())
    for (const char* k : {"claim", "id", "label", "stage", "name"})
      if (auto it = element.find(k); it != element.end() && (it->is_string() || it->is_number()))
        return std::string("[") + k + "=" + Show(*it) + "]";
  return "[" + std::to_string(i) + "]";
}

struct Collector {
  const CompareOptions* options;
  std::vector<Change>* changes;
  std::size_t* omitted;
  std::size_t listed = 0;
  void List(Change c) {
    if (listed++ < options->listed_per_file)
      changes->push_back(std::move(c));
    else
      ++*omitted;
  }
};

void CompareJson(const json& a, const json& b, const std::string& where, const std::string& key,
                 FileComparison* f, Collector* out) {
  if (a.is_object() && b.is_object()) {
    std::set<std::string> keys;
    for (const auto& [k, v] : a.items()) keys.insert(k);
    for (const auto& [k, v] : b.items()) keys.insert(k);
    for (const std::string& k : keys) {
      if (Volatile(k)) continue;
      const std::string w = where.empty() ? k : where + "." + k;
      const auto ia = a.find(k), ib = b.find(k);
      if (ia == a.end() || ib == b.end()) {
        ++f->compared;
        ++f->changed;
        out->List({f->path, w, "structure", ia == a.end() ? "(absent)" : Show(*ia),
                   ib == b.end() ? "(absent)" : Show(*ib)});
        continue;
      }
      CompareJson(*ia, *ib, w, k, f, out);
    }
    return;
  }
  if (a.is_array() && b.is_array()) {
    if (a.size() != b.size()) {
      ++f->compared;
      ++f->changed;
      out->List({f->path, where, "structure", std::to_string(a.size()) + " elements",
                 std::to_string(b.size()) + " elements"});
    }
    const std::size_t n = std::min(a.size(), b.size());
    for (std::size_t i = 0; i < n; ++i)
      CompareJson(a[i], b[i], where + ElementName(a[i], i), key, f, out);
    return;
  }
  ++f->compared;
  bool same = false;
  if (a.is_number() && b.is_number()) {
    const bool integers = a.is_number_integer() && b.is_number_integer();
    const std::string category = CategoryOf(key, a);
    const Tolerance t = integers                       ? kExactTolerance
                        : category == "basin fraction" ? Tolerance{1e-12, 0}
                                                       : kNumericTolerance;
    const double x = a.get<double>(), y = b.get<double>();
    same = t.Within(x, y);
    if (!same) {
      f->max_abs = std::max(f->max_abs, std::abs(x - y));
      ++f->changed;
      out->List({f->path, where, category, Show(a), Show(b)});
    }
    return;
  }
  same = a == b;
  if (!same) {
    ++f->changed;
    out->List({f->path, where, a.type() == b.type() ? CategoryOf(key, a) : "structure", Show(a),
               Show(b)});
  }
}

json ReadJson(const fs::path& p) { return ReadJsonObject(p); }

void CompareTables(const fs::path& a_path, const fs::path& b_path, FileComparison* f,
                   Collector* out) {
  const Table a = ReadCsv(a_path), b = ReadCsv(b_path);
  const std::string name = a_path.stem().string();
  if (a.columns != b.columns) {
    ++f->changed;
    f->note = "columns differ";
    std::string ca, cb;
    for (const auto& c : a.columns) ca += (ca.empty() ? "" : ",") + c;
    for (const auto& c : b.columns) cb += (cb.empty() ? "" : ",") + c;
    out->List({f->path, "columns", "structure", ca, cb});
    return;
  }
  if (a.rows.size() != b.rows.size()) {
    ++f->changed;
    f->note = "rows " + std::to_string(a.rows.size()) + " → " + std::to_string(b.rows.size());
    out->List({f->path, "rows", "structure", std::to_string(a.rows.size()),
               std::to_string(b.rows.size())});
  }
  std::vector<Tolerance> tol;
  std::vector<std::string> category;
  for (const std::string& c : a.columns) {
    tol.push_back(tables::ToleranceOf(name, c));
    category.push_back(c == "basin_fraction" ? "basin fraction"
                       : c == "label"        ? "class"
                       : c == "period_code" || c == "map_code" || EndsWith(c, "code")
                           ? "period code"
                           : "number");
  }
  const std::size_t rows = std::min(a.rows.size(), b.rows.size());
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t c = 0; c < a.columns.size(); ++c) {
      ++f->compared;
      const double x = a.rows[r][c], y = b.rows[r][c];
      if (tol[c].Within(x, y)) continue;
      ++f->changed;
      if (!std::isnan(x) && !std::isnan(y)) f->max_abs = std::max(f->max_abs, std::abs(x - y));
      out->List({f->path, "row " + std::to_string(r + 1) + ", " + a.columns[c], category[c],
                 Number(x), Number(y)});
    }
}

// Changed pixels: the new figure faded to a fifth, with every changed pixel opaque red.
void CompareFigures(const fs::path& a_path, const fs::path& b_path, const CompareOptions& o,
                    FileComparison* f) {
  plot::RasterImage a, b;
  try {
    a = plot::ReadPng(a_path.string());
    b = plot::ReadPng(b_path.string());
  } catch (const std::runtime_error& e) {
    throw FileError(e.what());
  }
  if (a.width != b.width || a.height != b.height) {
    ++f->changed;
    f->note = "size " + std::to_string(a.width) + "×" + std::to_string(a.height) + " → " +
              std::to_string(b.width) + "×" + std::to_string(b.height);
    return;
  }
  plot::RasterImage diff = b;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    ++f->compared;
    const std::uint32_t p = a.pixels[i], q = b.pixels[i];
    if (p != q) {
      ++f->changed;
      diff.pixels[i] = 0xffff0000u;
      continue;
    }
    auto fade = [](std::uint32_t c) { return 255 - (255 - c) / 5; };
    diff.pixels[i] = 0xff000000u | (fade((q >> 16) & 0xff) << 16) | (fade((q >> 8) & 0xff) << 8) |
                     fade(q & 0xff);
  }
  if (f->changed == 0) return;
  f->note = std::to_string(f->changed) + " pixels";
  if (o.diff_dir.empty()) return;
  const std::string rel = fs::path(f->path).replace_extension(".diff.png").string();
  try {
    WriteFileAtomically(o.diff_dir / rel, plot::EncodePng(diff));
  } catch (const std::runtime_error& e) {
    throw FileError(std::string("cannot write a difference image: ") + e.what());
  }
  f->diff_image = rel;
}

// The experiments' root: <dir>/experiments of a report folder, else the folder itself.
fs::path RootOf(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw FileError(dir.string() + ": not a folder");
  const fs::path root =
      fs::is_regular_file(dir / "manifest.json") && fs::is_directory(dir / "experiments")
          ? dir / "experiments"
          : dir;
  for (const auto& e : fs::directory_iterator(root))
    if (e.is_directory() && fs::is_regular_file(e.path() / "result.json")) return root;
  throw FileError(dir.string() + ": neither an output folder nor a report folder (no " +
                  "<id>/result.json in it)");
}

// Every file under the experiments' folders (the top level's index, rules and logs are derived
// or not results).
std::set<std::string> FilesUnder(const fs::path& root) {
  std::set<std::string> out;
  for (const auto& d : fs::directory_iterator(root)) {
    if (!d.is_directory()) continue;
    for (const auto& e : fs::recursive_directory_iterator(d.path()))
      if (e.is_regular_file()) out.insert(fs::relative(e.path(), root).generic_string());
  }
  return out;
}

std::string KindOf(const std::string& rel) {
  const fs::path p(rel);
  if (p.filename() == "result.json") return "result";
  if (p.extension() == ".csv" && p.parent_path().filename() == "data") return "table";
  if (p.extension() == ".png") return "figure";
  return "bytes";
}

std::string Pad(const std::string& s, std::size_t w) { return PadRight(s, w); }

json WithoutVolatile(const json& v) {
  if (v.is_object()) {
    json out = json::object();
    for (const auto& [k, x] : v.items())
      if (!Volatile(k)) out[k] = WithoutVolatile(x);
    return out;
  }
  if (v.is_array()) {
    json out = json::array();
    for (const json& x : v) out.push_back(WithoutVolatile(x));
    return out;
  }
  return v;
}

constexpr std::size_t kTextFiles = 60;  // rows of the summary table on stdout

}  // namespace

std::string StableResult(const json& result) { return WithoutVolatile(result).dump(); }

bool Comparison::Changed() const {
  return std::any_of(files.begin(), files.end(), [](const FileComparison& f) {
    return f.status == "changed" || f.status == "added" || f.status == "removed";
  });
}

Comparison CompareFolders(const fs::path& old_dir, const fs::path& new_dir,
                          const CompareOptions& options) {
  const fs::path ra = RootOf(old_dir), rb = RootOf(new_dir);
  Comparison c;
  c.old_label = old_dir.string();
  c.new_label = new_dir.string();
  const std::set<std::string> fa = FilesUnder(ra), fb = FilesUnder(rb);
  std::set<std::string> all = fa;
  all.insert(fb.begin(), fb.end());
  for (const std::string& rel : all) {
    FileComparison f;
    f.path = rel;
    f.kind = KindOf(rel);
    if (!fa.count(rel) || !fb.count(rel)) {
      f.status = fa.count(rel) ? "removed" : "added";
      c.files.push_back(std::move(f));
      continue;
    }
    Collector out{&options, &c.changes, &c.omitted_changes};
    const fs::path a = ra / rel, b = rb / rel;
    if (f.kind == "result") {
      CompareJson(ReadJson(a), ReadJson(b), "", "", &f, &out);
    } else if (f.kind == "table") {
      CompareTables(a, b, &f, &out);
    } else if (f.kind == "figure") {
      CompareFigures(a, b, options, &f);
    } else {
      f.compared = 1;
      if (ReadFile(a) != ReadFile(b)) f.status = "differs";
    }
    if (f.changed > 0) f.status = "changed";
    c.files.push_back(std::move(f));
  }
  return c;
}

Comparison CompareManifests(const fs::path& old_manifest, const fs::path& new_manifest) {
  auto read = [](const fs::path& p) {
    const json m = ReadJson(p);
    if (!m.is_object() || !m.contains("files") || !m["files"].is_array())
      throw FileError(p.string() + ": not a manifest (no \"files\")");
    std::map<std::string, std::string> out;
    for (const json& f : m["files"])
      out[f.value("path", "")] = f.value("content_sha256", f.value("sha256", ""));
    return out;
  };
  const auto a = read(old_manifest), b = read(new_manifest);
  Comparison c;
  c.old_label = old_manifest.string();
  c.new_label = new_manifest.string();
  std::set<std::string> all;
  for (const auto& [k, v] : a) all.insert(k);
  for (const auto& [k, v] : b) all.insert(k);
  for (const std::string& rel : all) {
    FileComparison f;
    f.path = rel;
    f.kind = "hash";
    const auto ia = a.find(rel), ib = b.find(rel);
    if (ia == a.end()) {
      f.status = "added";
    } else if (ib == b.end()) {
      f.status = "removed";
    } else {
      f.compared = 1;
      // The page, the PDF and the vector figures carry run times or follow the data: listed.
      if (ia->second != ib->second) {
        f.changed = KindOf(rel) == "bytes" ? 0 : 1;
        f.status = KindOf(rel) == "bytes" ? "differs" : "changed";
      }
    }
    c.files.push_back(std::move(f));
  }
  return c;
}

std::string Comparison::Text() const {
  std::ostringstream s;
  s << "compare " << old_label << " → " << new_label << "\n";
  std::size_t width = 4;
  for (const FileComparison& f : files)
    if (f.status != "same") width = std::max(width, f.path.size());
  std::map<std::string, int> counts;
  bool header = false;
  std::size_t rows = 0;
  for (const FileComparison& f : files) {
    ++counts[f.status];
    if (f.status == "same" || rows++ >= kTextFiles) continue;
    if (!header) {
      s << "  " << Pad("file", width) << "  " << Pad("kind", 7) << Pad("status", 9)
        << PadLeft("compared", 10) << PadLeft("changed", 9) << "  max |Δ|     note\n";
      header = true;
    }
    s << "  " << Pad(f.path, width) << "  " << Pad(f.kind, 7) << Pad(f.status, 9)
      << PadLeft(std::to_string(f.compared), 10) << PadLeft(std::to_string(f.changed), 9) << "  "
      << Pad(f.max_abs > 0 ? Number(f.max_abs) : "", 12) << f.note
      << (f.diff_image.empty() ? "" : " (difference: " + f.diff_image + ")") << "\n";
  }
  if (rows > kTextFiles) s << "  … and " << rows - kTextFiles << " more files (--json lists all)\n";
  if (!changes.empty()) {
    s << "changes:\n";
    for (const Change& ch : changes)
      s << "  " << ch.file << "  " << ch.where << " (" << ch.category << "): " << ch.old_value
        << " → " << ch.new_value << "\n";
    if (omitted_changes > 0) s << "  … and " << omitted_changes << " more\n";
  }
  s << files.size() << " files: " << counts["same"] << " same, " << counts["changed"]
    << " changed, " << counts["added"] << " added, " << counts["removed"] << " removed, "
    << counts["differs"] << " differing in bytes only (not counted)\n";
  s << (Changed() ? "changed beyond tolerance\n" : "no change beyond tolerance\n");
  return s.str();
}

json Comparison::Json() const {
  json fl = json::array(), ch = json::array();
  for (const FileComparison& f : files) {
    if (f.status == "same") continue;
    fl.push_back({{"path", f.path},
                  {"kind", f.kind},
                  {"status", f.status},
                  {"compared", f.compared},
                  {"changed", f.changed},
                  {"max_abs", f.max_abs},
                  {"note", f.note},
                  {"diff_image", f.diff_image}});
  }
  for (const Change& c : changes)
    ch.push_back({{"file", c.file},
                  {"where", c.where},
                  {"category", c.category},
                  {"old", c.old_value},
                  {"new", c.new_value}});
  std::size_t same = 0;
  for (const FileComparison& f : files) same += f.status == "same";
  return {{"schema", "magpend-compare/1"},
          {"old", old_label},
          {"new", new_label},
          {"changed", Changed()},
          {"files_compared", files.size()},
          {"files_same", same},
          {"files", fl},
          {"changes", ch},
          {"omitted_changes", omitted_changes}};
}

std::string Comparison::Html() const {
  std::ostringstream s;
  s << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
       "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">"
       "<title>magpend compare</title><style>body{font-family:sans-serif;margin:1em}"
       "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:2px 6px;"
       "text-align:left}.changed,.added,.removed{background:#fde0dc}img{max-width:100%}"
       "</style></head><body>\n<h1>magpend compare</h1>\n<p>"
    << HtmlEscape(old_label) << " → " << HtmlEscape(new_label) << ": <strong>"
    << (Changed() ? "changed beyond tolerance" : "no change beyond tolerance")
    << "</strong></p>\n<table><tr><th>file</th><th>kind</th><th>status</th><th>compared</th>"
       "<th>changed</th><th>max |Δ|</th><th>note</th></tr>\n";
  for (const FileComparison& f : files) {
    if (f.status == "same") continue;
    s << "<tr class=\"" << f.status << "\"><td>" << HtmlEscape(f.path) << "</td><td>" << f.kind
      << "</td><td>" << f.status << "</td><td>" << f.compared << "</td><td>" << f.changed
      << "</td><td>" << (f.max_abs > 0 ? Number(f.max_abs) : "") << "</td><td>"
      << HtmlEscape(f.note) << "</td></tr>\n";
  }
  s << "</table>\n";
  if (!changes.empty()) {
    s << "<h2>Changes</h2>\n<table><tr><th>file</th><th>where</th><th>what</th><th>old</th>"
         "<th>new</th></tr>\n";
    for (const Change& c : changes)
      s << "<tr><td>" << HtmlEscape(c.file) << "</td><td>" << HtmlEscape(c.where) << "</td><td>"
        << HtmlEscape(c.category) << "</td><td>" << HtmlEscape(c.old_value) << "</td><td>"
        << HtmlEscape(c.new_value) << "</td></tr>\n";
    s << "</table>\n";
    if (omitted_changes > 0) s << "<p>… and " << omitted_changes << " more.</p>\n";
  }
  for (const FileComparison& f : files)
    if (!f.diff_image.empty())
      s << "<h2>" << HtmlEscape(f.path) << "</h2>\n<p>" << HtmlEscape(f.note)
        << " changed (red).</p><img src=\"" << HtmlEscape(f.diff_image) << "\" alt=\"difference of "
        << HtmlEscape(f.path) << "\">\n";
  s << "</body></html>\n";
  return s.str();
}

}  // namespace magpend::report
