// protocol_source.hpp: where the log of an experiment kind that runs a protocol comes from (the
// virtual rig runs it, or a user's log follows it) and which other experiments it is set against.
// Shared by the kinds of Figs 2, 3 (quasi_static.hpp) and 8, 13 (stepped_sine.hpp): the rig's log
// is written as logs/run_0.csv (+ .lvm) and logs/truth.json like the rig kind's, so that
// `logs: [{experiment: <id>}]` reads it back, and a user's log goes through the same reading.
//
//   rig: {seed: 2101, bearing_friction_scale: 1.15, write_lvm: true}   or   logs: [{file: a.csv}]
//   models: [fig02a, fig02a_m2]
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/io/encoder_log.hpp"
#include "core/rig/virtual_rig.hpp"
#include "pipeline/kinds/kind.hpp"
#include "pipeline/kinds/log_source.hpp"

namespace magpend {

struct ProtocolSource {
  bool rig = true;                       // the virtual rig runs the protocol (else: logs)
  std::uint64_t seed = 1;                // the rig's seed
  double bearing_friction_scale = 1.15;  // the rig's Stribeck levels over the table's
  bool write_lvm = true;                 // an LVM copy of the rig's log
  std::vector<LogSource> logs;           // one log following the spec's protocol
  std::vector<std::string> models;       // experiments the reading is set against
};

// `rig: {seed, bearing_friction_scale, write_lvm}` or `logs: [...]` (exactly one), `models`.
void ReadProtocolSource(spec_detail::MapReader& m, const ExperimentSpec& s, ProtocolSource* src);

// The protocol's log, its description for result.json, and the files to write beside it.
struct ProtocolLog {
  EncoderLog log;
  nlohmann::json described;
  std::vector<std::pair<std::string, std::string>> files;
};

// The source's log: the rig runs `run` (rig sources) or the user's log is read. "" or why not;
// *bad_input tells a bad or missing log (exit 2) from a failed rig run.
std::string LoadProtocolLog(const RunContext& ctx, const ProtocolSource& src, const RigRun& run,
                            ProtocolLog* out, bool* bad_input);

// The log's angle with its known offset removed.
std::vector<double> ProtocolTheta(const EncoderLog& log);

// The source in a protocol kind's output: summary "source", "logs", "models" (and "truth" for the
// rig), and the rig's log files to write.
void AddProtocolSource(const ProtocolSource& src, ProtocolLog* log, AnalysisOutput* out);

// A compared experiment (one of `models`) that must have run as analysis `kind`: its result.json,
// or "" replaced by why not (has not run, failed, another kind).
std::string LoadCompared(const RunContext& ctx, const std::string& id, const std::string& kind,
                         nlohmann::json* result);
// Its table `name`, or why not ("wrote no <name> table").
std::string ReadComparedTable(const RunContext& ctx, const std::string& id,
                              const nlohmann::json& result, const std::string& name, Table* t);

}  // namespace magpend
