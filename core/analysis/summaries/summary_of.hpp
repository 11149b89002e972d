// summary_of.hpp: a result.json's summary as its kind's struct (core/analysis/summaries/*.hpp),
// for the readers of results: the figures, the composites and the report.
//
//   const PeriodMapSummary s = SummaryOf<PeriodMapSummary>(result);   // throws JsonFieldError
//   const ProtocolSourceView v = SummaryOf<ProtocolSourceView>(result, kView);  // shared keys
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "core/io/json_fields.hpp"

namespace magpend {

// A view (core/analysis/summaries/shared.hpp) reads the keys it names and ignores the others.
inline constexpr bool kView = true;

template <class S>
S SummaryOf(const nlohmann::json& result, bool view = false) {
  const auto a = result.find("analysis");
  if (a == result.end() || !a->is_object()) throw JsonFieldError("result.json has no analysis");
  const auto s = a->find("summary");
  const auto k = a->find("kind");
  const std::string kind = k != a->end() && k->is_string() ? k->get<std::string>() : "?";
  if (s == a->end()) throw JsonFieldError("result.json of kind " + kind + " has no summary");
  return FromJson<S>(*s, "the summary of kind " + kind, !view);
}

}  // namespace magpend
