#include "reports/build_report.hpp"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <utility>

#include <nlohmann/json.hpp>

#include "core/analysis/claims.hpp"
#include "core/analysis/summaries/curves.hpp"
#include "core/analysis/summaries/experiment.hpp"
#include "core/analysis/summaries/forced.hpp"
#include "core/analysis/summaries/orbits.hpp"
#include "core/analysis/summaries/summary_of.hpp"
#include "core/analysis/summaries/sweeps.hpp"
#include "core/version.hpp"
#include "reports/fit_misses.hpp"
#include "reports/format.hpp"
#include "reports/paper_text.hpp"
#include "reports/sha256.hpp"

namespace magpend::report {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

std::string Cite(const std::string& section) { return std::string(kModelDocument) + " " + section; }

void AddFrontMatter(const std::string& profile, Document* doc) {
  doc->short_title = "magpend report";
  doc->Add(Heading{.level = 0, .title = "The two-coil magnetic pendulum: reproduced and checked"});
  const std::string run = std::string("magpend ") + kVersion + " (" + kGitRevision + "), profile ";
  Text page = Text(run).Bold(profile);
  if (profile != "full") page.Add(" (reduced resolution: numbers are coarser than the full run's)");
  page.Add(
      ". Every number, figure and verdict below was computed by the pipeline from the specs in ");
  page.Code("experiments/").Add("; the experimental data come from the ").Bold("virtual rig");
  page.Add(", a simulator richer than both models that writes logs in the rig's formats. Also as ");
  page.Link("report.pdf", "PDF").Add("; every file with its SHA-256 in ");
  page.Link("manifest.json", "manifest.json").Add(".");
  doc->Add(Paragraph{.text = page, .style = "muted"}, Media::kHtml);
  Text pdf = Text(run).Bold(profile);
  pdf.Add(
      ". Every number, figure and verdict was computed by the pipeline from the specs in "
      "experiments/; the experimental data come from the virtual rig, a simulator richer than both "
      "models that writes logs in the rig's formats. The HTML report (index.html) has the same "
      "content with links to every data table.");
  doc->Add(Paragraph{.text = pdf}, Media::kPdf);
}

// Of the fits' parameters compared with the rig's truth, how many lie inside their intervals: in
// the fits to the rig, and in the controls, the fits to logs of the model itself.
struct Coverage {
  int inside = 0, compared = 0;
  int control_inside = 0, control_compared = 0;
};
Coverage FitsCoverTruth(const std::vector<Entry>& entries) {
  Coverage c;
  for (const Entry* f : FitEntries(entries)) {
    const FitMisses m = MissesOf(*f, entries);
    (m.control ? c.control_inside : c.inside) += m.inside;
    (m.control ? c.control_compared : c.compared) += static_cast<int>(m.parameters.size());
  }
  return c;
}

// `text` cut at a word to at most `limit` bytes, with " …" where it was cut.
std::string Shorten(std::string text, std::size_t limit) {
  if (text.size() <= limit) return text;
  std::size_t cut = text.rfind(' ', limit);
  if (cut == std::string::npos || cut < limit / 2) cut = limit;
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;  // not mid-UTF-8
  return text.substr(0, cut) + " …";
}

// "1, 2 and 3"
std::string Series(const std::vector<std::string>& items) {
  std::string out;
  for (std::size_t k = 0; k < items.size(); ++k)
    out += (k == 0 ? "" : k + 1 == items.size() ? " and " : ", ") + items[k];
  return out;
}

// Whether a verdict judges the claim (not "not computed" or "not applicable").
bool Judged(const std::string& v) { return v == "holds" || v == "partly" || v == "does not hold"; }

// A claim's verdicts across the three columns, and what they say together.
struct ClaimStatus {
  int claim = 0;
  std::string verdict[3];
  enum Kind { kHolds, kPartly, kFails, kDisagree, kNotComputed } kind = kNotComputed;
};

ClaimStatus StatusOf(const Claims& claims, int c) {
  ClaimStatus s;
  s.claim = c;
  std::set<std::string> seen;
  for (const Side col : kSides) {
    const std::string v = claims.Overall(c, col);
    s.verdict[static_cast<int>(col)] = v;
    if (Judged(v)) seen.insert(v);
  }
  if (seen.empty()) return s;
  if (seen.size() > 1)
    s.kind = ClaimStatus::kDisagree;
  else
    s.kind = *seen.begin() == "holds"    ? ClaimStatus::kHolds
             : *seen.begin() == "partly" ? ClaimStatus::kPartly
                                         : ClaimStatus::kFails;
  return s;
}

// The columns whose verdict is `v`: "model 1 and the experiment".
std::string ColumnsWith(const ClaimStatus& s, const std::string& v) {
  std::vector<std::string> names;
  for (const Side col : kSides)
    if (s.verdict[static_cast<int>(col)] == v) names.emplace_back(SideName(col));
  if (names.size() == 3) return "both models and the experiment";
  return Series(names);
}

// Where claim `c` fails in the first column that does not hold, with the column named: "fails
// for 0.05 ≤ I₂ ≤ 0.15 A (model 1)".
std::string FirstWhere(const Claims& claims, const ClaimStatus& s, std::size_t limit) {
  for (const Side col : kSides) {
    const std::string& v = s.verdict[static_cast<int>(col)];
    if (v != "partly" && v != "does not hold") continue;
    const auto failures = claims.Failures(s.claim, col);
    if (failures.empty()) continue;
    return Shorten(failures.front().second, limit) + " (" + SideName(col) + ")";
  }
  return "";
}

// "model 1 and model 2 hold in part, the experiment holds": the columns grouped by verdict, in
// the columns' order.
std::string VerdictsInWords(const ClaimStatus& s) {
  std::vector<std::string> parts;
  std::set<std::string> said;
  for (const Side col : kSides) {
    const std::string& v = s.verdict[static_cast<int>(col)];
    if (!Judged(v) || !said.insert(v).second) continue;
    std::vector<std::string> cols;
    for (const Side c : kSides)
      if (s.verdict[static_cast<int>(c)] == v)
        cols.push_back(c == Side::kExperiment ? "the experiment" : SideName(c));
    const bool many = cols.size() > 1;
    const std::string verb = v == "holds"    ? (many ? "hold" : "holds")
                             : v == "partly" ? (many ? "hold in part" : "holds in part")
                                             : (many ? "do not hold" : "does not hold");
    parts.push_back(Series(cols) + " " + verb);
  }
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : ", ") + p;
  return out;
}

