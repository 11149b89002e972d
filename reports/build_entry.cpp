// One experiment's card of the report (build_report.hpp).
#include <exception>

#include <nlohmann/json.hpp>

#include "core/analysis/summaries/stepped_sine.hpp"
#include "core/analysis/summaries/summary_of.hpp"
#include "renderers/figures/figures.hpp"
#include "reports/build_report.hpp"
#include "reports/claim_text.hpp"
#include "reports/format.hpp"
#include "reports/sha256.hpp"

namespace magpend::report {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

Heading EntryHeading(const Entry& e) {
  Text title;
  if (e.figure > 0) title.Add("Fig " + e.r.value("paper_figure", "") + ": ");
  title.Add(e.Title()).Badge(e.Label()).Badge(e.id);
  return Heading{.level = 3, .title = title};
}

// The picture and animation on the page; the vector figure in the PDF.
Figure EntryFigure(const Entry& e, const fs::path& out_dir) {
  const std::string base = "experiments/" + e.id + "/";
  const std::string png = FigureFile(e, ".png"), webp = FigureFile(e, ".webp");
  Figure f{.image = png.empty() ? "" : base + png,
           .alt = e.Title(),
           .animation = webp.empty() ? "" : base + webp,
           .animation_alt = "animation of " + e.id};
  const std::string caption = e.r.value("caption", "");
  if (!caption.empty()) f.caption.Bold("Paper's caption:").Add(" " + caption);
  if (!e.ok()) return f;
  const RenderSpec render = figures::RenderFromJson(e.r.value("render", json::object()));
  if (render.enabled && !e.r.value("figures", json::array()).empty())
    f.vector = [out_dir, result = e.r] { return figures::FigureOfResult(out_dir, result); };
  return f;
}

// The claims this experiment computes: each verdict in words, then its numbers.
void AddEntryClaims(const json& claims, Group* card, Media media) {
  for (const auto& c : claims) {
    const int n = c.value("claim", 0);
    const std::string verdict = c.value("verdict", std::string("not computed"));
    const ClaimReading r = ReadClaim(n, verdict, c.value("evidence", json::object()));
    Text t;
    t.HtmlOnly(Text().Link("#claim-" + std::to_string(n), "Claim " + std::to_string(n), kBold));
    t.PdfOnly(Text().Bold("Claim " + std::to_string(n)));
    t.Add(" ").Verdict(verdict).Add(". " + r.sentence);
    card->Add(Paragraph{.text = t, .style = "small"}, media);
    if (r.numbers.empty()) continue;
    Table numbers{
        .columns = {{.header = "quantity", .width = 0.5}, {.header = "value", .width = 0.25}},
        .size_pt = 7.0};
    for (const auto& [quantity, value] : r.numbers)
      numbers.rows.push_back({.cells = {{.text = quantity}, {.text = value}}});
    card->Add(std::move(numbers), media);
  }
}

// A basin map's structure in words (core/analysis/basin_structure.hpp): its entropies against the
// log 2 criterion, the uncertainty exponent and dimension of its boundary, the Wada test, read at
// the grid's resolution. With constant currents the phase plane is two-dimensional: a boundary
// is a saddle's stable manifold, a smooth curve, and what reads as fractal is its winding finer
// than a cell.
Text BasinStructureText(const json& b) {
  Text t = Text().Bold("Basin boundaries:").Add(" ");
  if (!b.value("ok", false))
    return t.Add("not computed: " + b.value("message", std::string()) + ".");
  const bool log2 = b.value("fractal_by_log2", false);
  const std::string box = std::to_string(b.value("box_cells", 0));
  std::string s = "basin entropy " + Num(b.value("entropy", 0.0), 3) + ", boundary basin entropy " +
                  Num(b.value("boundary_entropy", 0.0), 3) + " nats in boxes of " + box + " × " +
                  box + " cells, " +
                  (log2 ? "above ln 2 = 0.693, which the log 2 criterion reads as fractal"
                        : "below ln 2 = 0.693, where that criterion cannot tell");
  bool finer = log2;
  const json& ci = b.value("alpha_ci95", json());
  if (b.value("alpha", json()).is_number() && ci.is_array() && ci.size() == 2) {
    const double lo = 2.0 - ci[1].get<double>(), hi = 2.0 - ci[0].get<double>();
    finer = finer || lo > 1.05;
    s += "; the uncertainty exponent α = " + Num(b["alpha"].get<double>(), 2) + " [" +
         Num(ci[0].get<double>(), 2) + ", " + Num(ci[1].get<double>(), 2) +
         "] gives the boundary a dimension of " + Num(b.value("dimension", 0.0), 3) + " [" +
         Num(lo, 3) + ", " + Num(hi, 3) + "] at this resolution";
  }
  if (const json& f = b.value("uncertain_shares", json()); f.is_array() && !f.empty())
    s += "; " + Percent(f[0].get<double>()) + " of the cells lie within one cell of another basin";
  const int basins = b.value("basins", 0);
  s += basins < 3 ? "; with " + std::to_string(basins) + " basins there is no Wada test"
       : b.value("wada", false)
           ? "; Wada: every boundary cell touches all " + std::to_string(basins) + " basins"
           : "; not Wada: one basin's boundary against the others strays up to " +
                 Num(b.value("wada_distance_cells", 0.0), 3) + " cells from the whole boundary";
  s += finer ? ". With constant currents the boundaries are the saddles' stable manifolds, smooth "
               "curves; these wind more finely than the grid's cells, so at this resolution a "
               "small error in the initial state decides the final one."
             : ". The boundary is smooth at this resolution.";
  return t.Add(s);
}

// Numbers of agreement with the experiment (Figs 17–21).
Table Agreement(const json& agreement) {
  Table t{
      .columns = {{.header = "model", .width = 0.22},
                  {.header = "parameters", .width = 0.2},
                  {.header = Text().HtmlOnly("period ").Add("classes agree"), .width = 0.18},
                  {.header = Text().HtmlOnly("dominant ").Add("frequencies agree"), .width = 0.2},
                  {.header = Text().HtmlOnly("mean ").Add("portrait distance (rad)"), .width = 0.2},
                  {.header = "attractors (experiment / model)", .media = Media::kHtml}}};
  for (const auto& m : agreement.value("models", json::array())) {
    const std::string id = m.value("id", ""), states = std::to_string(m.value("initial_states", 0));
    const json da = m.value("distinct_attractors", json::object());
    t.rows.push_back(
        {.cells = {
             {.text = Text().Link("#" + id, id).HtmlOnly(" (" + m.value("model", "") + ")")},
             {.text = m.value("parameters", "")},
             {.text = std::to_string(m.value("period_codes_agree", 0)) + " of " + states},
             {.text = std::to_string(m.value("dominant_frequencies_agree", 0)) + " of " + states},
             {.text = JsonNum(m.value("mean_portrait_distance_rad", json(nullptr)), 3)},
             {.text = JsonNum(da.value("experiment", json(nullptr))) + " / " +
                      JsonNum(da.value("model", json(nullptr)))}}});
  }
  return t;
}

// Numbers of agreement of the models with a ramp (Fig 2's experiment) or with free decays (Fig
// 3's).
Table QuasiStaticAgreement(const json& agreement, bool ramp) {
  Table t;
  if (ramp)
    t.columns = {{.header = "model", .width = 0.25},
                 {.header = "RMS θ difference (rad)", .width = 0.2},
                 {.header = "largest (rad)", .width = 0.15},
                 {.header = "fold currents: experiment / model (A)", .width = 0.4}};
  else
    t.columns = {{.header = "model", .width = 0.25},
                 {.header = "decays compared", .width = 0.15},
                 {.header = "RMS Re λ difference (1/s)", .width = 0.2},
                 {.header = "RMS relative frequency difference", .width = 0.2},
                 {.header = "largest", .width = 0.2}};
  for (const auto& m : agreement.value("models", json::array())) {
    const std::string id = m.value("id", "");
    Text name = Text().Link("#" + id, id).Add(" (" + m.value("model", "") + ")");
    if (ramp) {
      std::string folds;
      for (const auto& f : m.value("folds", json::array())) {
        if (!folds.empty()) folds += "; ";
        folds += f.value("direction", "") + " " +
                 JsonNum(f.value("experiment_a", json(nullptr)), 3) + " / " +
                 (f["model_a"].is_null() ? std::string("none") : JsonNum(f["model_a"], 3));
      }
      t.rows.push_back({.cells = {{.text = name},
                                  {.text = JsonNum(m.value("rms_theta_rad", json(nullptr)), 3)},
                                  {.text = JsonNum(m.value("max_abs_theta_rad", json(nullptr)), 3)},
                                  {.text = folds.empty() ? std::string("no jump") : folds}}});
    } else {
      t.rows.push_back(
          {.cells = {
               {.text = name},
               {.text = std::to_string(m.value("compared_decays", 0))},
               {.text = JsonNum(m.value("rms_re_difference_per_s", json(nullptr)), 3)},
               {.text = JsonNum(m.value("rms_relative_frequency_difference", json(nullptr)), 3)},
               {.text = JsonNum(m.value("max_relative_frequency_difference", json(nullptr)), 3)}}});
    }
  }
  return t;
}

// "0.5–1.2, 3.4 Hz": a sweep's value ranges.
std::string RangesText(const json& ranges, const std::string& unit) {
  std::string out;
  for (const auto& r : ranges) {
    if (!out.empty()) out += ", ";
    const double lo = r.at(0).get<double>(), hi = r.at(1).get<double>();
    out += lo == hi ? JsonNum(r.at(0), 3) : JsonNum(r.at(0), 3) + "–" + JsonNum(r.at(1), 3);
  }
  return out.empty() ? "none" : out + " " + unit;
}

// A stepped sine (Figs 8 and 13's experiment): each model simulated through the protocol against
// the experiment, and where each source's rising and falling sweeps differ (hysteresis).
Table SteppedSineAgreement(const json& agreement, const std::string& unit) {
  Table t{.columns = {{.header = "source", .width = 0.24},
                      {.header = "visits of the same class", .width = 0.16},
                      {.header = "RMS half-range difference (rad)", .width = 0.16},
                      {.header = "RMS θm difference (rad)", .width = 0.14},
                      {.header = "hysteresis: rising ≠ falling at", .width = 0.3}}};
  const json& h = agreement.value("hysteresis", json::object());
  if (h.contains("experiment"))
    t.rows.push_back(
        {.cells = {{.text = "experiment"},
                   {.text = "—"},
                   {.text = "—"},
                   {.text = "—"},
                   {.text = RangesText(h["experiment"].value("ranges", json::array()), unit)}}});
  for (const auto& m : agreement.value("models", json::array())) {
    const std::string label = m.value("model", "");
    t.rows.push_back(
        {.cells = {{.text = label},
                   {.text = std::to_string(m.value("same_class", 0)) + " of " +
                            std::to_string(m.value("compared_visits", 0))},
                   {.text = JsonNum(m.value("rms_half_range_difference_rad", json(nullptr)), 3)},
                   {.text = JsonNum(m.value("rms_theta_m_difference_rad", json(nullptr)), 3)},
                   {.text = RangesText(m.value("hysteresis_ranges", json::array()), unit)}}});
  }
  for (const auto& b : agreement.value("balances", json::array())) {
    const std::string id = b.value("id", "");
    t.rows.push_back(
        {.cells = {{.text = Text().Link("#" + id, id).Add(" (balance, nearest stable root)")},
                   {.text = std::to_string(b.value("within_10_percent", 0)) + " of " +
                            std::to_string(b.value("compared_visits", 0)) + " within 10 %"},
                   {.text = "—"},
                   {.text = JsonNum(b.value("rms_theta_m_difference_rad", json(nullptr)), 3)},
                   {.text = "—"}}});
  }
  return t;
}

// The page's line of links under the experiment: its figure at full size, its data tables and
// result.json.
Paragraph DataLinks(const Entry& e) {
  const std::string base = "experiments/" + e.id + "/";
  Text links = Text().Bold("Data:").Add(" ");
  bool first = true;
  for (const std::string& f : ArtifactsOf(e)) {
    if (!first) links.Add(" · ");
    first = false;
    links.Link(base + f, f);
  }
  return Paragraph{.text = links, .style = "small"};
}

// The page's folded account of how the experiment ran.
Group Provenance(const Entry& e) {
  const json prov = e.r.value("provenance", json::object());
  Text how = Text("spec ").Code(prov.value("spec_file", ""));
  how.Add(", SHA-256 ").Code(Sha256Hex(prov.value("spec_text", "")));
  how.Add("; profile " + e.r.value("profile", "full") + "; run time " +
          JsonNum(prov.value("run_time_s", json(nullptr)), 3) + " s on " + prov.value("host", "") +
          "; magpend " + prov.value("git_revision", ""));
  if (e.r.contains("solver")) how.Add("; solver ").Code(e.r["solver"].dump());
  if (prov.contains("opengl")) how.Add("; OpenGL " + prov.value("opengl", ""));
  Group g{.kind = GroupKind::kDetails, .summary = "how it ran"};
  g.Add(Paragraph{.text = how, .style = "small"});
  return g;
}

}  // namespace

