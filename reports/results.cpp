#include "reports/results.hpp"

#include <algorithm>
#include <cctype>
#include <set>

#include "core/analysis/claims.hpp"
#include "core/analysis/summaries/shared.hpp"
#include "core/analysis/summaries/summary_of.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/json_file.hpp"
#include "reports/format.hpp"

namespace magpend::report {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

void ParseFigure(const std::string& paper_figure, Entry* e) {
  std::size_t i = 0;
  while (i < paper_figure.size() && std::isdigit(static_cast<unsigned char>(paper_figure[i]))) ++i;
  if (i == 0) return;
  e->figure = std::stoi(paper_figure.substr(0, i));
  std::size_t j = i;
  while (j < paper_figure.size() &&
         (std::isalpha(static_cast<unsigned char>(paper_figure[j])) || paper_figure[j] == ','))
    ++j;
  e->panel = paper_figure.substr(i, j - i);
}

Entry LoadEntry(const fs::path& d) {
  Entry e;
  e.id = d.filename().string();
  e.dir = d;
  if (!fs::exists(d / "result.json")) {
    e.problem = "no result.json: the run did not finish";
    return e;
  }
  try {
    e.r = ReadJsonObject(d / "result.json");
    ParseFigure(e.r.value("paper_figure", ""), &e);
    if (e.r.value("status", "") != "ok")
      e.problem = "the computation failed: " + e.r.value("message", std::string("?"));
  } catch (const std::exception& ex) {
    e.problem = std::string("unreadable result.json: ") + ex.what();
    e.r = nullptr;
  }
  return e;
}

}  // namespace

bool Entry::ok() const { return problem.empty() && r.value("status", "") == "ok"; }

bool Entry::Composite() const { return !r.is_null() && r.value("kind", "") == "composite"; }

std::string Entry::Kind() const {
  if (r.is_null()) return "";
  if (Composite()) return "composite";
  return r.contains("analysis") ? r["analysis"].value("kind", "") : "";
}

bool Entry::ModelTwo() const {
  return (id.size() > 3 && id.compare(id.size() - 3, 3, "_m2") == 0) ||
         (!r.is_null() && r.value("model", "") == "2" && role.source != Source::kFit);
}

std::string Entry::Label() const {
  if (r.is_null()) return "";
  if (Composite()) return ModelTwo() ? "model 2, composite" : "composite";
  switch (role.source) {
    case Source::kRig:
      return "experiment (virtual rig)";
    case Source::kLogs:
      return "experiment (logs)";
    case Source::kProtocol:
      return SummaryOf<ProtocolSourceView>(r, kView).source == "rig" ? "experiment (virtual rig)"
                                                                     : "experiment (logs)";
    case Source::kFit:
      return "fit of model " + r.value("model", std::string("?")) + " to logs";
    case Source::kDrawing:
      return "the rig, rendered";
    case Source::kModel:
      break;
  }
  std::string m = r.value("model", std::string());
  std::string s = m == "hb" ? "approximate model (hb)" : "model " + m;
  if (r.contains("parameter_sources")) s += ", fitted parameters";
  return s;
}

std::string Entry::Title() const { return r.is_null() ? id : r.value("title", id); }

std::vector<Entry> LoadEntries(const fs::path& out, const std::vector<KindRole>& roles) {
  std::error_code ec;
  std::vector<fs::path> dirs;
  for (const auto& d : fs::directory_iterator(out, ec))
    if (d.is_directory()) dirs.push_back(d.path());
  if (ec) throw FileError("cannot read " + out.string() + ": " + ec.message());
  std::sort(dirs.begin(), dirs.end());
  std::vector<Entry> entries;
  for (const fs::path& d : dirs) {
    entries.push_back(LoadEntry(d));
    entries.back().role = RoleOf(roles, entries.back().Kind());
  }
  return entries;
}

std::string Combine(const std::vector<std::string>& verdicts) {
  std::set<std::string> v;
  for (const auto& x : verdicts)
    if (x != "not computed") v.insert(x);
  if (v.empty()) return "not computed";
  if (v.size() == 1) return *v.begin();
  if (v.count("holds") || v.count("partly")) return "partly";
  return "does not hold";
}

const char* SideName(Side c) {
  switch (c) {
    case Side::kModelOne:
      return "model 1";
    case Side::kModelTwo:
      return "model 2";
    case Side::kExperiment:
      return "experiment";
  }
  return "";
}

Side SideOf(const Entry& e, const std::vector<Entry>& entries) {
  switch (e.role.source) {
    case Source::kRig:
    case Source::kLogs:
    case Source::kProtocol:
      return Side::kExperiment;
    default:
      break;
  }
  if (e.Composite()) {
    // The column of the panels it draws, when they all share one.
    std::set<Side> panels;
    for (const json& p : e.r.value("panels", json::array())) {
      if (!p.is_string()) continue;
      const std::string id = p.get<std::string>().substr(0, p.get<std::string>().find(':'));
      for (const Entry& x : entries)
        if (x.id == id && !x.Composite()) panels.insert(SideOf(x, entries));
    }
    if (panels.size() == 1) return *panels.begin();
  }
  return e.ModelTwo() ? Side::kModelTwo : Side::kModelOne;
}

Side SideOf(const Entry& e, const json& claim, const std::vector<Entry>& entries) {
  const std::string m = claim.value("model", std::string());
  if (m == "1") return Side::kModelOne;
  if (m == "2") return Side::kModelTwo;
  if (m == "experiment") return Side::kExperiment;
  return SideOf(e, entries);
}