// What a disagreement between the columns suggests.
std::string DisagreementMeaning(const ClaimStatus& s) {
  const std::string& m1 = s.verdict[0];
  const std::string& m2 = s.verdict[1];
  const std::string& ex = s.verdict[2];
  if (Judged(m1) && Judged(m2) && Judged(ex)) {
    if (m1 == m2 && ex != m1)
      return "The two models agree and the experiment does not: the virtual rig's extra physics "
             "(a magnet of finite width, coils off their nominal angles, L–R coils, a Stribeck "
             "bearing) or what a measurement can read (a ramp sees two branches at most, a "
             "stepped sine a few periods) changes the answer";
    if (m1 == ex && m2 != m1)
      return "Model 2 alone differs: the claim turns on the coil torque law, and the rig, whose "
             "magnet follows model 1's charge law, behaves here as model 1 does";
    if (m2 == ex && m1 != m2)
      return "Model 1 alone differs: the claim turns on the coil torque law, and the rig behaves "
             "here as model 2's fitted torque does, not as model 1's point charges";
    return "All three differ: the claim turns on the details in which they differ";
  }
  if (Judged(m1) && Judged(m2) && m1 != m2)
    return "The models differ: the claim turns on the coil torque law, where they differ";
  return "The verdicts differ between the sources that compute it";
}

// What the claims of one kind say in the abstract: "1 (topic) fails for … (model 1); 2 …".
std::string AbstractItems(const Claims& claims, const std::vector<ClaimStatus>& status,
                          ClaimStatus::Kind kind) {
  constexpr std::size_t kWhere = 90;
  std::string joined;
  for (const ClaimStatus& s : status) {
    if (s.kind != kind) continue;
    std::string item = std::to_string(s.claim) + " (" + ClaimTopic(s.claim) + ")";
    if (kind == ClaimStatus::kHolds) {
      item += ": " + ColumnsWith(s, "holds");
    } else if (kind == ClaimStatus::kDisagree) {
      item += ": " + VerdictsInWords(s);
    } else if (const std::string w = FirstWhere(claims, s, kWhere); !w.empty()) {
      item += ": " + w;
    }
    joined += (joined.empty() ? "" : "; ") + item;
  }
  return joined;
}

// Page 1's abstract, generated from the verdicts: what holds for every source, what holds only
// in part and where it fails, what does not hold and why, where the sources disagree; the fits.
Text AbstractText(const std::vector<Entry>& entries, const Claims& claims) {
  std::vector<ClaimStatus> status;
  for (int c = 1; c <= kClaimCount; ++c) status.push_back(StatusOf(claims, c));
  Text t;
  t.Add(
      "The paper makes twelve claims about the pendulum. Each is checked here against model 1 "
      "(magnetic charges), model 2 (the fitted torque) and the experiment (the virtual rig's "
      "logs), wherever it applies.");
  // Each kind of claim in bold: "Claims 2 and 3" + " hold only in part", then its items.
  struct Part {
    ClaimStatus::Kind kind;
    const char* lead;        // before the claims' numbers
    const char *one, *many;  // after them, for one claim and for several
  };
  for (const Part& p :
       {Part{ClaimStatus::kHolds, "", " holds for every source that computes it",
             " hold for every source that computes them"},
        Part{ClaimStatus::kPartly, "", " holds only in part", " hold only in part"},
        Part{ClaimStatus::kFails, "", " does not hold", " do not hold"},
        Part{ClaimStatus::kDisagree, "The sources disagree on ", "", ""},
        Part{ClaimStatus::kNotComputed, "", " is not computed", " are not computed"}}) {
    std::vector<std::string> n;
    for (const ClaimStatus& s : status)
      if (s.kind == p.kind) n.push_back(std::to_string(s.claim));
    if (n.empty()) continue;
    std::string lead = std::string(p.lead) + (n.size() == 1 ? "claim " : "claims ") + Series(n) +
                       (n.size() == 1 ? p.one : p.many);
    lead[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(lead[0])));
    t.Add(" ").Bold(lead);
    if (p.kind == ClaimStatus::kNotComputed) {
      t.Add(" by any experiment of this run.");
      continue;
    }
    t.Add(": " + AbstractItems(claims, status, p.kind) + ".");
  }
  if (const Coverage f = FitsCoverTruth(entries); f.compared > 0) {
    t.Add(" Fitted to the rig's logs, " + std::to_string(f.inside) + " of " +
          std::to_string(f.compared) +
          " parameters lie inside their 95 % intervals of the rig's truth");
    if (f.control_compared > 0)
      t.Add("; fitted to logs of the model itself, " + std::to_string(f.control_inside) + " of " +
            std::to_string(f.control_compared) +
            (f.control_inside == f.control_compared
                 ? ": the intervals are honest, and the misses are the models' simplifications of "
                   "a richer rig"
                 : ""));
    t.Add(" (Parameters says by how much each misses).");
  }
  return t;
}

// Page 1: the abstract; on the web page thumbnails of the key figures after it.
void AddAbstract(const std::vector<Entry>& entries, const Claims& claims, Document* doc) {
  doc->Add(Heading{.level = 2, .title = "Abstract", .id = "summary"});
  doc->Add(Paragraph{.text = AbstractText(entries, claims)});
  if (const Entry* t1 = TableOneSource(entries); t1 != nullptr && !t1->r["stages"].empty()) {
    const json& st = t1->r["stages"][0];
    doc->Add(Paragraph{.text = Text()
                                   .Bold("σ identified")
                                   .Add(" (model 1's coil torque fitted to model 2's): σ = " +
                                        JsonNum(st.value("sigma_nm_per_a", json(nullptr)), 4) +
                                        " N m/A, relative rms " +
                                        JsonNum(st.value("relative_rms", json(nullptr)), 2) + "."),
                       .style = "small"});
  }
  // Thumbnails of the key figures, each a link to its section (the page only: the PDF's
  // contents follow).
  Group grid{.kind = GroupKind::kGrid};
  for (const int n : {4, 6, 8, 13, 17}) {
    for (const Entry* e : FigureGroup(entries, n)) {
      const std::string png = FigureFile(*e, ".png");
      if (!e->ok() || png.empty()) continue;
      Group card{.kind = GroupKind::kCard, .id = "summary-fig-" + std::to_string(n)};
      card.Add(Figure{.image = "experiments/" + e->id + "/" + png,
                      .alt = "Fig " + std::to_string(n) + ": " + e->Title(),
                      .caption = Text()
                                     .Link("#fig-" + std::to_string(n), "Fig " + std::to_string(n))
                                     .Add(": " + e->Title())});
      grid.Add(std::move(card));
      break;
    }
  }
  if (!grid.blocks.empty()) doc->Add(std::move(grid), Media::kHtml);
}

