#include "pipeline/spec/spec.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <numbers>
#include <optional>
#include <sstream>

#include "core/io/atomic_file.hpp"
#include "core/io/format.hpp"
#include "core/io/utf8.hpp"
#include "pipeline/spec/read_options.hpp"
#include "pipeline/spec/yaml_reader.hpp"
#include "renderers/figures/render_spec.hpp"
#include "renderers/plot/markup.hpp"

namespace magpend {

using spec_detail::Diagnostics;
using spec_detail::kPi;
using spec_detail::MapReader;
using spec_detail::Range;
using spec_detail::ValidId;

std::string Diagnostic::ToString() const {
  // Appends instead of operator+ chains: GCC 12 gives a false -Wrestrict on "literal" + string&&.
  std::string s = file;
  if (line > 0) {
    s.append(":").append(std::to_string(line)).append(":").append(std::to_string(column));
  }
  s.append(": ");
  if (!key_path.empty()) s.append(key_path).append(": ");
  return s.append(message);
}

static std::string JoinDiagnostics(const std::vector<Diagnostic>& d) {
  std::string s;
  for (const auto& x : d) {
    if (!s.empty()) s += '\n';
    s += x.ToString();
  }
  return s;
}

SpecError::SpecError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(JoinDiagnostics(diagnostics)), diagnostics_(std::move(diagnostics)) {}

std::shared_ptr<const Drive> DriveSpec::Make() const {
  if (kind == Kind::kConstant) return std::make_shared<ConstantDrive>(constant);
  return std::make_shared<SineDrive>(amplitude_1_a, amplitude_2_a, frequency_hz, phase_rad);
}

std::string DidYouMean(const std::string& word, const std::vector<std::string>& candidates) {
  auto distance = [](const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
      std::size_t diag = row[0];
      row[0] = i;
      for (std::size_t j = 1; j <= b.size(); ++j) {
        const std::size_t up = row[j];
        const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                          std::tolower(static_cast<unsigned char>(b[j - 1]));
        row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (same ? 0 : 1)});
        diag = up;
      }
    }
    return row[b.size()];
  };
  std::string best;
  std::size_t best_d = static_cast<std::size_t>(-1);
  for (const auto& c : candidates) {
    const std::size_t d = distance(word, c);
    if (d < best_d) best_d = d, best = c;
  }
  // Close enough: a few edits, or the word is a prefix of the candidate ("alpha" → "alpha_rad").
  const std::size_t limit = std::max<std::size_t>(2, word.size() / 3);
  if (best_d <= limit) return best;
  for (const auto& c : candidates)
    if (word.size() >= 3 && c.rfind(word, 0) == 0) return c;
  return "";
}