std::string NotApplicable(int claim, Side column) {
  if (column == Side::kModelTwo) return ClaimNotApplicableToModel2(claim);
  if (column == Side::kExperiment) return ClaimNotApplicableToExperiment(claim);
  return "";
}

std::string Claims::Overall(int claim, Side column) const {
  std::vector<std::string> v;
  if (auto it = rows.find(claim); it != rows.end())
    for (const auto& r : it->second)
      if (r.side == column) v.push_back(r.verdict);
  const std::string combined = Combine(v);
  if (combined == "not computed" && !NotApplicable(claim, column).empty()) return "not applicable";
  return combined;
}

std::vector<std::pair<std::string, std::string>> Claims::Failures(int claim, Side column) const {
  std::vector<std::pair<std::string, std::string>> out;
  const bool none_computed = Overall(claim, column) == "not computed";
  if (auto it = rows.find(claim); it != rows.end())
    for (const auto& r : it->second)
      if (r.side == column && r.verdict != "holds" && !r.reading.where.empty() &&
          (r.verdict != "not computed" || none_computed))
        out.emplace_back(r.id, r.reading.where);
  return out;
}

std::string Claims::Where(int claim, Side column, std::size_t limit) const {
  const auto failures = Failures(claim, column);
  std::string out;
  for (std::size_t k = 0; k < failures.size() && k < limit; ++k)
    out += (k == 0 ? "" : "; ") + failures[k].first + ": " + failures[k].second;
  if (failures.size() > limit) out += "; and " + std::to_string(failures.size() - limit) + " more";
  return out;
}

std::vector<std::string> Claims::Unread() const {
  std::vector<std::string> out;
  for (const auto& [n, list] : rows)
    for (const ClaimRow& r : list)
      for (const std::string& k : r.reading.unread)
        out.push_back(r.id + ": claim " + std::to_string(n) + ": " + k);
  return out;
}

namespace {

// The claims of the experiments `from`, each in its column among `all`.
Claims CollectFrom(const std::vector<const Entry*>& from, const std::vector<Entry>& all) {
  Claims c;
  for (const Entry* e : from) {
    if (!e->ok()) continue;
    for (const auto& cl : e->r.value("claims", json::array())) {
      const int n = cl.value("claim", 0);
      const std::string verdict = cl.value("verdict", std::string("not computed"));
      c.rows[n].push_back(ClaimRow{.id = e->id,
                                   .verdict = verdict,
                                   .reading = ReadClaim(n, verdict, cl.value("evidence", json())),
                                   .side = SideOf(*e, cl, all)});
    }
  }
  return c;
}

}  // namespace

Claims CollectClaims(const std::vector<Entry>& entries) {
  std::vector<const Entry*> all;
  for (const Entry& e : entries) all.push_back(&e);
  return CollectFrom(all, entries);
}

std::vector<GroupClaim> GroupClaims(const std::vector<const Entry*>& group,
                                    const std::vector<Entry>& entries) {
  const Claims claims = CollectFrom(group, entries);
  std::vector<GroupClaim> out;
  for (const auto& [n, rows] : claims.rows) {
    if (n < 1 || n > kClaimCount) continue;
    GroupClaim g;
    g.claim = n;
    for (const Side col : kSides) {
      const auto k = static_cast<std::size_t>(col);
      g.verdict[k] = claims.Overall(n, col);
      g.where[k] = claims.Where(n, col);
    }
    out.push_back(std::move(g));
  }
  return out;
}

std::vector<const Entry*> FigureGroup(const std::vector<Entry>& entries, int n) {
  std::vector<const Entry*> g;
  for (const Entry& e : entries)
    if (e.figure == n) g.push_back(&e);
  std::stable_sort(g.begin(), g.end(), [](const Entry* a, const Entry* b) {
    const bool fa = a->panel.empty(), fb = b->panel.empty();
    if (fa != fb) return fa;
    return a->id < b->id;
  });
  return g;
}

const Entry* TableOneSource(const std::vector<Entry>& entries) {
  for (const Entry& e : entries)
    if (e.ok() && e.r.value("model", "") == "1" && !e.r.contains("parameter_sources") &&
        e.r.contains("stages") && !e.r["stages"].empty() && e.r.contains("parameters"))
      return &e;
  return nullptr;
}

std::vector<const Entry*> FitEntries(const std::vector<Entry>& entries) {
  std::vector<const Entry*> out;
  for (const Entry& e : entries)
    if (e.role.source == Source::kFit) out.push_back(&e);
  return out;
}

std::vector<std::string> ArtifactsOf(const Entry& e) {
  if (e.r.is_null()) return {};
  std::vector<std::string> files = {"result.json"};
  for (const auto& f : e.r.value("figures", json::array())) {
    const std::string name = f.get<std::string>();
    const std::string ext = fs::path(name).extension().string();
    if (ext != ".svg" && ext != ".pdf") files.push_back(name);
  }
  for (const auto& t : e.r.value("tables", json::array()))
    if (t.contains("file")) files.push_back(t["file"].get<std::string>());
  for (const auto& f : e.r.value("files", json::array())) {
    const std::string p = f.is_string() ? f.get<std::string>() : f.value("path", std::string());
    if (!p.empty() && p.rfind("logs/", 0) != 0) files.push_back(p);
  }
  return files;
}

std::string FigureFile(const Entry& e, const std::string& ext) {
  for (const auto& f : e.r.value("figures", json::array())) {
    const std::string s = f.get<std::string>();
    if (s.size() > ext.size() && s.compare(s.size() - ext.size(), ext.size(), ext) == 0) return s;
  }
  return "";
}

}  // namespace magpend::report
