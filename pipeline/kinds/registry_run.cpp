// registry_run.cpp: the one call from the registry into the kinds' runs. Apart from the rest of
// the registry so that the spec side (registry.cpp and the kinds' *_spec.cpp) builds without the
// physics (the spec fuzzer links it alone).
#include "pipeline/kinds/registry.hpp"

namespace magpend {

AnalysisOutput RunKind(const AnalysisSpec& a, const RunContext& c) {
  return std::visit([&](const auto& k) { return k.Run(c); }, a);
}

}  // namespace magpend