// A column's verdict on claim `c` with where it fails, or why it does not apply.
Text VerdictCell(const Claims& claims, int c, Side col) {
  const std::string v = claims.Overall(c, col);
  Text t = Text().Verdict(v);
  std::string why = v == "not applicable" ? NotApplicable(c, col) : claims.Where(c, col, 2);
  if (why.empty() && v == "not computed") why = "no experiment of this column computes it";
  if (!why.empty()) t.Break().Quiet(why);
  return t;
}

void AddClaimsChecklist(const Claims& claims, Document* doc) {
  doc->Add(Heading{.title = "Claims checklist", .id = "claims"});
  doc->Add(Paragraph{.text = Text("Model 1, model 2 and the experiment each have their own "
                                  "verdict. A column combines the verdicts its experiments "
                                  "computed, which each figure's section gives in words: all "
                                  "alike give that verdict; ")
                                 .Italic("holds")
                                 .Add(" and ")
                                 .Italic("does not hold")
                                 .Add(" mixed give ")
                                 .Italic("partly")
                                 .Add(", followed by where it fails. The claims are stated in " +
                                      Cite("§5") + "."),
                     .style = "small"});
  Table t{.columns = {{.header = "#", .width = 0.04},
                      {.header = "claim", .width = 0.27},
                      {.header = "model 1", .width = 0.23},
                      {.header = "model 2", .width = 0.23},
                      {.header = "experiment", .width = 0.23}}};
  List disagree{.style = "small"};
  for (int c = 1; c <= kClaimCount; ++c) {
    Row row{.cells = {{.text = std::to_string(c)}, {.text = ClaimStatement(c)}},
            .id = "claim-" + std::to_string(c)};
    for (const Side col : kSides)
      row.cells.push_back({.text = VerdictCell(claims, c, col), .style = "small"});
    t.rows.push_back(std::move(row));
    const ClaimStatus s = StatusOf(claims, c);
    if (s.kind != ClaimStatus::kDisagree) continue;
    std::string v = VerdictsInWords(s);
    if (!v.empty()) v[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(v[0])));
    disagree.items.push_back(Text()
                                 .Bold("Claim " + std::to_string(c))
                                 .Add(" (" + std::string(ClaimTopic(c)) + "). " + v + ". " +
                                      DisagreementMeaning(s) + "."));
  }
  doc->Add(std::move(t));
  if (disagree.items.empty()) return;
  doc->Add(Heading{.level = 2, .title = "Where the sources disagree", .id = "disagreements"});
  doc->Add(std::move(disagree));
}

// Table 1 as used: symbol, key, value, unit, what (a reading such as eta_reading in its row).
Table ParameterTable(const json& params) {
  Table t{.columns = {{.header = "symbol", .width = 0.1},
                      {.header = "key", .width = 0.25},
                      {.header = "value", .width = 0.15},
                      {.header = "unit", .width = 0.15},
                      {.header = "what", .width = 0.35}}};
  for (auto it = params.begin(); it != params.end(); ++it) {
    const json& p = it.value();
    if (!p.is_object())
      t.rows.push_back({.cells = {{},
                                  {.text = Text().Code(it.key())},
                                  {.text = p.is_string() ? p.get<std::string>() : p.dump()},
                                  {},
                                  {.text = "reading taken"}}});
    else
      t.rows.push_back({.cells = {{.text = p.value("symbol", it.key())},
                                  {.text = Text().Code(it.key())},
                                  {.text = JsonNum(p.value("value", json(nullptr)), 5)},
                                  {.text = p.value("unit", "")},
                                  {.text = p.value("description", "")}}});
  }
  return t;
}

void AddTableOne(const Entry& t1, Document* doc) {
  doc->Add(Heading{
      .level = 2,
      .title =
          Text("Table 1 (as used").HtmlOnly(Text(", from ").Link("#" + t1.id, t1.id)).Add(")")});
  doc->Add(ParameterTable(t1.r["parameters"]));
  const json& st = t1.r["stages"][0];
  Text sigma = Text().Bold("σ as identified").Add(" (model 1 fitted to model 2's torque");
  sigma.HtmlOnly(", " + Cite("§3.1"));
  sigma.Add("): σ = " + JsonNum(st.value("sigma_nm_per_a", json(nullptr)), 5) +
            " N m/A (closed form " +
            JsonNum(st.value("closed_form_sigma_nm_per_a", json(nullptr)), 5));
  sigma.HtmlOnly("), relative rms of the torque fit " +
                 JsonNum(st.value("relative_rms", json(nullptr)), 3) +
                 ", ε = " + JsonNum(st.value("epsilon", json(nullptr)), 4) + ".");
  sigma.PdfOnly(").");
  doc->Add(Paragraph{.text = sigma});
}

// A fit's free parameters, then the coil angles α₁ and α₂ where they were held, then each log's
// angle offset: start, estimate, the reported 95 % interval (profile likelihood where computed),
// the linearised one, the rig's truth, the error and the miss (`misses`, MissesOf the fit).
Table FitTable(const FitSummary& summary, const FitMisses& misses) {
  Table t{.columns = {{.header = "parameter", .width = 0.15},
                      {.header = "start (Table 1)", .width = 0.1},
                      {.header = "fitted", .width = 0.11},
                      {.header = "95 % interval", .width = 0.17},
                      {.header = "linearised", .width = 0.16},
                      {.header = "rig truth", .width = 0.12},
                      {.header = "error", .width = 0.11},
                      {.header = "miss", .width = 0.08}}};
  const json& truth = summary.against_rig_truth;
  const auto interval = [](const json& ci) {
    return ci.is_array() && ci.size() == 2 && !ci[0].is_null()
               ? "[" + JsonNum(ci[0]) + ", " + JsonNum(ci[1]) + "]"
               : std::string("–");
  };
  const auto row = [&](const std::string& label, const std::string& name, const json& p,
                       const json& tr) {
    const bool free = p.value("free", false);
    std::string error = "–";
    if (tr.contains("relative_error")) {
      // Offsets (truth near 0 possible) as absolute errors.
      error = label.rfind("offset", 0) == 0
                  ? Num(tr["value"].get<double>() - tr["truth"].get<double>(), 3) + " rad"
                  : Num(100.0 * tr["relative_error"].get<double>(), 3) + " %";
      if (!tr.value("inside_ci95", false)) error += " (outside)";
    }
    std::string held = p.value("interval", std::string());
    if (held.empty()) held = "fixed";
    const ParameterMiss* m = tr.contains("truth") ? misses.Find(name) : nullptr;
    const std::string miss = m != nullptr ? Num(m->miss, 2) : "–";
    t.rows.push_back(
        {.cells = {{.text = label + " (" + p.value("unit", "") + ")"},
                   {.text = JsonNum(p.value("start", json(nullptr)))},
                   {.text = JsonNum(p.value("value", json(nullptr)))},
                   {.text = free ? interval(p.value("ci95", json())) : "(" + held + ")"},
                   {.text = free ? interval(p.value("ci95_linearised", json())) : "–"},
                   {.text = JsonNum(tr.value("truth", json(nullptr)))},
                   {.text = error},
                   {.text = miss}}});
  };
  const json& params = summary.parameters;
  for (auto it = params.begin(); it != params.end(); ++it)
    if (it.value().value("free", false))
      row(it.value().value("symbol", it.key()), it.key(), it.value(),
          truth.value(it.key(), json::object()));
  for (const char* key : {"alpha_1", "alpha_2"})
    if (params.contains(key) && !params[key].value("free", false))
      row(params[key].value("symbol", key), key, params[key], json::object());
  const json& offsets = summary.offsets;
  for (std::size_t l = 0; l < offsets.size(); ++l) {
    const std::string name = offsets.size() == 1 ? "offset" : "offset[" + std::to_string(l) + "]";
    const std::string source = offsets[l].value("source", std::string());
    const std::string file = std::filesystem::path(source).filename().string();
    row(offsets.size() == 1 ? name : name + " " + file, name, offsets[l],
        truth.value(name, json::object()));
  }
  return t;
}