namespace {

void ReadParameters(MapReader m, ExperimentSpec* s) {
  if (auto preset = m.TakeChoice("preset", {"paper"})) s->parameters = PaperParameters();
  const YAML::Node from = m.TakeNode("from_fit");
  if (from.IsDefined()) {
    std::vector<std::string> ids;
    if (from.IsScalar()) ids.push_back(from.Scalar());
    for (std::size_t k = 0; from.IsSequence() && k < from.size(); ++k)
      ids.push_back(from[k].IsScalar() ? from[k].Scalar() : "");
    if (ids.empty()) m.Error("from_fit", "expected a fit experiment's id or a list of them");
    for (std::size_t k = 0; k < ids.size(); ++k) {
      if (!ValidId(ids[k])) m.Error("from_fit", "'" + ids[k] + "' is not an experiment id");
      if (std::find(ids.begin(), ids.begin() + k, ids[k]) != ids.begin() + k)
        m.Error("from_fit", "'" + ids[k] + "' is listed twice");
    }
    s->parameters_from_fit = ids;
  }
  for (const ParameterField& f : ParameterFields()) {
    if (f.member == &PendulumParameters::sigma_nm_per_a) continue;
    if (auto v = m.TakeNumber(f.key, Range{f.min, f.max, f.min_exclusive})) {
      s->parameters.*(f.member) = *v;
      s->parameter_keys_set.emplace_back(f.key);
    }
  }
  // σ: a number, or "fit" (the default) to identify it from model 2 (docs/model.md §3.1).
  const YAML::Node sig = m.TakeNode("sigma_nm_per_a");
  if (sig.IsDefined()) {
    if (sig.IsScalar() && sig.Scalar() == "fit") {
      s->sigma_from_fit = true;
    } else if (auto v =
                   m.NumberFromNode(sig, m.path() + ".sigma_nm_per_a", Range{0, 1e300, true})) {
      s->parameters.sigma_nm_per_a = *v;
      s->sigma_from_fit = false;
      s->parameter_keys_set.emplace_back("sigma_nm_per_a");
    }
  }
  if (auto eps = m.TakeNumber("epsilon", Range{0, 1e300, true})) {
    s->parameters.epsilon_override = *eps;
    s->parameter_keys_set.emplace_back("epsilon");
  }
  if (auto r = m.TakeChoice("eta_reading", {"printed", "peak-matched"}))
    s->parameters.eta_reading = *r == "printed" ? EtaReading::kPrinted : EtaReading::kPeakMatched;
  m.Finish();
}

void ReadDrive(MapReader m, DriveSpec* d) {
  const auto kind = m.TakeChoice("kind", {"constant", "sine"});
  if (!m.Has("kind") && m.present())
    m.Error("kind", "required string is missing (constant or sine)");
  const Range current{-10.0, 10.0};
  if (kind && *kind == "sine") {
    d->kind = DriveSpec::Kind::kSine;
    d->amplitude_1_a = m.TakeNumber("amplitude_1_a", 0.0, current);
    d->amplitude_2_a = m.TakeNumber("amplitude_2_a", 0.0, current);
    d->frequency_hz = m.RequireNumber("frequency_hz", Range{0, 1e3, true}).value_or(1.0);
    d->phase_rad = m.TakeNumber("phase_rad", 0.0, Range{-2 * kPi, 2 * kPi});
  } else {
    d->kind = DriveSpec::Kind::kConstant;
    d->constant.i1_a = m.TakeNumber("current_1_a", 0.0, current);
    d->constant.i2_a = m.TakeNumber("current_2_a", 0.0, current);
  }
  m.Finish();
}

void ReadSolver(MapReader m, IntegratorOptions* o) {
  if (auto name = m.TakeChoice("method", {"cvode-adams", "cvode-bdf", "arkode-erk"}))
    ParseMethod(*name, &o->method);
  o->rtol = m.TakeNumber("rtol", o->rtol, Range{0, 1e-2, true});
  o->atol = m.TakeNumber("atol", o->atol, Range{0, 1, true});
  if (auto v = m.TakeInteger("max_steps", 1, 1000000000)) o->max_steps = *v;
  o->max_step = m.TakeNumber("max_step_s", o->max_step, Range{0, 1e6});
  if (auto v = m.TakeInteger("erk_order", 2, 8)) o->erk_order = static_cast<int>(*v);
  std::string why;
  if (!o->IsValid(&why)) m.Error("method", why);
  m.Finish();
}

// `analysis: {kind: ..., ...}`: the kind's drive need is checked, then the kind reads its keys.
AnalysisSpec ReadAnalysis(MapReader m, const ExperimentSpec& s) {
  const auto kind = m.TakeChoice("kind", AnalysisKindNames());
  if (!kind) {
    if (m.present() && !m.Has("kind")) m.Error("kind", "required analysis kind is missing");
    m.Finish();
    return EquilibriaAnalysis{};
  }
  const bool constant = s.drive.kind == DriveSpec::Kind::kConstant;
  const DriveNeed need = FindKind(*kind)->drive;
  if (need == DriveNeed::kConstant && !constant)
    m.Error("kind", "'" + *kind + "' needs a constant drive (drive.kind: constant)");
  if (need == DriveNeed::kSine && constant)
    m.Error("kind", "'" + *kind + "' needs a sinusoidal drive (drive.kind: sine)");
  AnalysisSpec out = ReadKind(*kind, m, s);
  m.Finish();
  return out;
}

// `figure`: one kind, or a list of kinds drawn as panels of one figure (the kind's first by
// default); an analysis kind without figures writes data only.
void ReadFigureKinds(MapReader& m, const std::string& analysis_kind, RenderSpec* r) {
  const std::vector<std::string> kinds = FigureKinds(analysis_kind);
  // `figure`: one kind, or a list of kinds drawn as panels of one figure.
  const YAML::Node node = m.TakeNode("figure");
  if (node.IsDefined() && kinds.empty()) {
    m.Error("figure", "analysis '" + analysis_kind + "' has no figure");
  } else if (node.IsDefined()) {
    std::vector<std::string> asked;
    if (node.IsSequence()) {
      for (const auto& x : node) asked.push_back(x.IsScalar() ? x.Scalar() : "?");
    } else if (node.IsScalar()) {
      asked.push_back(node.Scalar());
    }
    if (asked.empty()) m.Error("figure", "expected a figure kind or a list of them");
    for (std::size_t k = 0; k < asked.size(); ++k)
      if (std::find(asked.begin(), asked.begin() + k, asked[k]) != asked.begin() + k)
        m.Error("figure", "'" + asked[k] + "' is listed twice");
    for (const auto& f : asked) {
      if (std::find(kinds.begin(), kinds.end(), f) != kinds.end()) continue;
      std::string msg = "'" + f + "' is not a figure of analysis '" + analysis_kind + "'";
      const std::string hint = DidYouMean(f, kinds);
      if (!hint.empty()) msg += " (did you mean '" + hint + "'?)";
      m.Error("figure", msg);
    }
    r->figures = asked;
  } else if (!kinds.empty()) {
    r->figures = {kinds.front()};
  }
  if (kinds.empty()) r->enabled = false;
}

// Formats, page size, axis limits, labels and colours.
void ReadPage(MapReader& m, RenderSpec* r) {
  if (auto f = m.TakeStringList("formats")) {
    for (const auto& x : *f)
      if (x != "png" && x != "svg" && x != "pdf")
        m.Error("formats", "'" + x + "' is not one of: png, svg, pdf");
    r->formats = *f;
  }
  r->width_mm = m.TakeNumber("width_mm", r->width_mm, Range{20, 500});
  r->height_mm = m.TakeNumber("height_mm", r->height_mm, Range{20, 500});
  r->dpi = m.TakeNumber("dpi", r->dpi, Range{50, 1200});
  for (auto [key, field] :
       {std::pair{"x_min", &RenderSpec::x_min}, std::pair{"x_max", &RenderSpec::x_max},
        std::pair{"y_min", &RenderSpec::y_min}, std::pair{"y_max", &RenderSpec::y_max}})
    if (auto v = m.TakeNumber(key)) r->*field = *v;
  if (r->x_min >= r->x_max) m.Error("x_max", "x_max must exceed x_min");
  if (r->y_min >= r->y_max) m.Error("y_max", "y_max must exceed y_min");
  // Labels and the title are Pango markup: one that Pango refuses would fail the run after it
  // computed everything.
  for (auto [key, field] :
       {std::pair{"x_label", &RenderSpec::x_label}, std::pair{"y_label", &RenderSpec::y_label},
        std::pair{"title", &RenderSpec::title}}) {
    r->*field = m.TakeString(key).value_or("");
    if (const std::string why = plot::MarkupProblem(r->*field); !why.empty())
      m.Error(key, "not valid Pango markup (write &lt; &gt; &amp; for < > &): " + why);
  }
  if (auto c = m.TakeStringList("colors", spec_detail::Repeats::kAllowed)) {
    for (const auto& x : *c) {
      const bool hex =
          x.size() == 7 && x[0] == '#' && std::all_of(x.begin() + 1, x.end(), [](char ch) {
            return std::isxdigit(static_cast<unsigned char>(ch));
          });
      if (!hex) m.Error("colors", "'" + x + "' is not a colour of the form #rrggbb");
    }
    r->colors = *c;
  }
}

// Whether an analysis kind draws snapshots (so a run of it can be animated), and which do.
bool DrawsSnapshots(const std::string& analysis_kind) {
  const std::vector<std::string> f = FigureKinds(analysis_kind);
  return std::find(f.begin(), f.end(), "snapshot") != f.end();
}
std::string SnapshotKinds() {
  std::string out;
  for (const std::string& k : AnalysisKindNames())
    if (DrawsSnapshots(k)) out.append(out.empty() ? "" : ", ").append(k);
  return out;
}

// The camera and contents of the 3-D figure kinds.
void ReadScene(MapReader sc, const std::string& analysis_kind, SceneView* view) {
  SceneView& v = *view;
  if (auto x = sc.TakeNumber("azimuth_deg", Range{-360, 360})) v.azimuth_deg = *x;
  if (auto x = sc.TakeNumber("elevation_deg", Range{-85, 85})) v.elevation_deg = *x;
  v.fov_deg = sc.TakeNumber("fov_deg", v.fov_deg, Range{2, 110});
  v.zoom = sc.TakeNumber("zoom", v.zoom, Range{0.05, 50});
  if (auto f = sc.TakeChoice("focus", {"rig", "coils", "coil_1", "coil_2"})) v.focus = *f;
  if (auto t = sc.TakeNumberList("times_s", 0)) {
    for (double x : *t)
      if (!(x >= 0.0)) sc.Error("times_s", "times must be >= 0 s");
    if (t->size() > 24) sc.Error("times_s", "at most 24 snapshot times");
    v.times_s = *t;
  }
  if (auto x = sc.TakeInteger("frames", 1, 24)) v.frames = static_cast<int>(*x);
  if (auto x = sc.TakeInteger("exposures", 2, 64)) v.exposures = static_cast<int>(*x);
  if (auto x = sc.TakeInteger("response", 0, 1000)) v.response = static_cast<int>(*x);
  if (auto x = sc.TakeInteger("periods", 1, 2000)) v.periods = static_cast<int>(*x);
  if (auto x = sc.TakeInteger("supersample", 1, 4)) v.supersample = static_cast<int>(*x);
  if (auto b = sc.TakeBool("current_hints")) v.current_hints = *b;
  if (auto b = sc.TakeBool("animation")) v.animation = *b;
  if (v.animation && !DrawsSnapshots(analysis_kind))
    sc.Error("animation", "an animation needs an analysis whose figures include snapshots (" +
                              SnapshotKinds() + ")");
  if (auto x = sc.TakeInteger("animation_frames", 4, 240))
    v.animation_frames = static_cast<int>(*x);
  sc.Finish();
}

void ReadRender(MapReader m, const std::string& analysis_kind, bool composite, RenderSpec* r) {
  if (auto e = m.TakeBool("enabled")) r->enabled = *e;
  if (!composite) ReadFigureKinds(m, analysis_kind, r);
  ReadPage(m, r);
  ReadScene(m.TakeMap("scene"), analysis_kind, &r->scene);
  m.Finish();
}

}  // namespace

