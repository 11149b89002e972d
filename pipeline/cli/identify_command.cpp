// identify_command.cpp: Identify, FormatIdentify, IdentifyJson (identify_command.hpp).
#include "pipeline/cli/identify_command.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/io/atomic_file.hpp"
#include "core/io/csv.hpp"
#include "core/io/format.hpp"
#include "pipeline/cli/fit_command.hpp"
#include "renderers/plot/output.hpp"
#include "reports/html.hpp"

namespace magpend {
namespace {

std::string Num(double v, int digits = 4) { return FormatNumber(v, digits); }

// A column choice in words: "column 'ms'" or "the 2nd column".
std::string ColumnWords(const std::string& c) {
  if (!c.empty() && c[0] == '#') return "column " + c.substr(1) + " (by position)";
  return "column '" + c + "'";
}

std::string ReadWords(const std::filesystem::path& file, const EncoderLog& log,
                      const LvmChannels& lvm, const TableLogFormat& table) {
  const std::string n = std::to_string(log.t_s.size()) + " samples";
  if (IsLvmFile(file))
    return "LabVIEW LVM, " + n + ": the angle is channel " + lvm.angle + " in " + lvm.angle_unit +
           ", the time from the file's X values";
  if (log.metadata.count("table:dialect") == 0)
    return "magpend log v1, " + n + ": t_s in s, counts of a " + Num(log.counts_per_rev, 6) +
           "-count encoder";
  std::string s = "a table, " + log.metadata.at("table:dialect") + ", " + n + ": ";
  s += table.time.empty() ? "no time column (" + Num(table.sample_rate_hz, 6) + " Hz declared)"
                          : "time from " + ColumnWords(table.time) + " in " + table.time_unit;
  s += ", the angle from " + ColumnWords(table.angle) + " in " + table.angle_unit;
  if (table.angle_unit == "counts") s += " of " + Num(table.counts_per_rev, 6) + " a revolution";
  if (!table.current_1.empty() || !table.current_2.empty())
    s += "; the current columns are read but not used (a free decay)";
  return s;
}

// (a) The data and the fitted trajectory of the first log.
void TrajectoryPanel(const FreeDecayResult& r, const FreeDecayFit* best, plot::Axes& a) {
  a.title = "The first log and the fitted trajectory";
  a.x.label = "t (s)";
  a.y.label = "θ (rad)";
  a.legend = plot::LegendLocation::kBest;
  a.Add(plot::Line{.x = r.t_s[0],
                   .y = r.theta_rad[0],
                   .color = plot::colors::kGrey,
                   .width_pt = 1.6,
                   .label = "data"});
  if (best != nullptr)
    a.Add(plot::Line{.x = r.t_s[0],
                     .y = best->theta_model_rad[0],
                     .color = plot::CycleStyle(0).color,
                     .width_pt = 0.7,
                     .label = "fit (" + HtmlEscape(best->law) + ")"});
}

// (b) The residual of the first log: the fitted window in colour, the rest after the last swing
// (not fitted) in grey, and ±2σ.
void ResidualPanel(const FreeDecayResult& r, const FreeDecayFit* best, plot::Axes& b) {
  b.title = "Residual (dashed: ±2 × the noise)";
  b.x.label = "t (s)";
  b.y.label = "θ<sub>model</sub> − θ<sub>data</sub> (mrad)";
  if (best != nullptr) {
    const std::size_t fitted = r.logs[0].fitted_samples;
    std::vector<double> t_in, res_in, t_out, res_out;
    for (std::size_t k = 0; k < r.t_s[0].size(); ++k) {
      const double v = 1e3 * (best->theta_model_rad[0][k] - r.theta_rad[0][k]);
      (k < fitted ? t_in : t_out).push_back(r.t_s[0][k]);
      (k < fitted ? res_in : res_out).push_back(v);
    }
    b.Add(plot::Line{.x = t_in,
                     .y = res_in,
                     .color = plot::CycleStyle(0).color,
                     .width_pt = 0.6,
                     .label = "fitted"});
    if (!t_out.empty()) {
      b.Add(plot::Line{.x = t_out,
                       .y = res_out,
                       .color = plot::colors::kGrey,
                       .width_pt = 0.6,
                       .label = "at rest, not fitted"});
      b.legend = plot::LegendLocation::kBest;
    }
    const double t_end = r.t_s[0].back();
    for (double s : {2.0, -2.0})
      b.Add(plot::Line{.x = {0.0, t_end},
                       .y = {s * 1e3 * r.noise_rad, s * 1e3 * r.noise_rad},
                       .color = plot::colors::kBlack,
                       .width_pt = 0.8,
                       .dash = plot::Dash::kDashed});
  }
}

// (c) The envelope: the data's extremes and every converged law's, the chosen one bold.
void EnvelopePanel(const FreeDecayResult& r, plot::Axes& c) {
  c.title = "Decay envelope: |θ − centre| at each extreme";
  c.x.label = "t (s)";
  c.y.label = "amplitude (rad)";
  c.y.scale = plot::Scale::kLog;
  c.legend = plot::LegendLocation::kBest;
  for (std::size_t l = 0; l < r.logs.size(); ++l)
    c.Add(plot::Scatter{.x = r.logs[l].peak_t_s,
                        .y = r.logs[l].peak_amplitude_rad,
                        .shape = plot::MarkerShape::kCircle,
                        .size_pt = 3.0,
                        .color = plot::colors::kGrey,
                        .label = l == 0 ? "data" : ""});
  int style = 0;
  for (std::size_t i = 0; i < r.laws.size(); ++i) {
    const FreeDecayFit& f = r.laws[i];
    if (!f.converged) continue;
    const bool chosen = static_cast<int>(i) == r.chosen;
    const plot::CycleEntry e = plot::CycleStyle(style++, true);
    std::vector<double> x, y;
    for (std::size_t l = 0; l < f.peak_t_s.size(); ++l) {
      for (std::size_t k = 0; k < f.peak_t_s[l].size(); ++k)
        if (f.peak_amplitude_rad[l][k] > 0) {
          x.push_back(f.peak_t_s[l][k]);
          y.push_back(f.peak_amplitude_rad[l][k]);
        }
      x.push_back(NAN);
      y.push_back(NAN);
    }
    c.Add(plot::Line{.x = x,
                     .y = y,
                     .color = e.color,
                     .width_pt = chosen ? 1.8 : 0.9,
                     .dash = chosen ? plot::Dash::kSolid : e.dash,
                     .label = HtmlEscape(f.law) + (chosen ? " (chosen)" : "")});
  }
}

plot::Figure MakeFigure(const IdentifyOutcome& o) {
  const FreeDecayResult& r = o.result;
  plot::Figure fig({.width_mm = 170, .height_mm = 200}, 3, 1);
  const FreeDecayFit* best = r.chosen >= 0 ? &r.laws[static_cast<std::size_t>(r.chosen)] : nullptr;
  TrajectoryPanel(r, best, fig.At(0, 0));
  ResidualPanel(r, best, fig.At(1, 0));
  EnvelopePanel(r, fig.At(2, 0));
  return fig;
}

Table TraceTable(const FreeDecayResult& r) {
  Table t;
  t.name = "trace";
  t.columns = {"log", "t_s", "theta_data_rad", "theta_model_rad", "residual_rad"};
  if (r.chosen < 0) return t;
  const FreeDecayFit& f = r.laws[static_cast<std::size_t>(r.chosen)];
  for (std::size_t l = 0; l < r.t_s.size(); ++l)
    for (std::size_t k = 0; k < r.t_s[l].size(); ++k)
      t.AddRow({static_cast<double>(l), r.t_s[l][k], r.theta_rad[l][k], f.theta_model_rad[l][k],
                f.theta_model_rad[l][k] - r.theta_rad[l][k]});
  return t;
}

std::string Interval(const FreeDecayValue& v) {
  if (!std::isfinite(v.ci95_lo)) return "(no interval)";
  return "[" + Num(v.ci95_lo, 5) + ", " + Num(v.ci95_hi, 5) + "]";
}

std::string Html(const IdentifyOutcome& o) {
  const FreeDecayResult& r = o.result;
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
       "<title>magpend identify</title><style>body{font-family:'DejaVu Sans',sans-serif;"
       "max-width:52em;margin:2em auto;line-height:1.45}table{border-collapse:collapse}"
       "td,th{border-bottom:1px solid #ccc;padding:0.2em 0.6em;text-align:left}"
       "img{max-width:100%}.bad{color:#a00}</style></head><body>\n";
  h << "<h1>A free decay identified</h1>\n";
  h << "<p>"
    << (r.ok ? "The identification holds."
             : "<span class=\"bad\">The identification "
               "does not hold: " +
                   HtmlEscape(r.message) + "</span>")
    << "</p>\n<h2>What the data determine</h2>\n<ul>\n";
  for (const std::string& s : r.determined) h << "<li>" << HtmlEscape(s) << "</li>\n";
  h << "</ul>\n<h2>What they do not</h2>\n<ul>\n";
  for (const std::string& s : r.undetermined) h << "<li>" << HtmlEscape(s) << "</li>\n";
  h << "</ul>\n<h2>How the logs were read</h2>\n<ul>\n";
  for (std::size_t l = 0; l < o.read.size(); ++l) {
    h << "<li><code>" << HtmlEscape(r.logs[l].source) << "</code>: " << HtmlEscape(o.read[l]);
    for (const std::string& n : o.notes[l]) h << "<br>" << HtmlEscape(n);
    h << "</li>\n";
  }
  h << "</ul>\n<h2>Friction laws compared</h2>\n<p>Noise σ = " << Num(r.noise_rad, 3)
    << " rad, from " << HtmlEscape(r.noise_source) << ". A law explains the data when its "
    << "residual is at most " << Num(r.options.threshold, 3) << " σ.</p>\n"
    << "<table><tr><th>law</th><th>f(v)</th><th>BIC − best</th><th>residual/σ</th>"
       "<th>status</th></tr>\n";
  const double best_bic = r.chosen >= 0 ? r.laws[static_cast<std::size_t>(r.chosen)].bic : 0.0;
  for (std::size_t i = 0; i < r.laws.size(); ++i) {
    const FreeDecayFit& f = r.laws[i];
    std::string status = static_cast<int>(i) == r.chosen
                             ? "chosen"
                             : (static_cast<int>(i) == r.runner_up ? "runner-up" : "");
    if (f.ok && !f.explains_data)
      status += std::string(status.empty() ? "" : "; ") + "does not explain the data";
    for (const std::string& p : f.problems) status += (status.empty() ? "" : "; ") + p;
    h << "<tr><td>" << HtmlEscape(f.law) << "</td><td>" << HtmlEscape(f.formula) << "</td><td>"
      << (f.converged ? FormatFixed(f.bic - best_bic, 1) : "—") << "</td><td>"
      << Num(f.residual_to_noise, 3) << "</td><td>" << HtmlEscape(status) << "</td></tr>\n";
  }
  h << "</table>\n";
  if (r.chosen >= 0) {
    const FreeDecayFit& f = r.laws[static_cast<std::size_t>(r.chosen)];
    h << "<h2>Parameters (" << HtmlEscape(f.law)
      << ")</h2>\n<table><tr><th>quantity</th>"
         "<th>value</th><th>95 % interval</th><th>unit</th></tr>\n";
    for (const FreeDecayValue& v : f.parameters)
      h << "<tr><td>" << HtmlEscape(v.symbol) << "</td><td>" << Num(v.value, 6) << "</td><td>"
        << HtmlEscape(Interval(v)) << "</td><td>" << HtmlEscape(v.unit) << "</td></tr>\n";
    h << "</table>\n";
  }
  h << "<h2>Figure</h2>\n<p><img src=\"identify.png\" alt=\"data and fit, residual, decay "
       "envelope with each friction law\"></p>\n</body></html>\n";
  return h.str();
}

}  // namespace

nlohmann::json IdentifyJson(const IdentifyOutcome& o) {
  nlohmann::json j = o.result.ToJson();
  j["read"] = o.read;
  j["reader_notes"] = o.notes;
  return j;
}

IdentifyOutcome Identify(const IdentifyRequest& q) {
  std::string why;
  if (!q.options.IsValid(&why)) throw std::invalid_argument(why);
  IdentifyOutcome o;
  std::vector<EncoderLog> logs;
  for (const auto& file : q.logs) {
    logs.push_back(ReadAnyLog(file, q.lvm, q.table));
    o.read.push_back(ReadWords(file, logs.back(), q.lvm, q.table));
    o.notes.push_back(logs.back().notes);
  }
  o.result = IdentifyFreeDecay(logs, q.options);
  if (!q.out.empty()) {
    std::filesystem::create_directories(q.out);
    if (!o.result.t_s.empty() && !o.result.t_s[0].empty())
      plot::Save(MakeFigure(o), q.out / "identify.png");
    WriteCsv(TraceTable(o.result), q.out / "trace.csv");
    WriteFileAtomically(q.out / "index.html", Html(o));
    WriteFileAtomically(q.out / "identify.json", IdentifyJson(o).dump(2) + "\n");
  }
  return o;
}

std::string FormatIdentify(const IdentifyOutcome& o) {
  const FreeDecayResult& r = o.result;
  std::ostringstream s;
  s << "Read:\n";
  for (std::size_t l = 0; l < o.read.size(); ++l) {
    s << "  " << r.logs[l].source << ": " << o.read[l] << "\n";
    for (const std::string& n : o.notes[l]) s << "    " << n << "\n";
  }
  s << "Noise: " << Num(r.noise_rad, 3) << " rad (" << r.noise_source << ")\n";
  s << "Friction laws (BIC: smaller is better; residual in noise units, ok at <= "
    << Num(r.options.threshold, 3) << "):\n";
  const double best_bic = r.chosen >= 0 ? r.laws[static_cast<std::size_t>(r.chosen)].bic : 0.0;
  for (std::size_t i = 0; i < r.laws.size(); ++i) {
    const FreeDecayFit& f = r.laws[i];
    s << "  " << PadRight(f.law, 26) << " BIC "
      << PadLeft(f.converged ? "+" + FormatFixed(f.bic - best_bic, 1) : "-", 9) << "  residual "
      << PadLeft(FormatFixed(f.residual_to_noise, 2), 7) << " σ";
    if (static_cast<int>(i) == r.chosen) s << "  chosen";
    if (static_cast<int>(i) == r.runner_up) s << "  runner-up";
    for (const std::string& p : f.problems) s << "\n      " << p;
    s << "\n";
  }
  if (r.chosen >= 0) {
    const FreeDecayFit& f = r.laws[static_cast<std::size_t>(r.chosen)];
    s << "Parameters (" << f.law << ", 95 % intervals):\n";
    for (const FreeDecayValue& v : f.parameters)
      s << "  " << PadRight(v.symbol, 6) << PadLeft(Num(v.value, 6), 12) << "  "
        << PadRight(Interval(v), 28) << v.unit << (v.at_zero ? "  (at 0)" : "") << "\n";
  }
  s << "Determined:\n";
  for (const std::string& x : r.determined) s << "  " << x << "\n";
  s << "Not determined:\n";
  for (const std::string& x : r.undetermined) s << "  " << x << "\n";
  if (!r.ok) s << "Not identified: " << r.message << "\n";
  return s.str();
}

}  // namespace magpend