// How the intervals were computed and how the residual compares with the encoder's noise.
Text FitQuality(const FitSummary& summary) {
  const double ratio = summary.residual_to_noise;
  const double noise = summary.noise_rad;
  Text q = Text("Intervals: " + summary.interval_method + ". Residual " +
                Num(1e3 * summary.rms_residual_rad, 3) + " mrad rms, " + Num(ratio, 3) +
                " × the encoder's noise (" + Num(1e3 * noise, 3) + " mrad)");
  q.Add(summary.explains_data_to_noise
            ? std::string(".")
            : std::string(": the model does not explain the data to the noise level."));
  return q;
}

void AddFits(const std::vector<Entry>& entries, Document* doc) {
  doc->Add(Heading{.level = 2, .title = "Fitted to the virtual rig's logs (95 % intervals)"});
  doc->Add(Paragraph{.text = "Each fit's parameters against the rig's truth. The miss is (fitted − "
                             "truth) over the half-width of the 95 % interval: within ±1 the "
                             "interval covers the truth. A fit to logs of the rig reduced to the "
                             "model itself (a rig experiment run as the model) is the control of "
                             "the fit of the same parameters to the full rig: its misses are "
                             "estimation error alone.",
                     .style = "small"});
  const auto fits = FitEntries(entries);
  if (fits.empty())
    doc->Add(Box{.kind = BoxKind::kMissing, .text = "No fit experiment ran."}, Media::kHtml);
  for (const Entry* f : fits) {
    if (!f->ok()) {
      doc->Add(Box{.text = Text().Bold(f->id).Add(": " + f->problem)});
      continue;
    }
    const FitSummary sm = SummaryOf<FitSummary>(f->r);
    doc->Add(Paragraph{.text = Text().Link("#" + f->id, f->id, kBold).Add(" (" + f->Label() + ")"),
                       .style = "small"});
    const FitMisses m = MissesOf(*f, entries);
    doc->Add(FitTable(sm, m));
    doc->Add(Paragraph{.text = FitQuality(sm), .style = "small"});
    if (const std::string misses = FitMissesSentence(*f, m, entries); !misses.empty())
      doc->Add(Paragraph{.text = Text().Bold("What the misses show:").Add(" " + misses),
                         .style = "small"});
    for (const auto& w : sm.warnings)
      doc->Add(Paragraph{.text = "⚠ " + (w.is_string() ? w.get<std::string>() : w.dump()),
                         .style = "small fails"},
               Media::kHtml);
  }
}

void AddReadings(Document* doc) {
  doc->Add(Heading{.level = 2,
                   .title = Text("What the paper leaves open, and the reading taken")
                                .HtmlOnly(" (" + Cite("§3") + ")")});
  Table t{.columns = {{.header = "open in the paper", .width = 0.45},
                      {.header = "reading taken", .width = 0.55},
                      {.header = "see", .media = Media::kHtml}}};
  for (const Reading& r : Readings())
    t.rows.push_back({.cells = {{.text = r.open},
                                {.text = r.taken},
                                {.text = Text().Link(std::string("#") + r.where, r.where)}}});
  doc->Add(std::move(t));
}

void AddParameters(const std::vector<Entry>& entries, Document* doc) {
  doc->Add(Heading{.title = "Parameters", .id = "parameters"});
  if (const Entry* t1 = TableOneSource(entries))
    AddTableOne(*t1, doc);
  else
    doc->Add(Box{.kind = BoxKind::kMissing,
                 .text = "No finished model-1 experiment with the paper's parameters: Table 1 "
                         "cannot be shown."},
             Media::kHtml);
  AddFits(entries, doc);
  AddReadings(doc);
}

// What the paper claims about a figure: each column's verdict, with where it fails.
List FigureClaims(const std::vector<GroupClaim>& claims) {
  List list{.style = "small"};
  for (const GroupClaim& g : claims) {
    const std::string n = std::to_string(g.claim);
    Text item;
    item.HtmlOnly(Text().Link("#claim-" + n, n).Add(". "));
    item.PdfOnly(Text().Bold("Claim " + n).Add(" ("));
    item.Add(ClaimStatement(g.claim)).PdfOnly(")");
    item.Add(":");
    for (const Side col : kSides) {
      const auto k = static_cast<std::size_t>(col);
      item.Add(std::string(col == Side::kModelOne ? " " : "; ") + SideName(col) + " ")
          .Verdict(g.verdict[k]);
      std::string why = g.verdict[k] == "not applicable" ? NotApplicable(g.claim, col) : g.where[k];
      if (!why.empty()) item.Add(" (").Quiet(why).Add(")");
    }
    list.items.push_back(item.Add("."));
  }
  return list;
}