namespace {

// `compose: {panels, columns, no_oscillation_grows_with_alpha, experiment_agreement}`.
CompositeSpec ReadCompose(MapReader c) {
  CompositeSpec comp;
  if (auto panels = c.TakeStringList("panels")) {
    comp.panels = *panels;
    for (const auto& panel : comp.panels)
      if (!ValidId(panel.substr(0, panel.find(':'))))
        c.Error("panels",
                "'" + panel + "' is not an experiment id (optionally followed by :figure)");
    if (comp.panels.empty()) c.Error("panels", "at least one panel is needed");
  } else if (!c.Has("panels")) {
    c.Error("panels", "required list of experiment ids is missing");
  }
  if (auto n = c.TakeInteger("columns", 1, 10)) comp.columns = static_cast<int>(*n);
  if (auto ids = c.TakeStringList("no_oscillation_grows_with_alpha")) {
    comp.no_oscillation_grows_with_alpha = *ids;
    if (ids->size() != 2 || !ValidId((*ids)[0]) || !ValidId((*ids)[1]))
      c.Error("no_oscillation_grows_with_alpha",
              "expected [id of the smaller-alpha in-phase map, id of the larger-alpha one]");
  }
  MapReader ag = c.TakeMap("experiment_agreement");
  if (ag.present()) {
    if (auto e = ag.RequireString("experiment")) comp.agreement_experiment = *e;
    if (auto m = ag.TakeStringList("models")) comp.agreement_models = *m;
    if (comp.agreement_models.empty())
      ag.Error("models", "required list of model experiments to compare is missing");
    for (const auto& id : comp.agreement_models)
      if (!ValidId(id)) ag.Error("models", "'" + id + "' is not an experiment id");
    if (!comp.agreement_experiment.empty() && !ValidId(comp.agreement_experiment))
      ag.Error("experiment", "'" + comp.agreement_experiment + "' is not an experiment id");
  }
  ag.Finish();
  c.Finish();
  return comp;
}

// A composite figure: panels from other experiments, nothing of its own to compute.
void ReadComposite(MapReader& top, ExperimentSpec* s) {
  const CompositeSpec comp = ReadCompose(top.TakeMap("compose"));
  for (const char* k : {"model", "parameters", "drive", "solver", "analysis", "outputs"})
    if (top.Has(k)) {
      top.TakeNode(k);
      top.Error(k, "a composite figure (compose) has no '" + std::string(k) + "' section");
    }
  s->composite = comp;
  s->render.width_mm = 160;
  s->render.height_mm = 55.0 * ((comp.panels.size() + comp.columns - 1) / comp.columns) + 5;
  ReadRender(top.TakeMap("render"), "", true, &s->render);
}

// `outputs: {tables: [...]}`: which of the kind's tables to write (its default ones otherwise).
void ReadOutputs(MapReader& out, ExperimentSpec* s) {
  std::vector<std::string> available, by_default;
  for (const TableSchema& t : AnalysisTables(s->analysis)) {
    available.push_back(t.name);
    if (t.by_default) by_default.push_back(t.name);
  }
  const auto tables = out.TakeStringList("tables");
  if (!tables) {
    s->tables = by_default;
    return;
  }
  for (const auto& t : *tables) {
    if (std::find(available.begin(), available.end(), t) != available.end()) continue;
    std::string msg =
        "table '" + t + "' is not written by analysis '" + AnalysisKindName(s->analysis) + "'";
    const std::string hint = DidYouMean(t, available);
    if (!hint.empty()) msg += " (did you mean '" + hint + "'?)";
    out.Error("tables", msg);
  }
  s->tables = *tables;
}

// model, parameters, drive, solver, analysis, outputs and render of an experiment.
void ReadExperiment(YAML::Node root, MapReader& top, ExperimentSpec* s) {
  if (auto m = top.TakeChoice("model", {"1", "2", "hb"}))
    ParseModel(*m, &s->model);
  else if (!top.Has("model"))
    top.Error("model", "required model is missing (1, 2 or hb)");
  if (s->model == ModelKind::kFitted) s->sigma_from_fit = false;
  ReadParameters(top.TakeMap("parameters"), s);
  if (s->model == ModelKind::kFitted) s->sigma_from_fit = false;
  // A kind whose drive is in its logs (a fit) needs no drive section.
  const KindInfo* kind = root["analysis"].IsMap() && root["analysis"]["kind"].IsScalar()
                             ? FindKind(root["analysis"]["kind"].Scalar())
                             : nullptr;
  if (!top.Has("drive") && (kind == nullptr || kind->drive != DriveNeed::kFromLogs))
    top.Error("drive", "required drive section is missing");
  ReadDrive(top.TakeMap("drive"), &s->drive);
  ReadSolver(top.TakeMap("solver"), &s->solver);
  if (!top.Has("analysis")) top.Error("analysis", "required analysis section is missing");
  s->analysis = ReadAnalysis(top.TakeMap("analysis"), *s);
  MapReader out = top.TakeMap("outputs");
  ReadOutputs(out, s);
  ReadRender(top.TakeMap("render"), AnalysisKindName(s->analysis), false, &s->render);
  // The attractor map is drawn from the map's settling run, which only settle_cap_periods asks
  // for: without it the figure would fail after the whole computation.
  if (const auto* map = std::get_if<PeriodMapAnalysis>(&s->analysis);
      map != nullptr && map->options.settle_cap_periods == 0 &&
      std::find(s->render.figures.begin(), s->render.figures.end(), "attractor_map") !=
          s->render.figures.end())
    top.Error("render",
              "figure attractor_map is drawn from the settling run, which "
              "analysis.settle_cap_periods (> 0) asks for: set it, or draw period_map");
  out.Finish();
}

}  // namespace

