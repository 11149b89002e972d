#include "reports/claim_text.hpp"

#include <cmath>
#include <numbers>
#include <set>

#include "reports/format.hpp"

namespace magpend::report {
namespace {

using json = nlohmann::json;

// The evidence of one claim, remembering which keys were read.
class Evidence {
 public:
  explicit Evidence(const json& e) : e_(e.is_object() ? e : json::object()) {}
  [[nodiscard]] bool Has(const std::string& key) const { return e_.contains(key); }
  const json& Get(const std::string& key) {
    static const json kNull;
    used_.insert(key);
    return e_.contains(key) ? e_[key] : kNull;
  }
  double Num(const std::string& key) {
    const json& v = Get(key);
    return v.is_number() ? v.get<double>() : NAN;
  }
  int Int(const std::string& key) {
    const json& v = Get(key);
    return v.is_number() ? static_cast<int>(v.get<double>()) : 0;
  }
  std::string Str(const std::string& key) {
    const json& v = Get(key);
    return v.is_string() ? v.get<std::string>() : "";
  }
  bool Bool(const std::string& key) {
    const json& v = Get(key);
    return v.is_boolean() && v.get<bool>();
  }
  // Read by a sentence without its value (a rule or source the sentence states in its own words).
  void Use(const std::string& key) { used_.insert(key); }
  // The first key that starts with `prefix`, "" when none.
  [[nodiscard]] std::string KeyStartingWith(const std::string& prefix) const {
    for (auto it = e_.begin(); it != e_.end(); ++it)
      if (it.key().rfind(prefix, 0) == 0) return it.key();
    return "";
  }
  [[nodiscard]] std::vector<std::string> Unread() const {
    std::vector<std::string> out;
    for (auto it = e_.begin(); it != e_.end(); ++it)
      if (used_.count(it.key()) == 0) out.push_back(it.key());
    return out;
  }