// Which of model 1, model 2 and the experiment the figure's experiments give, each id linked, and
// why a column is absent.
Text FigureColumns(const std::vector<const Entry*>& group, const std::vector<Entry>& entries,
                   const PaperFigure& figure) {
  std::vector<const Entry*> cols[3];  // by Side; model 1's holds the approximate model too
  for (const Entry* e : group)
    if (!e->Composite()) cols[static_cast<int>(SideOf(*e, entries))].push_back(e);
  const char* absent[] = {nullptr, figure.model_two_absent, figure.experiment_absent};
  Text t = Text().Bold("Columns:");
  for (const Side col : kSides) {
    const int c = static_cast<int>(col);
    t.Add(std::string(c == 0 ? " " : "; ") + SideName(col) + " ");
    if (!cols[c].empty()) {
      for (std::size_t k = 0; k < cols[c].size(); ++k) {
        if (k > 0) t.Add(", ");
        t.Link("#" + cols[c][k]->id, cols[c][k]->id);
      }
      if (absent[c] != nullptr) t.Add(" (" + std::string(absent[c]) + ")");
    } else {
      t.Quiet(absent[c] != nullptr ? absent[c] : "not computed");
    }
  }
  return t.Add(".");
}

void AddFigureSection(const std::vector<Entry>& entries, const PaperFigure& figure,
                      const fs::path& out_dir, Document* doc) {
  const std::string n = std::to_string(figure.number);
  doc->Add(Heading{.title = Text("Fig " + n + ": ").Append(Scripted(figure.what)),
                   .id = "fig-" + n,
                   .short_title = "Fig " + n});
  const auto group = FigureGroup(entries, figure.number);
  if (group.empty()) {
    doc->Add(Box{.kind = BoxKind::kMissing, .text = "No experiment reproduces this figure."});
    return;
  }
  doc->Add(Paragraph{.text = FigureColumns(group, entries, figure), .style = "small"});
  const std::vector<GroupClaim> claims = GroupClaims(group, entries);
  if (!claims.empty()) {
    doc->Add(
        Paragraph{.text = Text()
                              .Bold("The paper claims")
                              .Add(" (" + Cite("§5") + "; verdicts of this figure's experiments):"),
                  .style = "small"},
        Media::kHtml);
    doc->Add(FigureClaims(claims));
  }
  Group grid{.kind = GroupKind::kGrid};
  for (const Entry* e : group) {
    if (e->panel.empty())
      doc->Add(EntryCard(*e, out_dir));
    else
      grid.Add(EntryCard(*e, out_dir));
  }
  if (grid.blocks.empty()) return;
  Group panels{.kind = GroupKind::kDetails,
               .summary = "panels, companions and the runs behind them (" +
                          std::to_string(grid.blocks.size()) + ")",
               .open = group.size() == grid.blocks.size()};
  panels.Add(std::move(grid));
  doc->Add(std::move(panels));
}

// The experiments on periodic orbits: the two orbit kinds, and the brute-force diagrams their
// continuations are drawn over (`over`).
bool IsOrbitEntry(const Entry& e, const std::set<std::string>& overs) {
  const Structure k = e.role.structure;
  const bool attractor_map = k == Structure::kAttractorMap && e.ok() &&
                             SummaryOf<PeriodMapSummary>(e.r).attractor_map.has_value();
  return e.figure == 0 && (k == Structure::kContinuation || k == Structure::kOrbit ||
                           k == Structure::kCurves || attractor_map || overs.count(e.id) > 0);
}

std::set<std::string> OrbitOvers(const std::vector<Entry>& entries) {
  std::set<std::string> overs;
  for (const Entry& e : entries)
    if (e.ok() && e.role.structure == Structure::kContinuation) {
      const std::string o = SummaryOf<ContinuationSummary>(e.r).over.value_or("");
      if (!o.empty()) overs.insert(o);
    }
  return overs;
}

// Every period doubling of the continuations against the brute-force diagram's n → 2n change.
Table DoublingTable(const std::vector<const Entry*>& runs) {
  Table t{.columns = {{.header = "experiment", .width = 0.22},
                      {.header = "branch", .width = 0.2},
                      {.header = "period n → 2n", .width = 0.12},
                      {.header = "continuation", .width = 0.12},
                      {.header = "brute force", .width = 0.12},
                      {.header = "difference", .width = 0.12},
                      {.header = "sweep step", .width = 0.1}},
          .size_pt = 7.0};
  for (const Entry* e : runs) {
    const ContinuationSummary sm = SummaryOf<ContinuationSummary>(e->r);
    const json& cascade = sm.cascade;
    for (const json& c : sm.period_doubling_check.value_or(json::array())) {
      const int b = c.value("branch", 0);
      const int n = c.value("period", 0);
      std::string branch = "started from";
      if (b > 0 && std::size_t(b - 1) < cascade.size())
        branch =
            "switched at " + JsonNum(cascade[std::size_t(b - 1)].value("at", json(nullptr)), 6);
      Text diff = Text(JsonNum(c.value("difference", json(nullptr)), 2));
      if (c.contains("within_step") && !c["within_step"].get<bool>()) diff.Add(" (over a step)");
      t.rows.push_back(
          {.cells = {{.text = Text().Link("#" + e->id, e->id)},
                     {.text = "period " + std::to_string(n) + ", " + branch},
                     {.text = std::to_string(n) + " → " + std::to_string(2 * n)},
                     {.text = JsonNum(c.value("continuation", json(nullptr)), 6)},
                     {.text = c.contains("brute_force")
                                  ? JsonNum(c["brute_force"], 6) + " (" +
                                        c.value("brute_force_branch", std::string()) + ")"
                                  : std::string("none of that period")},
                     {.text = diff},
                     {.text = JsonNum(c.value("sweep_step", json(nullptr)), 3)}}});
    }
  }
  return t;
}

// The orbits found from close returns, per period: counted, unstable, the range of max |μ|.
Table UpoTable(const std::vector<const Entry*>& runs) {
  Table t{.columns = {{.header = "experiment", .width = 0.26},
                      {.header = "period", .width = 0.1},
                      {.header = "close returns shot", .width = 0.16},
                      {.header = "orbits (unstable)", .width = 0.16},
                      {.header = "max |μ|, from – to", .width = 0.18},
                      {.header = "largest residual", .width = 0.14}},
          .size_pt = 7.0};
  for (const Entry* e : runs) {
    const PeriodicOrbitSummary sm = SummaryOf<PeriodicOrbitSummary>(e->r);
    for (const json& p : sm.per_period) {
      const json range = p.value("max_abs_multiplier_range", json::array());
      const bool any = p.value("orbits", 0) > 0 && range.size() == 2;
      t.rows.push_back(
          {.cells = {{.text = Text().Link("#" + e->id, e->id)},
                     {.text = std::to_string(p.value("period", 0))},
                     {.text = std::to_string(p.value("guesses", 0))},
                     {.text = std::to_string(p.value("orbits", 0)) + " (" +
                              std::to_string(p.value("unstable", 0)) + ")"},
                     {.text = any ? JsonNum(range[0], 3) + " – " + JsonNum(range[1], 3) : "–"},
                     {.text = any ? JsonNum(p.value("max_residual", json(nullptr)), 2) : "–"}}});
    }
  }
  return t;
}