namespace {

// Captions and notes reproduce the paper's text (the longest shipped is about 500 bytes).
constexpr std::size_t kMaxCaptionBytes = 20000;

YAML::Mark MarkAt(int line, int column) {
  YAML::Mark m;
  m.line = line;
  m.column = column;
  return m;
}

// The byte offset where 0-based `line` of `text` starts.
std::size_t LineStart(const std::string& text, int line) {
  std::size_t at = 0;
  for (int k = 0; k < line && at < text.size(); ++k) {
    const auto nl = text.find('\n', at);
    if (nl == std::string::npos) return text.size();
    at = nl + 1;
  }
  return at;
}

// The line of the "---" (or "...") marker before the document that starts at `second`, if any.
std::optional<YAML::Mark> DocumentMarker(const std::string& text, const YAML::Mark& second) {
  std::vector<std::size_t> starts = {0};
  for (std::size_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n') starts.push_back(i + 1);
  const int last = std::min<int>(second.line, static_cast<int>(starts.size()) - 1);
  for (int line = last; line >= 0; --line) {
    const std::size_t at = starts[static_cast<std::size_t>(line)];
    if (text.compare(at, 3, "---") == 0 || text.compare(at, 3, "...") == 0) return MarkAt(line, 0);
  }
  return std::nullopt;
}

// The start of each document of a YAML stream, asking for at most `most` documents. Documents are
// counted with the parser's events rather than loaded one after the other: yaml-cpp 0.7 can keep
// reporting empty documents at the same place of a malformed stream, so "all of them" never ends.
std::vector<YAML::Mark> DocumentStarts(const std::string& text, int most) {
  struct Starts : YAML::EventHandler {
    std::vector<YAML::Mark> marks;
    void OnDocumentStart(const YAML::Mark& m) override { marks.push_back(m); }
    void OnDocumentEnd() override {}
    void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
    void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
    void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  const std::string&) override {}
    void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                         YAML::EmitterStyle::value) override {}
    void OnSequenceEnd() override {}
    void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                    YAML::EmitterStyle::value) override {}
    void OnMapEnd() override {}
  } handler;
  std::istringstream in(text);
  YAML::Parser parser(in);
  for (int k = 0; k < most && parser.HandleNextDocument(handler); ++k) {
  }
  return handler.marks;
}

