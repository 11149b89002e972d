#include "reports/fit_misses.hpp"

#include <cmath>
#include <set>

#include "core/analysis/summaries/experiment.hpp"
#include "core/analysis/summaries/summary_of.hpp"
#include "reports/format.hpp"

namespace magpend::report {
namespace {

using json = nlohmann::json;

// The 95 % interval of a parameter or offset ([lo, hi]), or null.
json IntervalOf(const FitSummary& s, const std::string& name) {
  if (s.parameters.contains(name)) return s.parameters[name].value("ci95", json());
  if (name.rfind("offset", 0) == 0 && s.offsets.is_array()) {
    const std::size_t k = name == "offset" ? 0 : std::stoul(name.substr(7));
    if (k < s.offsets.size()) return s.offsets[k].value("ci95", json());
  }
  return json();
}

// Whether every log of the fit comes from a rig experiment run as the model (as_model).
bool IsControl(const FitSummary& s, const std::vector<Entry>& entries) {
  if (!s.sources.is_array() || s.sources.empty()) return false;
  for (const json& src : s.sources) {
    const std::string id = src.value("experiment", std::string());
    bool as_model = false;
    for (const Entry& e : entries)
      if (e.id == id && e.ok() && e.role.source == Source::kRig)
        as_model = SummaryOf<RigSummary>(e.r).method.value("as_model", false);
    if (!as_model) return false;
  }
  return true;
}

// The free parameters without the offsets, the set a control must share.
std::set<std::string> FreeParameters(const FitSummary& s) {
  std::set<std::string> out;
  for (const json& f : s.free)
    if (f.is_string() && f.get<std::string>().rfind("offset", 0) != 0)
      out.insert(f.get<std::string>());
  return out;
}

std::string Symbol(const FitSummary& s, const std::string& name) {
  if (name == "offset") return "the angle offset";
  if (name.rfind("offset[", 0) == 0)
    return "the angle offset of log " + std::to_string(std::stoul(name.substr(7)) + 1);
  return s.parameters.contains(name) ? s.parameters[name].value("symbol", name) : name;
}

// "4 of 6 inside their intervals, the largest miss 4.6 intervals (α₁)"
std::string Coverage(const FitMisses& m, const FitSummary& s) {
  std::string t = std::to_string(m.inside) + " of " + std::to_string(m.parameters.size()) +
                  " lie inside their 95 % intervals";
  if (const ParameterMiss* w = m.Worst())
    t += ", the largest miss " + Num(std::abs(w->miss), 2) + " half-intervals (" +
         Symbol(s, w->name) + ")";
  return t;
}

}  // namespace

const ParameterMiss* FitMisses::Worst() const {
  const ParameterMiss* w = nullptr;
  for (const ParameterMiss& p : parameters)
    if (w == nullptr || std::abs(p.miss) > std::abs(w->miss)) w = &p;
  return w;
}

const ParameterMiss* FitMisses::Find(const std::string& name) const {
  for (const ParameterMiss& p : parameters)
    if (p.name == name) return &p;
  return nullptr;
}

FitMisses MissesOf(const Entry& fit, const std::vector<Entry>& entries) {
  FitMisses m;
  if (!fit.ok()) return m;
  const FitSummary s = SummaryOf<FitSummary>(fit.r);
  for (const auto& [name, t] : s.against_rig_truth.items()) {
    const json ci = IntervalOf(s, name);
    if (!t.is_object() || !ci.is_array() || ci.size() != 2 || !ci[0].is_number()) continue;
    const double half = 0.5 * (ci[1].get<double>() - ci[0].get<double>());
    const double miss = half > 0 ? (t.value("value", 0.0) - t.value("truth", 0.0)) / half : NAN;
    m.parameters.push_back({name, miss, t.value("inside_ci95", false)});
    m.inside += m.parameters.back().inside;
  }
  m.control = IsControl(s, entries);
  if (m.control) return m;
  for (const Entry* other : FitEntries(entries)) {
    if (other == &fit || !other->ok()) continue;
    const FitSummary o = SummaryOf<FitSummary>(other->r);
    if (o.model == s.model && FreeParameters(o) == FreeParameters(s) && IsControl(o, entries))
      m.control_fit = other;
  }
  return m;
}

std::string FitMissesSentence(const Entry& fit, const FitMisses& m,
                              const std::vector<Entry>& entries) {
  if (m.parameters.empty()) return "";
  const FitSummary s = SummaryOf<FitSummary>(fit.r);
  const bool all = m.inside == static_cast<int>(m.parameters.size());
  if (m.control)
    return "Logs of the model itself: " + Coverage(m, s) +
           (all ? ". Where the model is exact the intervals cover the truth: they measure the "
                  "estimation error as stated."
                : ". Even where the model is exact the intervals miss: they understate the "
                  "estimation error.");
  std::string t = "Against the rig, " + Coverage(m, s) + ".";
  if (s.residual_to_noise > 1.5)
    t += " The residual is " + Num(s.residual_to_noise, 2) +
         " × the encoder's noise: the model does not follow the rig's motion to its resolution.";
  if (m.control_fit == nullptr) {
    if (!all && s.residual_to_noise > 1.5)
      t += " No fit of these parameters to logs of the model itself ran, but a residual that far "
           "above the noise is model error by itself: the misses are the price of the simpler "
           "model.";
    else if (!all)
      t += " No fit of these parameters to logs of the model itself ran, so model error and "
           "estimation error are not told apart here.";
    return t;
  }
  const FitMisses c = MissesOf(*m.control_fit, entries);  // the control's own misses
  const FitSummary cs = SummaryOf<FitSummary>(m.control_fit->r);
  const bool control_all = c.inside == static_cast<int>(c.parameters.size());
  t += " The same fit to logs of the model itself (" + m.control_fit->id + "): " + Coverage(c, cs) +
       ".";
  if (all) return t;
  t += control_all ? " The intervals hold where the model is exact, so the misses against the rig "
                     "are model error: the rig's richer physics (the magnet's width, the coils' "
                     "offsets and gains, the bearing) absorbed into the fitted parameters, a bias "
                     "that more data would not remove."
                   : " The control misses too: part of the misses is estimation error that the "
                     "intervals understate.";
  return t;
}

}  // namespace magpend::report
