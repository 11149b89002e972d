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

std::string EvidenceText(const json& ev, int depth) {
  if (ev.is_number()) return JsonNum(ev);
  if (ev.is_string()) return ev.get<std::string>();
  if (ev.is_boolean()) return ev.get<bool>() ? "yes" : "no";
  if (ev.is_array()) {
    std::string s = "[";
    std::size_t k = 0;
    for (const auto& x : ev) {
      if (k++ == 6) {
        s += ", …";
        break;
      }
      s += (k > 1 ? ", " : "") + EvidenceText(x, depth + 1);
    }
    return s + "]";
  }
  if (ev.is_object()) {
    if (depth >= 2) return "{…}";
    std::string s;
    for (auto it = ev.begin(); it != ev.end(); ++it) {
      if (!s.empty()) s += "; ";
      s += it.key() + ": " + EvidenceText(it.value(), depth + 1);
    }
    return depth == 0 ? s : "{" + s + "}";
  }
  return "";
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

std::string EvidenceText(const json& evidence) { return EvidenceText(evidence, 0); }

std::string Claims::Overall(int claim, bool model_two) const {
  std::vector<std::string> v;
  if (auto it = rows.find(claim); it != rows.end())
    for (const auto& r : it->second)
      if (r.model_two == model_two) v.push_back(r.verdict);
  const std::string combined = Combine(v);
  if (model_two && combined == "not computed" && *ClaimNotApplicableToModel2(claim) != '\0')
    return "not applicable";
  return combined;
}

bool ClaimOfModelTwo(const Entry& e, const json& claim) {
  if (claim.contains("model")) return claim.value("model", "") == "2";
  return e.ModelTwo();
}

Claims CollectClaims(const std::vector<Entry>& entries) {
  Claims c;
  for (const Entry& e : entries) {
    if (!e.ok()) continue;
    for (const auto& cl : e.r.value("claims", json::array())) {
      ClaimRow row{e.id, e.Label(), cl.value("verdict", std::string("not computed")),
                   EvidenceText(cl.value("evidence", json::object())), ClaimOfModelTwo(e, cl)};
      if (row.evidence.size() > 400) row.evidence = row.evidence.substr(0, 400) + " …";
      c.rows[cl.value("claim", 0)].push_back(std::move(row));
    }
  }
  return c;
}

std::vector<GroupClaim> GroupClaims(const std::vector<const Entry*>& group) {
  std::map<int, std::pair<std::vector<std::string>, std::vector<std::string>>> v;
  for (const Entry* e : group) {
    if (!e->ok()) continue;
    for (const auto& c : e->r.value("claims", json::array())) {
      const int n = c.value("claim", 0);
      if (n < 1 || n > kClaimCount) continue;
      auto& side = ClaimOfModelTwo(*e, c) ? v[n].second : v[n].first;
      side.push_back(c.value("verdict", std::string("not computed")));
    }
  }
  std::vector<GroupClaim> out;
  for (const auto& [n, pair] : v) {
    std::string two = Combine(pair.second);
    if (two == "not computed" && *ClaimNotApplicableToModel2(n) != '\0') two = "not applicable";
    out.push_back({n, Combine(pair.first), two});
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