// Every node of the tree within kMaxSpecDepth levels, and at most kMaxSpecNodes of them (an alias
// is walked each time it is used, so a "billion laughs" of aliases, or an alias inside its own
// anchor, stops here instead of in the reader).
bool CheckTree(const YAML::Node& n, int depth, std::size_t* nodes, Diagnostics* diag) {
  if (++*nodes > kMaxSpecNodes) {
    diag->Add(n.Mark(), "",
              "more than " + std::to_string(kMaxSpecNodes) +
                  " YAML nodes (aliases counted each time they are used)");
    return false;
  }
  if (depth > kMaxSpecDepth) {
    diag->Add(n.Mark(), "", "nested deeper than " + std::to_string(kMaxSpecDepth) + " levels");
    return false;
  }
  if (n.IsMap()) {
    for (const auto& kv : n)
      if (!CheckTree(kv.first, depth + 1, nodes, diag) ||
          !CheckTree(kv.second, depth + 1, nodes, diag))
        return false;
  } else if (n.IsSequence()) {
    for (const auto& x : n)
      if (!CheckTree(x, depth + 1, nodes, diag)) return false;
  }
  return true;
}

// The spec's one YAML document, once the text has passed the checks that keep a hostile file
// from the reader: its size, UTF-8, one document, bounded nesting and node count. Problems are
// added to *diag (and an undefined node returned).
YAML::Node LoadOneDocument(const std::string& text, Diagnostics* diag) {
  if (text.size() > kMaxSpecBytes) {
    diag->Add(YAML::Mark::null_mark(), "",
              "a spec of " + std::to_string(text.size()) + " bytes is larger than the " +
                  std::to_string(kMaxSpecBytes) + " allowed");
    return {};
  }
  if (const auto bad = FindInvalidUtf8(text)) {
    diag->Add(MarkAt(bad->line - 1, bad->column - 1), "",
              bad->Describe() + "; a spec is UTF-8 text");
    return {};
  }
  // YAML's printable characters exclude the C0 controls but tab, line feed and carriage return
  // (a NUL inside a quoted string would reach the figures and result.json).
  int line = 0, column = 0;
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7F) {
      static const char* kHex = "0123456789ABCDEF";
      diag->Add(MarkAt(line, column), "",
                std::string("control character U+00") + kHex[c >> 4] + kHex[c & 15] +
                    " is not allowed in a YAML file");
      return {};
    }
    if (c == '\n') {
      ++line;
      column = 0;
    } else if ((c & 0xC0) != 0x80) {  // columns count characters, as for UTF-8 problems
      ++column;
    }
  }
  YAML::Node root;
  std::vector<YAML::Mark> starts;
  try {
    root = YAML::Load(text);
    starts = DocumentStarts(text, 2);
  } catch (const YAML::DeepRecursion& e) {
    diag->Add(e.mark, "",
              "YAML nested too deeply (more than " + std::to_string(kMaxSpecDepth) +
                  " levels are refused)");
    return {};
  } catch (const YAML::Exception& e) {
    diag->Add(e.mark, "", "YAML syntax error: " + e.msg);
    return {};
  }
  if (starts.size() > 1) {
    if (const auto marker = DocumentMarker(text, starts[1]))
      diag->Add(*marker, "",
                "a second YAML document starts here ('" +
                    text.substr(LineStart(text, marker->line), 3) +
                    "'); a spec file holds one document: put each spec in its own file");
    else
      diag->Add(starts[1], "", "YAML syntax error: text after the end of the document");
    return {};
  }
  std::size_t nodes = 0;
  if (!CheckTree(root, 1, &nodes, diag)) return {};
  return root;
}