Group EntryCard(const Entry& e, const fs::path& out_dir) {
  Group card{.kind = GroupKind::kCard, .id = e.id};
  card.Add(EntryHeading(e));
  if (!e.ok()) card.Add(Box{.text = Text().Bold("Not computed.").Add(" " + e.problem)});
  if (e.r.is_null()) return card;
  // The PDF shows a failed experiment as its box only; the page shows what the result has.
  const Media rest = e.ok() ? Media::kBoth : Media::kHtml;
  if (FigureFile(e, ".png").empty() && e.ok() && e.r.value("figures", json::array()).empty())
    card.Add(
        Paragraph{.text = "(no figure: this experiment writes data only)", .style = "muted small"},
        Media::kHtml);
  card.Add(EntryFigure(e, out_dir), rest);
  card.Add(DataLinks(e), Media::kHtml);
  // The figure lint's findings (renderers/plot/lint.hpp), written by the run that drew it.
  const json lint = e.r.value("figure_lint", json::array());
  if (!lint.empty()) {
    card.Add(Paragraph{.text = Text()
                                   .Bold("Figure lint:")
                                   .Add(" " + std::to_string(lint.size()) + " finding" +
                                        (lint.size() == 1 ? "" : "s")),
                       .style = "small"},
             rest);
    List l{.style = "small"};
    for (const json& f : lint)
      l.items.push_back(
          Text().Code(f.value("rule", "")).Add(std::string(" ").append(f.value("message", ""))));
    card.Add(std::move(l), rest);
  }
  const std::string note = e.r.value("note", "");
  if (!note.empty())
    card.Add(Paragraph{.text = Text().Bold("Reading taken:").Add(" " + note), .style = "small"},
             rest);
  const json claims = e.r.value("claims", json::array());
  AddEntryClaims(claims, &card, rest);
  if (const json& a = e.r.value("analysis", json::object());
      a.contains("summary") && a["summary"].contains("basin_structure"))
    card.Add(
        Paragraph{.text = BasinStructureText(a["summary"]["basin_structure"]), .style = "small"},
        rest);
  if (e.r.contains("agreement")) {
    const json& a = e.r["agreement"];
    card.Add(Paragraph{.text = Text()
                                   .Bold("Agreement with the experiment")
                                   .Add(" (" + a.value("method", "") + ")"),
                       .style = "small"},
             Media::kHtml);
    switch (e.role.agreement) {
      case AgreementTable::kRamp:
      case AgreementTable::kTaps:
        card.Add(QuasiStaticAgreement(a, e.role.agreement == AgreementTable::kRamp), rest);
        break;
      case AgreementTable::kSteppedSine:
        card.Add(
            SteppedSineAgreement(
                a, SummaryOf<SteppedSineSummary>(e.r).parameter == "frequency_hz" ? "Hz" : "A"),
            rest);
        break;
      case AgreementTable::kGeneric:
        card.Add(Agreement(a), rest);
        break;
    }
  }
  card.Add(Provenance(e), Media::kHtml);
  return card;
}

}  // namespace magpend::report