// The curves of folds and period doublings over (Im, f), per experiment and curve: where each
// lies, how it ends, and how it sits on the period map beneath it.
Table CurveTable(const std::vector<const Entry*>& runs) {
  Table t{.columns = {{.header = "experiment", .width = 0.2},
                      {.header = "curve", .width = 0.2},
                      {.header = "f (Hz)", .width = 0.14},
                      {.header = "Im (A)", .width = 0.14},
                      {.header = "ends", .width = 0.2},
                      {.header = "separates classes", .width = 0.12}},
          .size_pt = 7.0};
  const auto range = [](const json& r) {
    return r.is_array() && r.size() == 2 ? JsonNum(r[0], 3) + " – " + JsonNum(r[1], 3)
                                         : std::string("–");
  };
  for (const Entry* e : runs) {
    const BifurcationCurvesSummary sm = SummaryOf<BifurcationCurvesSummary>(e->r);
    const json per = sm.map_comparison.value_or(json::object()).value("per_curve", json::array());
    std::size_t k = 0;
    for (const json& c : sm.curves) {
      const json ends = c.value("ends", json::array());
      std::string end = ends.size() == 2
                            ? ends[0].get<std::string>() + "; " + ends[1].get<std::string>()
                            : c.value("message", std::string());
      std::string share = "–";
      if (k < per.size() && per[k].value("samples", 0) > 0)
        share = JsonNum(per[k].value("separating_share", json(nullptr)), 2);
      t.rows.push_back({.cells = {{.text = Text().Link("#" + e->id, e->id)},
                                  {.text = c.value("name", std::string()) + ", period " +
                                           std::to_string(c.value("period", 0))},
                                  {.text = range(c.value("frequency_range", json()))},
                                  {.text = range(c.value("amplitude_range", json()))},
                                  {.text = end},
                                  {.text = share}}});
      ++k;
    }
  }
  return t;
}

// The attractor maps: how many cells of class 11 after the fixed transient settle by the cap,
// and claims 5–7 read on the map after the fixed transient and on the attractor map.
Table AttractorTable(const std::vector<const Entry*>& runs) {
  Table t{.columns = {{.header = "experiment", .width = 0.2},
                      {.header = "cap (T)", .width = 0.08},
                      {.header = "class 11: fixed → attractor", .width = 0.2},
                      {.header = "settled late", .width = 0.14},
                      {.header = "claims, fixed transient", .width = 0.19},
                      {.header = "claims, attractor map", .width = 0.19}},
          .size_pt = 7.0};
  const auto verdicts = [](const json& list) {
    std::string out;
    for (const json& c : list) {
      if (!out.empty()) out += "; ";
      out += std::to_string(c.value("claim", 0)) + ": " + c.value("verdict", std::string());
    }
    return out;
  };
  for (const Entry* e : runs) {
    const json a = SummaryOf<PeriodMapSummary>(e->r).attractor_map.value_or(json::object());
    t.rows.push_back(
        {.cells = {{.text = Text().Link("#" + e->id, e->id)},
                   {.text = std::to_string(a.value("settle_cap_periods", 0))},
                   {.text = JsonNum(a.value("unclassified_share_fixed", json(nullptr)), 3) + " → " +
                            JsonNum(a.value("unclassified_share_attractor", json(nullptr)), 3)},
                   {.text = std::to_string(a.value("settled_late", 0)) + " of " +
                            std::to_string(a.value("candidates", 0))},
                   {.text = verdicts(a.value("claims_fixed_transient", json::array()))},
                   {.text = verdicts(a.value("claims_attractor_map", json::array()))}}});
  }
  return t;
}

// The bifurcation diagrams whose disagreeing values were checked by shooting: how many changed
// class, and claim 8 before and after.
Table ClassCheckTable(const std::vector<const Entry*>& runs) {
  Table t{.columns = {{.header = "experiment", .width = 0.16},
                      {.header = "class and λ₁ disagree (checked)", .width = 0.11},
                      {.header = "at rest, λ₁ > 0", .width = 0.07},
                      {.header = "stable orbit confirmed the class", .width = 0.11},
                      {.header = "11 → periodic", .width = 0.08},
                      {.header = "periodic and λ₁ < 0: stable orbit of the class", .width = 0.13},
                      {.header = "λ₁ agrees, before → after", .width = 0.12},
                      {.header = "consistent after", .width = 0.1},
                      {.header = "claim 8, before → after", .width = 0.12}},
          .size_pt = 7.0};
  for (const Entry* e : runs) {
    const BifurcationSummary sm = SummaryOf<BifurcationSummary>(e->r);
    const json c = sm.class_checks.value_or(json::object());
    const json outcomes = c.value("outcomes", json::object());
    const json robust = c.value("robust_periodic", json(nullptr));
    const int compared = static_cast<int>(sm.lyapunov_compared);
    const auto share = [compared](int n) {
      return compared > 0 ? JsonNum(json(double(n) / compared), 3) : std::string("–");
    };
    std::string before = "–", after = "–";
    for (const json& cl : e->r.value("claims", json::array()))
      if (cl.value("claim", 0) == 8) before = cl.value("verdict", std::string("–"));
    if (c.contains("claim_8_after") && c["claim_8_after"].is_object())
      after = c["claim_8_after"].value("verdict", std::string("–"));
    t.rows.push_back(
        {.cells = {
             {.text = Text().Link("#" + e->id, e->id)},
             {.text = std::to_string(c.value("disagreeing", 0)) + " (" +
                      std::to_string(c.value("checked", 0)) + ")"},
             {.text = std::to_string(c.value("at_rest_on_an_unstable_equilibrium", 0))},
             {.text = std::to_string(outcomes.value("confirmed", 0))},
             {.text = std::to_string(outcomes.value("settles on a stable orbit", 0))},
             {.text = robust.is_object() ? std::to_string(robust.value("stable_orbit", 0)) +
                                               " of " + std::to_string(robust.value("shot", 0))
                                         : std::string("–")},
             {.text = share(static_cast<int>(sm.lyapunov_agrees_with_period)) + " → " +
                      share(c.value("lyapunov_agrees_with_period_after", 0))},
             {.text = share(c.value("consistent_after", 0))},
             {.text = before + " → " + after}}});
  }
  return t;
}