// `limits: {max_steps, max_memory_mb, max_pixels}` over the environment's (limits.hpp).
void ReadLimits(MapReader m, Diagnostics* diag, CostLimits* l) {
  std::vector<std::string> problems;
  *l = LimitsFromEnvironment(&problems);
  for (const auto& p : problems) diag->Add(YAML::Mark::null_mark(), "", p);
  l->max_steps = m.TakeNumber("max_steps", l->max_steps, Range{0, 1e18, true});
  l->max_memory_mb = m.TakeNumber("max_memory_mb", l->max_memory_mb, Range{0, 1e9, true});
  l->max_pixels = m.TakeNumber("max_pixels", l->max_pixels, Range{0, 1e12, true});
  m.Finish();
}

// The position of root[a][b]..., or of the deepest of them that exists.
YAML::Mark MarkOfPath(const YAML::Node& root, std::initializer_list<const char*> keys) {
  YAML::Node n = root;
  YAML::Mark mark = root.Mark();
  for (const char* k : keys) {
    if (!n.IsMap() || !n[k].IsDefined()) break;
    n.reset(n[k]);  // rebinds (operator= would overwrite the node in the document)
    mark = n.Mark();
  }
  return mark;
}

// What the 3-D figures draw must exist in the run: the response they show and the instants of
// snapshots and filmstrips (the renderer checks the same on the data, after the run).
void CheckScene(const ExperimentSpec& s, const YAML::Node& root, Diagnostics* diag) {
  const RenderSpec& r = s.render;
  if (s.composite || !r.enabled) return;
  if (std::none_of(r.figures.begin(), r.figures.end(), figures::IsSceneFigure) &&
      !r.scene.animation)
    return;
  double lo = std::numeric_limits<double>::quiet_NaN(), hi = lo;
  if (const auto* f = std::get_if<ForcedResponseAnalysis>(&s.analysis)) {
    const int n = static_cast<int>(f->initial_states.size());
    if (r.scene.response >= n)
      diag->Add(MarkOfPath(root, {"render", "scene", "response"}), "render.scene.response",
                std::to_string(r.scene.response) + ": the experiment has " + std::to_string(n) +
                    " initial states (0 to " + std::to_string(n - 1) + ")");
    // The drawn window's dense samples (core/analysis/strobe): after the transient, from one
    // sample interval on.
    const double T = 1.0 / s.drive.frequency_hz;
    lo = (f->strobe.transient_periods + 1.0 / std::max(1, f->strobe.samples_per_period)) * T;
    hi = (f->strobe.transient_periods + f->strobe.sample_periods) * T;
  } else if (const auto* t = std::get_if<TrajectoryAnalysis>(&s.analysis)) {
    lo = 0.0;
    hi = t->duration_s;
  }
  if (std::isnan(lo)) return;
  for (double t : r.scene.times_s)
    if (t < lo - 1e-9 || t > hi + 1e-9)
      diag->Add(MarkOfPath(root, {"render", "scene", "times_s"}), "render.scene.times_s",
                FormatNumber(t, 6) + " s is outside the drawn run [" + FormatNumber(lo, 6) + ", " +
                    FormatNumber(hi, 6) + "] s");
}

}  // namespace

