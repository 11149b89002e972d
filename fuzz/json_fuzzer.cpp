// libFuzzer target: the JSON reader of results, manifests, index files and fit JSON
// (core/io/json_file, with its nesting bound), then every kind's summary check and the views on
// what it parsed, as `compare`, `report` and the composites read a result. Any input is a document
// or a FileError; a document is a summary or a JsonFieldError naming the key.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/analysis/summaries/constant.hpp"
#include "core/analysis/summaries/curves.hpp"
#include "core/analysis/summaries/experiment.hpp"
#include "core/analysis/summaries/forced.hpp"
#include "core/analysis/summaries/orbits.hpp"
#include "core/analysis/summaries/quasi_static.hpp"
#include "core/analysis/summaries/shared.hpp"
#include "core/analysis/summaries/stepped_sine.hpp"
#include "core/analysis/summaries/summary_of.hpp"
#include "core/analysis/summaries/sweeps.hpp"
#include "core/analysis/summaries/trajectory.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/json_file.hpp"

namespace {

template <class... S>
void CheckAll(const nlohmann::json& doc) {
  (
      [&] {
        try {
          (void)magpend::SummaryOf<S>(doc);
          (void)magpend::SummaryOf<S>(doc, magpend::kView);
        } catch (const magpend::JsonFieldError&) {
        }
      }(),
      ...);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  nlohmann::json doc;
  try {
    doc = magpend::ParseJson(std::string_view(reinterpret_cast<const char*>(data), size),
                             "fuzz.json");
  } catch (const magpend::FileError&) {
    return 0;
  }
  if (!doc.is_object()) return 0;
  using namespace magpend;
  CheckAll<ProtocolSourceView, ResponsesView, NoOscillationView, EquilibriaSummary,
           EquilibriumSweepSummary, PotentialSummary, RigViewSummary, BifurcationCurvesSummary,
           RigSummary, LogsSummary, FitSummary, ForcedResponseSummary, BifurcationSummary,
           HarmonicBalanceSummary, PeriodicOrbitSummary, ContinuationSummary,
           EquilibriumRampSummary, SmallOscillationsSummary, SteppedSineSummary,
           SteppedSineMapSummary, PeriodMapSummary, BasinsSummary, TrajectorySummary>(doc);
  (void)doc.dump();
  return 0;
}
