// shared.hpp: views of the summaries, the keys that several kinds' summaries share, for readers
// that take any of those kinds (read with SummaryOf<View>(result, kView): the other keys are
// ignored, these are checked).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/io/json_fields.hpp"

namespace magpend {

// The protocol kinds (equilibrium_ramp, small_oscillations, stepped_sine, stepped_sine_map): where
// their experiment came from (pipeline/kinds/protocol_source: AddProtocolSource).
struct ProtocolSourceView {
  std::string source;
  static const std::vector<JsonField<ProtocolSourceView>>& Fields() {
    using S = ProtocolSourceView;
    static const std::vector<JsonField<S>> f{
        {"source", &S::source, "rig (the virtual rig ran the protocol) or logs"}};
    return f;
  }
};

// `own` and the fields of a protocol kind's source (pipeline/kinds/protocol_source:
// AddProtocolSource), for an S with the members source, logs, models and truth; `models`: what
// its models are.
template <class S>
std::vector<JsonField<S>> WithProtocolSource(std::vector<JsonField<S>> own, const char* models) {
  own.insert(
      own.end(),
      {{"source", &S::source, "where the log comes from: rig or logs"},
       {"logs", &S::logs,
        "the log read: [{rig, seed, file}] for the rig, [{experiment, run, file}] or "
        "[{file}] for logs",
        "array"},
       {"models", &S::models, models, "array"},
       {"truth", &S::truth, "the rig's truth file (logs/truth.json); only when the rig ran"}});
  return own;
}

// The response kinds (forced_response, rig, logs): the responses' attractors.
struct ResponsesView {
  std::int64_t distinct_attractors = 0;
  static const std::vector<JsonField<ResponsesView>>& Fields() {
    using S = ResponsesView;
    static const std::vector<JsonField<S>> f{
        {"distinct_attractors", &S::distinct_attractors, "attractors told apart"}};
    return f;
  }
};

// The maps whose cells are classed (period_map, stepped_sine_map): claim 5's shares and the coil
// angle they were read at.
struct NoOscillationView {
  double no_oscillation_share = 0.0;
  double small_amplitude_no_oscillation_share = 0.0;
  double alpha_rad = 0.0;
  static const std::vector<JsonField<NoOscillationView>>& Fields() {
    using S = NoOscillationView;
    static const std::vector<JsonField<S>> f{
        {"no_oscillation_share", &S::no_oscillation_share, "share of the cells of class 0"},
        {"small_amplitude_no_oscillation_share", &S::small_amplitude_no_oscillation_share,
         "share of class 0 among the small-amplitude cells"},
        {"alpha_rad", &S::alpha_rad, "the coils' angle α, rad"}};
    return f;
  }
};

}  // namespace magpend