ExperimentSpec ParseSpec(const std::string& text, const std::string& file) {
  Diagnostics diag(file);
  const YAML::Node root = LoadOneDocument(text, &diag);
  if (!diag.empty()) throw SpecError(diag.Take());
  ExperimentSpec s;
  s.source_file = file;
  s.source_text = text;
  s.parameters = PaperParameters();
  if (!root.IsMap()) {
    diag.Add(root.Mark(), "", "a spec is a mapping with at least id, model, drive and analysis");
    throw SpecError(diag.Take());
  }
  MapReader top(root, "", &diag);
  if (auto id = top.RequireString("id")) {
    if (ValidId(*id))
      s.id = *id;
    else
      top.Error("id",
                "'" + *id + "' must be lowercase letters, digits, '_' or '-' (it names a folder)");
  }
  s.title = top.TakeString("title", 500).value_or(s.id);
  s.paper_figure = top.TakeString("paper_figure", 100).value_or("");
  s.caption = top.TakeString("caption", kMaxCaptionBytes).value_or("");
  s.note = top.TakeString("note", kMaxCaptionBytes).value_or("");
  if (top.Has("compose"))
    ReadComposite(top, &s);
  else
    ReadExperiment(root, top, &s);
  ReadLimits(top.TakeMap("limits"), &diag, &s.limits);
  // An experiment cannot read its own result (a composite's panel, a fit's rig run, a
  // continuation's `over`, a from_fit source).
  for (const std::string& dep : SpecDependencies(s))
    if (!s.id.empty() && dep == s.id)
      top.Error(s.composite ? "compose" : "analysis",
                "'" + dep + "' is this experiment itself: it cannot read its own result");
  top.Finish();
  if (!diag.empty()) throw SpecError(diag.Take());
  // The scene and the cost are checked on valid options only.
  CheckScene(s, root, &diag);
  std::string part;
  const std::string why = CheckCost(EstimateSpecCost(s), s.limits, &part);
  // Reported at what asks for it: the analysis, or the figure (a composite's is its panels').
  const std::string at = s.composite        ? (top.Has("render") ? "render" : "compose")
                         : part == "pixels" ? "render"
                                            : "analysis";
  if (!why.empty()) top.Error(at, why);
  if (!diag.empty()) throw SpecError(diag.Take());
  return s;
}

