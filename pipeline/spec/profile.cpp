#include "pipeline/spec/profile.hpp"

#include <algorithm>

namespace magpend {

void QuickStrobe(StrobeOptions* s) {
  s->transient_periods = std::min(s->transient_periods, 80.0);
  s->sample_periods = std::min(s->sample_periods, std::max(2 * s->max_period + 2, 24));
}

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
  ApplyQuick(&spec->analysis);  // each kind's own cut (pipeline/kinds)
  return true;
}

}  // namespace magpend
