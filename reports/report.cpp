#include "reports/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/atomic_file.hpp"
#include "io/sha256.hpp"
#include "renderers/figures/figures.hpp"
#include "renderers/plot/document.hpp"
#include "reports/html.hpp"
#include "version.hpp"

namespace magpend {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

// The paper's figures (NOTES §4): number and what each shows.
struct CatalogEntry {
  int number;
  const char* what;
};
constexpr CatalogEntry kCatalog[] = {
    {1, "schematic of the pendulum and the two coils"},
    {2, "equilibrium positions against I<sub>2</sub>: approximate roots and Newton–Raphson"},
    {3, "real parts of the Jacobian's eigenvalues against I<sub>2</sub>"},
    {4, "the potential U(θ) for four current pairs"},
    {5, "basins of attraction of the stable equilibria"},
    {6, "two-parameter period map over (I<sub>m</sub>, f), α = π/10"},
    {7, "two-parameter period map over (I<sub>m</sub>, f), α = π/6"},
    {8, "bifurcation diagrams and largest Lyapunov exponents against f"},
    {9, "four coexisting attractors at f = 1.35 Hz"},
    {10, "phase portrait and spectrum, f = 1.8 Hz, in phase"},
    {11, "phase portrait and spectrum, f = 2 Hz, out of phase"},
    {12, "phase portrait and spectrum, f = 2 Hz, I<sub>m</sub> = 0.4 A"},
    {13, "θ<sub>m</sub> against I<sub>m</sub>: harmonic balance and simulation"},
    {14, "response diagrams, α = π/10"},
    {15, "response diagrams, α = π/8"},
    {16, "the rig and its signal-flow diagram"},
    {17, "phase portraits: model 1 / experiment / model 2, I<sub>m</sub> = 1.5 A, f = 3.5 Hz"},
    {18, "phase portraits: model 1 / experiment / model 2, I<sub>m</sub> = 0.5 A, f = 3 Hz"},
    {19, "phase portraits: model 1 / experiment / model 2, I<sub>m</sub> = 1.5 A, f = 4 Hz"},
    {20, "phase portraits: model 1 / experiment / model 2, out of phase, f = 3.5 Hz"},
    {21, "phase portraits: model 1 / experiment / model 2, out of phase, f = 4.5 Hz"},
};

// NOTES §5: the claims the report must confirm or refute.
constexpr const char* kClaims[] = {
    "I1, I2 ≤ 0: three equilibria (θb, θo, θc), outer two stable: bistable, symmetric when I1 = I2",
    "Currents of opposite sign: three equilibria, asymmetric bistable",
    "I1, I2 > 0: five equilibria, three stable: tristable",
    "The approximate roots (EQUAT13) agree with Newton–Raphson",
    "In phase, small current amplitudes: no oscillation; that region grows with α",
    "Out of phase, small current amplitudes: period-1 at any frequency",
    "Above 4 Hz the response is very sensitive to f and Im",
    "Fixed-IC and continued-IC bifurcation diagrams differ (multistability), and the Lyapunov "
    "exponent agrees with the bifurcation diagram",
    "Four coexisting chaotic attractors at f = 1.35 Hz, in and out of phase",
    "Spectral content of Figs 10, 11, 12 (f/2, 3f/2; f/3, f, 5f/3; f, 3f)",
    "Harmonic balance agrees with simulation for Im > 0.5 A (α = π/10) and Im > 0.8 A (α = π/8)",
    "The experiment confirms the multistability of model 1 and model 2 (Figs 17–21)",
};

// NOTES §3: what the paper leaves open, the reading taken, and where the report shows it.
struct Reading {
  const char* open;
  const char* taken;
  const char* where;  // an anchor of the page
};
constexpr Reading kReadings[] = {
    {"σ of model 1 is never given.",
     "σ is identified by a least-squares fit of model 1's torque to model 2's (unit current, ε "
     "from r and ℓ); fits to the rig's logs give it again.",
     "parameters"},
    {"ℓ = 1.2 m is implausible for J and γ (0.12 m fits both).",
     "The table's value is kept; ε depends only on r/ℓ, so only the physical reading of σ "
     "changes. The rig views are drawn with ℓ = 1.2 m.",
     "parameters"},
    {"Period n, \"no oscillation\", transients and tolerances are not defined.",
     "Period n is the number of distinct stroboscopic points (θ, θ̇) at t = kT after a transient, "
     "within a stated tolerance; every spec states its transient, window and tolerances.",
     "fig-6"},
    {"Figs 14–15: the captions say bifurcation diagrams against Im, the text a portrait and a "
     "spectrum at f = 1.8 Hz, Im = 0.2 A.",
     "Both readings are computed (fig14_caption*, fig14_text, fig15_text).", "fig-14"},
    {"Fig 11: caption α = π/10, text π/8; Fig 3: caption I1 = ±1.5 A, text ±1 A; Fig 8: "
     "caption θ(0) = 0.57, text −0.57.",
     "The caption's version is the figure; fig11_text is the text's.", "fig-11"},
    {"The text calls the f/2-dominated response near 1.8 Hz period-3.",
     "The period class is computed (Fig 10 reports what the strobe finds).", "fig-10"},
    {"There is no experimental data in the paper.",
     "A virtual rig, richer than both models, writes logs in the rig's formats; Figs 17–21 use "
     "them.",
     "fig-17"},
};

std::string Escape(const std::string& s) { return HtmlEscape(s); }

// Pango markup of the catalog (<sub>) is also valid HTML; plain text is escaped for both.
std::string Num(double v, int digits = 4) {
  if (!std::isfinite(v)) return "–";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  std::string s = buf;
  if (!s.empty() && s[0] == '-') s.replace(0, 1, "\u2212");
  return s;
}

std::string JsonNum(const json& j, int digits = 4) {
  return j.is_number() ? Num(j.get<double>(), digits) : "–";
}

struct Entry {
  std::string id;
  fs::path dir;
  json r;               // result.json; null when missing or unreadable
  std::string problem;  // why there is no usable result ("" when read)
  int figure = 0;       // paper figure number, 0 when none
  std::string panel;    // "a", "b,d", "" (the figure itself)