std::vector<std::string> SpecDependencies(const ExperimentSpec& spec) {
  std::vector<std::string> out;
  auto add = [&](const std::string& id) {
    if (std::find(out.begin(), out.end(), id) == out.end()) out.push_back(id);
  };
  if (spec.composite) {
    for (const auto& p : spec.composite->panels) add(p.substr(0, p.find(':')));
    for (const auto& p : spec.composite->no_oscillation_grows_with_alpha) add(p);
    if (!spec.composite->agreement_experiment.empty()) add(spec.composite->agreement_experiment);
    for (const auto& p : spec.composite->agreement_models) add(p);
  }
  for (const auto& id : spec.parameters_from_fit) add(id);
  const std::vector<LogSource>* sources = nullptr;
  if (const auto* fit = std::get_if<FitAnalysis>(&spec.analysis)) sources = &fit->logs;
  if (const auto* logs = std::get_if<LogsAnalysis>(&spec.analysis)) sources = &logs->logs;
  if (const ProtocolSource* quasi = ProtocolSourceOf(spec.analysis)) {
    sources = &quasi->logs;
    for (const auto& id : quasi->models) add(id);
  }
  for (std::size_t k = 0; sources && k < sources->size(); ++k)
    if (!(*sources)[k].experiment.empty()) add((*sources)[k].experiment);
  if (const std::string over = DrawnOver(spec.analysis); !over.empty()) add(over);
  return out;
}

std::vector<std::filesystem::path> SpecInputFiles(const ExperimentSpec& spec) {
  std::vector<std::filesystem::path> out;
  const std::vector<LogSource>* sources = nullptr;
  if (const auto* fit = std::get_if<FitAnalysis>(&spec.analysis)) sources = &fit->logs;
  if (const auto* logs = std::get_if<LogsAnalysis>(&spec.analysis)) sources = &logs->logs;
  if (const ProtocolSource* p = ProtocolSourceOf(spec.analysis)) sources = &p->logs;
  for (std::size_t k = 0; sources && k < sources->size(); ++k)
    if (!(*sources)[k].file.empty()) out.push_back((*sources)[k].file);
  return out;
}

std::vector<ExperimentSpec> OrderByDependencies(std::vector<ExperimentSpec> specs,
                                                std::string* cycle) {
  const std::size_t n = specs.size();
  std::vector<std::vector<std::size_t>> deps(n);
  for (std::size_t i = 0; i < n; ++i)
    for (const auto& id : SpecDependencies(specs[i]))
      for (std::size_t j = 0; j < n; ++j)
        if (j != i && specs[j].id == id) deps[i].push_back(j);
  // Repeatedly take the first spec (in the given order) whose dependencies are all placed.
  std::vector<bool> placed(n, false);
  std::vector<std::size_t> order;
  while (order.size() < n) {
    bool progress = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (placed[i]) continue;
      if (std::all_of(deps[i].begin(), deps[i].end(), [&](std::size_t j) { return placed[j]; })) {
        placed[i] = true;
        order.push_back(i);
        progress = true;
        break;
      }
    }
    if (!progress) {
      cycle->clear();
      for (std::size_t i = 0; i < n; ++i)
        if (!placed[i]) *cycle += (cycle->empty() ? "" : ", ") + specs[i].id;
      return specs;
    }
  }
  std::vector<ExperimentSpec> out;
  out.reserve(n);
  for (std::size_t i : order) out.push_back(std::move(specs[i]));
  return out;
}

ExperimentSpec LoadSpec(const std::filesystem::path& file) {
  const std::string name = file.string();
  const auto refuse = [&](const std::string& why) {
    Diagnostic d;
    d.file = name;
    d.message = why;
    return SpecError({d});
  };
  if (!IsValidUtf8(name))
    throw refuse("the file name is not valid UTF-8 (it is written into result.json)");
  // stat before open: opening a FIFO would wait for a writer, and a device never ends.
  std::error_code ec;
  const auto st = std::filesystem::status(file, ec);
  if (st.type() == std::filesystem::file_type::not_found)
    throw FileError("cannot open '" + name + "': no such file");
  if (st.type() != std::filesystem::file_type::regular)
    throw refuse(std::string("not a regular file (a spec is a YAML file, not a ") +
                 FileTypeName(st.type()) + ")");
  const auto size = std::filesystem::file_size(file, ec);
  if (!ec && size > kMaxSpecBytes)
    throw refuse("a spec of " + std::to_string(size) + " bytes is larger than the " +
                 std::to_string(kMaxSpecBytes) + " allowed");
  // Read at most one byte more than allowed, whatever the file does meanwhile.
  std::ifstream in(file, std::ios::binary);
  if (!in) throw FileError("cannot open '" + name + "'");
  std::string text(kMaxSpecBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw FileError("cannot read '" + name + "'");
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxSpecBytes)
    throw refuse("the spec is larger than the " + std::to_string(kMaxSpecBytes) + " bytes allowed");
  return ParseSpec(text, name);
}

Cost EstimateSpecCost(const ExperimentSpec& spec) {
  const Cost render = RenderCost(spec.render);
  if (spec.composite) return render;
  Cost c = EstimateKind(spec.analysis, spec);
  c.bytes += render.bytes;
  c.pixels = render.pixels;
  return c;
}

}  // namespace magpend
