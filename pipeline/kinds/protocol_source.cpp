#include "pipeline/kinds/protocol_source.hpp"

#include <exception>
#include <filesystem>

#include "core/io/atomic_file.hpp"
#include "core/io/json_file.hpp"
#include "core/io/lvm.hpp"
#include "core/model/pendulum.hpp"
#include "pipeline/kinds/experiment.hpp"
#include "pipeline/spec/read_options.hpp"
#include "pipeline/spec/spec.hpp"

namespace magpend {

using spec_detail::MapReader;
using spec_detail::Range;

namespace {

// The rig's run of the protocol, written as logs/run_0.csv (+ .lvm) and logs/truth.json.
std::string RunRig(const RunContext& ctx, const ProtocolSource& src, const RigRun& run,
                   ProtocolLog* out) {
  RigBuild b;
  b.pendulum = ctx.pendulum.parameters();
  b.bearing_friction_scale = src.bearing_friction_scale;
  b.seed = src.seed;
  nlohmann::json truth;
  try {
    out->log = SimulateRig(b, run, &truth);
  } catch (const std::exception& e) {
    return std::string("rig run: ").append(e.what());
  }
  out->log.metadata["experiment"] = ctx.spec.id;
  out->log.metadata["run"] = std::to_string(0);  // (a literal here trips GCC 12 -Wrestrict)
  out->log.source = "logs/run_0.csv";
  out->files.emplace_back("logs/run_0.csv", FormatEncoderLog(out->log));
  if (src.write_lvm) out->files.emplace_back("logs/run_0.lvm", FormatLvm(out->log));
  truth["log"] = "logs/run_0.csv";
  std::string truth_text = nlohmann::json({{"runs", {truth}}}).dump(2);
  truth_text += '\n';
  out->files.emplace_back("logs/truth.json", std::move(truth_text));
  out->described = nlohmann::json::array(
      {{{"rig", "virtual rig (simulated; docs/model.md §6), not a measurement"},
        {"seed", src.seed},
        {"file", "logs/run_0.csv"}}});
  return "";
}

}  // namespace

std::string LoadProtocolLog(const RunContext& ctx, const ProtocolSource& src, const RigRun& run,
                            ProtocolLog* out, bool* bad_input) {
  *bad_input = !src.rig;
  if (src.rig) return RunRig(ctx, src, run, out);
  std::vector<EncoderLog> logs;
  std::vector<nlohmann::json> truths;
  std::string why;
  if (!LoadLogSources(src.logs, ctx.out_root, &logs, &truths, &out->described, &why)) return why;
  out->log = std::move(logs.front());
  return "";
}

void AddProtocolSource(const ProtocolSource& src, ProtocolLog* log, AnalysisOutput* out) {
  out->summary["source"] = src.rig ? "rig" : "logs";
  out->summary["logs"] = log->described;
  out->summary["models"] = src.models;
  if (src.rig) out->summary["truth"] = "logs/truth.json";
  out->files = std::move(log->files);
}

std::string LoadCompared(const RunContext& ctx, const std::string& id, const std::string& kind,
                         nlohmann::json* result) {
  const auto file = ctx.out_root / id / "result.json";
  const std::string name = std::string("model experiment '").append(id).append("'");
  std::error_code ec;
  if (!std::filesystem::exists(file, ec))
    return std::string(name).append(" has not run (no ").append(file.string()).append(")");
  *result = ReadJsonObject(file);
  if (result->value("status", "") != "ok") return std::string(name).append(" failed");
  if ((*result)["analysis"].value("kind", "") != kind)
    return std::string(name)
        .append(std::string("aeiou").find(kind.front()) != std::string::npos ? " is not an "
                                                                             : " is not a ")
        .append(kind);
  return "";
}

std::string ReadComparedTable(const RunContext& ctx, const std::string& id,
                              const nlohmann::json& result, const std::string& name, Table* t) {
  std::string file;
  for (const auto& e : result.value("tables", nlohmann::json::array()))
    if (e.value("name", "") == name) file = e.value("file", "");
  if (file.empty())
    return std::string("model experiment '")
        .append(id)
        .append("' wrote no ")
        .append(name)
        .append(" table");
  *t = ReadCsv(ctx.out_root / id / file);
  return "";
}

std::vector<double> ProtocolTheta(const EncoderLog& log) {
  std::vector<double> theta = log.ThetaRad();
  if (log.known_offset_rad)
    for (double& v : theta) v -= *log.known_offset_rad;
  return theta;
}

}  // namespace magpend