// The experiments of the section "Beyond the paper: the bifurcation structure", by their part.
struct StructureEntries {
  std::vector<const Entry*> all, continuations, upos, curves, attractors, checked;
};

StructureEntries GatherStructure(const std::vector<Entry>& entries) {
  const std::set<std::string> overs = OrbitOvers(entries);
  StructureEntries s;
  for (const Entry& e : entries) {
    if (e.ok() && e.role.structure == Structure::kClassChecks &&
        SummaryOf<BifurcationSummary>(e.r).class_checks.has_value())
      s.checked.push_back(&e);
    if (!IsOrbitEntry(e, overs)) continue;
    s.all.push_back(&e);
    if (!e.ok()) continue;
    if (e.role.structure == Structure::kContinuation) s.continuations.push_back(&e);
    if (e.role.structure == Structure::kCurves) s.curves.push_back(&e);
    if (e.role.structure == Structure::kAttractorMap) s.attractors.push_back(&e);
    if (e.role.structure == Structure::kOrbit &&
        SummaryOf<PeriodicOrbitSummary>(e.r).search == "close_returns")
      s.upos.push_back(&e);
  }
  return s;
}

void AddDoublings(const std::vector<const Entry*>& continuations, Document* doc) {
  bool any_pd = false;
  std::int64_t compared = 0, within = 0;
  for (const Entry* e : continuations) {
    const ContinuationSummary sm = SummaryOf<ContinuationSummary>(e->r);
    any_pd |= !sm.period_doubling_check.value_or(json::array()).empty();
    compared += sm.doublings_compared.value_or(0);
    within += sm.doublings_within_step.value_or(0);
  }
  if (!any_pd) return;
  doc->Add(
      Paragraph{.text = Text()
                            .Bold("Period doublings against the brute force")
                            .Add(": " + std::to_string(within) + " of " + std::to_string(compared) +
                                 " doublings found by continuation lie within one sweep "
                                 "step of the nearest n → 2n change of the diagram's "
                                 "period codes (same n)."),
                .style = "small"});
  doc->Add(DoublingTable(continuations));
}

void AddSimulationChecks(const std::vector<const Entry*>& continuations, Document* doc) {
  for (const Entry* e : continuations) {
    const ContinuationSummary sm = SummaryOf<ContinuationSummary>(e->r);
    if (!sm.simulation_check.has_value() || !sm.simulation_check->is_object()) continue;
    const json& c = *sm.simulation_check;
    doc->Add(Paragraph{
        .text = Text()
                    .Bold("Simulations on the continued branch")
                    .Add(" (")
                    .Link("#" + e->id, e->id)
                    .Add("): " + std::to_string(c.value("on_branch", 0)) + " of " +
                         std::to_string(c.value("compared", 0)) + " simulated θm of " +
                         sm.over.value_or("") +
                         " at an Im where the branch has a stable stretch lie on it (within " +
                         JsonNum(c.value("tolerance_rad", json(nullptr)), 2) +
                         " rad; the largest difference of those " +
                         JsonNum(c.value("largest_difference_on_branch_rad", json(nullptr)), 2) +
                         " rad); the others settled on another response."),
        .style = "small"});
  }
}

void AddUnstableOrbits(const std::vector<const Entry*>& upos, Document* doc) {
  if (upos.empty()) return;
  doc->Add(Paragraph{
      .text = Text()
                  .Bold("Unstable periodic orbits inside the chaos")
                  .Add(": every orbit of period 1–6 that Newton shooting finds from the close "
                       "returns of one long chaotic trajectory, counted once up to a cyclic "
                       "shift of its strobe points, when its residual is below the absolute "
                       "bound (max_residual). With multiple shooting (nodes_per_period) the "
                       "residual is the largest mismatch of a segment's end and the next "
                       "node, so orbits whose |μ| reaches 1e8 converge; single shooting's "
                       "‖Pⁿ(x) − x‖ carries the integration error times ‖M‖ and stops near "
                       "|μ| = 1e3. The paper's closing section names chaos "
                       "control as future work: these are the orbits such control would "
                       "stabilise."),
      .style = "small"});
  doc->Add(UpoTable(upos));
}

void AddCurves(const std::vector<const Entry*>& curves, Document* doc) {
  if (curves.empty()) return;
  Text t = Text()
               .Bold("Curves of folds and period doublings over the period maps")
               .Add(
                   ": each located fold and period doubling of a seed orbit's branch in f is "
                   "followed in (Im, f) by two-parameter continuation of "
                   "(Pⁿ(x) − x, det(M ∓ I)) = 0. A curve separates classes where the map's "
                   "cells 1.5 cells to either side of it differ.");
  for (const Entry* e : curves) {
    const json mc =
        SummaryOf<BifurcationCurvesSummary>(e->r).map_comparison.value_or(json::object());
    if (mc.empty()) continue;
    t.Add(" " + e->id + ": " + std::to_string(mc.value("boundaries_near_a_curve", 0)) + " of " +
          std::to_string(mc.value("boundaries_with_periodic_side", 0)) +
          " class boundaries with a periodic side lie within 2 cells of a curve (" +
          std::to_string(mc.value("periodic_periodic_near_a_curve", 0)) + " of " +
          std::to_string(mc.value("periodic_periodic_boundaries", 0)) +
          " between two periodic classes); the others are not explained by the curves "
          "followed.");
  }
  doc->Add(Paragraph{.text = t, .style = "small"});
  doc->Add(CurveTable(curves));
}

void AddAttractorMaps(const std::vector<const Entry*>& attractors, Document* doc) {
  if (attractors.empty()) return;
  doc->Add(Paragraph{
      .text = Text()
                  .Bold("Attractor maps")
                  .Add(": the paper's maps classify after a fixed transient, so a long chaotic "
                       "transient counts as chaos. Beside each map below, every cell still of "
                       "class 11 (more than 10 or chaotic) goes on from the same initial state up "
                       "to the cap (the early exit stops it once its strobe repeats) and is "
                       "classified again; claims 5–7 are read on both maps."),
      .style = "small"});
  doc->Add(AttractorTable(attractors));
}

