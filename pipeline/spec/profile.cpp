#include "spec/profile.hpp"

#include <algorithm>
#include <variant>

namespace magpend {

namespace {

template <class T>
void Cap(T* value, T cap) {
  *value = std::min(*value, cap);
}

// The strobe window of a classifier: shorter transient, the fewest samples that still tell
// period 10 from chaos (sample_periods must exceed max_period).
void Quick(StrobeOptions* s) {
  Cap(&s->transient_periods, 80.0);
  s->sample_periods = std::min(s->sample_periods, std::max(2 * s->max_period + 2, 24));
}

struct QuickAnalysis {
  void operator()(EquilibriaAnalysis& a) const { Cap(&a.options.grid_points, 4001); }
  void operator()(EquilibriumSweepAnalysis& a) const {
    Cap(&a.count, 101);
    Cap(&a.options.grid_points, 4001);
  }
  void operator()(PotentialAnalysis& a) const { Cap(&a.options.points, 1001); }
  void operator()(TrajectoryAnalysis&) const {}
  void operator()(ForcedResponseAnalysis& a) const {
    Quick(&a.strobe);
    Cap(&a.lyapunov_periods, 32);
  }
  void operator()(BifurcationAnalysis& a) const {
    Cap(&a.options.count, 48);
    Cap(&a.options.lyapunov_periods, 16);
    Quick(&a.options.strobe);
  }
  void operator()(HarmonicBalanceAnalysis& a) const {
    Cap(&a.count, 10);
    Cap(&a.sweep.simulation.transient_drive_periods, 80.0);
    Cap(&a.sweep.simulation.sample_response_periods, 8);
  }
  void operator()(PeriodMapAnalysis& a) const {
    PeriodMapOptions& o = a.options;
    Cap(&o.frequency_count, 36);
    Cap(&o.amplitude_count, 36);
    Cap(&o.engine.transient_periods, 100);
    o.engine.sample_periods = std::min(o.engine.sample_periods, 2 * o.engine.max_period + 4);
    Cap(&o.sensitivity_sample, 24);
    Cap(&o.reference_sample, 4);
  }
  void operator()(BasinsAnalysis& a) const {
    Cap(&a.options.theta_count, 120);
    Cap(&a.options.velocity_count, 120);
    Cap(&a.options.exit_check_sample, 24);
    Cap(&a.options.reference_sample, 4);
    Cap(&a.options.reference_time_s, 20.0);
  }
  void operator()(RigAnalysis&) const {}  // the rig's runs are cheap; fits read them whole
  void operator()(FitAnalysis& a) const {
    Cap(&a.options.max_iterations, 30);
    Cap(&a.options.robust_rounds, 1);
    Cap(&a.options.to_s, a.options.from_s + 8.0);  // the first 8 s of every log
  }
  void operator()(LogsAnalysis&) const {}
  void operator()(RigViewAnalysis&) const {}
};

}  // namespace

const std::vector<std::string>& ProfileNames() {
  static const std::vector<std::string> kNames = {"full", "quick"};
  return kNames;
}

bool ApplyProfile(const std::string& profile, ExperimentSpec* spec, std::string* why) {
  if (profile == "full") {
    spec->profile = profile;
    return true;
  }
  if (profile != "quick") {
    if (why != nullptr) *why = "unknown profile '" + profile + "' (profiles: full, quick)";
    return false;
  }
  spec->profile = profile;
  if (spec->composite) return true;
  std::visit(QuickAnalysis{}, spec->analysis);
  return true;
}

}  // namespace magpend