 private:
  json e_;
  std::set<std::string> used_;
};

std::string Count(int n, const std::string& one, const std::string& many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// "π/10" where x is a simple fraction of π, else its value in rad.
std::string Angle(double x) {
  for (int d = 1; d <= 12; ++d) {
    const double k = x * d / std::numbers::pi;
    if (std::abs(k - std::round(k)) < 1e-9 && std::round(k) != 0) {
      const long n = std::lround(k);
      std::string s = (n == 1 ? "" : n == -1 ? "−" : Num(static_cast<double>(n), 3)) + "π";
      return d == 1 ? s : s + "/" + std::to_string(d);
    }
  }
  return Num(x, 3) + " rad";
}

std::string Amps(double a) { return Num(a, 3) + " A"; }

// "I₂" for the sweep column "i2_a".
std::string CurrentSymbol(const std::string& unit_key) {
  if (unit_key == "i1_a") return "I₁";
  if (unit_key == "i2_a") return "I₂";
  return "the current";
}

// "1" or "1–3" from an array of distinct counts.
std::string Counts(const json& counts) {
  if (!counts.is_array() || counts.empty()) return "";
  const int lo = counts.front().get<int>(), hi = counts.back().get<int>();
  return lo == hi ? std::to_string(lo) : std::to_string(lo) + "–" + std::to_string(hi);
}

// What claims 1–3 expect at a current pair.
const char* Expected(int claim) {
  if (claim == 1) return "three equilibria, the outer two stable";
  if (claim == 2) return "three equilibria, two of them stable";
  return "five equilibria, three of them stable";
}
const char* Multistable(int claim) { return claim == 3 ? "tristable" : "bistable"; }
int StableNeeded(int claim) { return claim == 3 ? 3 : 2; }

class Writer {
 public:
  Writer(int number, std::string verdict, const json& evidence)
      : n_(number), verdict_(std::move(verdict)), ev_(evidence) {}
  ClaimReading Read();
  // The readers, one per shape of evidence (kShapes).
  void EquilibriumPoint();
  void EquilibriumSweep();
  void Ramp();
  void ApproximateRoots();
  void NoOscillation();
  void NoOscillationGrows();
  void PeriodOne();
  void Sensitivity();
  void Bifurcation();
  void Hysteresis();
  void ChaoticAttractors();
  void SpectralPeaks();
  void HarmonicBalance();
  void ExperimentAgainstModel();

 private:
  void Row(const std::string& quantity, const std::string& value) {
    out_.numbers.emplace_back(quantity, value);
  }
  [[nodiscard]] bool Holds() const { return verdict_ == "holds"; }
  [[nodiscard]] bool NotComputed() const { return verdict_ == "not computed"; }
  void Source();  // the measurement's "source", said before the sentence
  // Whether a map claim about `region` has no cell there (then its reading says so).
  bool NoCellIn(int cells, const std::string& region);
  // `rest` after the source's prefix, or capitalised when there is none.
  [[nodiscard]] std::string Lead(std::string rest) const {
    if (prefix_.empty() && !rest.empty() && rest[0] >= 'a' && rest[0] <= 'z') rest[0] -= 'a' - 'A';
    return prefix_ + rest;
  }

  int n_;
  std::string verdict_;
  Evidence ev_;
  ClaimReading out_;
  std::string prefix_;  // "From the measured …: "
};

bool Writer::NoCellIn(int cells, const std::string& region) {
  if (cells > 0) return false;
  out_.sentence = "No cell of the map has " + region +
                  ": its grid does not reach the small amplitudes the claim is about.";
  out_.where = "the map has no cell with " + region;
  return true;
}

void Writer::Source() {
  const std::string s = ev_.Str("source");
  if (s.rfind("experiment: ", 0) == 0) prefix_ = "From " + s.substr(12) + ": ";
}

void Writer::EquilibriumPoint() {
  const double i1 = ev_.Num("current_1_a"), i2 = ev_.Num("current_2_a");
  const int eq = ev_.Int("equilibria"), stable = ev_.Int("stable");
  const bool outer = ev_.Bool("outer_two_stable"), symmetric = ev_.Bool("symmetric");
  const std::string at = "At I₁ = " + Amps(i1) + ", I₂ = " + Amps(i2);
  if (ev_.Has("message")) {
    out_.sentence = at + " the equilibria could not be computed: " + ev_.Str("message") + ".";
    out_.where = "not computed at " + at.substr(3);
    return;
  }
  std::string found = Count(eq, "equilibrium", "equilibria") + ", " + std::to_string(stable) +
                      " stable" + (outer ? ", the outer two among them" : "");
  found += symmetric ? "; the potential is symmetric" : "; the potential is asymmetric";
  out_.sentence = at + ": " + found + ". The claim expects " + Expected(n_) +
                  (n_ == 1 && i1 == i2 ? ", and a symmetric potential"
                   : n_ == 2           ? ", and an asymmetric potential"
                                       : "") +
                  ".";
  if (!Holds()) out_.where = "at I₁ = " + Amps(i1) + ", I₂ = " + Amps(i2) + ": " + found;
  Row("I₁ (A)", Num(i1, 4));
  Row("I₂ (A)", Num(i2, 4));
  Row("equilibria", std::to_string(eq));
  Row("stable equilibria", std::to_string(stable));
  Row("outer two stable", outer ? "yes" : "no");
  if (ev_.Has("potential_asymmetry"))
    Row("potential asymmetry", Num(ev_.Num("potential_asymmetry"), 3));
}

void Writer::EquilibriumSweep() {
  const std::string key = ev_.KeyStartingWith("failing_ranges_");
  const std::string unit_key = key.substr(std::string("failing_ranges_").size());
  const std::string sym = CurrentSymbol(unit_key);
  const int points = ev_.Int("sweep_points"), holds = ev_.Int("points_where_it_holds");
  const json& ranges = ev_.Get(key);
  std::string span;
  if (const json& r = ev_.Get("range_" + unit_key); r.is_array() && r.size() == 2)
    span = " from " + Num(r[0].get<double>(), 3) + " to " + Amps(r[1].get<double>());
  std::string fails;
  for (const json& r : ranges) {
    if (!fails.empty()) fails += "; ";
    const double from = r.value("from", NAN), to = r.value("to", NAN);
    fails += from == to ? sym + " = " + Amps(from) : Num(from, 3) + " ≤ " + sym + " ≤ " + Amps(to);
    if (r.contains("equilibria")) {
      const std::string eq = Counts(r["equilibria"]), st = Counts(r.value("stable", json()));
      fails += " (" + eq + (eq == "1" ? " equilibrium" : " equilibria") + ", " + st + " stable";
      const json& s = r.value("stable", json());
      const json& e = r["equilibria"];
      if (s.is_array() && !s.empty() && s.back().get<int>() < StableNeeded(n_))
        fails += std::string(": not ") + Multistable(n_);
      else if (e.is_array() && !e.empty() && e.front().get<int>() > (n_ == 3 ? 5 : 3))
        fails += std::string(": more than the claim's ") + (n_ == 3 ? "five" : "three");
      fails += ")";
    }
  }
  const std::string of = std::to_string(points) + " values of " + sym + span;
  if (holds == points)
    out_.sentence = "Holds at all " + of + ": " + Expected(n_) + " throughout.";
  else if (holds == 0)
    out_.sentence =
        "Fails at all " + of + ": " + fails + ". The claim expects " + Expected(n_) + ".";
  else
    out_.sentence = "Holds at " + std::to_string(holds) + " of the " + of + "; fails for " + fails +
                    ". Elsewhere there are " + Expected(n_) + ".";
  if (holds < points) out_.where = "fails for " + fails;
  Row("values of " + sym + " in the claim's sign region", std::to_string(points));
  Row("values where it holds", std::to_string(holds));
}

void Writer::Ramp() {
  ev_.Use("source");  // the ramp says what it is
  ev_.Use("rule");
  const int compared = ev_.Int("compared_currents"), two = ev_.Int("two_states_currents");
  const double share = ev_.Num("two_states_share");
  const std::string swept = ev_.Str("swept") == "current_1_a" ? "I₁" : "I₂";
  const std::string held = swept == "I₁" ? "I₂" : "I₁";
  std::string ramp = "In a ramp of " + swept + " up and down";
  if (ev_.Has("held_current_a"))
    ramp += " (" + held + " held at " + Amps(ev_.Num("held_current_a")) + ")";
  if (compared < 3) {
    out_.sentence = ramp + ", only " + std::to_string(compared) +
                    " currents of the claim's sign region have a settled reading in both "
                    "directions: too few to judge.";
    out_.where = "too few currents compared";
  } else if (two == 0) {
    out_.sentence = ramp + ", both directions settled on the same branch at all " +
                    std::to_string(compared) +
                    " currents of the claim's sign region: a ramp cannot show a second stable "
                    "state there, which it could reach only by a jump.";
    out_.where = "both ramp directions stayed on one branch";
    ev_.Use("note");
  } else {
    out_.sentence = ramp +
                    ", the rising and falling ramps settled on branches more than a jump "
                    "apart (two stable states) at " +
                    std::to_string(two) + " of the " + std::to_string(compared) +
                    " currents of the claim's sign region (" + Percent(share) +
                    "); bistability is confirmed where this reaches 90 %.";
    if (n_ == 3) {
      ev_.Use("note");
      out_.sentence +=
          " A ramp visits at most two branches at one current, so the third stable "
          "state of claim 3 cannot be seen.";
      out_.where = "a ramp can show two of the three stable states";
    } else if (!Holds()) {
      out_.where = "two states at only " + Percent(share) + " of the currents";
    }
  }
  if (const json& m = ev_.Get("models_two_states_share"); m.is_object() && !m.empty()) {
    std::string s;
    for (auto it = m.begin(); it != m.end(); ++it)
      s += (s.empty() ? "" : ", ") + Percent(it.value().get<double>()) + " (" + it.key() + ")";
    out_.sentence += " The models' ramps, read the same way: " + s + ".";
  }
  Row("currents compared", std::to_string(compared));
  Row("currents with two states", std::to_string(two));
}

void Writer::ApproximateRoots() {
  ev_.Use("deviations_measured_over");
  const int points = ev_.Int("sweep_points"),
            match = ev_.Int("points_where_count_matches_paper_case");
  const int roots = ev_.Int("compared_roots"),
            missing = ev_.Int("expected_roots_without_real_approximation");
  const double max = ev_.Num("max_deviation_rad"), mean = ev_.Num("mean_deviation_rad");
  const double tol = ev_.Num("tolerance_rad");
  std::string within, beyond;
  for (const auto& [label, d] : ev_.Get("max_deviation_by_label_rad").items()) {
    std::string& s = d.get<double>() <= tol ? within : beyond;
    s += (s.empty() ? "" : ", ") + ("θ" + label) + " (" + Num(d.get<double>(), 2) + " rad)";
    Row("largest deviation of θ" + label + " (rad)", Num(d.get<double>(), 3));
  }
  if (roots == 0) {
    out_.sentence = "No root could be paired: at none of the " + std::to_string(points) +
                    " values is the exact count that of the paper's case.";
    out_.where = "no root paired";
    return;
  }
  out_.sentence =
      "At " + std::to_string(match) + " of " + std::to_string(points) +
      " values the exact equilibria are as many as the paper's case predicts. There, "
      "pairing the " +
      std::to_string(roots) +
      " roots by letter, the approximate roots of Eq. (13) differ from Newton–Raphson's "
      "by at most " +
      Num(max, 2) + " rad and by " + Num(mean, 2) + " rad on average (tolerance " + Num(tol, 2) +
      " rad)";
  if (!beyond.empty()) out_.sentence += "; beyond it: " + beyond;
  if (!within.empty()) out_.sentence += "; within it: " + within;
  out_.sentence += ".";
  if (missing > 0)
    out_.sentence += " " + std::to_string(missing) + " expected roots have no real approximation.";
  if (!Holds()) {
    std::string w;
    if (!beyond.empty()) w = "roots beyond " + Num(tol, 2) + " rad: " + beyond;
    if (match < points)
      w += (w.empty() ? "" : "; ") + std::string("counts differ at ") +
           std::to_string(points - match) + " of " + std::to_string(points) + " values";
    out_.where = w;
  }
  Row("values swept", std::to_string(points));
  Row("values where the count matches the paper's case", std::to_string(match));
  Row("roots compared", std::to_string(roots));
  Row("largest deviation (rad)", Num(max, 3));
  Row("mean deviation (rad)", Num(mean, 3));
  Row("tolerance (rad)", Num(tol, 3));
  Row("expected roots without a real approximation", std::to_string(missing));
}

void Writer::NoOscillation() {
  Source();
  ev_.Use("rule");
  const double small = ev_.Num("small_amplitude_a");
  const int cells = ev_.Int("small_amplitude_cells");
  const double share = ev_.Num("small_amplitude_no_oscillation_share");
  const double all = ev_.Num("no_oscillation_share");
  const std::string region = "0 < Im ≤ " + Amps(small);
  if (NoCellIn(cells, region)) return;
  out_.sentence =
      Lead("of the " + std::to_string(cells) + " cells with " + region + ", " + Percent(share) +
           " show no oscillation (class 0); the claim holds at 90 % and in part at 50 %. "
           "Over the whole map " +
           Percent(all) + " of the cells are at rest.");
  if (!Holds())
    out_.where = "at rest at only " + Percent(share) + " of the cells with Im ≤ " + Amps(small);
  Row("small amplitudes: Im up to (A)", Num(small, 3));
  Row("cells at small amplitudes", std::to_string(cells));
  Row("of them at rest", Percent(share));
  Row("cells at rest, whole map", Percent(all));
}

void Writer::NoOscillationGrows() {
  ev_.Use("rule");
  const double as = ev_.Num("alpha_smaller_rad"), al = ev_.Num("alpha_larger_rad");
  const double s = ev_.Num("no_oscillation_share_smaller_alpha");
  const double l = ev_.Num("no_oscillation_share_larger_alpha");
  const double ss = ev_.Num("small_amplitude_no_oscillation_share_smaller_alpha");
  const double sl = ev_.Num("small_amplitude_no_oscillation_share_larger_alpha");
  std::string maps;
  for (const json& m : ev_.Get("maps"))
    if (m.is_string()) maps += (maps.empty() ? "" : " and ") + m.get<std::string>();
  const bool grows = l > s, rest = ss >= 0.9 && sl >= 0.9;
  out_.sentence = "At α = " + Angle(as) + ", " + Percent(s) +
                  " of the map's cells are at rest; at α = " + Angle(al) + ", " + Percent(l) +
                  (maps.empty() ? "" : " (maps " + maps + ")") +
                  ": the region without oscillation " +
                  (grows ? "grows with α" : "does not grow with α") + ". At small amplitudes " +
                  Percent(ss) + " and " + Percent(sl) + " of the cells are at rest" +
                  (rest ? "." : ", where the claim needs 90 %.");
  if (!grows)
    out_.where = "the region at rest does not grow with α";
  else if (!rest)
    out_.where = "grows with α, but at small Im only " + Percent(ss) + " and " + Percent(sl) +
                 " of the cells are at rest";
  Row("α, smaller", Angle(as));
  Row("α, larger", Angle(al));
  Row("cells at rest, smaller α", Percent(s));
  Row("cells at rest, larger α", Percent(l));
  Row("at small amplitudes, smaller α", Percent(ss));
  Row("at small amplitudes, larger α", Percent(sl));
}

void Writer::PeriodOne() {
  Source();
  ev_.Use("rule");
  const double small = ev_.Num("small_amplitude_a");
  const int cells = ev_.Int("small_amplitude_cells");
  const double cell_share = ev_.Num("period_1_share");
  const double row_share = ev_.Num("frequencies_all_period_1_share");
  std::string f;
  const json& list = ev_.Get("frequencies_not_all_period_1_hz_first_20");
  for (std::size_t k = 0; k < list.size() && k < 6; ++k)
    f += (f.empty() ? "" : ", ") + Num(list[k].get<double>(), 3);
  if (list.size() > 6) f += ", …";
  const std::string region = "0 < Im ≤ " + Amps(small);
  if (NoCellIn(cells, region)) return;
  out_.sentence =
      Lead("at " + Percent(row_share) + " of the frequencies every cell with " + region +
           " is period 1 (the claim holds at 95 %); " + Percent(cell_share) + " of those " +
           std::to_string(cells) + " cells are period 1 (in part at 50 %).");
  if (!f.empty()) out_.sentence += " Not period 1 throughout at f = " + f + " Hz.";
  if (!Holds())
    out_.where = "period 1 throughout at only " + Percent(row_share) + " of the frequencies" +
                 (f.empty() ? "" : " (not at f = " + f + " Hz)");
  Row("small amplitudes: Im up to (A)", Num(small, 3));
  Row("cells at small amplitudes", std::to_string(cells));
  Row("of them period 1", Percent(cell_share));
  Row("frequencies with period 1 throughout", Percent(row_share));
}

void Writer::Sensitivity() {
  Source();
  ev_.Use("rule");
  const double split = ev_.Num("split_hz");
  const double above = ev_.Num("neighbour_change_rate_above");
  const double below = ev_.Num("neighbour_change_rate_below");
  const json& r = ev_.Get("ratio");
  const std::string ratio = r.is_number() ? Num(r.get<double>(), 2) : "unbounded";
  const std::string f = Num(split, 3) + " Hz";
  out_.sentence = Lead("neighbouring cells (in f or Im) differ in class at " + Percent(above) +
                       " of the pairs above " + f + " and at " + Percent(below) +
                       " below: the map is " + ratio + " times as sensitive above " + f +
                       " as below (the claim holds at 1.5, in part above 1).");
  if (!Holds())
    out_.where = (r.is_number() && r.get<double>() < 1 ? "less" : "barely more") +
                 std::string(" sensitive above ") + f + " than below (ratio " + ratio + ")";
  Row("class changes between neighbours above " + f, Percent(above));
  Row("class changes between neighbours below " + f, Percent(below));
  Row("ratio", ratio);
}

void Writer::Bifurcation() {
  ev_.Use("agreement_rule");
  const int differ = ev_.Int("values_where_fixed_and_continued_differ");
  const int compared = ev_.Int("values_compared");
  const double share = ev_.Num("lyapunov_agreement_share");
  out_.sentence =
      "The diagram from fixed initial states and the one continued from the previous "
      "value differ at " +
      std::to_string(differ) + " of " + std::to_string(compared) + " values" +
      (differ > 0 ? " (coexisting responses)" : " (no sign of multistability)") +
      "; the Lyapunov exponent agrees with the period class (λ₁ < 0.02 s⁻¹ for "
      "periods 0–10, λ₁ > −0.02 s⁻¹ for longer or chaotic ones) at " +
      Percent(share) + " of the values, where the claim needs 90 %.";
  std::string w;
  if (differ == 0) w = "the two diagrams never differ";
  if (share < 0.9)
    w += (w.empty() ? "" : "; ") + std::string("λ₁ agrees with the class at only ") +
         Percent(share) + " of the values";
  if (!Holds()) out_.where = w;
  Row("values compared", std::to_string(compared));
  Row("values where the diagrams differ", std::to_string(differ));
  Row("λ₁ agrees with the class", Percent(share));
}

void Writer::Hysteresis() {
  const std::string source = ev_.Str("source");
  ev_.Use("scope");
  const int compared = ev_.Int("values_compared");
  const int differ = ev_.Int("values_where_rising_and_falling_differ");
  const std::string what =
      source.rfind("experiment: ", 0) == 0 ? source.substr(12) : "stepped sine";
  if (compared < 5) {
    out_.sentence = "In the " + what + ", only " + std::to_string(compared) +
                    " values were visited in both directions: too few to judge.";
    out_.where = "too few values";
  } else {
    out_.sentence = "In the " + what + ", the rising and falling visits differ at " +
                    std::to_string(differ) + " of " + std::to_string(compared) + " values" +
                    (differ > 0 ? ": hysteresis, two coexisting responses." : ": no hysteresis.");
    if (!Holds()) out_.where = "no hysteresis at the " + std::to_string(compared) + " values";
  }
  if (const json& m = ev_.Get("models_values_that_differ"); m.is_object() && !m.empty()) {
    std::string s;
    for (auto it = m.begin(); it != m.end(); ++it)
      s += (s.empty() ? "" : ", ") + it.key() + " at " + std::to_string(it.value().get<int>());
    out_.sentence += " The models through the same protocol differ at: " + s + ".";
  }
  out_.sentence +=
      " This is the multistability half of the claim; the Lyapunov half is not "
      "measured from an encoder log.";
  Row("values compared", std::to_string(compared));
  Row("values where rising ≠ falling", std::to_string(differ));
}

void Writer::ChaoticAttractors() {
  const int expected = ev_.Int("expected"), distinct = ev_.Int("distinct_attractors");
  const int chaotic = ev_.Int("chaotic_distinct_attractors");
  const double zero = ev_.Num("lyapunov_zero_per_s");
  out_.sentence = "The initial states reach " +
                  Count(distinct, "distinct attractor", "distinct attractors") + ", " +
                  std::to_string(chaotic) + " of them chaotic (λ₁ > " + Num(zero, 2) +
                  " s⁻¹); the paper names " + std::to_string(expected) + " chaotic attractors.";
  if (!Holds())
    out_.where = std::to_string(chaotic) + " chaotic attractor" + (chaotic == 1 ? "" : "s") +
                 " of the " + std::to_string(expected) + " named";
  Row("distinct attractors", std::to_string(distinct));
  Row("of them chaotic", std::to_string(chaotic));
  Row("named by the paper", std::to_string(expected));
}

std::string Labels(const json& list) {
  std::string s;
  for (const json& x : list)
    if (x.is_string()) s += (s.empty() ? "" : ", ") + x.get<std::string>();
  return s.empty() ? "none" : s;
}

void Writer::SpectralPeaks() {
  const std::string expected = Labels(ev_.Get("expected"));
  const std::string top = Labels(ev_.Get("largest_peaks"));
  const std::string all = Labels(ev_.Get("all_peaks_by_amplitude"));
  const std::string period = ev_.Str("period");
  out_.sentence = "The largest spectral peaks are " + top + " (all, by amplitude: " + all +
                  "); the paper names " + expected + "." +
                  (period.empty() ? "" : " The response is " + period + ".");
  std::string missing;
  for (const json& e : ev_.Get("expected")) {
    bool in = false;
    for (const json& t : ev_.Get("largest_peaks")) in = in || t == e;
    if (!in) missing += (missing.empty() ? "" : ", ") + e.get<std::string>();
  }
  if (!Holds() && !missing.empty()) out_.where = missing + " not among the largest peaks";
  Row("largest peaks", top);
  Row("named by the paper", expected);
  Row("period class", period.empty() ? "–" : period);
}

void Writer::HarmonicBalance() {
  const double threshold = ev_.Num("threshold_a");
  const int above = ev_.Int("points_above");
  const int paper = ev_.Int("paper_polynomial_within_tolerance");
  const int ours = ev_.Int("our_balance_within_tolerance");
  const double tol = ev_.Num("tolerance_relative");
  ev_.Use("simulated_reference");
  if (above == 0) {
    out_.sentence = "No simulated amplitude lies above Im = " + Amps(threshold) + ".";
    out_.where = "nothing above " + Amps(threshold);
    return;
  }
  out_.sentence = "Above Im = " + Amps(threshold) + " (" + std::to_string(above) +
                  " amplitudes), a root of the paper's polynomial, Eq. (20), lies within " +
                  Percent(tol) + " of model 1's simulated f/2 amplitude at " +
                  std::to_string(paper) +
                  " of them; a root of the balance as this project "
                  "derives it at " +
                  std::to_string(ours) + ".";
  if (!Holds())
    out_.where = "Eq. (20) within " + Percent(tol) + " at " + std::to_string(paper) + " of " +
                 std::to_string(above) + " amplitudes above " + Amps(threshold);
  Row("amplitudes above the threshold", std::to_string(above));
  Row("Eq. (20) within the tolerance", std::to_string(paper));
  Row("our balance within the tolerance", std::to_string(ours));
  Row("tolerance (relative)", Percent(tol));
}

void Writer::ExperimentAgainstModel() {
  ev_.Use("rule");
  const int states = ev_.Int("initial_states");
  const std::string exp = ev_.Str("experiment"), model = ev_.Str("model");
  const json& d = ev_.Get("distinct_attractors");
  const int e = d.value("experiment", 0);
  Row("initial states", std::to_string(states));
  Row("attractors, experiment", std::to_string(e));
  std::string models;
  for (auto it = d.begin(); it != d.end(); ++it) {
    if (it.key() == "experiment") continue;
    const std::string name = it.key() == "model"
                                 ? (model.empty() ? "the model" : "the model (" + model + ")")
                                 : "model " + it.key().substr(it.key().size() - 1);
    models +=
        (models.empty() ? "" : ", ") + name + " reaches " + std::to_string(it.value().get<int>());
    Row("attractors, " + name, std::to_string(it.value().get<int>()));
  }
  if (ev_.Has("why")) {
    out_.sentence = "Not computed: " + ev_.Str("why") + ".";
    out_.where = ev_.Str("why");
    return;
  }
  out_.sentence = "From " + std::to_string(states) + " initial states the experiment" +
                  (exp.empty() ? "" : " (" + exp + ")") + " reaches " +
                  Count(e, "attractor", "attractors") + "; " + models + ".";
  out_.sentence += Holds() ? " Both are multistable." : " They are not both multistable.";
  if (!Holds())
    out_.where = "the experiment reaches " + Count(e, "attractor", "attractors") + ", " + models;
}

// The shapes of evidence: the claims they answer, a key (or the prefix of one) that tells the
// shape apart, and its reader; the first that matches reads the claim.
struct Shape {
  int first_claim, last_claim;
  const char* key;  // "" for any evidence
  void (Writer::*read)();
};
constexpr Shape kShapes[] = {
    {1, 3, "failing_ranges_", &Writer::EquilibriumSweep},
    {1, 3, "compared_currents", &Writer::Ramp},
    {1, 3, "equilibria", &Writer::EquilibriumPoint},
    {4, 4, "", &Writer::ApproximateRoots},
    {5, 5, "alpha_smaller_rad", &Writer::NoOscillationGrows},
    {5, 5, "small_amplitude_cells", &Writer::NoOscillation},
    {6, 6, "", &Writer::PeriodOne},
    {7, 7, "", &Writer::Sensitivity},
    {8, 8, "values_where_fixed_and_continued_differ", &Writer::Bifurcation},
    {8, 8, "values_where_rising_and_falling_differ", &Writer::Hysteresis},
    {9, 9, "", &Writer::ChaoticAttractors},
    {10, 10, "", &Writer::SpectralPeaks},
    {11, 11, "", &Writer::HarmonicBalance},
    {12, 12, "", &Writer::ExperimentAgainstModel},
};

ClaimReading Writer::Read() {
  for (const Shape& shape : kShapes) {
    if (n_ < shape.first_claim || n_ > shape.last_claim) continue;
    if (*shape.key != '\0' && ev_.KeyStartingWith(shape.key).empty()) continue;
    (this->*shape.read)();
    break;
  }
  if (out_.sentence.empty()) out_.sentence = "The computation gives no reading of this claim.";
  if (NotComputed() && out_.where.empty()) out_.where = "its evidence does not decide it";
  out_.unread = ev_.Unread();
  return out_;
}

}  // namespace

std::string Percent(double share) {
  if (!std::isfinite(share)) return "–";
  const double p = 100.0 * share;
  return (p == 0.0 || p >= 99.5 ? Num(std::round(p), 3) : Num(p, 2)) + " %";
}

ClaimReading ReadClaim(int number, const std::string& verdict, const json& evidence) {
  return Writer(number, verdict, evidence).Read();
}

}  // namespace magpend::report