  [[nodiscard]] bool ok() const { return problem.empty() && r.value("status", "") == "ok"; }
  [[nodiscard]] std::string Kind() const {
    if (r.is_null()) return "";
    if (r.value("kind", "") == "composite") return "composite";
    return r.contains("analysis") ? r["analysis"].value("kind", "") : "";
  }
  [[nodiscard]] bool ModelTwo() const {
    return (id.size() > 3 && id.compare(id.size() - 3, 3, "_m2") == 0) ||
           (!r.is_null() && r.value("model", "") == "2" && Kind() != "fit");
  }
  // "model 1", "model 2 (fitted parameters)", "experiment (virtual rig)", "composite"…
  [[nodiscard]] std::string Label() const {
    const std::string k = Kind();
    if (k == "composite") return ModelTwo() ? "model 2, composite" : "composite";
    if (k == "rig") return "experiment (virtual rig)";
    if (k == "logs") return "experiment (logs)";
    if (k == "fit") return "fit of model " + r.value("model", std::string("?")) + " to logs";
    if (k == "rig_view") return "the rig, rendered";
    std::string m = r.value("model", std::string());
    std::string s = m == "hb" ? "approximate model (hb)" : "model " + m;
    if (r.contains("parameter_sources")) s += ", fitted parameters";
    return s;
  }
  [[nodiscard]] std::string Title() const { return r.is_null() ? id : r.value("title", id); }
};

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

std::vector<Entry> LoadEntries(const fs::path& out) {
  std::vector<Entry> entries;
  std::error_code ec;
  std::vector<fs::path> dirs;
  for (const auto& d : fs::directory_iterator(out, ec))
    if (d.is_directory()) dirs.push_back(d.path());
  if (ec) throw FileError("cannot read " + out.string() + ": " + ec.message());
  std::sort(dirs.begin(), dirs.end());
  for (const fs::path& d : dirs) {
    Entry e;
    e.id = d.filename().string();
    e.dir = d;
    if (!fs::exists(d / "result.json")) {
      e.problem = "no result.json: the run did not finish";
    } else {
      try {
        e.r = json::parse(ReadFile(d / "result.json"));
        ParseFigure(e.r.value("paper_figure", ""), &e);
        if (e.r.value("status", "") != "ok")
          e.problem = "the computation failed: " + e.r.value("message", std::string("?"));
      } catch (const std::exception& ex) {
        e.problem = std::string("unreadable result.json: ") + ex.what();
        e.r = nullptr;
      }
    }
    entries.push_back(std::move(e));
  }
  return entries;
}

// Combines the verdicts of several experiments on one claim: all agree → that verdict; holds and
// does-not-hold mixed → partly; "not computed" counts only when nothing else is there.
std::string Combine(const std::vector<std::string>& verdicts) {
  std::set<std::string> v;
  for (const auto& x : verdicts)
    if (x != "not computed") v.insert(x);
  if (v.empty()) return "not computed";
  if (v.size() == 1) return *v.begin();
  if (v.count("holds") || v.count("partly")) return "partly";
  return "does not hold";
}

std::string VerdictClass(const std::string& v) {
  if (v == "holds") return "holds";
  if (v == "partly") return "partly";
  if (v == "does not hold") return "fails";
  return "none";
}

plot::Rgba VerdictColor(const std::string& v) {
  if (v == "holds") return plot::FromHex(0x1E7B34);
  if (v == "partly") return plot::FromHex(0x9A6700);
  if (v == "does not hold") return plot::FromHex(0xB42318);
  return plot::FromHex(0x57606A);
}

std::string PangoVerdict(const std::string& v) {
  char hex[8];
  const plot::Rgba c = VerdictColor(v);
  std::snprintf(hex, sizeof hex, "#%02X%02X%02X", static_cast<int>(c.r * 255),
                static_cast<int>(c.g * 255), static_cast<int>(c.b * 255));
  return "<span foreground='" + std::string(hex) + "'><b>" + Escape(v) + "</b></span>";
}

struct ClaimRow {
  std::string id, label, verdict, evidence;
  bool model_two = false;
};

// The evidence of a claim as short "key: value" text (numbers to 4 digits, nested levels flat).
std::string EvidenceText(const json& ev, int depth = 0) {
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

struct Claims {
  std::map<int, std::vector<ClaimRow>> rows;
  [[nodiscard]] std::string Overall(int c, bool model_two) const {
    std::vector<std::string> v;
    if (auto it = rows.find(c); it != rows.end())
      for (const auto& r : it->second)
        if (r.model_two == model_two) v.push_back(r.verdict);
    return Combine(v);
  }
};

Claims CollectClaims(const std::vector<Entry>& entries) {
  Claims c;
  for (const Entry& e : entries) {
    if (!e.ok()) continue;
    for (const auto& cl : e.r.value("claims", json::array())) {
      ClaimRow row{e.id, e.Label(), cl.value("verdict", std::string("not computed")),
                   EvidenceText(cl.value("evidence", json::object())), e.ModelTwo()};
      if (row.evidence.size() > 400) row.evidence = row.evidence.substr(0, 400) + " …";
      c.rows[cl.value("claim", 0)].push_back(std::move(row));
    }
  }
  return c;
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
    if (e.Kind() == "fit") out.push_back(&e);
  return out;
}

// Everything a report copies from an experiment's folder: figures, data tables, result.json and
// its small files (fit.json, truth.json; not the raw logs).
std::vector<std::string> ArtifactsOf(const Entry& e) {
  std::vector<std::string> files = {"result.json"};
  if (e.r.is_null()) return {};
  // The page shows PNG (and WebP) figures and the PDF draws its own vector figures: the
  // experiments' SVG and PDF copies stay in the output folder.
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

// ---------------------------------------------------------------------------------------------
// HTML

const char* kCss = R"(
:root{--fg:#1f2328;--muted:#57606a;--line:#d0d7de;--bg:#fff}
*{box-sizing:border-box}body{font-family:"DejaVu Sans",sans-serif;color:var(--fg);background:var(--bg);
margin:0 auto;max-width:64rem;padding:0 1rem 4rem;line-height:1.45;font-size:15px}
h1{font-size:1.7rem;margin:1.2rem 0 .3rem}h2{font-size:1.35rem;border-bottom:1px solid var(--line);
padding-bottom:.2rem;margin-top:2.2rem}h3{font-size:1.08rem;margin:1.4rem 0 .3rem}
img{max-width:100%;height:auto;display:block;margin:.4rem 0;border:1px solid #eee}
.muted{color:var(--muted)}.small{font-size:.85rem}
table{border-collapse:collapse;width:100%;font-size:.86rem;margin:.5rem 0}
th,td{border-bottom:1px solid var(--line);padding:.28rem .4rem;text-align:left;vertical-align:top}
th{background:#f3f4f6}.scroll{overflow-x:auto}
.v{font-weight:bold;white-space:nowrap}.holds{color:#1e7b34}.partly{color:#9a6700}
.fails{color:#b42318}.none{color:#57606a}
.card{border:1px solid var(--line);border-radius:6px;padding:.6rem .9rem;margin:.8rem 0}
.failed{border:2px solid #b42318;background:#fdecea;border-radius:6px;padding:.6rem .9rem;margin:.6rem 0}
.missing{border:2px dashed #9a6700;background:#fff8e1;border-radius:6px;padding:.6rem .9rem;margin:.6rem 0}
.badge{display:inline-block;font-size:.78rem;border:1px solid var(--line);border-radius:1rem;
padding:0 .5rem;margin-left:.4rem;color:var(--muted)}
.grid{display:grid;grid-template-columns:repeat(auto-fill,minmax(18rem,1fr));gap:.6rem}
nav ol{columns:2;font-size:.9rem}@media(max-width:40rem){nav ol{columns:1}body{font-size:14px}.v{white-space:normal}th,td{padding:.2rem .25rem}}
details{margin:.3rem 0}summary{cursor:pointer;color:var(--muted)}
code{font-size:.85em;word-break:break-all}
)";

class Html {
 public:
  void Raw(const std::string& s) { out_ << s; }
  std::string str() const { return out_.str(); }

 private:
  std::ostringstream out_;
};

std::string Link(const std::string& href, const std::string& text) {
  return "<a href=\"" + Escape(href) + "\">" + text + "</a>";
}

std::string VerdictSpan(const std::string& v) {
  return "<span class=\"v " + VerdictClass(v) + "\">" + Escape(v) + "</span>";
}

void HtmlEntry(const Entry& e, Html* h) {
  const std::string base = "experiments/" + e.id + "/";
  h->Raw("<div class=\"card\" id=\"" + Escape(e.id) + "\"><h3>" +
         (e.figure > 0 ? "Fig " + Escape(e.r.value("paper_figure", "")) + ": " : "") +
         Escape(e.Title()) + "<span class=\"badge\">" + Escape(e.Label()) + "</span>" +
         "<span class=\"badge\">" + Escape(e.id) + "</span></h3>\n");
  if (!e.ok()) {
    h->Raw("<div class=\"failed\"><b>Not computed.</b> " + Escape(e.problem) + "</div>\n");
  }
  if (!e.r.is_null()) {
    const std::string png = FigureFile(e, ".png"), webp = FigureFile(e, ".webp");
    if (!png.empty())
      h->Raw(Link(base + png, "<img src=\"" + Escape(base + png) + "\" alt=\"" + Escape(e.Title()) +
                                  "\" loading=\"lazy\">") +
             "\n");
    else if (e.ok() && e.r.value("figures", json::array()).empty())
      h->Raw("<p class=\"muted small\">(no figure: this experiment writes data only)</p>\n");
    if (!webp.empty())
      h->Raw("<p class=\"small muted\">Animation (looping):</p><img src=\"" + Escape(base + webp) +
             "\" alt=\"animation of " + Escape(e.id) + "\" loading=\"lazy\">\n");
    const std::string caption = e.r.value("caption", "");
    if (!caption.empty())
      h->Raw("<p class=\"small\"><b>Paper's caption:</b> " + Escape(caption) + "</p>\n");
    const std::string note = e.r.value("note", "");
    if (!note.empty())
      h->Raw("<p class=\"small\"><b>Reading taken:</b> " + Escape(note) + "</p>\n");
    // Claims computed by this experiment.
    const json claims = e.r.value("claims", json::array());
    if (!claims.empty()) {
      h->Raw(
          "<div class=\"scroll\"><table><tr><th>claim</th><th>verdict</th><th>evidence</th></tr>");
      for (const auto& c : claims) {
        std::string ev = EvidenceText(c.value("evidence", json::object()));
        if (ev.size() > 600) ev = ev.substr(0, 600) + " …";
        h->Raw("<tr><td><a href=\"#claim-" + std::to_string(c.value("claim", 0)) + "\">" +
               std::to_string(c.value("claim", 0)) + "</a></td><td>" +
               VerdictSpan(c.value("verdict", "")) + "</td><td class=\"small\">" + Escape(ev) +
               "</td></tr>");
      }
      h->Raw("</table></div>\n");
    }
    // Numbers of agreement with the experiment (Figs 17–21).
    if (e.r.contains("agreement")) {
      h->Raw("<p class=\"small\"><b>Agreement with the experiment</b> (" +
             Escape(e.r["agreement"].value("method", "")) +
             ")</p><div class=\"scroll\"><table>"
             "<tr><th>model</th><th>parameters</th><th>period classes agree</th>"
             "<th>dominant frequencies agree</th><th>mean portrait distance (rad)</th>"
             "<th>attractors (experiment / model)</th></tr>");
      for (const auto& m : e.r["agreement"].value("models", json::array())) {
        const json da = m.value("distinct_attractors", json::object());
        h->Raw("<tr><td>" + Link("#" + m.value("id", std::string()), Escape(m.value("id", ""))) +
               " (" + Escape(m.value("model", "")) + ")</td><td>" +
               Escape(m.value("parameters", "")) + "</td><td>" +
               std::to_string(m.value("period_codes_agree", 0)) + " of " +
               std::to_string(m.value("initial_states", 0)) + "</td><td>" +
               std::to_string(m.value("dominant_frequencies_agree", 0)) + " of " +
               std::to_string(m.value("initial_states", 0)) + "</td><td>" +
               JsonNum(m.value("mean_portrait_distance_rad", json(nullptr)), 3) + "</td><td>" +
               JsonNum(da.value("experiment", json(nullptr))) + " / " +
               JsonNum(da.value("model", json(nullptr))) + "</td></tr>");
      }
      h->Raw("</table></div>\n");
    }
    // Files and provenance.
    std::string links;
    for (const std::string& f : ArtifactsOf(e))
      links += (links.empty() ? "" : " · ") + Link(base + f, Escape(f));
    h->Raw("<details><summary>data, figures and provenance</summary><p class=\"small\">" + links +
           "</p>");
    const json prov = e.r.value("provenance", json::object());
    h->Raw("<p class=\"small\">spec <code>" + Escape(prov.value("spec_file", "")) +
           "</code>, SHA-256 <code>" + Sha256Hex(prov.value("spec_text", "")) +
           "</code>; profile " + Escape(e.r.value("profile", "full")) + "; run time " +
           JsonNum(prov.value("run_time_s", json(nullptr)), 3) + " s on " +
           Escape(prov.value("host", "")) + "; magpend " + Escape(prov.value("git_revision", "")));
    if (e.r.contains("solver"))
      h->Raw("; solver <code>" + Escape(e.r["solver"].dump()) + "</code>");
    if (prov.contains("opengl")) h->Raw("; OpenGL " + Escape(prov.value("opengl", "")));
    h->Raw("</p></details>\n");
  }
  h->Raw("</div>\n");
}

std::vector<const Entry*> FigureGroup(const std::vector<Entry>& entries, int n) {
  std::vector<const Entry*> g;
  for (const Entry& e : entries)
    if (e.figure == n) g.push_back(&e);
  // The figure itself (no panel letter) first, model 1 before model 2; then panels by id.
  std::stable_sort(g.begin(), g.end(), [](const Entry* a, const Entry* b) {
    const bool fa = a->panel.empty(), fb = b->panel.empty();
    if (fa != fb) return fa;
    return a->id < b->id;
  });
  return g;
}

struct GroupClaim {
  int claim;
  std::string model_one, model_two;
};

// The claims that a figure's experiments compute, each with their verdicts combined.
std::vector<GroupClaim> GroupClaims(const std::vector<const Entry*>& group) {
  std::map<int, std::pair<std::vector<std::string>, std::vector<std::string>>> v;
  for (const Entry* e : group) {
    if (!e->ok()) continue;
    for (const auto& c : e->r.value("claims", json::array())) {
      const int n = c.value("claim", 0);
      if (n < 1 || n > 12) continue;
      auto& side = e->ModelTwo() ? v[n].second : v[n].first;
      side.push_back(c.value("verdict", std::string("not computed")));
    }
  }
  std::vector<GroupClaim> out;
  for (const auto& [n, pair] : v) out.push_back({n, Combine(pair.first), Combine(pair.second)});
  return out;
}

// A table as rows of cells (row 0 the header). Cells are escaped text with at most <b>/<i>, valid
// both as HTML and as Pango markup, so the page and the PDF draw the same rows.
using Rows = std::vector<std::vector<std::string>>;

std::string HtmlTable(const Rows& rows, int code_column = -1) {
  std::string out = "<div class=\"scroll\"><table>";
  for (std::size_t r = 0; r < rows.size(); ++r) {
    out += "<tr>";
    for (std::size_t c = 0; c < rows[r].size(); ++c) {
      const bool code = r > 0 && static_cast<int>(c) == code_column;
      out += std::string(r == 0 ? "<th>" : "<td>") + (code ? "<code>" : "") + rows[r][c] +
             (code ? "</code>" : "") + (r == 0 ? "</th>" : "</td>");
    }
    out += "</tr>";
  }
  return out + "</table></div>";
}

// Table 1 as used: symbol, key, value, unit, what (a reading such as eta_reading in its row).
Rows ParameterRows(const json& params) {
  Rows rows = {{"symbol", "key", "value", "unit", "what"}};
  for (auto it = params.begin(); it != params.end(); ++it) {
    const json& p = it.value();
    if (!p.is_object())
      rows.push_back({"", Escape(it.key()), Escape(p.is_string() ? p.get<std::string>() : p.dump()),
                      "", "reading taken"});
    else
      rows.push_back({Escape(p.value("symbol", it.key())), Escape(it.key()),
                      JsonNum(p.value("value", json(nullptr)), 5), Escape(p.value("unit", "")),
                      Escape(p.value("description", ""))});
  }
  return rows;
}

// A fit's free parameters: start, estimate, 95 % interval, the rig's truth and the error.
Rows FitRows(const json& summary) {
  Rows rows = {{"parameter", "start (Table 1)", "fitted", "95 % interval", "rig truth", "error"}};
  const json truth = summary.value("against_rig_truth", json::object());
  const json params = summary.value("parameters", json::object());
  for (auto it = params.begin(); it != params.end(); ++it) {
    const json& p = it.value();
    if (!p.value("free", false)) continue;
    const json ci = p.value("ci95", json::array());
    const json t = truth.value(it.key(), json::object());
    rows.push_back(
        {Escape(p.value("symbol", it.key())) + " (" + Escape(p.value("unit", "")) + ")",
         JsonNum(p.value("start", json(nullptr))), JsonNum(p.value("value", json(nullptr))),
         ci.size() == 2 ? "[" + JsonNum(ci[0]) + ", " + JsonNum(ci[1]) + "]" : "–",
         JsonNum(t.value("truth", json(nullptr))),
         t.contains("relative_error") ? Num(100.0 * t["relative_error"].get<double>(), 3) + " %" +
                                            (t.value("inside_ci95", false) ? "" : " (outside)")
                                      : "–"});
  }
  return rows;
}

std::string BuildHtml(const std::vector<Entry>& entries, const Claims& claims,
                      const std::string& profile) {
  Html h;
  h.Raw(
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">"
      "<title>magpend report</title><style>");
  h.Raw(kCss);
  h.Raw("</style></head><body>\n<h1>The two-coil magnetic pendulum: reproduced and checked</h1>\n");
  h.Raw(
      "<p class=\"muted\">magpend " + std::string(kVersion) + " (" + Escape(kGitRevision) +
      "), profile <b>" + Escape(profile) + "</b>" +
      (profile != "full" ? " (reduced resolution: numbers are coarser than the full run's)" : "") +
      ". Every number, figure and verdict below was computed by the pipeline from the specs in "
      "<code>experiments/</code>; the experimental data come from the <b>virtual rig</b>, a "
      "simulator richer than both models that writes logs in the rig's formats. Also as " +
      Link("report.pdf", "PDF") + "; every file with its SHA-256 in " +
      Link("manifest.json", "manifest.json") + ".</p>\n");
  // Contents.
  h.Raw(
      "<nav><h2>Contents</h2><ol><li><a href=\"#claims\">Claims checklist</a></li>"
      "<li><a href=\"#parameters\">Parameters</a></li>");
  for (const CatalogEntry& c : kCatalog)
    h.Raw("<li><a href=\"#fig-" + std::to_string(c.number) + "\">Fig " + std::to_string(c.number) +
          ": " + c.what + "</a></li>");
  h.Raw(
      "<li><a href=\"#beyond\">Beyond the paper</a></li><li><a href=\"#provenance\">"
      "Provenance</a></li></ol></nav>\n");
  // Claims.
  h.Raw(
      "<h2 id=\"claims\">Claims checklist</h2><p class=\"small muted\">Each verdict combines "
      "the verdicts the experiments computed (listed under each claim): all alike gives that "
      "verdict; <i>holds</i> and <i>does not hold</i> mixed give <i>partly</i>; nothing "
      "computed gives <i>not computed</i>. Model 1 (with the experiment) and model 2 are "
      "combined separately.</p><div class=\"scroll\"><table><tr><th>#</th><th>claim (NOTES "
      "§5)</th><th>model 1</th><th>model 2</th><th>evidence</th></tr>");
  for (int c = 1; c <= 12; ++c) {
    std::string ev;
    if (auto it = claims.rows.find(c); it != claims.rows.end())
      for (const auto& r : it->second)
        ev += (ev.empty() ? "" : "<br>") + Link("#" + r.id, Escape(r.id)) + ": " +
              VerdictSpan(r.verdict);
    h.Raw("<tr id=\"claim-" + std::to_string(c) + "\"><td>" + std::to_string(c) + "</td><td>" +
          Escape(kClaims[c - 1]) + "</td><td>" + VerdictSpan(claims.Overall(c, false)) +
          "</td><td>" + VerdictSpan(claims.Overall(c, true)) + "</td><td class=\"small\">" +
          (ev.empty() ? "<span class=\"none\">no experiment computes it</span>" : ev) +
          "</td></tr>");
  }
  h.Raw("</table></div>\n");
  // Parameters.
  h.Raw("<h2 id=\"parameters\">Parameters</h2>");
  if (const Entry* t1 = TableOneSource(entries)) {
    h.Raw("<h3>Table 1 (as used, from " + Link("#" + t1->id, t1->id) + ")</h3>" +
          HtmlTable(ParameterRows(t1->r["parameters"]), 1));
    const json& st = t1->r["stages"][0];
    h.Raw("<p><b>σ as identified</b> (model 1 fitted to model 2's torque, NOTES §3.1): σ = " +
          JsonNum(st.value("sigma_nm_per_a", json(nullptr)), 5) + " N m/A (closed form " +
          JsonNum(st.value("closed_form_sigma_nm_per_a", json(nullptr)), 5) +
          "), relative rms of the torque fit " +
          JsonNum(st.value("relative_rms", json(nullptr)), 3) +
          ", ε = " + JsonNum(st.value("epsilon", json(nullptr)), 4) + ".</p>\n");
  } else {
    h.Raw(
        "<div class=\"missing\">No finished model-1 experiment with the paper's parameters: "
        "Table 1 cannot be shown.</div>");
  }
  h.Raw("<h3>Fitted to the virtual rig's logs (95 % intervals)</h3>");
  const auto fits = FitEntries(entries);
  if (fits.empty()) h.Raw("<div class=\"missing\">No fit experiment ran.</div>");
  for (const Entry* f : fits) {
    if (!f->ok()) {
      h.Raw("<div class=\"failed\"><b>" + Escape(f->id) + "</b>: " + Escape(f->problem) + "</div>");
      continue;
    }
    const json& sm = f->r["analysis"]["summary"];
    h.Raw("<p class=\"small\"><b>" + Link("#" + f->id, Escape(f->id)) + "</b> (" +
          Escape(f->Label()) + ")</p>" + HtmlTable(FitRows(sm)));
    for (const auto& w : sm.value("warnings", json::array()))
      h.Raw("<p class=\"small fails\">⚠ " +
            Escape(w.is_string() ? w.get<std::string>() : w.dump()) + "</p>");
  }
  h.Raw(
      "<h3>What the paper leaves open, and the reading taken (NOTES §3)</h3><div "
      "class=\"scroll\"><table><tr><th>open in the paper</th><th>reading taken</th><th>see</th>"
      "</tr>");
  for (const Reading& r : kReadings)
    h.Raw("<tr><td>" + Escape(r.open) + "</td><td>" + Escape(r.taken) + "</td><td>" +
          Link(std::string("#") + r.where, r.where) + "</td></tr>");
  h.Raw("</table></div>\n");
  // Figures of the paper.
  for (const CatalogEntry& c : kCatalog) {
    h.Raw("<h2 id=\"fig-" + std::to_string(c.number) + "\">Fig " + std::to_string(c.number) + ": " +
          c.what + "</h2>\n");
    const auto group = FigureGroup(entries, c.number);
    if (group.empty()) {
      h.Raw("<div class=\"missing\">No experiment reproduces this figure.</div>\n");
      continue;
    }
    // What the paper claims about this figure, with the verdicts of its experiments combined.
    const std::vector<GroupClaim> gc = GroupClaims(group);
    if (!gc.empty()) {
      h.Raw(
          "<p class=\"small\"><b>The paper claims</b> (NOTES §5; verdicts of this figure's "
          "experiments):</p><ul class=\"small\">");
      for (const GroupClaim& g : gc)
        h.Raw("<li><a href=\"#claim-" + std::to_string(g.claim) + "\">" + std::to_string(g.claim) +
              "</a>. " + Escape(kClaims[g.claim - 1]) + ": model 1 " + VerdictSpan(g.model_one) +
              ", model 2 " + VerdictSpan(g.model_two) + "</li>");
      h.Raw("</ul>\n");
    }
    std::vector<const Entry*> panels;
    for (const Entry* e : group) {
      if (e->panel.empty())
        HtmlEntry(*e, &h);
      else
        panels.push_back(e);
    }
    if (!panels.empty()) {
      h.Raw("<details" + std::string(group.size() == panels.size() ? " open" : "") +
            "><summary>panels, companions and the runs behind them (" +
            std::to_string(panels.size()) + ")</summary><div class=\"grid\">");
      for (const Entry* e : panels) HtmlEntry(*e, &h);
      h.Raw("</div></details>\n");
    }
  }
  h.Raw(
      "<h2 id=\"beyond\">Beyond the paper</h2><p class=\"small muted\">The virtual rig's runs, "
      "the fits to them and the 3-D views of the motion.</p><div class=\"grid\">");
  for (const Entry& e : entries)
    if (e.figure == 0) HtmlEntry(e, &h);
  h.Raw("</div>\n");
  // Provenance.
  h.Raw("<h2 id=\"provenance\">Provenance</h2>");
  std::set<std::string> software;
  for (const Entry& e : entries) {
    if (e.r.is_null()) continue;
    const json p = e.r.value("provenance", json::object());
    software.insert("magpend " + p.value("magpend_version", std::string("?")) + " (" +
                    p.value("git_revision", std::string("?")) + "), SUNDIALS " +
                    p.value("sundials_version", std::string("?")) + ", Ceres " +
                    p.value("ceres_version", std::string("?")) + ", Eigen " +
                    p.value("eigen_version", std::string("?")) + ", " +
                    p.value("cairo_pango", std::string("Cairo/Pango ?")) + ", GCC " +
                    p.value("compiler", std::string("?")) + "; host " +
                    p.value("host", std::string("?")));
  }
  h.Raw("<p class=\"small\"><b>Software and machine</b>:</p><ul class=\"small\">");
  for (const auto& s : software) h.Raw("<li>" + Escape(s) + "</li>");
  h.Raw(
      "</ul><div class=\"scroll\"><table><tr><th>experiment</th><th>spec</th><th>spec SHA-256"
      "</th><th>profile</th><th>run time (s)</th><th>status</th></tr>");
  for (const Entry& e : entries) {
    const json p = e.r.is_null() ? json::object() : e.r.value("provenance", json::object());
    h.Raw("<tr><td>" + Link("#" + e.id, Escape(e.id)) + "</td><td><code>" +
          Escape(p.value("spec_file", "")) + "</code></td><td><code>" +
          Sha256Hex(p.value("spec_text", "")).substr(0, 16) + "…</code></td><td>" +
          Escape(e.r.is_null() ? "" : e.r.value("profile", "full")) + "</td><td>" +
          JsonNum(p.value("run_time_s", json(nullptr)), 3) + "</td><td>" +
          (e.ok() ? "ok" : "<span class=\"fails\">" + Escape(e.problem) + "</span>") +
          "</td></tr>");
  }
  h.Raw("</table></div>\n</body></html>\n");
  return h.str();
}

// ---------------------------------------------------------------------------------------------
// PDF

void PdfEntry(const fs::path& out, const Entry& e, plot::Document* d) {
  d->Heading((e.figure > 0 ? "Fig " + Escape(e.r.value("paper_figure", "")) + ": " : "") +
                 Escape(e.Title()) + "  <span size='smaller' foreground='#57606A'>" +
                 Escape(e.Label()) + " · " + Escape(e.id) + "</span>",
             3);
  if (!e.ok()) {
    d->Box("<b>Not computed.</b> " + Escape(e.problem), plot::FromHex(0xFDECEA),
           plot::FromHex(0xB42318));
    return;
  }
  const RenderSpec r = figures::RenderFromJson(e.r.value("render", json::object()));
  if (r.enabled && !e.r.value("figures", json::array()).empty()) {
    try {
      std::string cap = e.r.value("caption", "");
      d->AddFigure(figures::FigureOfResult(out, e.r),
                   cap.empty() ? "" : "<b>Paper's caption:</b> " + Escape(cap));
    } catch (const std::exception& ex) {
      d->Box("<b>The figure could not be drawn:</b> " + Escape(ex.what()), plot::FromHex(0xFDECEA),
             plot::FromHex(0xB42318));
    }
  }
  const std::string note = e.r.value("note", "");
  if (!note.empty()) d->Paragraph("<b>Reading taken:</b> " + Escape(note), 8.0);
  std::vector<std::vector<std::string>> rows = {{"claim", "verdict", "evidence"}};
  for (const auto& c : e.r.value("claims", json::array())) {
    std::string ev = EvidenceText(c.value("evidence", json::object()));
    if (ev.size() > 300) ev = ev.substr(0, 300) + " …";
    rows.push_back(
        {std::to_string(c.value("claim", 0)), PangoVerdict(c.value("verdict", "")), Escape(ev)});
  }
  if (rows.size() > 1) d->Table(rows, {0.08, 0.17, 0.75}, true, 7.5);
  if (e.r.contains("agreement")) {
    std::vector<std::vector<std::string>> a = {
        {"model", "parameters", "classes agree", "frequencies agree", "portrait distance (rad)"}};
    for (const auto& m : e.r["agreement"].value("models", json::array()))
      a.push_back({Escape(m.value("id", "")), Escape(m.value("parameters", "")),
                   std::to_string(m.value("period_codes_agree", 0)) + " of " +
                       std::to_string(m.value("initial_states", 0)),
                   std::to_string(m.value("dominant_frequencies_agree", 0)) + " of " +
                       std::to_string(m.value("initial_states", 0)),
                   JsonNum(m.value("mean_portrait_distance_rad", json(nullptr)), 3)});
    d->Table(a, {0.22, 0.2, 0.18, 0.2, 0.2}, true, 7.5);
  }
}

std::string BuildPdf(const fs::path& out, const std::vector<Entry>& entries, const Claims& claims,
                     const std::string& profile, int* pages) {
  plot::Document d;
  d.Heading("The two-coil magnetic pendulum: reproduced and checked", 0);
  d.Paragraph("magpend " + std::string(kVersion) + " (" + Escape(kGitRevision) + "), profile <b>" +
              Escape(profile) +
              "</b>. Every number, figure and verdict was computed by the "
              "pipeline from the specs in experiments/; the experimental data come from the "
              "virtual rig, a simulator richer than both models that writes logs in the rig's "
              "formats. The HTML report (index.html) has the same content with links to every "
              "data table.");
  d.Heading("Contents", 2);
  std::string toc = "Claims checklist · Parameters";
  for (const CatalogEntry& c : kCatalog) toc += " · Fig " + std::to_string(c.number);
  d.Paragraph(toc + " · Beyond the paper · Provenance");
  d.Heading("Claims checklist", 1);
  d.Paragraph(
      "Each verdict combines the verdicts the experiments computed: all alike gives that "
      "verdict; holds and does-not-hold mixed give partly; nothing computed gives not "
      "computed. Model 1 (with the experiment) and model 2 are combined separately.",
      8.0);
  std::vector<std::vector<std::string>> rows = {{"#", "claim", "model 1", "model 2", "evidence"}};
  for (int c = 1; c <= 12; ++c) {
    std::string ev;
    if (auto it = claims.rows.find(c); it != claims.rows.end())
      for (const auto& r : it->second)
        ev += (ev.empty() ? "" : ", ") + Escape(r.id) + ": " + Escape(r.verdict);
    rows.push_back({std::to_string(c), Escape(kClaims[c - 1]),
                    PangoVerdict(claims.Overall(c, false)), PangoVerdict(claims.Overall(c, true)),
                    ev.empty() ? "no experiment computes it" : ev});
  }
  d.Table(rows, {0.04, 0.36, 0.12, 0.12, 0.36}, true, 7.5);
  d.Heading("Parameters", 1);
  if (const Entry* t1 = TableOneSource(entries)) {
    d.Heading("Table 1 (as used)", 2);
    d.Table(ParameterRows(t1->r["parameters"]), {0.1, 0.25, 0.15, 0.15, 0.35}, true, 7.5);
    const json& st = t1->r["stages"][0];
    d.Paragraph("<b>σ as identified</b> (model 1 fitted to model 2's torque): σ = " +
                JsonNum(st.value("sigma_nm_per_a", json(nullptr)), 5) + " N m/A (closed form " +
                JsonNum(st.value("closed_form_sigma_nm_per_a", json(nullptr)), 5) + ").");
  }
  d.Heading("Fitted to the virtual rig's logs (95 % intervals)", 2);
  for (const Entry* f : FitEntries(entries)) {
    if (!f->ok()) {
      d.Box("<b>" + Escape(f->id) + "</b>: " + Escape(f->problem), plot::FromHex(0xFDECEA),
            plot::FromHex(0xB42318));
      continue;
    }
    d.Paragraph("<b>" + Escape(f->id) + "</b> (" + Escape(f->Label()) + ")", 8.0);
    d.Table(FitRows(f->r["analysis"]["summary"]), {0.22, 0.14, 0.14, 0.24, 0.14, 0.12}, true, 7.5);
  }
  d.Heading("What the paper leaves open, and the reading taken", 2);
  std::vector<std::vector<std::string>> rd = {{"open in the paper", "reading taken"}};
  for (const Reading& r : kReadings) rd.push_back({Escape(r.open), Escape(r.taken)});
  d.Table(rd, {0.45, 0.55}, true, 7.5);
  for (const CatalogEntry& c : kCatalog) {
    d.Heading("Fig " + std::to_string(c.number) + ": " + c.what, 1);
    const auto group = FigureGroup(entries, c.number);
    if (group.empty())
      d.Box("No experiment reproduces this figure.", plot::FromHex(0xFFF8E1),
            plot::FromHex(0x9A6700));
    for (const GroupClaim& g : GroupClaims(group))
      d.Paragraph("<b>Claim " + std::to_string(g.claim) + "</b> (" + Escape(kClaims[g.claim - 1]) +
                      "): model 1 " + PangoVerdict(g.model_one) + ", model 2 " +
                      PangoVerdict(g.model_two),
                  8.0);
    for (const Entry* e : group) PdfEntry(out, *e, &d);
  }
  d.Heading("Beyond the paper", 1);
  for (const Entry& e : entries)
    if (e.figure == 0) PdfEntry(out, e, &d);
  d.Heading("Provenance", 1);
  std::vector<std::vector<std::string>> p = {
      {"experiment", "spec", "spec SHA-256", "run time (s)", "status"}};
  for (const Entry& e : entries) {
    const json pr = e.r.is_null() ? json::object() : e.r.value("provenance", json::object());
    p.push_back({Escape(e.id), Escape(pr.value("spec_file", "")),
                 Sha256Hex(pr.value("spec_text", "")).substr(0, 16) + "…",
                 JsonNum(pr.value("run_time_s", json(nullptr)), 3),
                 e.ok() ? "ok" : Escape(e.problem)});
  }
  d.Table(p, {0.2, 0.3, 0.22, 0.1, 0.18}, true, 7.0);
  if (!entries.empty() && !entries.front().r.is_null()) {
    const json pr = entries.front().r.value("provenance", json::object());
    d.Paragraph("Software: magpend " + Escape(pr.value("git_revision", "")) + ", SUNDIALS " +
                    Escape(pr.value("sundials_version", "")) + ", Ceres " +
                    Escape(pr.value("ceres_version", "")) + ", Eigen " +
                    Escape(pr.value("eigen_version", "")) + ", " +
                    Escape(pr.value("cairo_pango", "")) + "; host " + Escape(pr.value("host", "")) +
                    ".",
                8.0);
  }
  *pages = d.pages();
  return d.Finish();
}

}  // namespace

ReportSummary WriteReport(const ReportOptions& o) {
  ReportSummary s;
  if (!fs::is_directory(o.out_dir)) throw FileError("no output folder " + o.out_dir.string());
  const std::vector<Entry> entries = LoadEntries(o.out_dir);
  std::string profile = "full";
  for (const Entry& e : entries) {
    if (e.r.is_null()) {
      ++s.missing;
      continue;
    }
    ++s.experiments;
    if (!e.ok()) ++s.failed;
    if (e.r.value("profile", "full") != "full") profile = e.r.value("profile", "full");
  }
  for (const CatalogEntry& c : kCatalog)
    if (FigureGroup(entries, c.number).empty()) ++s.missing;
  const Claims claims = CollectClaims(entries);
  for (int c = 1; c <= 12; ++c)
    if (claims.Overall(c, false) != "not computed" || claims.Overall(c, true) != "not computed")
      ++s.claims;

  // Copy every experiment's artifacts (a stale copy from an earlier report is removed first).
  std::error_code ec;
  fs::remove_all(o.report_dir / "experiments", ec);
  json manifest_files = json::array();
  std::vector<std::string> all_results;
  for (const Entry& e : entries) {
    if (e.r.is_null()) continue;
    const json prov = e.r.value("provenance", json::object());
    json inputs = json::array({prov.value("spec_file", std::string())});
    for (const auto& dep : e.r.value("panels", json::array()))
      inputs.push_back("experiments/" +
                       dep.get<std::string>().substr(0, dep.get<std::string>().find(':')) +
                       "/result.json");
    all_results.push_back("experiments/" + e.id + "/result.json");
    for (const std::string& f : ArtifactsOf(e)) {
      if (!fs::exists(e.dir / f)) continue;
      const std::string bytes = ReadFile(e.dir / f);
      const std::string rel = "experiments/" + e.id + "/" + f;
      WriteFileAtomically(o.report_dir / rel, bytes);
      manifest_files.push_back({{"path", rel},
                                {"sha256", Sha256Hex(bytes)},
                                {"bytes", bytes.size()},
                                {"producer", "magpend run " + e.id},
                                {"inputs", inputs}});
    }
  }
  const std::string html = BuildHtml(entries, claims, profile);
  WriteFileAtomically(o.report_dir / "index.html", html);
  manifest_files.push_back({{"path", "index.html"},
                            {"sha256", Sha256Hex(html)},
                            {"bytes", html.size()},
                            {"producer", "magpend report"},
                            {"inputs", all_results}});
  if (o.pdf) {
    const std::string pdf = BuildPdf(o.out_dir, entries, claims, profile, &s.pdf_pages);
    WriteFileAtomically(o.report_dir / "report.pdf", pdf);
    manifest_files.push_back({{"path", "report.pdf"},
                              {"sha256", Sha256Hex(pdf)},
                              {"bytes", pdf.size()},
                              {"producer", "magpend report"},
                              {"inputs", all_results}});
  }
  const json manifest = {{"schema", "magpend-manifest/1"}, {"magpend_version", kVersion},
                         {"git_revision", kGitRevision},   {"profile", profile},
                         {"experiments", s.experiments},   {"failed", s.failed},
                         {"files", manifest_files}};
  WriteFileAtomically(o.report_dir / "manifest.json", manifest.dump(2) + "\n");
  return s;
}

}  // namespace magpend