void AddClassChecks(const std::vector<const Entry*>& checked, Document* doc) {
  if (checked.empty()) return;
  doc->Add(Paragraph{
      .text = Text()
                  .Bold("Classes checked by shooting")
                  .Add(": on the bifurcation diagrams, every value whose period class and λ₁ "
                       "disagree (a periodic class with λ₁ ≥ 0.02 s⁻¹, or class 11 with λ₁ ≤ "
                       "−0.02 s⁻¹) is shot from its last strobe point. A stable orbit of the "
                       "class confirms it (λ₁ over the short accumulation was wrong); class 11 "
                       "takes the period of a stable orbit found from the close returns there (a "
                       "transient still contracting); an unstable orbit turns a periodic class "
                       "into 11. A value at rest with λ₁ > 0 sits on an unstable equilibrium "
                       "(θ = 0 in phase, exactly, by symmetry): no orbit to shoot, counted "
                       "apart. Claim 8 is read again on the classes after the check. The "
                       "values whose periodic class λ₁ confirms (λ₁ ≤ −0.02 s⁻¹) are shot too: "
                       "each should have a stable orbit of its period there."),
      .style = "small"});
  doc->Add(ClassCheckTable(checked));
}

void AddBifurcationStructure(const std::vector<Entry>& entries, const fs::path& out_dir,
                             Document* doc) {
  const StructureEntries s = GatherStructure(entries);
  if (s.all.empty() && s.checked.empty()) return;
  doc->Add(Heading{.title = "Beyond the paper: the bifurcation structure",
                   .id = "bifurcation-structure",
                   .short_title = "Bifurcation structure"});
  doc->Add(Paragraph{
      .text = "The paper reads its diagrams by brute force: integrate, strobe, count. Here the "
              "periodic orbits are computed as roots of Pⁿ(x) − x (Newton shooting, the monodromy "
              "from the variational equations), stable and unstable alike, with their Floquet "
              "multipliers; continued in one parameter by pseudo-arclength with folds, period "
              "doublings (PD) and Neimark–Sacker points located by their test functions; switched "
              "at each period doubling onto the period-2n branch (predictor along the eigenvector "
              "of the multiplier −1), so that a cascade is followed; and found inside the chaos "
              "from the close returns of a long chaotic trajectory.",
      .style = "small"});
  AddDoublings(s.continuations, doc);
  AddSimulationChecks(s.continuations, doc);
  AddUnstableOrbits(s.upos, doc);
  AddCurves(s.curves, doc);
  AddAttractorMaps(s.attractors, doc);
  AddClassChecks(s.checked, doc);
  Group grid{.kind = GroupKind::kGrid};
  for (const Entry* e : s.all) grid.Add(EntryCard(*e, out_dir));
  doc->Add(std::move(grid));
}

void AddBeyond(const std::vector<Entry>& entries, const fs::path& out_dir, Document* doc) {
  doc->Add(Heading{.title = "Beyond the paper", .id = "beyond"});
  doc->Add(Paragraph{.text = "The virtual rig's runs, the fits to them and the 3-D views of the "
                             "motion.",
                     .style = "small muted"},
           Media::kHtml);
  Group grid{.kind = GroupKind::kGrid};
  const std::set<std::string> overs = OrbitOvers(entries);
  for (const Entry& e : entries)
    if (e.figure == 0 && !IsOrbitEntry(e, overs)) grid.Add(EntryCard(e, out_dir));
  doc->Add(std::move(grid));
}

// The software and machine of every result, each distinct line once (the page's list).
List SoftwareList(const std::vector<Entry>& entries) {
  std::set<std::string> software;
  for (const Entry& e : entries) {
    if (e.r.is_null()) continue;
    const json p = e.r.value("provenance", json::object());
    const auto v = [&p](const char* key, const char* absent) {
      return p.value(key, std::string(absent));
    };
    software.insert("magpend " + v("magpend_version", "?") + " (" + v("git_revision", "?") +
                    "), SUNDIALS " + v("sundials_version", "?") + ", Ceres " +
                    v("ceres_version", "?") + ", Eigen " + v("eigen_version", "?") + ", " +
                    v("cairo_pango", "Cairo/Pango ?") + ", GCC " + v("compiler", "?") + "; host " +
                    v("host", "?"));
  }
  List list{.style = "small"};
  for (const std::string& s : software) list.items.emplace_back(s);
  return list;
}

Table RunTable(const std::vector<Entry>& entries) {
  Table t{.columns = {{.header = "experiment", .width = 0.2},
                      {.header = "spec", .width = 0.3},
                      {.header = "spec SHA-256", .width = 0.22},
                      {.header = "profile", .media = Media::kHtml},
                      {.header = "run time (s)", .width = 0.1},
                      {.header = "status", .width = 0.18}},
          .size_pt = 7.0};
  for (const Entry& e : entries) {
    const json p = e.r.is_null() ? json::object() : e.r.value("provenance", json::object());
    t.rows.push_back(
        {.cells = {{.text = Text().Link("#" + e.id, e.id)},
                   {.text = Text().Code(p.value("spec_file", ""))},
                   {.text = Text().Code(Sha256Hex(p.value("spec_text", "")).substr(0, 16) + "…")},
                   {.text = e.r.is_null() ? "" : e.r.value("profile", "full")},
                   {.text = JsonNum(p.value("run_time_s", json(nullptr)), 3)},
                   {.text = e.ok() ? Text("ok") : Text().Alert(e.problem)}}});
  }
  return t;
}

void AddProvenance(const std::vector<Entry>& entries, Document* doc) {
  doc->Add(Heading{.title = "Provenance", .id = "provenance"});
  doc->Add(Paragraph{.text = Text().Bold("Software and machine").Add(":"), .style = "small"},
           Media::kHtml);
  doc->Add(SoftwareList(entries), Media::kHtml);
  doc->Add(RunTable(entries));
  if (entries.empty() || entries.front().r.is_null()) return;
  const json p = entries.front().r.value("provenance", json::object());
  doc->Add(
      Paragraph{.text = "Software: magpend " + p.value("git_revision", "") + ", SUNDIALS " +
                        p.value("sundials_version", "") + ", Ceres " +
                        p.value("ceres_version", "") + ", Eigen " + p.value("eigen_version", "") +
                        ", " + p.value("cairo_pango", "") + "; host " + p.value("host", "") + ".",
                .style = "small"},
      Media::kPdf);
}

}  // namespace

Document BuildReport(const std::vector<Entry>& entries, const Claims& claims,
                     const std::string& profile, const fs::path& out_dir) {
  Document doc;
  AddFrontMatter(profile, &doc);
  AddAbstract(entries, claims, &doc);
  doc.Add(Contents{.title = "Contents"});
  AddClaimsChecklist(claims, &doc);
  AddParameters(entries, &doc);
  for (const PaperFigure& f : PaperFigures()) AddFigureSection(entries, f, out_dir, &doc);
  AddBifurcationStructure(entries, out_dir, &doc);
  AddBeyond(entries, out_dir, &doc);
  AddProvenance(entries, &doc);
  return doc;
}

}  // namespace magpend::report
